// footnav stream reads what footnav simulate writes, in either line format, from a pipe;
// a stream of something else ends at once with one line naming the input, the line and what
// was expected; a stream that ends inside a line does not track that line.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class StreamFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(footnav::test::footnav_binary())) GTEST_SKIP() << "no footnav binary";
    std::string tmpl = (fs::temp_directory_path() / "footnav_stream_formats_XXXXXX").string();
    ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// Runs a shell command line where FOOTNAV is the binary; returns its exit status.
  static int sh(std::string cmd) {
    const std::string bin = footnav::test::footnav_binary();
    for (size_t at; (at = cmd.find("FOOTNAV")) != std::string::npos;) cmd.replace(at, 7, bin);
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  static std::vector<std::string> lines(const std::string& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  /// The stream's JSON lines of one type.
  static std::vector<json> of_type(const std::string& p, const std::string& type) {
    std::vector<json> out;
    for (const std::string& l : lines(p)) {
      const json j = json::parse(l, nullptr, false);
      EXPECT_TRUE(j.is_object()) << "not a JSON line: " << l;
      if (j.is_object() && j.value("type", "") == type) out.push_back(j);
    }
    return out;
  }
  /// Simulates the rectangle walk as footnav CSV and tracks it in batch; truth and batch steps.
  void simulate_and_track(int* truth_steps, int* batch_steps) {
    ASSERT_EQ(sh("FOOTNAV simulate --scenario rectangle --seed 3 -q -o " + path("walk.csv") + " --strides " +
                 path("strides.csv")),
              0);
    *truth_steps = int(lines(path("strides.csv")).size()) - 1;  // header, one row per stride
    ASSERT_EQ(sh("FOOTNAV track " + path("walk.csv") + " -q --summary " + path("batch.json")), 0);
    std::ifstream in(path("batch.json"));
    *batch_steps = json::parse(in)["steps"].get<int>();
    ASSERT_GT(*truth_steps, 20);
  }

  fs::path dir_;
};

TEST_F(StreamFormats, RawCountsFromTheSimulatorPipedIntoTheStreamGiveTheWalksSteps) {
  int truth = 0, batch = 0;
  simulate_and_track(&truth, &batch);
  const int status = sh("FOOTNAV simulate --scenario rectangle --seed 3 -q --format raw-counts-csv -o - | "
                        "FOOTNAV stream - --timeout 0 > " + path("out.jsonl") + " 2> " + path("err.txt"));
  ASSERT_EQ(status, 0) << lines(path("err.txt")).size();
  EXPECT_TRUE(lines(path("err.txt")).empty()) << lines(path("err.txt"))[0];
  const auto steps = of_type(path("out.jsonl"), "step");
  const auto summary = of_type(path("out.jsonl"), "summary");
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0]["format"], "raw-counts-csv");
  EXPECT_EQ(summary[0]["dropped"]["lines"].get<int>(), 0);
  EXPECT_EQ(summary[0]["steps"].get<int>(), int(steps.size()));
  // Every step of the walk, as near the truth as the batch track of the same walk comes.
  EXPECT_LE(std::abs(int(steps.size()) - truth), std::abs(batch - truth))
      << "stream " << steps.size() << ", batch " << batch << ", truth " << truth;
  // One sample per line of the recording (less its two comments and the header).
  EXPECT_EQ(summary[0]["samples"].get<size_t>(), lines(path("walk.csv")).size() - 3);
}

TEST_F(StreamFormats, FootnavCsvOnStandardInputGivesTheWalksSteps) {
  int truth = 0, batch = 0;
  simulate_and_track(&truth, &batch);
  ASSERT_EQ(sh("FOOTNAV stream - --timeout 0 < " + path("walk.csv") + " > " + path("out.jsonl") + " 2> " +
               path("err.txt")),
            0);
  EXPECT_TRUE(lines(path("err.txt")).empty());
  const auto steps = of_type(path("out.jsonl"), "step");
  const auto summary = of_type(path("out.jsonl"), "summary");
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0]["format"], "footnav-csv");
  EXPECT_EQ(summary[0]["dropped"]["lines"].get<int>(), 0);
  // The same samples through the same causal tracker as the batch track.
  EXPECT_EQ(int(steps.size()), batch);
  EXPECT_LE(std::abs(int(steps.size()) - truth), std::abs(batch - truth));
  // Forced to the right format, the same.
  ASSERT_EQ(sh("FOOTNAV stream - --timeout 0 --input-format footnav-csv < " + path("walk.csv") + " > " +
               path("forced.jsonl") + " 2>/dev/null"),
            0);
  EXPECT_EQ(of_type(path("forced.jsonl"), "step").size(), steps.size());
}

TEST_F(StreamFormats, GarbageEndsWithOneLineNamingInputLineAndWhatWasExpected) {
  {
    std::ofstream g(path("garbage.txt"));
    for (int i = 0; i < 200; ++i) g << "hello, this is not a sensor " << i << "\n";
  }
  const int status = sh("FOOTNAV stream - --timeout 0 < " + path("garbage.txt") + " > " + path("out.jsonl") +
                        " 2> " + path("err.txt"));
  EXPECT_NE(status, 0);
  const auto err = lines(path("err.txt"));
  ASSERT_EQ(err.size(), 1u);
  EXPECT_NE(err[0].find("standard input:20: "), std::string::npos) << err[0];
  EXPECT_NE(err[0].find("expected raw-counts-csv"), std::string::npos) << err[0];
  EXPECT_NE(err[0].find("footnav-csv"), std::string::npos) << err[0];
  const auto summary = of_type(path("out.jsonl"), "summary");
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0]["end"], "bad_input");
  EXPECT_EQ(summary[0]["samples"].get<int>(), 0);

  // Binary bytes are lines that do not parse too.
  {
    std::ofstream g(path("binary.bin"), std::ios::binary);
    for (int i = 0; i < 100; ++i) g << std::string("\x01\x02\xff\xfe\x00", 5) << "\n";
  }
  EXPECT_NE(sh("FOOTNAV stream - --timeout 0 < " + path("binary.bin") + " > /dev/null 2> " + path("err.txt")), 0);
  const auto err_binary = lines(path("err.txt"));
  ASSERT_EQ(err_binary.size(), 1u);
  EXPECT_NE(err_binary[0].find("standard input:20: "), std::string::npos) << err_binary[0];
}

TEST_F(StreamFormats, AForcedFormatSaysWhatItExpected) {
  int truth = 0, batch = 0;
  simulate_and_track(&truth, &batch);
  // Two comment lines, the header (line 3) and data lines: the 20th that does not parse is line 22.
  EXPECT_NE(sh("FOOTNAV stream - --timeout 0 --input-format raw-counts-csv < " + path("walk.csv") +
               " > /dev/null 2> " + path("err.txt")),
            0);
  const auto err = lines(path("err.txt"));
  ASSERT_EQ(err.size(), 1u);
  EXPECT_NE(err[0].find("standard input:22: "), std::string::npos) << err[0];
  EXPECT_NE(err[0].find("expected raw-counts-csv"), std::string::npos) << err[0];
  EXPECT_EQ(err[0].find("footnav-csv"), std::string::npos) << err[0];
  EXPECT_EQ(sh("FOOTNAV stream - --input-format raw-counts < /dev/null > /dev/null 2>&1"), 2);
}

TEST_F(StreamFormats, AStreamEndingInsideALineDoesNotTrackIt) {
  {
    std::ofstream f(path("cut.csv"));
    f << "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n";
    for (int i = 0; i < 100; ++i) f << i * 0.01 << ",0,0,9.80665,0,0,0\n";
    f << "1.00,0,0,9.80665,0,0,0.01";  // "0.0123" cut to "0.01"
  }
  ASSERT_EQ(sh("FOOTNAV stream - --timeout 0 < " + path("cut.csv") + " > " + path("out.jsonl") + " 2> " +
               path("err.txt")),
            0);
  const auto err = lines(path("err.txt"));
  ASSERT_EQ(err.size(), 1u);
  EXPECT_NE(err[0].find("warning: standard input:102: "), std::string::npos) << err[0];
  const auto summary = of_type(path("out.jsonl"), "summary");
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0]["samples"].get<int>(), 100);
  EXPECT_EQ(summary[0]["dropped"]["cut_off_lines"].get<int>(), 1);
}

}  // namespace
