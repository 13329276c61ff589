#include <gtest/gtest.h>

#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/paper/heading_fusion.hpp"

using namespace footnav::core;

namespace {
constexpr double kDt = 0.006;  // the paper's fusion period
}

TEST(HeadingFusion, ConvergesToTheCompassEq7) {
  // Gyro heading 3 deg off the compass (the paper's Fig. 4 drift over 2 min).
  HeadingFusion f;
  const double c = 0.5, y = 0.5 - 3 * kDegToRad;
  f.reset(y);
  for (int i = 0; i < int(120 / kDt); ++i) f.update(y, c, kDt);
  EXPECT_NEAR(f.heading(), c, 0.1 * kDegToRad);  // the paper's Fig. 4: within 1 deg
}

TEST(HeadingFusion, IntegralIsBoundedByT2AndErrorByT1Eq8) {
  HeadingFusionSettings s;
  s.outlier_policy = CompassOutlierPolicy::kClamp;  // the paper's limiter
  HeadingFusion f(s);
  f.reset(0);
  // A disturbed compass 40 deg away for ten minutes.
  for (int i = 0; i < int(600 / kDt); ++i) {
    f.update(0.0, 40 * kDegToRad, kDt);
    ASSERT_LE(std::fabs(f.diagnostics().error_rad), 20 * kDegToRad + 1e-12);
    ASSERT_LE(std::fabs(f.diagnostics().integral_rad), 6 * kDegToRad + 1e-12);
  }
  // The fused heading can move at most kp * T1 + T2 from the gyro.
  EXPECT_LE(f.heading(), (0.065 * 20 + 6) * kDegToRad + 1e-9);
  EXPECT_TRUE(f.diagnostics().error_limited);
}

TEST(HeadingFusion, RejectPolicySkipsDisturbedCompass) {
  HeadingFusionSettings s;
  s.outlier_policy = CompassOutlierPolicy::kReject;
  HeadingFusion f(s);
  f.reset(0);
  for (int i = 0; i < 1000; ++i) f.update(0.0, 40 * kDegToRad, kDt);
  EXPECT_NEAR(f.heading(), 0.0, 1e-12);
  EXPECT_TRUE(f.diagnostics().compass_rejected);
}

TEST(HeadingFusion, DifferencesAreTakenOnTheCircle) {
  HeadingFusion f;
  f.reset(kPi - 0.01);
  for (int i = 0; i < int(120 / kDt); ++i) f.update(kPi - 0.01, -kPi + 0.01, kDt);
  EXPECT_NEAR(std::fabs(wrap_angle(f.heading() - (-kPi + 0.01))), 0, 0.05 * kDegToRad);
}

TEST(HeadingFusion, TimedFusionDueEveryTwoMinutes) {
  HeadingFusion f;
  f.reset(0);
  int fusions = 0;
  for (int i = 0; i < int(600 / kDt) + 1; ++i) {
    f.update(0.01, 0.0, kDt);
    if (f.timed_fusion_due()) {
      ++fusions;
      f.timed_fusion_done();
      EXPECT_FALSE(f.timed_fusion_due());
    }
  }
  EXPECT_EQ(fusions, 5);
}

TEST(HeadingFusion, GainIsRateIndependent) {
  // The same 20 s of fusion at 100 Hz and 400 Hz ends at the same heading.
  double h[2];
  const double rates[2] = {100, 400};
  for (int k = 0; k < 2; ++k) {
    HeadingFusion f;
    f.reset(0);
    const double dt = 1 / rates[k];
    for (int i = 0; i < int(20 * rates[k]); ++i) f.update(0.0, 5 * kDegToRad, dt);
    h[k] = f.heading();
  }
  EXPECT_NEAR(h[0], h[1], 0.02 * kDegToRad);
}
