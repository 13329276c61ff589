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
// NaN for the first stride of a bout.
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

}  // namespace footnav::core
