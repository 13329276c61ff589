// The `footnav eval` command end to end, through the built binary (env FOOTNAV_BIN).
#include <gtest/gtest.h>

#include "test_paths.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "footnav/io/trajectory_csv.hpp"
#include "footnav/io/truth_csv.hpp"

namespace {

namespace fs = std::filesystem;

fs::path work_dir() {
  const fs::path d = fs::temp_directory_path() /
                     ("footnav_cli_eval_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                      "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(d);
  return d;
}

/// The footnav binary: env FOOTNAV_BIN, else the path the build compiled in.
std::string footnav_bin() { return footnav::test::footnav_binary(); }

int run(const std::string& args, const fs::path& out) {
  const std::string cmd = std::string(footnav_bin()) + " eval " + args + " > " + out.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliEval, SimulatorTruth) {
  if (!fs::exists(footnav_bin())) GTEST_SKIP() << "no footnav binary at " << footnav_bin();
  const fs::path dir = work_dir();
  // A 10 m straight walk of 10 strides; the estimate ends 0.3 m short in x.
  std::vector<footnav::io::TruthRow> truth;
  std::vector<footnav::core::Pose> poses;
  for (int k = 0; k <= 1000; ++k) {
    footnav::io::TruthRow r;
    r.t_s = k * 0.01;
    r.p_w = {k * 0.01, 0, 0};
    r.stride = uint32_t(k / 100);
    truth.push_back(r);
    footnav::core::Pose p;
    p.t_s = r.t_s;
    p.p_w = {k * 0.0097, 0, 0};
    p.step = uint32_t(k / 100);
    p.stance = k % 100 == 0;
    poses.push_back(p);
  }
  ASSERT_TRUE(footnav::io::write_truth_csv((dir / "truth.csv").string(), truth).ok());
  ASSERT_TRUE(footnav::io::write_trajectory_csv((dir / "traj.csv").string(), poses).ok());
  const fs::path json = dir / "out.json";
  ASSERT_EQ(run((dir / "traj.csv").string() + " --truth " + (dir / "truth.csv").string() +
                    " --json " + json.string(),
                dir / "stdout.txt"),
            0)
      << slurp(dir / "stdout.txt");
  const std::string table = slurp(dir / "stdout.txt");
  EXPECT_NE(table.find("return_2d_m"), std::string::npos) << table;
  const auto doc = nlohmann::json::parse(slurp(json));
  const auto& m = doc["recordings"][0]["metrics"];
  EXPECT_NEAR(m["return_x_m"].get<double>(), -0.3, 1e-4);
  EXPECT_EQ(m["steps_detected"].get<int>(), 10);
  EXPECT_EQ(m["strides_true"].get<int>(), 10);
  fs::remove_all(dir);
}

TEST(CliEval, ManifestWithAFailingRecording) {
  if (!fs::exists(footnav_bin())) GTEST_SKIP() << "no footnav binary at " << footnav_bin();
  const fs::path dir = work_dir();
  std::ofstream(dir / "m.json") << R"({"schema": "footnav-manifest/1", "recordings": [
    {"id": "missing", "path": "nothing_here.csv", "format": "xio-ngimu-csv",
     "truth": [{"kind": "closed_loop"}]}]})";
  const fs::path json = dir / "out.json";
  EXPECT_NE(run("--manifest " + (dir / "m.json").string() + " --jobs 2 --json " + json.string(),
                dir / "stdout.txt"),
            0);
  const auto doc = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(doc["recordings"][0]["id"], "missing");
  EXPECT_TRUE(doc["recordings"][0]["error"].is_string());
  EXPECT_NE(slurp(dir / "stdout.txt").find("median"), std::string::npos);
  // Neither or both modes at once is a usage error.
  EXPECT_EQ(run("", dir / "stdout.txt"), 2);
  fs::remove_all(dir);
}

}  // namespace
