// Hamilton quaternion, w first, used as q_b_to_w: v_w = q * v_b * conj(q).
//
// Paper Eq. (5) is to_matrix() (the body-to-world direction cosine matrix Q21) and
// Eq. (6) is from_euler() with the Z-Y-X (yaw, pitch, roll) order of Eq. (3).
#pragma once

#include <cmath>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

/// Yaw about z, then pitch about the new y, then roll about the new x (paper Eq. 3), in rad.
struct Euler {
  real roll = 0;   ///< rad, about body x
  real pitch = 0;  ///< rad, about y, in [-pi/2, pi/2]
  real yaw = 0;    ///< rad, about world z, from world x (east) counter-clockwise
};

struct Quat {
  real w = 1, x = 0, y = 0, z = 0;

  constexpr Quat() = default;
  constexpr Quat(real w_, real x_, real y_, real z_) : w(w_), x(x_), y(y_), z(z_) {}

  static constexpr Quat identity() { return {}; }

  /// Rotation of angle |r| about r/|r| (the exponential map of a rotation vector).
  static Quat from_rotation_vector(const Vec3& r) {
    const real a2 = r.squared_norm();
    // Per-sample increments are small (|r| < 0.05 rad up to 20 rad/s at 400 Hz): there the
    // Taylor series of cos(a/2) and sin(a/2)/a to a^6 is exact to rounding in double (the next
    // terms are below 1e-17) and costs no sqrt, sin or cos.
    if (a2 < real(2.5e-3)) {
      const real c = 1 - a2 * (real(1) / 8 - a2 * (real(1) / 384 - a2 * (real(1) / 46080)));
      const real s = real(0.5) - a2 * (real(1) / 48 - a2 * (real(1) / 3840 - a2 * (real(1) / 645120)));
      return {c, r.x * s, r.y * s, r.z * s};
    }
    const real angle = std::sqrt(a2);
    const real s = std::sin(angle / 2) / angle;
    return {std::cos(angle / 2), r.x * s, r.y * s, r.z * s};
  }

  /// Paper Eq. (6): quaternion from Z-Y-X Euler angles, with y' = yaw/2, p' = pitch/2, r' = roll/2.
  static Quat from_euler(const Euler& e) {
    const real cy = std::cos(e.yaw / 2), sy = std::sin(e.yaw / 2);
    const real cp = std::cos(e.pitch / 2), sp = std::sin(e.pitch / 2);
    const real cr = std::cos(e.roll / 2), sr = std::sin(e.roll / 2);
    return {cy * cp * cr + sy * sp * sr,   // q0
            cy * cp * sr - sy * sp * cr,   // q1
            cy * sp * cr + sy * cp * sr,   // q2
            sy * cp * cr - cy * sp * sr};  // q3
  }

  constexpr Quat operator*(const Quat& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  constexpr Quat conjugate() const { return {w, -x, -y, -z}; }
  constexpr real squared_norm() const { return w * w + x * x + y * y + z * z; }
  Quat normalized() const {
    const real n = std::sqrt(squared_norm());
    if (!(n > real(0))) return identity();
    const real k = real(1) / n;  // one division, four products
    return {w * k, x * k, y * k, z * k};
  }

  /// Paper Eq. (5): the rotation matrix Q21 (body to world).
  constexpr Mat3 to_matrix() const {
    Mat3 r;
    r.m[0][0] = 1 - 2 * (y * y + z * z);
    r.m[0][1] = 2 * (x * y - w * z);
    r.m[0][2] = 2 * (w * y + x * z);
    r.m[1][0] = 2 * (w * z + x * y);
    r.m[1][1] = 1 - 2 * (x * x + z * z);
    r.m[1][2] = 2 * (y * z - w * x);
    r.m[2][0] = 2 * (x * z - w * y);
    r.m[2][1] = 2 * (w * x + y * z);
    r.m[2][2] = 1 - 2 * (x * x + y * y);
    return r;
  }

  /// v_w = q * v_b * conj(q), without building the matrix.
  constexpr Vec3 rotate(const Vec3& v) const {
    const Vec3 u{x, y, z};
    const Vec3 t = u.cross(v) * real(2);
    return v + t * w + u.cross(t);
  }
  constexpr Vec3 rotate_inverse(const Vec3& v) const { return conjugate().rotate(v); }

  /// Z-Y-X Euler angles from C21 = Q21 (paper Sec. 3.2).
  Euler to_euler() const {
    const Mat3 r = to_matrix();
    real s = -r.m[2][0];
    s = s > real(1) ? real(1) : (s < real(-1) ? real(-1) : s);
    return {std::atan2(r.m[2][1], r.m[2][2]), std::asin(s), std::atan2(r.m[1][0], r.m[0][0])};
  }

  /// The yaw of to_euler() alone (one atan2 instead of two and an asin).
  real yaw() const { return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)); }

  bool is_finite() const {
    return std::isfinite(w) && std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
  }
};

}  // namespace footnav::core
