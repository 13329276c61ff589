#include <gtest/gtest.h>

#include <cmath>

#include "footnav/eval/sim_truth.hpp"

namespace footnav::eval {
namespace {

using core::Vec3;

/// A square loop of 4 m sides at 100 Hz that returns to start, with origin (5, 5, 0).
Trajectory square_truth() {
  Trajectory t;
  for (int k = 0; k <= 1600; ++k) {
    const double s = k / 100.0, u = std::fmod(s, 4.0);
    const int side = int(s / 4.0) % 4;
    Vec3 p;
    if (side == 0) p = {u, 0, 0};
    if (side == 1) p = {4, u, 0};
    if (side == 2) p = {4 - u, 4, 0};
    if (side == 3) p = {0, 4 - u, 0};
    if (k == 1600) p = {0, 0, 0};
    t.t_s.push_back(s);
    t.p_w.push_back(p + Vec3{5, 5, 0});
  }
  return t;
}

TEST(SimTruth, PerfectEstimateHasNoError) {
  const Trajectory truth = square_truth();
  Trajectory est;
  for (std::size_t k = 0; k < truth.size(); k += 2) {  // half the rate, own origin
    est.t_s.push_back(truth.t_s[k]);
    est.p_w.push_back(truth.p_w[k] - Vec3{5, 5, 0});
  }
  const std::vector<Vec3> stances{est.p_w.front(), est.p_w.back()};
  const SimTruthErrors e = sim_truth_errors(est, stances, 16, truth, 16);
  EXPECT_LT(e.return_3d_m, 1e-12);
  EXPECT_LT(e.position_rmse_3d_m, 1e-12);
  EXPECT_EQ(e.steps_detected, 16u);
}

TEST(SimTruth, ReturnAndRmseOfAnOffsetEnd) {
  const Trajectory truth = square_truth();
  Trajectory est;
  est.t_s = truth.t_s;
  // A drift growing linearly to (0.3, -0.4, 0.12) at the end.
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const double a = double(k) / double(truth.size() - 1);
    est.p_w.push_back(truth.p_w[k] - Vec3{5, 5, 0} + Vec3{0.3, -0.4, 0.12} * a);
  }
  const std::vector<Vec3> stances{est.p_w.front(), est.p_w.back()};
  const SimTruthErrors e = sim_truth_errors(est, stances, 15, truth, 16);
  EXPECT_NEAR(e.return_x_m, 0.3, 1e-9);
  EXPECT_NEAR(e.return_y_m, -0.4, 1e-9);
  EXPECT_NEAR(e.return_z_m, 0.12, 1e-9);
  EXPECT_NEAR(e.return_2d_m, 0.5, 1e-9);
  EXPECT_NEAR(e.return_3d_m, std::sqrt(0.25 + 0.0144), 1e-9);
  // RMS of a linear ramp from 0 to d is d / sqrt(3) (discrete: a hair more).
  EXPECT_NEAR(e.position_rmse_2d_m, 0.5 / std::sqrt(3.0), 1e-3);
  EXPECT_EQ(e.steps_detected, 15u);
  EXPECT_EQ(e.strides_true, 16u);
  EXPECT_EQ(to_metric_list(e).size(), 9u);
}

}  // namespace
}  // namespace footnav::eval
