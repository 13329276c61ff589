#include <gtest/gtest.h>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/math/quat.hpp"

using namespace footnav::core;

namespace {
void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
}  // namespace

TEST(Conventions, EulerQuaternionRoundTripEq5Eq6) {
  for (double yaw : {-3.0, -1.2, 0.0, 0.4, 2.9})
    for (double pitch : {-1.4, -0.3, 0.0, 0.7, 1.3})
      for (double roll : {-2.8, -0.5, 0.0, 1.1, 3.0}) {
        const Quat q = Quat::from_euler({roll, pitch, yaw});  // Eq. (6)
        EXPECT_NEAR(q.squared_norm(), 1.0, 1e-12);
        const Euler e = q.to_euler();  // from Eq. (5)
        EXPECT_NEAR(e.roll, roll, 1e-9);
        EXPECT_NEAR(e.pitch, pitch, 1e-9);
        EXPECT_NEAR(e.yaw, yaw, 1e-9);
      }
}

TEST(Conventions, RotateMatchesMatrixAndHamiltonProduct) {
  const Quat q = Quat::from_euler({0.3, -0.2, 1.0});
  const Vec3 v{0.5, -1.0, 2.0};
  expect_vec_near(q.rotate(v), q.to_matrix() * v, 1e-12);
  const Quat p = q * Quat{0, v.x, v.y, v.z} * q.conjugate();
  expect_vec_near({p.x, p.y, p.z}, q.rotate(v), 1e-12);
  expect_vec_near(q.rotate_inverse(q.rotate(v)), v, 1e-12);
}

TEST(Conventions, YawIsCounterClockwiseAboutUp) {
  // A body yawed +90 deg points its x axis north (world +y) in ENU.
  const Quat q = Quat::from_euler({0, 0, kPi / 2});
  expect_vec_near(q.rotate({1, 0, 0}), {0, 1, 0}, 1e-12);
  // Pitch up (positive about y) lifts... the x axis downwards in a right-handed Z-Y-X frame.
  const Quat p = Quat::from_euler({0, 0.5, 0});
  EXPECT_LT(p.rotate({1, 0, 0}).z, 0);
}

TEST(Conventions, AccelerometerAtRestReadsPlusGUp) {
  // Specific force f_b = R^T (a_w - g_w); at rest a_w = 0 so a level body reads +g on z.
  const Quat q = Quat::identity();
  const Vec3 f_b = q.rotate_inverse(Vec3{} - kGravity_w);
  expect_vec_near(f_b, {0, 0, kStandardGravity_mps2}, 1e-12);
}

TEST(Conventions, RotationVectorExponential) {
  const Quat q = Quat::from_rotation_vector({0, 0, kPi / 2});
  expect_vec_near(q.rotate({1, 0, 0}), {0, 1, 0}, 1e-12);
  const Quat tiny = Quat::from_rotation_vector({1e-12, 0, 0});
  EXPECT_NEAR(tiny.w, 1.0, 1e-12);
}

TEST(Conventions, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(1e6), std::remainder(1e6, 2 * kPi), 1e-6);
}
