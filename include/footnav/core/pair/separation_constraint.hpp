// The two feet of one walker are never farther apart than the walker's reach: an inequality
// constraint on the two filters, applied only where it binds (Skog et al. 2012; Prateek et al.
// 2013, "sphere limit"). The reach is an ellipsoid about the standing foot, aligned with the
// walking direction (Shi et al. 2017): a step's length along it, two risers and a swing's lift
// up and down, and across it a band about the feet's usual distance, the left foot on the
// left: the feet may come closer or go wider but not cross. With the feet's vector
// d = p_left - (R p_right + t) (pair_frame.hpp) in the walking frame (along a, leftwards c, up v),
//   g(d) = |(d_a / A, (d_c - W) / C, d_v / V)|,   the constraint g <= 1,
// and where g > 1 the measurement g = 1 is one scalar update of the joint state, linearised:
//   h_left = n^T on dp_left,  h_right = -(R^T n)^T on dp_right,  n = dg/dd,  noise sigma |n|.
// The two filters keep separate covariances, so the joint update splits exactly into one
// update per filter, each with the other's projected variance added to its noise: the gains
// and the marginal covariances are those of the joint update; the cross-covariance it would
// create is dropped. Through each filter's covariance between position and attitude the
// correction turns both feet's heading, which is what keeps two tracks from drifting apart.
// The walking direction is where both feet point (each sensor's heading turned by its mounting
// on the foot, learned from its steps); while they point apart the walker turns and the
// direction is not known: then the step reach holds the same in every horizontal direction.
#pragma once

#include <cstdint>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/pair/pair_frame.hpp"

namespace footnav::core {

/// How far apart the feet may be; docs/two_feet.md, "Settings", says how each was chosen.
struct SeparationSettings {
  real step_reach_m = 0;                 ///< m, along the walking direction; 0: from leg_length_m, else learned
  real leg_length_m = 0;                 ///< m: stated leg length (floor to hip); 0: not stated
  real step_reach_per_leg_length = real(1.0);  ///< stated: step reach = this x the leg length
  real step_reach_per_half_stride = real(1.25);  ///< learned: this x half the longest recent stride ...
  static constexpr uint32_t kLearnStrides = 8;    ///< ... of the last this many strides of either foot
  real min_step_reach_m = real(0.4);     ///< m: the learned step reach is never below this ...
  real max_step_reach_m = real(1.2);     ///< ... nor above this
  real lateral_centre_m = real(0.2);     ///< m: W, the left sensor's usual distance left of the right one ...
  real lateral_reach_m = real(0.25);     ///< m: C, ... and how much closer or wider the feet may go
  real vertical_reach_m = real(0.45);    ///< m, up and down: two risers and a swing's lift
  real straight_min_cos = real(0.966);   ///< the ellipsoid while the feet point within 15 deg of each other
  bool double_support_only = false;      ///< true: applied only while both feet stand (docs/two_feet.md has its figures)
  real distance_std_m = real(0.02);      ///< m: sigma of the distance put on the reach where the constraint binds
};

struct SeparationDiagnostics {
  uint32_t updates = 0;        ///< samples where the constraint bound and was applied
  uint32_t rejected = 0;       ///< ... where an update was singular
  real step_reach_m = 0;       ///< m: the step reach in force (0 until the pair's frame is ready)
  real max_before = 0;         ///< the largest g found before an update (1: on the reach)
  real max_after = 0;          ///< the largest g left after the constraint at any sample 
};

class SeparationConstraint {
 public:
  explicit SeparationConstraint(const SeparationSettings& settings = {});

  /// Every step of either foot, in its own world, with the sensor's heading at its end: the
  /// lengths learn the reach, the directions the sensor's mounting on the foot.
  void add_step(Foot foot, const Vec3& p_start_w, const Vec3& p_end_w, real heading_rad);

  /// After a sample of either foot, once the frame is ready: where the feet are beyond the
  /// reach, both filters are pulled back onto it. True when it bound.
  bool apply(EskfTracker* left, EskfTracker* right, const PairFrame& frame);

  /// g of the feet's vector d_w (the pair's world): <= 1 within the reach.
  real normalised(const Vec3& d_w) const;
  const SeparationDiagnostics& diagnostics() const { return diag_; }

 private:
  /// The walking frame's along and across axes from where both feet point now.
  void walking_direction(const EskfTracker& left, const EskfTracker& right, const PairFrame& frame);
  /// dg/dd at d_w, where g = normalised(d_w).
  Vec3 gradient(const Vec3& d_w, real g) const;

  SeparationSettings settings_;
  SeparationDiagnostics diag_;
  real strides_m_[SeparationSettings::kLearnStrides] = {};
  uint32_t stride_count_ = 0;
  Vec3 offset_sum_[2];         ///< per foot: unit vectors of (step direction - heading), summed
  uint32_t offset_count_[2] = {0, 0};
  Vec3 along_w_{1, 0, 0}, across_w_{0, 1, 0};
  bool straight_ = false;      ///< the feet point the same way: the ellipsoid; else the same reach all round
};

}  // namespace footnav::core
