// Readings where the gyro stood at its full-scale range (clipped): the foot turned faster than
// the sensor reads, so the attitude integrated from that sample misses an unknown rotation. A
// running foot's pitch rate reaches 15-20 rad/s at push-off; a sensor with a +-500 deg/s range
// (8.7 rad/s) clips there on every stride, and a walk clips on its fastest swings. The ESKF
// tracker widens the attitude's covariance on those samples so that the next zero-velocity
// updates correct it (docs/eskf.md, "Clipped rates").
#pragma once

#include <cstdint>

#include "footnav/core/math/real.hpp"
#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct GyroClipSettings {
  real margin = real(0.985);  ///< a reading within this fraction of the range is clipped (the maker's calibration moves it)
};

/// The axes of `gyro_b` that read at `range_rad_s`, the sensor's full scale
/// (SampleGateSettings::gyro_full_scale_rad_s: not above 0 when unknown, none clipped), as bits
/// (1 << axis).
inline uint8_t clipped_axes(const Vec3& gyro_b, real range_rad_s, const GyroClipSettings& s) {
  if (!(range_rad_s > 0)) return 0;
  const real limit = s.margin * range_rad_s;
  uint8_t bits = 0;
  for (int k = 0; k < 3; ++k)
    if (gyro_b[k] >= limit || gyro_b[k] <= -limit) bits |= uint8_t(1u << k);
  return bits;
}

}  // namespace footnav::core
