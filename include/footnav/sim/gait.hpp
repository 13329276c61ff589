// How the instrumented foot moves during one stride, and where the sensor sits on it.
//
// One stride (a "step" of the paper, Sec. 4: one swing of the instrumented foot) is a still
// stance followed by a movement of (1 - stance_fraction) x period_s, split into
//   heel-off:    the foot pitches heel-up about the toe (ball of the foot), toe fixed;
//   swing:       the foot travels to the next footprint, lifted by clearance_m, pitching
//                from toe_off_pitch_rad through to heel_strike_pitch_rad;
//   heel strike: the foot rolls flat about the heel, heel fixed.
// Every profile is a smooth step whose first three derivatives vanish at its ends (a septic,
// one order above minimum-jerk), so position and attitude are C3: the accelerations are
// finite and continuous, the jerk too. Heading changes of a turn are spread over the whole
// movement, so part of them happens in the toe pivot of heel-off.
#pragma once

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/math/quat.hpp"
#include "footnav/core/math/vec3.hpp"

namespace footnav::sim {

struct GaitSettings {
  double stride_length_m = 1.1;        ///< m, level stride of the instrumented foot
  double period_s = 1.35;              ///< s, one gait cycle (stride period); 1/cadence
  double stance_fraction = 0.6;        ///< of period_s the foot is exactly still (slow walking)
  double heel_off_fraction = 0.2;      ///< of the movement spent pivoting on the toe
  double heel_strike_fraction = 0.16;  ///< of the movement spent rolling flat on the heel
  double clearance_m = 0.12;           ///< m, extra lift of the foot at mid-swing
  double toe_off_pitch_rad = -32 * core::kDegToRad;     ///< rad, heel up (toe-up positive)
  double heel_strike_pitch_rad = 18 * core::kDegToRad;  ///< rad, toe up at heel strike
};

/// The foot frame: x forward along the sole, y left, z up, origin on the sole under the ankle.
struct FootGeometry {
  double toe_x_m = 0.16;   ///< m, toe pivot (metatarsal heads) ahead of the origin
  double heel_x_m = 0.07;  ///< m, heel pivot behind the origin
  core::Vec3 sensor_f{0.08, 0,
                      0.07};  ///< m, sensor on the instep: ahead of the ankle, above the sole
  /// Mounting rotation body -> foot: a few degrees off, as a strap never sits square.
  core::Quat q_b_to_f =
      core::Quat::from_euler({3 * core::kDegToRad, -5 * core::kDegToRad, 2 * core::kDegToRad});
};

/// Stair geometry; each stride of the instrumented foot takes two risers.
struct StairSettings {
  double riser_m = 0.16;  ///< m, height of one step
  double going_m = 0.28;  ///< m, depth of one tread
  /// uT, field added near the middle of every flight by its iron rail and reinforcement
  /// (MagDisturbance, 0: none); 5..20 uT is typical of stairwells.
  double rail_field_uT = 10;
};

}  // namespace footnav::sim
