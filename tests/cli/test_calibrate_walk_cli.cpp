// footnav calibrate-mag --from-walk: the heading's calibration from an ordinary walk, written
// when its quality passes, and one line with the figures when it does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using footnav::test::data_dir;
using footnav::test::run_footnav;
using footnav::test::scratch_dir;

TEST(CalibrateMagCli, FromASimulatedWalkWithinItsFirstMinute) {
  const fs::path dir = scratch_dir("calwalk");
  const std::string rec = (dir / "walk.csv").string(), out = (dir / "cal.json").string();
  ASSERT_EQ(run_footnav("simulate --scenario long-walk --seed 2 -q -o " + rec, dir).status, 0);
  const auto r = run_footnav("calibrate-mag --from-walk " + rec + " -o " + out, dir);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["model"], "walk-levelled");
  EXPECT_GE(doc["stances"].get<int>(), 20);
  EXPECT_GE(doc["headings_covered_of_8"].get<int>(), 4);
  EXPECT_LE(doc["residual"].get<double>(), 0.05);
  EXPECT_GT(doc["ready_at_s"].get<double>(), 3.0);
  EXPECT_LE(doc["ready_at_s"].get<double>(), 63.0);  // 3 s standing, then the first minute
  // The simulated field: 50 uT at 45 deg dip, 35 uT horizontal, within the soft iron's 10 %.
  EXPECT_NEAR(doc["horizontal_field_uT"].get<double>(), 35.4, 3.6);
  fs::remove_all(dir);
}

TEST(CalibrateMagCli, AWalkWhoseFieldIsNoEllipseIsRefusedWithItsFigures) {
  const std::string data = data_dir();
  if (data.empty()) GTEST_SKIP() << "no shared recordings (FOOTNAV_DATA or ../shared/datasets): skipped";
  const fs::path dir = scratch_dir("calwalk_real");
  const std::string out = (dir / "cal.json").string();
  const auto r = run_footnav(
      "calibrate-mag --from-walk " + data + "/microstrain-footprints/SensorConnectData_17.csv -o " + out, dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("no calibration from this walk"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("residual"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

}  // namespace
