#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "footnav/core/sensors/mag_calibration.hpp"

using namespace footnav::core;

TEST(MagCalibration, RecoversOffsetAndScaleEq1Eq2) {
  // An ellipsoid: field of 50 uT seen through per-axis gains and a hard-iron offset.
  const Vec3 gain{1.10, 0.90, 1.00}, offset{12, -30, 5};
  MagCalibrator cal;
  for (int i = 0; i <= 60; ++i)
    for (int j = 0; j <= 120; ++j) {
      const double th = M_PI * i / 60, ph = 2 * M_PI * j / 120;
      const Vec3 u{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
      cal.update({u.x * 50 * gain.x + offset.x, u.y * 50 * gain.y + offset.y, u.z * 50 * gain.z + offset.z});
    }
  ASSERT_TRUE(cal.ready());
  const MagCalibration c = cal.calibration();
  EXPECT_NEAR(c.offset_uT.x, -12, 1e-9);  // Eq. (1): added to the reading
  EXPECT_NEAR(c.offset_uT.y, 30, 1e-9);
  EXPECT_NEAR(c.offset_uT.z, -5, 1e-9);
  // After Eq. (2) every axis spans the same radius: the ellipsoid became a sphere.
  const Vec3 px = c.apply({50 * gain.x + offset.x, offset.y, offset.z});
  const Vec3 py = c.apply({offset.x, 50 * gain.y + offset.y, offset.z});
  const Vec3 pz = c.apply({offset.x, offset.y, 50 * gain.z + offset.z});
  EXPECT_NEAR(px.norm(), py.norm(), 1e-9);
  EXPECT_NEAR(py.norm(), pz.norm(), 1e-9);
  EXPECT_NEAR(px.norm(), 50.0, 0.01 * 50);  // the mean half range keeps uT
}

TEST(MagCalibration, NotReadyWithoutEnoughRotationAndIgnoresNaN) {
  MagCalibrator cal;
  cal.update({20, 0, -40});
  cal.update({NAN, 1, 2});
  cal.update({22, 1, -41});
  EXPECT_EQ(cal.samples(), 2u);
  EXPECT_FALSE(cal.ready());
  const MagCalibration c = cal.calibration();
  EXPECT_EQ(c.scale.x, 1.0);
  EXPECT_EQ(c.offset_uT.x, 0.0);
}

TEST(MagCalibration, EllipsoidFitRemovesTiltedSoftIron) {
  // A tilted ellipsoid: min/max (Eq. 1, 2) cannot make it a sphere, the ellipsoid fit can.
  Mat3 soft = Mat3::identity();
  soft.m[0][0] = 1.08; soft.m[1][1] = 0.93; soft.m[2][2] = 1.02;
  soft.m[0][1] = soft.m[1][0] = 0.04; soft.m[0][2] = soft.m[2][0] = -0.05; soft.m[1][2] = soft.m[2][1] = 0.03;
  const Vec3 offset{12, -30, 5};
  MagCalibrator cal;
  auto reading = [&](const Vec3& u) { return soft * (u * 50) + offset; };
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j < 80; ++j) {
      const double th = M_PI * i / 40, ph = 2 * M_PI * j / 80;
      cal.update(reading({std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)}));
    }
  const MagCalibration fit = cal.calibration(MagCalibrationModel::kEllipsoid);
  const MagCalibration minmax = cal.calibration(MagCalibrationModel::kMinMax);
  EXPECT_NEAR(fit.offset_uT.x, -12, 1e-6);
  EXPECT_NEAR(fit.offset_uT.y, 30, 1e-6);
  double fit_spread = 0, minmax_spread = 0, mean = 0;
  const Vec3 dirs[4] = {{1, 0, 0}, {0, 0.6, 0.8}, {-0.48, 0.6, -0.64}, {0, 0, -1}};
  for (const Vec3& u : dirs) mean += fit.apply(reading(u)).norm() / 4;
  for (const Vec3& u : dirs) {
    fit_spread = std::max(fit_spread, std::fabs(fit.apply(reading(u)).norm() - mean));
    minmax_spread = std::max(minmax_spread, std::fabs(minmax.apply(reading(u)).norm() - mean));
  }
  EXPECT_LT(fit_spread, 1e-6 * mean);     // on a sphere
  EXPECT_GT(minmax_spread, 1e-2 * mean);  // still an ellipsoid
  EXPECT_NEAR(mean, 50.0, 2.5);           // microtesla kept
}
