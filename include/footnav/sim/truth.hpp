// What really happened during a simulated walk: the sensor's pose at every sample and the
// strides of the instrumented foot.
#pragma once

#include <cstdint>

#include "footnav/core/math/quat.hpp"
#include "footnav/core/math/vec3.hpp"

namespace footnav::sim {

struct TruthSample {
  double t_s = 0;       ///< s, the true sampling instant (ImuSample::t_s may carry jitter)
  core::Vec3 p_w;       ///< m, ENU, the sensor point; origin at the first sample
  core::Vec3 v_w;       ///< m/s, ENU
  core::Quat q_b_to_w;  ///< attitude of the sensor body frame
  bool stance = true;   ///< the foot is exactly still (zero velocity and rate)
  uint32_t stride = 0;  ///< strides completed at or before this sample (as core::Pose::step)
};

struct TruthStride {
  uint32_t index = 0;          ///< 1-based
  double t_start_s = 0;        ///< s, the foot starts moving (heel-off)
  double t_end_s = 0;          ///< s, the foot is still again (flat after heel strike)
  core::Vec3 p_start_w;        ///< m, sensor position at t_start_s
  core::Vec3 p_end_w;          ///< m, sensor position at t_end_s
  double height_change_m = 0;  ///< m, p_end_w.z - p_start_w.z
  int height_class = 0;        ///< +1 up, -1 down, 0 level (paper Eq. 13's s)
};

}  // namespace footnav::sim
