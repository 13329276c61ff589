// Second-order forward-mode derivatives (a truncated Taylor series in time), so that the
// simulator's velocity, acceleration and angular rate are exact derivatives of its pose
// functions instead of finite differences (which smear across the joins of the profiles).
// Private to src/sim.
#pragma once

#include <cmath>

namespace footnav::sim::detail {

/// f(t), f'(t), f''(t) at one instant.
struct Jet {
  double v = 0, d = 0, dd = 0;

  constexpr Jet() = default;
  constexpr Jet(double value) : v(value) {}  // NOLINT: constants promote implicitly
  constexpr Jet(double value, double d1, double d2) : v(value), d(d1), dd(d2) {}

  /// The time variable itself.
  static constexpr Jet variable(double t) { return {t, 1, 0}; }

  constexpr Jet operator+(const Jet& o) const { return {v + o.v, d + o.d, dd + o.dd}; }
  constexpr Jet operator-(const Jet& o) const { return {v - o.v, d - o.d, dd - o.dd}; }
  constexpr Jet operator-() const { return {-v, -d, -dd}; }
  constexpr Jet operator*(const Jet& o) const {
    return {v * o.v, d * o.v + v * o.d, dd * o.v + 2 * d * o.d + v * o.dd};
  }
  constexpr Jet& operator+=(const Jet& o) { return *this = *this + o; }
};

/// Chain rule for a scalar function g with g(v), g'(v), g''(v).
constexpr Jet chain(const Jet& x, double g, double g1, double g2) {
  return {g, g1 * x.d, g1 * x.dd + g2 * x.d * x.d};
}
inline Jet sin(const Jet& x) { return chain(x, std::sin(x.v), std::cos(x.v), -std::sin(x.v)); }
inline Jet cos(const Jet& x) { return chain(x, std::cos(x.v), -std::sin(x.v), -std::cos(x.v)); }

struct JVec3 {
  Jet x, y, z;
  JVec3 operator+(const JVec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  JVec3 operator-(const JVec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  JVec3 operator*(const Jet& s) const { return {x * s, y * s, z * s}; }
};

/// Hamilton quaternion of jets, w first.
struct JQuat {
  Jet w{1}, x, y, z;
  JQuat operator*(const JQuat& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  /// v_w = q v conj(q) for a unit q (the matrix of core::Quat::to_matrix, paper Eq. 5).
  JVec3 rotate(const JVec3& v) const {
    const Jet one{1}, two{2};
    const Jet r00 = one - two * (y * y + z * z), r01 = two * (x * y - w * z),
              r02 = two * (w * y + x * z);
    const Jet r10 = two * (w * z + x * y), r11 = one - two * (x * x + z * z),
              r12 = two * (y * z - w * x);
    const Jet r20 = two * (x * z - w * y), r21 = two * (w * x + y * z),
              r22 = one - two * (x * x + y * y);
    return {r00 * v.x + r01 * v.y + r02 * v.z, r10 * v.x + r11 * v.y + r12 * v.z,
            r20 * v.x + r21 * v.y + r22 * v.z};
  }
};

/// Rotation of angle a (a jet) about a fixed unit axis (ux, uy, uz).
inline JQuat axis_angle(double ux, double uy, double uz, const Jet& a) {
  const Jet h = a * Jet{0.5};
  const Jet s = sin(h);
  return {cos(h), s * Jet{ux}, s * Jet{uy}, s * Jet{uz}};
}

}  // namespace footnav::sim::detail
