// Tilt-compensated compass heading, paper Eq. (3) and (4).
//
// Eq. (3) is the Z-Y-X rotation from the reference frame to the body; its transpose with
// yaw = 0 is M21, which levels a body vector using roll and pitch only. Eq. (4): H = M21 * M.
// In ENU with magnetic north along +y, a level field H = (B_h sin(yaw), B_h cos(yaw), -B_v),
// so the heading (yaw from east, counter-clockwise) is atan2(H_x, H_y).
#pragma once

#include "footnav/core/math/quat.hpp"

namespace footnav::core {

/// Roll and pitch (yaw = 0) of a body whose accelerometer reads accel_b at rest.
Euler tilt_from_gravity(const Vec3& accel_b);

/// Eq. (4): the magnetic vector rotated into the level frame by roll and pitch.
Vec3 level_magnetic_field(const Vec3& mag_b, real roll, real pitch);

/// Compass yaw (rad, ENU) from a calibrated field and the roll and pitch of the body.
real compass_heading(const Vec3& mag_b, real roll, real pitch);

/// Eq. (3, 4) from the attitude quaternion whose Z-Y-X yaw is `yaw`: R = Rz(yaw) M21^T, so
/// the level field H = M21 m = Rz(-yaw) (R m) and atan2(H_x, H_y) = atan2((R m)_x, (R m)_y) + yaw.
/// The same heading as compass_heading(m, roll, pitch) with one atan2 and no sin or cos.
real compass_heading(const Vec3& mag_b, const Quat& q_b_to_w, real yaw);

/// Compass yaw with roll and pitch from gravity (the paper's static case).
real compass_heading_from_gravity(const Vec3& accel_b, const Vec3& mag_b);

/// Dip (inclination) of the field below the horizontal, rad, given the body's roll and pitch.
real magnetic_dip(const Vec3& mag_b, real roll, real pitch);

}  // namespace footnav::core
