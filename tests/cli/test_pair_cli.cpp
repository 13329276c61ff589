// Two feet through the command line: `track --left --right` and `eval --pairs` (docs/two_feet.md).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using footnav::test::data_dir;
using footnav::test::run_footnav;
using footnav::test::scratch_dir;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(PairCli, BothFeetOfOneFileGiveTracksStepsAndSummary) {
  const std::string data = data_dir();
  if (data.empty()) GTEST_SKIP() << "skipped: no datasets folder (set FOOTNAV_DATA)";
  const fs::path d = scratch_dir("pair");
  const std::string f = data + "/gaitmap/imu_sample.csv";
  const auto r = run_footnav("track --left " + f + " --right " + f + " -o " + (d / "pair.csv").string() +
                                 " --steps " + (d / "steps.csv").string() + " --summary " + (d / "s.json").string(),
                             d);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(read_text(d / "s.json"));
  // One file, one clock: nothing estimated.
  EXPECT_FALSE(s["pair"]["clock"]["estimated"].get<bool>());
  EXPECT_TRUE(s["pair"]["frame_ready"].get<bool>());
  EXPECT_GT(s["pair"]["constraint_updates"].get<int>(), 0);
  EXPECT_EQ(s["left"]["steps"].get<int>(), 32);
  EXPECT_EQ(s["right"]["steps"].get<int>(), 32);
  // A row per left sample, every column there.
  std::istringstream traj(read_text(d / "pair.csv"));
  std::string header, line;
  std::getline(traj, header);
  EXPECT_EQ(header, "t_s,left_x_m,left_y_m,left_z_m,right_x_m,right_y_m,right_z_m,body_x_m,body_y_m,body_z_m,separation_m");
  int rows = 0;
  while (std::getline(traj, line)) ++rows;
  EXPECT_EQ(rows, s["left"]["samples"].get<int>());
  std::istringstream steps(read_text(d / "steps.csv"));
  std::getline(steps, header);
  EXPECT_EQ(header, "foot,stride,t_ic_s,straight,step_length_m,stride_width_m,double_support_s");
  int n = 0;
  while (std::getline(steps, line)) ++n;
  EXPECT_EQ(n, s["pair"]["steps"].get<int>());
  EXPECT_GT(n, 50);
}

TEST(PairCli, AMissingFootIsOneLineAndLeavesTheOutputsAsTheyWere) {
  const std::string data = data_dir();
  if (data.empty()) GTEST_SKIP() << "skipped: no datasets folder (set FOOTNAV_DATA)";
  const fs::path d = scratch_dir("pair_missing");
  const fs::path out = d / "pair.csv";
  { std::ofstream(out) << "a good old file\n"; }
  const auto r = run_footnav("track --left " + data + "/ipol-xsens/1-1_lf.txt --right " + (d / "none.txt").string() +
                                 " -o " + out.string(),
                             d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("none.txt"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(read_text(out), "a good old file\n");
  // --left needs --right.
  EXPECT_NE(run_footnav("track --left " + data + "/ipol-xsens/1-1_lf.txt", d).status, 0);
  // The paper's chain cannot be fused.
  const auto p = run_footnav("track --method paper --left " + data + "/ipol-xsens/1-1_lf.txt --right " + data +
                                 "/ipol-xsens/1-1_rf.txt",
                             d);
  EXPECT_NE(p.status, 0);
  EXPECT_NE(p.output.find("causal ESKF"), std::string::npos) << p.output;
}

TEST(PairCli, EvalPairsTracksEveryPartneredRecordingWithItsPartner) {
  const std::string data = data_dir();
  if (data.empty()) GTEST_SKIP() << "skipped: no datasets folder (set FOOTNAV_DATA)";
  const fs::path d = scratch_dir("pair_eval");
  const std::string manifest = data + "/manifest.json";
  ASSERT_EQ(run_footnav("eval --manifest " + manifest + " --json " + (d / "alone.json").string(), d).status, 0);
  ASSERT_EQ(run_footnav("eval --manifest " + manifest + " --pairs --json " + (d / "pairs.json").string(), d).status, 0);
  const nlohmann::json alone = nlohmann::json::parse(read_text(d / "alone.json"));
  const nlohmann::json pairs = nlohmann::json::parse(read_text(d / "pairs.json"));
  const nlohmann::json m = nlohmann::json::parse(read_text(manifest));
  ASSERT_EQ(alone["recordings"].size(), pairs["recordings"].size());
  int partnered = 0, differ = 0;
  for (size_t i = 0; i < alone["recordings"].size(); ++i) {
    const nlohmann::json& a = alone["recordings"][i];
    const nlohmann::json& p = pairs["recordings"][i];
    ASSERT_EQ(a["id"], p["id"]);
    EXPECT_TRUE(p["error"].is_null() || p["error"].get<std::string>().empty()) << p["id"] << ": " << p["error"];
    // The same metric keys with and without the partner.
    std::string ka, kp;
    for (auto it = a["metrics"].begin(); it != a["metrics"].end(); ++it) ka += it.key() + ",";
    for (auto it = p["metrics"].begin(); it != p["metrics"].end(); ++it) kp += it.key() + ",";
    EXPECT_EQ(ka, kp) << a["id"];
    const bool has_partner = m["recordings"][i].contains("partner");
    partnered += has_partner;
    if (!has_partner) {
      EXPECT_EQ(a["metrics"], p["metrics"]) << a["id"];  // alone either way
    } else {
      // The gaitmap walks' mocap and stairs' heights move with the fusion (the Xsens pairs' gait
      // event figures may not: their events come from the gyro).
      if (a["id"].get<std::string>().rfind("gaitmap-", 0) == 0) differ += a["metrics"] != p["metrics"];
    }
  }
  EXPECT_EQ(partnered, 44);
  EXPECT_EQ(differ, 6);

  // --only keeps a selected foot's partner: the left walk alone is tracked with its right foot.
  ASSERT_EQ(run_footnav("eval --manifest " + manifest + " --pairs --only gaitmap-walk-left --json " +
                            (d / "only.json").string(),
                        d)
                .status,
            0);
  const nlohmann::json only = nlohmann::json::parse(read_text(d / "only.json"));
  ASSERT_EQ(only["recordings"].size(), 1u);
  for (const nlohmann::json& p : pairs["recordings"])
    if (p["id"] == "gaitmap-walk-left") EXPECT_EQ(only["recordings"][0]["metrics"], p["metrics"]);
  for (const nlohmann::json& a : alone["recordings"])
    if (a["id"] == "gaitmap-walk-left") EXPECT_NE(only["recordings"][0]["metrics"], a["metrics"]);
}
