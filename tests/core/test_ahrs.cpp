#include <gtest/gtest.h>

#include <cmath>

#include "footnav/core/paper/ahrs.hpp"
#include "footnav/core/math/conventions.hpp"

using namespace footnav::core;

TEST(Ahrs, StanceAccelerometerCorrectsTiltButNotYaw) {
  const Quat truth = Quat::from_euler({0.3, -0.2, 1.0});
  const Vec3 accel_b = truth.rotate_inverse(Vec3{} - kGravity_w);
  Ahrs ahrs;
  ahrs.reset(Quat::from_euler({0.0, 0.0, 1.0}));  // tilt wrong by 0.3 and 0.2 rad
  for (int i = 0; i < 4000; ++i) ahrs.update({0, 0, 0}, accel_b, 0.005, true);
  const Euler e = ahrs.attitude().to_euler();
  EXPECT_NEAR(e.roll, 0.3, 1e-3);
  EXPECT_NEAR(e.pitch, -0.2, 1e-3);
  EXPECT_NEAR(e.yaw, 1.0, 0.05);  // gravity says nothing about yaw: it moves only by coupling
}

TEST(Ahrs, SwingIsGyroOnlyTimeSharedFusion) {
  Ahrs ahrs;
  ahrs.reset();
  // A misleading accelerometer (swing) must not be fused when fuse_accel is false.
  for (int i = 0; i < 200; ++i) ahrs.update({0, 0, 0}, {5, 0, 9}, 0.005, false);
  const Euler e = ahrs.attitude().to_euler();
  EXPECT_NEAR(e.roll, 0, 1e-12);
  EXPECT_NEAR(e.pitch, 0, 1e-12);
  EXPECT_FALSE(ahrs.diagnostics().accel_used);
}

TEST(Ahrs, IntegratesAQuarterTurn) {
  Ahrs ahrs;
  ahrs.reset();
  const int n = 1000;  // 90 deg about z in 1 s
  for (int i = 0; i < n; ++i) ahrs.update({0, 0, kPi / 2}, {0, 0, 9.80665}, 1.0 / n, false);
  EXPECT_NEAR(ahrs.attitude().to_euler().yaw, kPi / 2, 1e-9);
}

TEST(Ahrs, LearnsGyroBiasDuringStance) {
  Ahrs ahrs;
  ahrs.reset();
  const Vec3 bias{0.01, -0.02, 0.0};
  for (int i = 0; i < 200000; ++i) ahrs.update(bias, {0, 0, 9.80665}, 0.005, true);
  EXPECT_NEAR(ahrs.gyro_bias().x, 0.01, 1e-3);
  EXPECT_NEAR(ahrs.gyro_bias().y, -0.02, 1e-3);
}
