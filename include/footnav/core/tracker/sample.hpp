// What goes into the core and what comes out of it. Every record carries its timestamp.
#pragma once

#include <cstdint>

#include "footnav/core/math/quat.hpp"

namespace footnav::core {

/// One reading of the foot-mounted sensor, already in SI units and the sensor's body frame.
struct ImuSample {
  double t_s = 0;     ///< s, the recording's own clock
  Vec3 accel_b;       ///< m/s^2, specific force, body frame (+g up at rest)
  Vec3 gyro_b;        ///< rad/s, body frame
  Vec3 mag_b;         ///< uT, body frame; meaningful only when has_mag
  bool has_mag = false;
};

/// The estimate at one sample. Position is provisional during a swing (plain integration)
/// and final once the step that contains it has ended (see StepEvent).
struct Pose {
  double t_s = 0;      ///< s
  Vec3 p_w;            ///< m, ENU, origin at the first sample
  Vec3 v_w;            ///< m/s, ENU
  Quat q_b_to_w;       ///< attitude
  bool stance = true;  ///< zero-velocity phase
  uint32_t step = 0;   ///< number of steps ended before or at this sample
};

/// One step: the swing between two stances, final when the foot is still again.
struct StepEvent {
  uint32_t index = 0;       ///< 1-based step number
  double t_start_s = 0;     ///< s, first moving sample
  double t_end_s = 0;       ///< s, first stance sample after the swing
  uint64_t first_sample = 0;  ///< index of the first moving sample in the stream
  uint32_t samples = 0;     ///< T, samples of the swing (paper Eq. 12)
  Vec3 p_start_w;           ///< m, foot position at the last stance sample before the swing
  Vec3 p_end_w;             ///< m, settled foot position in the stance that ends the step
  uint64_t p_end_sample = 0;  ///< index of the sample p_end_w is the position of
  Vec3 velocity_error_w;    ///< m/s, E_v: velocity at the end of the swing before correction
  real vz_max_mps = 0;      ///< m/s, V_zmax of Eq. (13)
  real vz_min_mps = 0;      ///< m/s, the most negative vertical velocity of the swing
  int height_class = 0;     ///< s of Eq. (13): +1 up, -1 down, 0 level
  real heading_rad = 0;     ///< rad, fused yaw at the end of the step
};

}  // namespace footnav::core
