#include <gtest/gtest.h>

#include <cmath>

#include "footnav/core/paper/zupt_smoother.hpp"

using namespace footnav::core;

namespace {
// A swing of T samples whose true velocity profile is v(t) = V sin(pi t / T) (zero at both
// ends) plus an acceleration error that grows linearly (the paper's 1 + t model).
struct Swing {
  int T = 300;
  double dt = 0.004;
  double peak = 3.0;
  Vec3 error_bias{0.05, -0.03, 0.02};
  Vec3 error_ramp{0.1, 0.05, -0.08};
  Vec3 accel(int k) const {
    const double t = (k - 0.5) * dt, dur = T * dt;  // midpoints: the clean swing ends at rest
    const double a = peak * M_PI / dur * std::cos(M_PI * t / dur);
    const double frac = double(k) / T;
    return Vec3{a, 0.3 * a, 0} + error_bias + error_ramp * frac;
  }
};
}  // namespace

TEST(ZuptSmoother, EndOfStepVelocityIsZeroForBEqualOneEq12) {
  Swing sw;
  ZuptSmoother z;
  z.begin();
  for (int k = 1; k <= sw.T; ++k) z.add(sw.accel(k), sw.dt);
  ASSERT_GT(z.velocity_w().norm(), 0.01);  // there is an error to remove
  const StepCorrection c = z.correction(1.0, 1.0);
  // v'_T = v_T - (m T + n T^2) with the resolved sign is exactly zero.
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(z.velocity_w()[j] - (c.m_eff[j] * sw.T + c.n_eff[j] * sw.T * sw.T), 0, 1e-12);
}

TEST(ZuptSmoother, PrintedMinusSignLeavesVelocityBehind) {
  // The printed form v' = v - b(m t - n t^2) removes E_v1 - E_v2 at t = T, not E_v.
  Swing sw;
  ZuptSmoother z;
  z.begin();
  for (int k = 1; k <= sw.T; ++k) z.add(sw.accel(k), sw.dt);
  const StepCorrection c = z.correction(1.0, 1.0);
  const double printed = z.velocity_w().x - (c.m_eff.x * sw.T - c.n_eff.x * sw.T * sw.T);
  EXPECT_GT(std::fabs(printed), 0.5 * std::fabs(z.velocity_w().x));
}

TEST(ZuptSmoother, CorrectionReducesDisplacementError) {
  // An error of the paper's shape: linear part a = 0.2 times the quadratic part.
  Swing sw;
  sw.error_bias = {0.01, -0.02, 0.004};
  sw.error_ramp = {0.1, -0.2, 0.04};
  Swing clean = sw;
  clean.error_bias = clean.error_ramp = Vec3{};
  ZuptSmoother z, truth;
  z.begin();
  truth.begin();
  for (int k = 1; k <= sw.T; ++k) {
    z.add(sw.accel(k), sw.dt);
    truth.add(clean.accel(k), clean.dt);
  }
  const Vec3 raw_err = z.displacement_w() - truth.displacement_w();
  const Vec3 cor_err = z.corrected_displacement(z.correction(1, 1)) - truth.displacement_w();
  EXPECT_LT(cor_err.norm(), 0.05 * raw_err.norm());
}

TEST(ZuptSmoother, ReplayOfProvisionalSamplesMatchesClosedForm) {
  // Without a lead, and with a lead of samples integrated before the first provisional pose.
  for (int lead : {0, 7}) {
    Swing sw;
    ZuptSmoother z;
    z.begin();
    std::vector<Vec3> p, v;
    for (int k = 1; k <= sw.T; ++k) {
      z.add(sw.accel(k), sw.dt);
      if (k == lead) z.mark_lead();
      if (k <= lead) continue;
      p.push_back(z.displacement_w());
      v.push_back(z.velocity_w());
    }
    EXPECT_EQ(z.lead_samples(), uint32_t(lead));
    StepCorrection c = z.correction(1.0, 1.15);
    c.detrend_m = Vec3{0.02, -0.005, 0.01};
    StepCorrector r;
    r.begin(c);
    for (size_t i = 0; i < p.size(); ++i) r.apply(sw.dt, p[i], v[i]);
    const Vec3 closed = z.corrected_displacement(c);
    EXPECT_NEAR(p.back().x, closed.x, 1e-12) << lead;
    EXPECT_NEAR(p.back().y, closed.y, 1e-12) << lead;
    EXPECT_NEAR(p.back().z, closed.z, 1e-12) << lead;
    EXPECT_NEAR(v.back().x, 0, 1e-12) << lead;
  }
}

TEST(ZuptSmoother, TracksVerticalExtremes) {
  ZuptSmoother z;
  z.begin();
  for (int k = 0; k < 100; ++k) z.add({0, 0, 10}, 0.001);   // up to +1 m/s
  for (int k = 0; k < 300; ++k) z.add({0, 0, -10}, 0.001);  // down to -2 m/s
  EXPECT_NEAR(z.vz_max_mps(), 1.0, 1e-9);
  EXPECT_NEAR(z.vz_min_mps(), -2.0, 1e-9);
}
