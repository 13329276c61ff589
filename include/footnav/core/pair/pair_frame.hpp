// Two feet, one world: each foot's filter starts at its own origin with its own sensor's
// heading as world x, so the right foot's world is turned and shifted against the left's (a
// toe-out of a few degrees per foot is enough to send straight tracks apart). Both feet walk
// the same path, so their first steps' net displacements point the same way: that gives the
// turn; the shift is the stated distance of the sensors at the start, the right foot on the
// right of the walking direction. The left foot's world is the pair's.
//
//   p_left_world = R_z(yaw_right_to_left) p_right_world + t_right_to_left
#pragma once

#include <cstdint>

#include "footnav/core/math/quat.hpp"

namespace footnav::core {

enum class Foot : uint8_t { kLeft = 0, kRight = 1 };

struct PairFrameSettings {
  uint32_t steps = 4;                   ///< steps of each foot whose net displacement gives the turn
  real min_net_m = real(1.5);           ///< m: ... when it is at least this long (a walk, not a shuffle)
  real initial_separation_m = real(0.2);  ///< m: the sensors' distance at the start, left of right
  real initial_separation_std_m = real(0.1);  ///< m: how well that is known
  real min_yaw_std_rad = real(0.0175);  ///< rad: the turn is never known better than this (1 deg)
};

class PairFrame {
 public:
  explicit PairFrame(const PairFrameSettings& settings = {}) : settings_(settings) {}

  /// One foot's step, start and end in that foot's own world. True when the frame became ready.
  bool add_step(Foot foot, const Vec3& p_start_w, const Vec3& p_end_w);

  bool ready() const { return ready_; }
  real yaw_right_to_left_rad() const { return yaw_; }
  /// rad: the turn's uncertainty, from the scatter of the steps' directions about their means.
  real yaw_std_rad() const { return yaw_std_; }
  real shift_std_m() const { return settings_.initial_separation_std_m; }
  const Vec3& t_right_to_left_m() const { return t_; }
  /// A right-world position (velocity: without the shift) in the pair's world.
  Vec3 right_to_left(const Vec3& p_right_w) const { return rotate(p_right_w) + t_; }
  Vec3 rotate(const Vec3& v_right_w) const;
  /// A pair's-world direction in the right foot's world.
  Vec3 rotate_inverse(const Vec3& v_w) const;
  /// The right foot's attitude in the pair's world.
  Quat right_to_left(const Quat& q_b_to_right_w) const;

 private:
  PairFrameSettings settings_;
  Vec3 net_[2];
  Vec3 unit_sum_[2];  ///< the steps' unit directions, summed
  uint32_t count_[2] = {0, 0};
  bool ready_ = false;
  real yaw_ = 0, cos_ = 1, sin_ = 0, yaw_std_ = 0;
  Vec3 t_;
};

}  // namespace footnav::core
