// The metrics on synthetic inputs whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "footnav/eval/alignment.hpp"
#include "footnav/eval/metrics.hpp"

namespace footnav::eval {
namespace {

using core::Vec3;

/// A rounded-rectangle walk sampled at `rate_hz`, 1.2 m/s, with a little height.
Trajectory walk(double rate_hz, double duration_s) {
  Trajectory t;
  const int n = int(std::floor(duration_s * rate_hz + 1e-9));
  for (int k = 0; k <= n; ++k) {
    const double s = k / rate_hz;
    t.t_s.push_back(s);
    const double a = 0.2 * s;
    t.p_w.push_back({6 * std::sin(a), 4 * (1 - std::cos(a)), 0.05 * std::sin(3 * a)});
  }
  return t;
}

std::vector<Vec3> rotate_shift_noise(const std::vector<Vec3>& p, double yaw, Vec3 shift,
                                     double sigma_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, sigma_m);
  const YawTranslation m{yaw, shift};
  std::vector<Vec3> out;
  for (const Vec3& q : p) out.push_back(m.apply(q) + Vec3{n(rng), n(rng), n(rng)});
  return out;
}

TEST(ClosedLoop, ReturnErrorAndPercent) {
  const ClosedLoopMetrics m = closed_loop_metrics(Vec3{0, 0, 0}, Vec3{3, 4, 1}, 50.0);
  EXPECT_DOUBLE_EQ(m.return_error_2d_m, 5.0);
  EXPECT_DOUBLE_EQ(m.return_error_3d_m, std::sqrt(26.0));
  EXPECT_DOUBLE_EQ(m.return_error_pct, 10.0);
  EXPECT_TRUE(std::isnan(closed_loop_metrics(Vec3{}, Vec3{3, 4, 1}, 0.0).return_error_pct));
  const MetricList list = to_metric_list(m);
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[0].first, "return_error_2d_m");
  EXPECT_EQ(list[3].first, "path_length_m");
}

TEST(PyshoeArmse, ZeroForARotatedShiftedCopy) {
  const Trajectory gt = walk(50, 30);
  const auto est = rotate_shift_noise(gt.p_w, 1.1, {3, -7, 2}, 0.0, 1);
  EXPECT_LT(pyshoe_armse_2d(est, gt.p_w), 1e-9);
}

TEST(PyshoeArmse, MatchesTheNoiseLevel) {
  // Noise of sigma per axis: sqrt((ex^2 + ey^2) / 2) has mean near sigma * sqrt(pi) / 2 * ...;
  // the alignment sample is noisy too, so only bound it loosely and check it grows with noise.
  const Trajectory gt = walk(50, 60);
  const double small = pyshoe_armse_2d(rotate_shift_noise(gt.p_w, -0.7, {1, 1, 0}, 0.01, 2), gt.p_w);
  const double large = pyshoe_armse_2d(rotate_shift_noise(gt.p_w, -0.7, {1, 1, 0}, 0.05, 2), gt.p_w);
  EXPECT_GT(small, 0.003);
  EXPECT_LT(small, 0.2);
  EXPECT_GT(large, small);
}

TEST(PyshoeArmse, FormulaOnAHandCase) {
  // Estimate equal to truth except one sample offset by (0.3, 0.4): the error of that sample is
  // sqrt((0.09 + 0.16) / 2), averaged over 4 samples. The far sample aligns exactly (no turn).
  const std::vector<Vec3> gt{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  std::vector<Vec3> est = gt;
  est[2] += Vec3{0.3, 0.4, 0};
  EXPECT_NEAR(pyshoe_armse_2d(est, gt), std::sqrt(0.25 / 2) / 4, 1e-12);
}

TEST(Ate, ZeroForRigidCopyAndNoiseForNoisyCopy) {
  const Trajectory gt = walk(50, 30);
  const AteMetrics exact = absolute_trajectory_error(rotate_shift_noise(gt.p_w, 2.5, {4, 5, 6}, 0, 3),
                                                     gt.p_w);
  EXPECT_LT(exact.ate_2d_m, 1e-9);
  EXPECT_LT(exact.ate_3d_m, 1e-9);
  const double sigma = 0.02;
  const AteMetrics noisy =
      absolute_trajectory_error(rotate_shift_noise(gt.p_w, 2.5, {4, 5, 6}, sigma, 3), gt.p_w);
  // E|e_xy|^2 = 2 sigma^2, E|e|^2 = 3 sigma^2 (the fit absorbs a little of it).
  EXPECT_NEAR(noisy.ate_2d_m, std::sqrt(2.0) * sigma, 0.2 * sigma);
  EXPECT_NEAR(noisy.ate_3d_m, std::sqrt(3.0) * sigma, 0.2 * sigma);
}

TEST(Mocap, InterpolatesATruthAtAnotherRate) {
  // Truth at 100 Hz, estimate at 204.8 Hz (the gaitmap case), rotated and shifted.
  const Trajectory gt = walk(100, 20);
  Trajectory est = walk(204.8, 20);
  est.p_w = rotate_shift_noise(est.p_w, 0.4, {-1, 2, 0.5}, 0, 4);
  const MocapMetrics m = mocap_metrics(est, gt);
  EXPECT_EQ(m.matched_samples, est.size());  // 20 s at both rates: all inside
  // Linear interpolation of a 0.2 rad/s arc at 100 Hz: errors of order micrometres.
  EXPECT_LT(m.armse_2d_m, 1e-4);
  EXPECT_LT(m.ate_2d_m, 1e-4);
  EXPECT_LT(m.ate_3d_m, 1e-4);
  // Estimate samples past the end of the truth are skipped, not extrapolated.
  Trajectory longer = walk(204.8, 25);
  longer.p_w = rotate_shift_noise(longer.p_w, 0.4, {-1, 2, 0.5}, 0, 4);
  const MocapMetrics m2 = mocap_metrics(longer, gt);
  EXPECT_LT(m2.matched_samples, longer.size());
  EXPECT_LT(m2.ate_2d_m, 1e-4);
}

TEST(Mocap, DetectsAWrongTrajectory) {
  const Trajectory gt = walk(100, 20);
  Trajectory est = gt;
  for (Vec3& p : est.p_w) p = p * 1.1;  // a 10 % scale error: no rigid motion removes it
  const MocapMetrics m = mocap_metrics(est, gt);
  EXPECT_GT(m.ate_2d_m, 0.1);
  EXPECT_GT(m.armse_2d_m, 0.1);
}

TEST(Footprints, AlignedRigidlyAndMirroredOnRequest) {
  // Five footprints; the estimate is the true floor path rotated and shifted.
  const std::vector<Vec3> floor{{0, 0, 0}, {0.7, 0, 0}, {1.4, 0.1, 0}, {1.5, 0.8, 0}, {1.5, 1.5, 0}};
  std::vector<Vec3> stances = rotate_shift_noise(floor, 0.9, {2, 3, 0}, 0, 5);
  Footprints gcp;
  for (std::size_t k = 0; k < floor.size(); k += 2) {  // only some strides measured
    gcp.x_m.push_back(floor[k].x);
    gcp.y_m.push_back(floor[k].y);
    gcp.stride_numbers.push_back(uint32_t(k));
  }
  gcp.strides_true = 4;
  const FootprintMetrics m = footprint_metrics(stances, gcp);
  EXPECT_EQ(m.strides_detected, 4u);
  EXPECT_EQ(m.strides_true, 4u);
  EXPECT_LT(m.footprint_rmse_m, 1e-9);

  // A mirrored GCP frame does not align rigidly: the metric sees it, and negate_y undoes it.
  Footprints mirrored = gcp;
  for (double& y : mirrored.y_m) y = -y;
  EXPECT_GT(footprint_metrics(stances, mirrored).footprint_rmse_m, 0.05);
  mirrored.negate_y = true;
  EXPECT_LT(footprint_metrics(stances, mirrored).footprint_rmse_m, 1e-9);

  // One stride missed: no RMSE, counts still reported.
  stances.pop_back();
  const FootprintMetrics miss = footprint_metrics(stances, gcp);
  EXPECT_TRUE(std::isnan(miss.footprint_rmse_m));
  EXPECT_EQ(miss.strides_detected, 3u);
  EXPECT_EQ(miss.strides_true, 4u);
}

TEST(HeightDirection, SignOfTheChange) {
  const std::vector<Vec3> up{{0, 0, 0}, {0, 0, 0.2}, {0, 0, 1.7}};
  EXPECT_DOUBLE_EQ(height_direction_metrics(up, +1).height_change_m, 1.7);
  EXPECT_TRUE(height_direction_metrics(up, +1).height_direction_ok);
  EXPECT_FALSE(height_direction_metrics(up, -1).height_direction_ok);
  const std::vector<Vec3> flat{{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(height_direction_metrics(flat, +1).height_direction_ok);
  EXPECT_FALSE(height_direction_metrics(flat, -1).height_direction_ok);
  const MetricList list = to_metric_list(height_direction_metrics(up, -1));
  EXPECT_EQ(list[1].first, "height_direction_ok");
  EXPECT_EQ(list[1].second, 0.0);
}

}  // namespace
}  // namespace footnav::eval

namespace footnav::eval {
namespace {

TEST(StrideLengthRatio, MeanOfEstimatedOverTrueStrides) {
  // True strides 1.0 and 2.0 m; estimated 0.9 and 2.2 m: ratios 0.9 and 1.1, mean 1.0.
  const std::vector<core::Vec3> truth{{0, 0, 0}, {1, 0, 0}, {1, 2, 0}};
  const std::vector<core::Vec3> est{{0, 0, 0}, {0, 0.9, 0}, {2.2, 0.9, 5}};  // heading and z do not count
  EXPECT_NEAR(stride_length_ratio(est, truth), 1.0, 1e-12);
  // A turn on the spot (a true stride under 0.2 m) and a non-finite end are left out.
  const std::vector<core::Vec3> t2{{0, 0, 0}, {1, 0, 0}, {1.05, 0, 0}, {2.05, 0, 0}};
  const std::vector<core::Vec3> e2{{0, 0, 0}, {0.97, 0, 0}, {1.5, 0, 0}, {2.47, 0, 0}};
  EXPECT_NEAR(stride_length_ratio(e2, t2), 0.97, 1e-12);
  EXPECT_TRUE(std::isnan(stride_length_ratio({{0, 0, 0}}, {{0, 0, 0}})));
}

TEST(StrideLengthRatio, FootprintsAStrideOrMoreApart) {
  Footprints gcp;
  gcp.x_m = {0, 2, 6};
  gcp.y_m = {0, 0, 0};
  gcp.stride_numbers = {0, 1, 3};  // the second pair spans two strides
  gcp.strides_true = 3;
  const std::vector<core::Vec3> stances{{0, 0, 0}, {1.8, 0, 0}, {3.8, 0, 0}, {5.4, 0, 0}};
  const FootprintMetrics m = footprint_metrics(stances, gcp);
  EXPECT_NEAR(m.stride_length_ratio, (1.8 / 2 + 3.6 / 4) / 2, 1e-12);
  gcp.strides_true = 4;  // a miscount: no stride comparison
  EXPECT_TRUE(std::isnan(footprint_metrics(stances, gcp).stride_length_ratio));
}

}  // namespace
}  // namespace footnav::eval
