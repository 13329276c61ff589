// footnav simulate | calibrate-mag | track | eval, end to end on a simulated walk.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using footnav::test::run_footnav;
using footnav::test::scratch_dir;

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(TrackCli, TrajectoryStepsAndSummaryOfASimulatedRectangle) {
  const fs::path d = scratch_dir("track");
  const std::string rec = (d / "rec.csv").string(), truth = (d / "truth.csv").string();
  ASSERT_EQ(run_footnav("simulate --scenario rectangle --seed 3 -o " + rec + " --truth " + truth + " -q", d).status, 0);
  ASSERT_EQ(run_footnav("simulate --scenario mag-calibration --seed 3 -o " + (d / "cal.csv").string() + " -q", d).status, 0);
  const auto cal = run_footnav("calibrate-mag " + (d / "cal.csv").string() + " -o " + (d / "cal.json").string(), d);
  ASSERT_EQ(cal.status, 0) << cal.output;
  const auto r = run_footnav("track " + rec + " --method paper --mag-cal " + (d / "cal.json").string() + " -o " +
                                 (d / "traj.csv").string() + " --steps " + (d / "steps.csv").string() +
                                 " --summary " + (d / "summary.json").string(),
                             d);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(first_line(d / "traj.csv").rfind(
                "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,stance,step", 0),
            0u);
  std::ifstream in(d / "summary.json");
  const auto s = nlohmann::json::parse(in);
  for (const char* k : {"samples", "duration_s", "steps", "distance_2d_m", "final_position_m",
                        "return_error_2d_m", "return_error_3d_m"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(s["final_position_m"].size(), 3u);
  EXPECT_GT(s["steps"].get<int>(), 10);
  EXPECT_LT(s["return_error_2d_m"].get<double>(), 0.5);  // a rectangle walk returns to its start

  const auto e = run_footnav("eval " + (d / "traj.csv").string() + " --truth " + truth, d);
  EXPECT_EQ(e.status, 0) << e.output;
  EXPECT_NE(e.output.find("return_2d_m"), std::string::npos) << e.output;
}

TEST(TrackCli, BadInputIsOneLineNamingFileAndLineAndLeavesNoOutput) {
  const fs::path d = scratch_dir("bad");
  const fs::path rec = d / "bad.csv";
  {
    std::ofstream out(rec);
    out << "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
        << "0.00,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,zero,0\n";
  }
  const fs::path traj = d / "traj.csv";
  const auto r = run_footnav("track " + rec.string() + " -o " + traj.string(), d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("bad.csv:3"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(traj));
}

TEST(TrackCli, TimeGoingBackwardsIsRefused) {
  const fs::path d = scratch_dir("backwards");
  const fs::path rec = d / "back.csv";
  {
    std::ofstream out(rec);
    out << "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
        << "0.00,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,0,0\n0.005,0,0,9.8,0,0,0\n";
  }
  const auto r = run_footnav("track " + rec.string(), d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("back.csv:4"), std::string::npos) << r.output;
}

TEST(TrackCli, HelpListsTheSubcommands) {
  const fs::path d = scratch_dir("help");
  const auto r = run_footnav("--help", d);
  EXPECT_EQ(r.status, 0);
  for (const char* c : {"simulate", "track", "calibrate-mag", "eval", "reproduce"})
    EXPECT_NE(r.output.find(c), std::string::npos) << c;
}

}  // namespace
