#include <gtest/gtest.h>

#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/detectors/gait_detector.hpp"

using namespace footnav::core;

namespace {
const Vec3 kStill_w{0, 0, kStandardGravity_mps2};
}

TEST(GaitDetector, StillFootIsStance) {
  GaitDetector g;
  for (int i = 0; i < 400; ++i) EXPECT_TRUE(g.update(kStill_w, {0.01, 0, 0}, 0.005));
}

TEST(GaitDetector, C1AloneMarksMotionEq9) {
  GaitDetector g;
  // 9 m/s^2 of motion acceleration without rotation: only C1 fires.
  for (int i = 0; i < 200; ++i) g.update(kStill_w + Vec3{5, 0, 0}, {0, 0, 0}, 0.005);
  EXPECT_TRUE(g.diagnostics().c1);
  EXPECT_FALSE(g.diagnostics().c2);
  EXPECT_FALSE(g.stance());
}

TEST(GaitDetector, C2AloneMarksMotionEq10) {
  GaitDetector g;
  for (int i = 0; i < 200; ++i) g.update(kStill_w, {0, 2.0, 0}, 0.005);
  EXPECT_FALSE(g.diagnostics().c1);
  EXPECT_TRUE(g.diagnostics().c2);
  EXPECT_FALSE(g.stance());
}

TEST(GaitDetector, ThresholdsAreThePapersInSI) {
  // 400e5 LSB^2 at 16384 LSB/g and 22e5 LSB^2 at 16.4 LSB/(deg/s), converted.
  const GaitDetectorSettings s;
  const double a = std::sqrt(400e5) / 16384 * 9.80665;
  const double w = std::sqrt(22e5) / 16.4 * kDegToRad;
  EXPECT_NEAR(s.accel_threshold_mps2_sq, a * a, 0.01);
  EXPECT_NEAR(s.gyro_threshold_rad_s_sq, w * w, 0.001);
}

TEST(GaitDetector, CountsSegmentsEq11) {
  GaitDetector g;
  for (int step = 0; step < 5; ++step) {
    for (int i = 0; i < 100; ++i) g.update(kStill_w, {0, 0, 0}, 0.005);
    for (int i = 0; i < 100; ++i) g.update(kStill_w, {0, 4.0, 0}, 0.005);
  }
  EXPECT_EQ(g.c_segments(), 5u);
  EXPECT_EQ(g.c2_segments(), 5u);
  EXPECT_EQ(g.c1_segments(), 0u);
}

TEST(GaitDetector, BehavesTheSameAcrossRates) {
  // The low-pass coefficient follows dt: the swing ends at the same time at 100 and 400 Hz.
  double end_time[2];
  const double rates[2] = {100, 400};
  for (int k = 0; k < 2; ++k) {
    GaitDetector g;
    const double dt = 1 / rates[k];
    double t = 0;
    end_time[k] = -1;
    for (int i = 0; i < int(1.0 * rates[k]); ++i, t += dt) g.update(kStill_w, {0, 5.0, 0}, dt);
    for (int i = 0; i < int(1.0 * rates[k]); ++i, t += dt) {
      if (g.update(kStill_w, {0, 0, 0}, dt) && end_time[k] < 0) end_time[k] = t;
    }
  }
  EXPECT_NEAR(end_time[0], end_time[1], 0.012);
}
