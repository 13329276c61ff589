// footnav gait end to end: a real recording of every format in, the strides CSV and the JSON out
// (docs/gait.md), and the steps CSV of track carrying each step's stride.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using footnav::test::data_dir;
using footnav::test::run_footnav;
using footnav::test::scratch_dir;

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f);
    if (!line.empty() && line.back() == ',') row.emplace_back();
    rows.push_back(row);
  }
  return rows;
}

const char* const kStrideColumns =
    "stride,bout,t_ms_s,t_tc_s,t_ic_s,ms_sample,tc_sample,ic_sample,stride_time_s,stance_time_s,swing_time_s,"
    "stance_share,swing_share,cadence_steps_per_min,stride_length_m,gait_speed_mps,height_change_m,max_lift_m,"
    "lateral_excursion_m,turning_angle_rad,pitch_ic_rad,pitch_tc_rad,turn_pivot";

struct Walk {
  const char* path;  ///< under the datasets folder
  const char* format;
};

// One recording of each format the manifest holds, all of them walks.
const Walk kWalks[] = {{"xio-gait-tracking/long_walk.csv", "xio-ngimu-csv"},
                       {"pyshoe-vicon/2017-11-22-11-22-03.mat", "pyshoe-mat"},
                       {"microstrain-footprints/SensorConnectData_31.csv", "microstrain-csv"},
                       {"openshoe/Measurement_100521_34.txt", "openshoe-txt"},
                       {"gaitmap/imu_sample.csv", "gaitmap-csv"},
                       {"ipol-xsens/1-1_lf.txt", "xsens-txt"}};

}  // namespace

TEST(GaitCli, EveryFormatGivesTheStridesCsvAndTheJsonOfTheSameStrides) {
  const std::string data = data_dir();
  if (data.empty()) GTEST_SKIP() << "skipped: no datasets folder (set FOOTNAV_DATA)";
  const fs::path d = scratch_dir("gait");
  for (const Walk& w : kWalks) {
    SCOPED_TRACE(w.path);
    const fs::path csv = d / "strides.csv", json = d / "gait.json";
    const auto r = run_footnav("gait " + data + "/" + w.path + " --csv " + csv.string() + " --json " + json.string(), d);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(std::string("format ") + w.format), std::string::npos) << r.output;
    const auto rows = read_csv(csv);
    ASSERT_GE(rows.size(), 2u);
    std::string header;
    for (const std::string& c : rows[0]) header += (header.empty() ? "" : ",") + c;
    EXPECT_EQ(header, kStrideColumns);
    std::ifstream in(json);
    const auto doc = nlohmann::json::parse(in);
    const auto& strides = doc["strides"];
    ASSERT_EQ(strides.size() + 1, rows.size()) << "one CSV row per JSON stride";
    // A walk: nearly a stride for every step, and walking figures.
    const int steps = doc["steps"].get<int>();
    EXPECT_LE(std::abs(int(strides.size()) - steps), 2) << steps << " steps";
    ASSERT_TRUE(doc["walk"].is_object());
    const auto& walk = doc["walk"]["parameters"];
    const double length = walk["stride_length_m"]["mean"].get<double>();
    const double stance = walk["stance_share"]["mean"].get<double>();
    const double cadence = walk["cadence_steps_per_min"]["mean"].get<double>();
    EXPECT_GT(length, 0.8);
    EXPECT_LT(length, 2.0);
    EXPECT_GT(stance, 0.5);  // walking: the foot is on the ground more than half the stride
    EXPECT_LT(stance, 0.85);
    EXPECT_GT(cadence, 70);
    EXPECT_LT(cadence, 150);
    EXPECT_LT(walk["pitch_tc_rad"]["mean"].get<double>(), 0) << "heel up at toe off";
    EXPECT_GT(walk["pitch_ic_rad"]["mean"].get<double>(), 0) << "toe up at heel strike";
    // The CSV's and the JSON's figures are the same strides.
    for (size_t k = 0; k < strides.size(); ++k) {
      EXPECT_EQ(std::stoi(rows[k + 1][0]), strides[k]["stride"].get<int>());
      EXPECT_NEAR(std::stod(rows[k + 1][14]), strides[k]["stride_length_m"].get<double>(), 1e-6);
      EXPECT_EQ(rows[k + 1][8].empty(), strides[k]["stride_time_s"].is_null()) << "stride " << k + 1;
    }
  }
}

TEST(GaitCli, TheStepsCsvOfTrackEndsEachStepWithItsStride) {
  const std::string data = data_dir();
  if (data.empty()) GTEST_SKIP() << "skipped: no datasets folder (set FOOTNAV_DATA)";
  const fs::path d = scratch_dir("gait_steps");
  const std::string rec = data + "/gaitmap/imu_sample.csv";
  ASSERT_EQ(run_footnav("track " + rec + " --steps " + (d / "steps.csv").string() + " -q", d).status, 0);
  ASSERT_EQ(run_footnav("gait " + rec + " --csv " + (d / "strides.csv").string() + " -q", d).status, 0);
  const auto steps = read_csv(d / "steps.csv");
  const auto strides = read_csv(d / "strides.csv");
  ASSERT_GE(steps.size(), 10u);
  const size_t step_columns = 11;
  ASSERT_EQ(steps[0].size(), step_columns + strides[0].size());
  EXPECT_EQ(steps[0][step_columns], "stride");
  // Every stride is in the steps CSV once, with the same figures, in the row of its swing.
  size_t joined = 0;
  for (size_t i = 1; i < steps.size(); ++i) {
    ASSERT_EQ(steps[i].size(), steps[0].size()) << "row " << i;
    if (steps[i][step_columns].empty()) continue;
    const size_t k = size_t(std::stoi(steps[i][step_columns]));
    ASSERT_LT(k, strides.size());
    for (size_t c = 0; c < strides[k].size(); ++c) EXPECT_EQ(steps[i][step_columns + c], strides[k][c]) << "row " << i;
    const double t_start = std::stod(steps[i][1]), t_end = std::stod(steps[i][2]);
    const double t_ic = std::stod(strides[k][4]);
    EXPECT_GT(t_ic, t_start);
    EXPECT_LT(t_ic, t_end + 0.5);
    ++joined;
  }
  EXPECT_GE(joined + 2, strides.size() - 1) << "nearly every stride is some step's";
}

TEST(GaitCli, ABadRecordingIsOneLineAndWritesNothing) {
  const fs::path d = scratch_dir("gait_bad");
  {
    std::ofstream out(d / "bad.csv");
    out << "t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps\n"
        << "0.00,0,0,9.8,0,0,0\n0.01,0,0,9.8,0,zero,0\n";
  }
  const auto r = run_footnav("gait " + (d / "bad.csv").string() + " --csv " + (d / "s.csv").string(), d);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("bad.csv:3"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(d / "s.csv"));
}
