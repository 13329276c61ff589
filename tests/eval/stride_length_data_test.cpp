// The stride-length metrics on one real recording of each truth family (skips without the
// shared recordings). No accuracy bound: only that each metric is there and finite, that most
// true strides find a detected one, and that the truth itself is a walk's.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>

#include "data_dir.hpp"
#include "footnav/eval/gait_event_truth.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "footnav/eval/stride_length_truth.hpp"
#include "footnav/eval/truth_files.hpp"

namespace footnav::eval {
namespace {

double mean_length_m(const std::vector<StrideLength>& strides) {
  double sum = 0;
  std::size_t n = 0;
  for (const StrideLength& s : strides) {
    if (!std::isfinite(s.length_m)) continue;
    sum += s.length_m;
    ++n;
  }
  return n > 0 ? sum / double(n) : std::nan("");
}

/// The recording's stride-length metrics are there and finite, and at least half of the
/// `true_count` true strides are matched.
void expect_metrics(const Manifest& m, const std::string& id, std::size_t true_count) {
  const RecordingEntry* r = find_recording(m, id);
  ASSERT_NE(r, nullptr) << id << " is not in the manifest";
  const RecordingResult res = evaluate_recording(*r, "eskf");
  ASSERT_TRUE(res.ok()) << id << ": " << res.error;
  for (const char* name : {"stride_length_mae_m", "stride_length_mae_pct", "stride_length_matched"}) {
    const double* v = find_metric(res.metrics, name);
    ASSERT_NE(v, nullptr) << id << ": no " << name;
    EXPECT_TRUE(std::isfinite(*v)) << id << " " << name;
  }
  EXPECT_GE(*find_metric(res.metrics, "stride_length_matched"), double(true_count) / 2) << id;
}

class StrideLengthData : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::have_data()) GTEST_SKIP() << "FOOTNAV_DATA has no manifest.json: set FOOTNAV_DATA";
    auto m = read_manifest(testing::data_dir() / "manifest.json");
    ASSERT_TRUE(m.ok()) << m.error;
    manifest_ = std::move(m.value);
  }
  Manifest manifest_;
};

TEST_F(StrideLengthData, ViconWalk) {
  const auto gt = read_pyshoe_truth(testing::data_dir() / "pyshoe-vicon/2017-11-22-11-22-03.mat");
  ASSERT_TRUE(gt.ok()) << gt.error;
  const std::vector<StrideLength> truth = strides_between_stances(gt.value);
  ASSERT_GE(truth.size(), 5u);
  const double mean_m = mean_length_m(truth);
  EXPECT_GT(mean_m, 0.8);
  EXPECT_LT(mean_m, 2.0);
  expect_metrics(manifest_, "vicon-2017-11-22-11-22-03", truth.size());
}

TEST_F(StrideLengthData, GaitmapWalkLeftHeel) {
  const RecordingEntry* r = find_recording(manifest_, "gaitmap-walk-left");
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->truth.size(), 1u);
  const TruthEntry& mocap = r->truth[0];
  const auto heel = read_mocap_csv(mocap.path, mocap.marker, mocap.unit, mocap.rate_hz);
  ASSERT_TRUE(heel.ok()) << heel.error;
  const auto events = read_gait_event_truth(r->gait_events, 1 / 204.8);
  ASSERT_TRUE(events.ok()) << events.error;
  const std::vector<StrideLength> truth =
      strides_between_contacts(heel.value, consecutive_initial_contacts(events.value));
  ASSERT_GE(truth.size(), 20u);
  const double mean_m = mean_length_m(truth);
  EXPECT_GT(mean_m, 0.8);
  EXPECT_LT(mean_m, 2.0);
  expect_metrics(manifest_, "gaitmap-walk-left", truth.size());
}

TEST_F(StrideLengthData, MicrostrainFootprintWalk) {
  const auto gcp = read_footprints_mat(testing::data_dir() / "microstrain-footprints/SensorConnectData_31.mat");
  ASSERT_TRUE(gcp.ok()) << gcp.error;
  const FootprintStrides truth = footprint_strides(gcp.value);
  ASSERT_GE(truth.strides.size(), 20u);
  const double mean_m = mean_length_m(truth.strides);
  EXPECT_GT(mean_m, 0.8);
  EXPECT_LT(mean_m, 2.0);
  expect_metrics(manifest_, "microstrain-31", truth.strides.size());
}

}  // namespace
}  // namespace footnav::eval
