// A stride's parameters, from its events and the tracker's poses (gait_event_detector.hpp),
// and the stride before it in the same walking bout. The definitions are those of clinical gait
// analysis (Perry, Gait Analysis, 1992) and of gaitmap's spatial and temporal parameters, so
// that figures can be compared:
// - stride time: initial contact to initial contact of the same foot;
// - stance time: the previous initial contact to this terminal contact; swing time: terminal
//   to initial contact; their shares of the stride time; cadence: steps per minute, two steps
//   a stride (the other foot's step is taken to last as long);
// - stride length: the horizontal distance between the stances before and after the swing
//   (the foot is still in both, so any stance sample gives it); gait speed: length / time;
// - height change: the vertical of the same (stairs, ramps);
// - max lift: the sensor's highest point in the swing above the stance before (gaitmap's
//   max_sensor_lift; the toe's clearance needs the sensor's place on the shoe, not known here);
// - lateral excursion: the sensor's farthest horizontal distance from the straight line between
//   both stances (gaitmap's max_lateral_excursion);
// - turning angle: the change of heading from stance to stance, in (-pi, pi];
// - the pitch at both contacts: the foot's rotation from flat about its swing axis (gaitmap's
//   ic_angle and tc_angle: positive toe up).
// Figures that need the previous stride (stride, stance times, their shares, cadence, speed) are
// NaN for the first stride of a bout, for a turn's pivot and for the stride after one.
#pragma once

#include <cstdint>

#include "footnav/core/gait/gait_event_detector.hpp"

namespace footnav::core {

struct StrideParameters {
  uint32_t bout = 0;              ///< 1-based walking bout
  real stride_time_s = 0;         ///< s
  real stance_time_s = 0;         ///< s
  real swing_time_s = 0;          ///< s
  real stance_share = 0;          ///< of the stride time, 0..1
  real swing_share = 0;           ///< of the stride time, 0..1
  real cadence_steps_per_min = 0; ///< 1/min
  real stride_length_m = 0;       ///< m, horizontal
  real gait_speed_mps = 0;        ///< m/s
  real height_change_m = 0;       ///< m, up positive
  real max_lift_m = 0;            ///< m
  real lateral_excursion_m = 0;   ///< m
  real turning_angle_rad = 0;     ///< rad, counter-clockwise (left) positive
  real pitch_ic_rad = 0;          ///< rad, toe up positive
  real pitch_tc_rad = 0;          ///< rad, heel up negative
};

/// `previous`: the stride before in the same bout, or nullptr for the first of a bout.
StrideParameters stride_parameters(const GaitStride& stride, const GaitStride* previous, uint32_t bout);

/// Calls visit(name, value) for a stride's events and parameters, in order: the one list that
/// every output (CSV, JSON, Python, report) writes them from. SI units, the unit in the name.
template <class Visit>
void visit_stride(const GaitStride& s, const StrideParameters& p, Visit&& visit) {
  visit("stride", double(s.index));
  visit("bout", double(p.bout));
  visit("t_ms_s", s.t_ms_s);
  visit("t_tc_s", s.t_tc_s);
  visit("t_ic_s", s.t_ic_s);
  visit("ms_sample", double(s.ms_sample));
  visit("tc_sample", double(s.tc_sample));
  visit("ic_sample", double(s.ic_sample));
  visit("stride_time_s", double(p.stride_time_s));
  visit("stance_time_s", double(p.stance_time_s));
  visit("swing_time_s", double(p.swing_time_s));
  visit("stance_share", double(p.stance_share));
  visit("swing_share", double(p.swing_share));
  visit("cadence_steps_per_min", double(p.cadence_steps_per_min));
  visit("stride_length_m", double(p.stride_length_m));
  visit("gait_speed_mps", double(p.gait_speed_mps));
  visit("height_change_m", double(p.height_change_m));
  visit("max_lift_m", double(p.max_lift_m));
  visit("lateral_excursion_m", double(p.lateral_excursion_m));
  visit("turning_angle_rad", double(p.turning_angle_rad));
  visit("pitch_ic_rad", double(p.pitch_ic_rad));
  visit("pitch_tc_rad", double(p.pitch_tc_rad));
  visit("turn_pivot", s.turn_pivot ? 1.0 : 0.0);
}

}  // namespace footnav::core
