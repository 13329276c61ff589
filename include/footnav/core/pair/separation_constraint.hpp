// The two feet of one walker are never farther apart than the walker's reach: an inequality
// constraint on the two filters (Skog et al. 2012; Prateek et al. 2013, "sphere limit"),
// applied only where it binds. There the distance d = |p_left - (R p_right + t)| (pair_frame.hpp)
// is measured to equal the reach: one scalar update of the joint state with
//   h_left = u^T on dp_left,  h_right = -(R^T u)^T on dp_right,  u = (p_left - R p_right - t) / d.
// The two filters keep separate covariances, so the joint update splits exactly into one
// update per filter, each with the other's projected variance added to the noise: the gains
// and the marginal covariances are those of the joint update; the cross-covariance it would
// create is dropped (conservative for the next updates). Through each filter's covariance
// between position and attitude the correction turns both feet's heading.
#pragma once

#include <cstdint>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/pair/pair_frame.hpp"

namespace footnav::core {

/// How far apart the feet may be; docs/two_feet.md, "Settings", says how each was chosen.
struct SeparationSettings {
  real reach_m = 0;                  ///< m: stated reach; 0: from leg_length_m, else learned from the walk
  real leg_length_m = 0;             ///< m: stated leg length (floor to hip); 0: not stated
  real reach_per_leg_length = real(1.2);  ///< reach = this x leg length: a long step's span plus stride width
  real reach_per_step = real(1.5);   ///< learned reach = this x the longest of the first steps' half strides ...
  real reach_margin_m = real(0.3);   ///< ... plus this (stride width, a longer step later)
  real min_reach_m = real(0.5);      ///< m: the learned reach is never below this ...
  real max_reach_m = real(1.6);      ///< ... nor above this
  real distance_std_m = real(0.02);  ///< m: sigma of the distance measured where the constraint binds
};

struct SeparationDiagnostics {
  uint32_t updates = 0;        ///< samples where the constraint bound and was applied
  uint32_t rejected = 0;       ///< ... where an update was singular
  real reach_m = 0;            ///< m: the reach in force (0 until the pair's frame is ready)
  real max_excess_m = 0;       ///< m: the largest distance beyond the reach found before an update
};

class SeparationConstraint {
 public:
  explicit SeparationConstraint(const SeparationSettings& settings = {}) : settings_(settings) {}

  /// Fixes the reach once the frame is ready (learned from its first steps unless stated).
  void start(const PairFrame& frame);
  bool started() const { return diag_.reach_m > 0; }

  /// After a sample of either foot: where the feet are beyond the reach, both filters are
  /// pulled back onto it. True when it bound.
  bool apply(EskfTracker* left, EskfTracker* right, const PairFrame& frame);

  const SeparationDiagnostics& diagnostics() const { return diag_; }

 private:
  SeparationSettings settings_;
  SeparationDiagnostics diag_;
};

}  // namespace footnav::core
