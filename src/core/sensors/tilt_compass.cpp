#include "footnav/core/sensors/tilt_compass.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

Euler tilt_from_gravity(const Vec3& a) {
  // At rest f_b = R^T (0, 0, g): f_x = -g sin(p), f_y = g cos(p) sin(r), f_z = g cos(p) cos(r).
  Euler e;
  e.roll = std::atan2(a.y, a.z);
  e.pitch = std::atan2(-a.x, std::sqrt(a.y * a.y + a.z * a.z));
  e.yaw = 0;
  return e;
}

Vec3 level_magnetic_field(const Vec3& m, real roll, real pitch) {
  // M21 = Ry(pitch) * Rx(roll): Eq. (3) transposed with y = 0.
  const real cr = std::cos(roll), sr = std::sin(roll);
  const real cp = std::cos(pitch), sp = std::sin(pitch);
  const real y1 = cr * m.y - sr * m.z;  // after Rx(roll)
  const real z1 = sr * m.y + cr * m.z;
  return {cp * m.x + sp * z1, y1, -sp * m.x + cp * z1};
}

real compass_heading(const Vec3& mag_b, real roll, real pitch) {
  const Vec3 h = level_magnetic_field(mag_b, roll, pitch);
  return std::atan2(h.x, h.y);
}

real compass_heading(const Vec3& mag_b, const Quat& q_b_to_w, real yaw) {
  const Vec3 m_w = q_b_to_w.rotate(mag_b);
  return wrap_angle(std::atan2(m_w.x, m_w.y) + yaw);
}

real compass_heading_from_gravity(const Vec3& accel_b, const Vec3& mag_b) {
  const Euler e = tilt_from_gravity(accel_b);
  return compass_heading(mag_b, e.roll, e.pitch);
}

real magnetic_dip(const Vec3& mag_b, real roll, real pitch) {
  const Vec3 h = level_magnetic_field(mag_b, roll, pitch);
  return std::atan2(-h.z, std::sqrt(h.x * h.x + h.y * h.y));
}

}  // namespace footnav::core
