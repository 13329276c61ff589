#include "footnav/core/gait/stride_parameters.hpp"

#include <cmath>
#include <limits>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

StrideParameters stride_parameters(const GaitStride& s, const GaitStride* previous, uint32_t bout) {
  constexpr real kNaN = std::numeric_limits<real>::quiet_NaN();
  StrideParameters p;
  p.bout = bout;
  p.swing_time_s = real(s.t_ic_s - s.t_tc_s);
  p.stride_time_s = previous != nullptr ? real(s.t_ic_s - previous->t_ic_s) : kNaN;
  p.stance_time_s = previous != nullptr ? real(s.t_tc_s - previous->t_ic_s) : kNaN;
  p.stance_share = p.stance_time_s / p.stride_time_s;
  p.swing_share = p.swing_time_s / p.stride_time_s;
  p.cadence_steps_per_min = real(120) / p.stride_time_s;
  const Vec3 d_w = s.p_end_w - s.p_start_w;
  p.stride_length_m = std::sqrt(d_w.x * d_w.x + d_w.y * d_w.y);
  p.gait_speed_mps = p.stride_length_m / p.stride_time_s;
  p.height_change_m = d_w.z;
  p.max_lift_m = s.max_lift_m;
  p.lateral_excursion_m = s.lateral_excursion_m;
  p.turning_angle_rad = wrap_angle(s.heading_end_rad - s.heading_start_rad);
  p.pitch_ic_rad = s.pitch_ic_rad;
  p.pitch_tc_rad = s.pitch_tc_rad;
  return p;
}

}  // namespace footnav::core
