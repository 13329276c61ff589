#include <gtest/gtest.h>

#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/sensors/tilt_compass.hpp"

using namespace footnav::core;

namespace {
// Earth field in ENU: 50 uT, 45 deg dip, magnetic north = +y.
const Vec3 kField_w{0, 50 * std::cos(kPi / 4), -50 * std::sin(kPi / 4)};
}  // namespace

TEST(TiltCompass, HeadingOfTiltedBodyEq3Eq4) {
  for (double yaw : {-2.5, -1.0, 0.0, 0.8, 3.0})
    for (double pitch : {-0.6, 0.0, 0.5})
      for (double roll : {-0.7, 0.0, 0.4}) {
        const Quat q = Quat::from_euler({roll, pitch, yaw});
        const Vec3 accel_b = q.rotate_inverse(Vec3{} - kGravity_w);
        const Vec3 mag_b = q.rotate_inverse(kField_w);
        const Euler t = tilt_from_gravity(accel_b);
        EXPECT_NEAR(t.roll, roll, 1e-9);
        EXPECT_NEAR(t.pitch, pitch, 1e-9);
        EXPECT_NEAR(wrap_angle(compass_heading_from_gravity(accel_b, mag_b) - yaw), 0, 1e-9);
        EXPECT_NEAR(magnetic_dip(mag_b, roll, pitch), kPi / 4, 1e-9);
      }
}

TEST(TiltCompass, WithoutTiltCompensationTheHeadingIsWrong) {
  // Why Eq. (4) matters: a 30 deg pitch read as level gives a large heading error.
  const Quat q = Quat::from_euler({0.0, 0.5, 1.0});
  const Vec3 mag_b = q.rotate_inverse(kField_w);
  const double naive = std::atan2(mag_b.x, mag_b.y);
  EXPECT_GT(std::fabs(wrap_angle(naive - 1.0)), 0.1);
  EXPECT_NEAR(wrap_angle(compass_heading(mag_b, 0.0, 0.5) - 1.0), 0, 1e-9);
}
