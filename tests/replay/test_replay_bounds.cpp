// The accuracy bounds of the real-recordings and beyond-the-paper specifications that each
// method meets today, held as regressions on the shared recordings (FOOTNAV_DATA). One manifest
// run per method; a bound that a method does not meet yet is not listed here (docs/eskf.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "footnav/eval/run_manifest.hpp"
#include "footnav/pipeline/methods.hpp"
#include "footnav/pipeline/track.hpp"
#include "test_paths.hpp"

namespace footnav::eval {
namespace {

using Table = std::map<std::string, std::map<std::string, double>>;  // id -> metric -> value

/// One manifest run of `variant` (a method, or METHOD:NAME=VALUE...); false without the data.
bool run(const std::string& variant, Table* table) {
  const std::filesystem::path manifest = std::filesystem::path(footnav::test::data_dir()) / "manifest.json";
  if (!std::filesystem::exists(manifest)) return false;
  const auto m = read_manifest(manifest);
  EXPECT_TRUE(m.ok()) << m.error;
  if (!m.ok()) return true;
  pipeline::TrackOptions options;
  const std::string error = pipeline::apply_variant(variant, &options);
  EXPECT_EQ(error, "");
  const ManifestResults r = run_manifest_with(m.value, variant, 2, [&options](const RecordingEntry& e) {
    return evaluate_recording(e, options);
  });
  for (const RecordingResult& rec : r.recordings) {
    EXPECT_TRUE(rec.ok()) << variant << " " << rec.id << ": " << rec.error;
    for (const auto& [name, v] : rec.metrics) (*table)[rec.id][name] = v;
  }
  return true;
}

/// The metric, or NaN (which fails every bound) if the recording or metric is missing.
double metric(const Table& t, const std::string& id, const std::string& name) {
  const auto r = t.find(id);
  if (r == t.end()) return std::nan("");
  const auto v = r->second.find(name);
  return v == r->second.end() ? std::nan("") : v->second;
}

void expect_at_most(const Table& t, const std::string& id, const std::string& name, double bound) {
  const double v = metric(t, id, name);
  EXPECT_TRUE(v <= bound) << id << " " << name << " = " << v << ", bound " << bound;
}

void expect_strides_exact(const Table& t, const std::string& id) {
  const double d = metric(t, id, "strides_detected"), n = metric(t, id, "strides_true");
  EXPECT_TRUE(std::isfinite(n) && d == n) << id << ": " << d << " strides of " << n;
}

void expect_height_sign(const Table& t, const std::string& id, double sign) {
  const double dh = metric(t, id, "height_change_m");
  EXPECT_TRUE(dh * sign > 0) << id << ": height change " << dh << " m, expected sign " << sign;
}

/// Every strides truth exact and all four stair directions right.
void expect_every_stride_and_stair(const Table& t) {
  for (const char* id : {"microstrain-31", "microstrain-17", "microstrain-34", "xsens-1-1-left",
                         "xsens-1-1-right"})
    expect_strides_exact(t, id);
  expect_height_sign(t, "gaitmap-stairs-up-left", +1);
  expect_height_sign(t, "gaitmap-stairs-up-right", +1);
  expect_height_sign(t, "gaitmap-stairs-down-left", -1);
  expect_height_sign(t, "gaitmap-stairs-down-right", -1);
}

TEST(ReplayBounds, EskfHoldsTheBoundsItMeets) {
  Table t;
  if (!run("eskf", &t)) GTEST_SKIP() << "no manifest.json in FOOTNAV_DATA (" << footnav::test::data_dir() << ")";
  // Beyond the paper: the OpenShoe loop within 0.2 % and 0.15 m in 3D (the x-io loops are not,
  // 0.54 / 0.29 %: the standing start's vertical gyro bias, docs/eskf.md; the next test), the
  // Vicon run within pyshoe's per-trial optimum.
  expect_at_most(t, "openshoe-44", "return_error_pct", 0.2);
  expect_at_most(t, "openshoe-44", "return_error_3d_m", 0.15);
  expect_at_most(t, "vicon-2017-11-27-11-11-24", "armse_2d_m", 0.035);
  expect_every_stride_and_stair(t);
  // Real recordings (paper-chain bounds), met by the ESKF too; the crawl short of pyshoe's
  // optimum 0.027 (measured 0.047 m).
  for (const char* id : {"vicon-2017-11-22-11-22-03", "vicon-2017-11-22-11-50-42", "vicon-2017-11-27-11-11-24",
                         "vicon-2018-02-09-11-16-53"})
    expect_at_most(t, id, "armse_2d_m", 0.10);
  // The heading's footprint bounds (0.15 m on 17 and 34, 0.25 m on 18 and 33): measured 0.084,
  // 0.143, 0.094 and 0.166 m; 31 (0.334 m) is short of its 0.15. microstrain-22, 1.140 m before
  // the contact updates, measured 0.157 m: held below 0.25.
  expect_at_most(t, "microstrain-17", "footprint_rmse_m", 0.15);
  expect_at_most(t, "microstrain-34", "footprint_rmse_m", 0.15);
  expect_at_most(t, "microstrain-18", "footprint_rmse_m", 0.25);
  expect_at_most(t, "microstrain-33", "footprint_rmse_m", 0.25);
  expect_at_most(t, "microstrain-22", "footprint_rmse_m", 0.25);
  // The strides keep their length: MicroStrain ratios 0.984 to 1.003 (0.962 to 0.980 before).
  for (const char* id : {"microstrain-17", "microstrain-18", "microstrain-22", "microstrain-33", "microstrain-34"}) {
    const double r = metric(t, id, "stride_length_ratio");
    EXPECT_TRUE(std::fabs(r - 1) <= 0.01) << id << " stride_length_ratio " << r;
  }
  const double d34 = metric(t, "microstrain-34", "strides_detected");
  EXPECT_TRUE(std::fabs(d34 - metric(t, "microstrain-34", "strides_true")) <= 1) << d34;
}

TEST(ReplayBounds, EskfWithTheStandingStartReleasedClosesEveryLoop) {
  Table t;
  if (!run("eskf:release_start_gyro_bias=true", &t))
    GTEST_SKIP() << "no manifest.json in FOOTNAV_DATA (" << footnav::test::data_dir() << ")";
  // Every closed loop within 0.2 %, the x-io's within 0.15 m in 3D as well (measured x-io 0.16 /
  // 0.13 %); openshoe-44 is at 0.164 m, short of it since the gyro's delay (0.127 m before;
  // docs/eskf.md, "The gyro's delay").
  for (const char* id : {"xio-long-walk", "xio-short-walk", "openshoe-44"})
    expect_at_most(t, id, "return_error_pct", 0.2);
  for (const char* id : {"xio-long-walk", "xio-short-walk"}) expect_at_most(t, id, "return_error_3d_m", 0.15);
  expect_every_stride_and_stair(t);
}

TEST(ReplayBounds, PaperHoldsTheBoundsItMeets) {
  Table t;
  if (!run("paper", &t)) GTEST_SKIP() << "no manifest.json in FOOTNAV_DATA (" << footnav::test::data_dir() << ")";
  for (const char* id : {"vicon-2017-11-22-11-22-03", "vicon-2018-02-09-11-16-53"})
    expect_at_most(t, id, "armse_2d_m", 0.10);
  expect_strides_exact(t, "microstrain-31");
  expect_strides_exact(t, "microstrain-17");
  expect_height_sign(t, "gaitmap-stairs-up-right", +1);
  expect_height_sign(t, "gaitmap-stairs-down-left", -1);
  expect_height_sign(t, "gaitmap-stairs-down-right", -1);
  expect_at_most(t, "openshoe-44", "return_error_pct", 0.5);
  // Regression guard short of the bound (measured 0.241 m): the walk that broke when the gyro
  // bias started at the start-up mean (306 m).
  expect_at_most(t, "gaitmap-walk-left", "armse_2d_m", 0.5);
}

TEST(ReplayBounds, PaperAdaptiveHoldsTheBoundsItMeets) {
  Table t;
  if (!run("paper-adaptive", &t)) GTEST_SKIP() << "no manifest.json in FOOTNAV_DATA (" << footnav::test::data_dir() << ")";
  for (const char* id : {"xio-long-walk", "xio-short-walk", "openshoe-44"})
    expect_at_most(t, id, "return_error_pct", 0.5);
  // The crawl: 0.207 m before swings in place held the foot.
  for (const char* id : {"vicon-2017-11-22-11-22-03", "vicon-2017-11-27-11-11-24", "vicon-2018-02-09-11-16-53"})
    expect_at_most(t, id, "armse_2d_m", 0.10);
  // Regression guard short of the bound (measured 0.101 m; 0.251 m when the start-up stillness
  // was judged by the paper's low-passed test, which noticed the first swing late).
  expect_at_most(t, "vicon-2017-11-22-11-50-42", "armse_2d_m", 0.13);
  expect_at_most(t, "microstrain-17", "footprint_rmse_m", 0.25);
  expect_every_stride_and_stair(t);
}

}  // namespace
}  // namespace footnav::eval
