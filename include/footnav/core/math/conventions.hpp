// The conventions of footnav, fixed once (docs/conventions.md says the same in prose).
//
// - World frame: ENU (x east, y north, z up), origin at the first sample's position.
//   "North" is magnetic north: no declination is applied.
// - Body frame: the sensor's own axes, whatever the mounting; the initial attitude comes
//   from gravity (and the magnetometer) during the first stance.
// - Quaternions: Hamilton, w first, q_b_to_w maps body vectors to world vectors.
// - Euler angles: Z-Y-X (yaw, pitch, roll), paper Eq. (3).
// - Units inside: s, m, m/s, m/s^2, rad, rad/s, and microtesla (uT) for magnetic field.
// - The accelerometer measures specific force: at rest it reads +g along the axis that
//   points up, so accel_w = R_b_to_w * accel_b + gravity_w with gravity_w = (0, 0, -g).
#pragma once

#include <cmath>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

inline constexpr real kStandardGravity_mps2 = real(9.80665);  ///< m/s^2, ISO 80000-3
inline constexpr Vec3 kGravity_w{0, 0, -kStandardGravity_mps2};  ///< m/s^2, ENU
inline constexpr real kPi = real(3.14159265358979323846);
inline constexpr real kDegToRad = kPi / real(180);
inline constexpr real kGaussToMicrotesla = real(100);  ///< 1 G = 100 uT

/// Wraps an angle to (-pi, pi].
inline real wrap_angle(real a) {
  if (!(a < 8 * kPi && a > -8 * kPi)) a = std::fmod(a, 2 * kPi);  // far out (or NaN): one fmod
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

}  // namespace footnav::core
