// footnav track --plot, footnav report and footnav eval --html from the outside, on a
// simulated walk with two floors (paper-4).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_paths.hpp"
#include "xml_check.hpp"

namespace {

namespace fs = std::filesystem;

std::string binary() { return footnav::test::footnav_binary(); }

int run(const std::string& args) {
  const int rc = std::system((binary() + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

size_t count(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

class CliReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("footnav_report_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    ok_ = fs::exists(binary()) &&
          run("simulate --scenario paper-4 --seed 3 --rate 100 -q -o " + (dir_ / "walk.csv").string() +
              " --truth " + (dir_ / "truth.csv").string()) == 0;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  void SetUp() override {
    if (!fs::exists(binary())) GTEST_SKIP() << "footnav binary missing: " << binary();
    ASSERT_TRUE(ok_) << "footnav simulate failed";
  }
  static inline fs::path dir_;
  static inline bool ok_ = false;
};

TEST_F(CliReport, TrackPlotIsValidSvgWithTheSteps) {
  const fs::path svg = dir_ / "walk.svg", summary = dir_ / "summary.json";
  ASSERT_EQ(run("track " + (dir_ / "walk.csv").string() + " -q --plot " + svg.string() +
                " --summary " + summary.string()),
            0);
  const std::string text = slurp(svg);
  EXPECT_EQ(footnav::test::xml_fault(text), "");
  const std::string sum = slurp(summary);
  const size_t at = sum.find("\"steps\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(count(text, "class=\"step-marker\""), std::stoul(sum.substr(at + 8)));
  // paper-4 climbs two floors: the height profile is there with its floors.
  EXPECT_EQ(count(text, "class=\"plot height\""), 1u);
  EXPECT_GE(count(text, "class=\"floor\""), 2u);
}

TEST_F(CliReport, ReportIsSelfContainedAndHasTheTruth) {
  const fs::path html = dir_ / "walk.html";
  ASSERT_EQ(run("report " + (dir_ / "walk.csv").string() + " -q --truth " +
                (dir_ / "truth.csv").string() + " -o " + html.string()),
            0);
  const std::string text = slurp(html);
  EXPECT_LT(text.size(), 1u << 20);
  EXPECT_EQ(count(text, "src=\"http"), 0u);
  EXPECT_EQ(count(text, "<link"), 0u);
  EXPECT_GE(count(text, "class=\"truth-path\""), 2u);  // top view and height
  EXPECT_NE(text.find("position_rmse_2d_m"), std::string::npos);
  EXPECT_NE(text.find("id=\"view3d\""), std::string::npos);
  // A missing recording fails with status 1 and writes nothing.
  EXPECT_EQ(run("report " + (dir_ / "none.csv").string() + " -o " + (dir_ / "none.html").string()), 1);
  EXPECT_FALSE(fs::exists(dir_ / "none.html"));
}

TEST_F(CliReport, EvalHtmlLinksEachRecordingsReport) {
  const fs::path manifest = dir_ / "manifest.json";
  std::ofstream(manifest) << R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "sim-paper-4", "path": "walk.csv", "format": "footnav-csv", "truth": [{"kind": "closed_loop"}]},
    {"id": "missing", "path": "nothing.csv", "format": "footnav-csv", "truth": [{"kind": "closed_loop"}]}]})";
  const fs::path page = dir_ / "eval.html";
  // One recording fails to read: exit 1, but the page is written with its error.
  EXPECT_EQ(run("eval --manifest " + manifest.string() + " --jobs 2 --html " + page.string()), 1);
  const std::string text = slurp(page);
  EXPECT_NE(text.find("href=\"eval_reports/sim-paper-4.html\""), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "eval_reports" / "sim-paper-4.html"));
  EXPECT_FALSE(fs::exists(dir_ / "eval_reports" / "missing.html"));
  EXPECT_NE(text.find("return_error_2d_m"), std::string::npos);
  EXPECT_NE(text.find("id=\"thumb-sim-paper-4\""), std::string::npos);
}

TEST_F(CliReport, EvalHtmlReportsDrawTheManifestsTruth) {
  const std::string data = footnav::test::data_dir();
  if (data.empty()) GTEST_SKIP() << "shared datasets absent";
  // Two real recordings: footprints on the floor (an open walk) and a Vicon capture.
  const fs::path manifest = dir_ / "truth_manifest.json";
  std::ofstream(manifest) << R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "microstrain-31", "path": ")" << data << R"(/microstrain-footprints/SensorConnectData_31.csv",
     "format": "microstrain-csv", "truth": [{"kind": "footprints",
     "path": ")" << data << R"(/microstrain-footprints/SensorConnectData_31.mat"}]},
    {"id": "vicon", "path": ")" << data << R"(/pyshoe-vicon/2017-11-22-11-22-03.mat",
     "format": "pyshoe-mat", "truth": [{"kind": "mocap", "source": "pyshoe-mat"}]}]})";
  const fs::path page = dir_ / "truth_eval.html";
  ASSERT_EQ(run("eval --manifest " + manifest.string() + " --jobs 2 --html " + page.string()), 0);
  const std::string ms = slurp(dir_ / "truth_eval_reports" / "microstrain-31.html");
  EXPECT_EQ(count(ms, "class=\"footprint\""), 34u);  // the start and after each of 33 strides
  EXPECT_EQ(count(ms, "start-to-end distance"), 1u);
  EXPECT_EQ(count(ms, "return error"), 0u);
  const std::string vicon = slurp(dir_ / "truth_eval_reports" / "vicon.html");
  EXPECT_GE(count(vicon, "class=\"truth-path\""), 2u);  // top view and height
  EXPECT_NE(vicon.find("\"truth\":["), std::string::npos);  // and the 3D view
  EXPECT_NE(vicon.find("ate_2d_m"), std::string::npos);
  // footnav report --manifest --id gives the same page's truth; a wrong id is an error.
  const fs::path one = dir_ / "vicon.html";
  ASSERT_EQ(run("report --manifest " + manifest.string() + " --id vicon -q -o " + one.string()), 0);
  EXPECT_GE(count(slurp(one), "class=\"truth-path\""), 2u);
  EXPECT_EQ(run("report --manifest " + manifest.string() + " --id nope -o " + (dir_ / "nope.html").string()), 1);
  EXPECT_FALSE(fs::exists(dir_ / "nope.html"));
}

TEST_F(CliReport, ManifestReportMarksTheAnnotatedContacts) {
  const std::string data = footnav::test::data_dir();
  if (data.empty()) GTEST_SKIP() << "shared datasets absent";
  // The Xsens walk 9-4's left foot: 14 annotated footsteps, each a terminal and an initial
  // contact, all within the whole-walk gait plot (and some again in its detail).
  const fs::path manifest = dir_ / "events_manifest.json";
  std::ofstream(manifest) << R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "xsens", "path": ")" << data << R"(/ipol-xsens/9-4_lf.txt", "format": "xsens-txt",
     "gait_events": {"source": "ipol-json", "path": ")" << data << R"(/ipol-xsens/9-4.json", "foot": "left"},
     "truth": [{"kind": "strides", "count": 14}]}]})";
  const fs::path page = dir_ / "events.html";
  ASSERT_EQ(run("report --manifest " + manifest.string() + " --id xsens -q -o " + page.string()), 0);
  const std::string html = slurp(page);
  EXPECT_GE(count(html, "class=\"truth-ic\""), 14u);
  EXPECT_GE(count(html, "class=\"truth-tc\""), 14u);
  EXPECT_LE(count(html, "class=\"truth-ic\""), 28u);
  EXPECT_NE(html.find("annotated contacts (ipol-json)"), std::string::npos);
}

}  // namespace
