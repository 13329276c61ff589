// Height compensation, paper Sec. 5.2, Eq. (13).
//
// Each step is classified from its vertical velocity:
//   s = +1 (up)    if (F < T1 and V_zmax > T2) or V_zmax > T3
//   s = -1 (down)  if  F < T1 and V_zmax < T4
//   s =  0 (level) otherwise,           T1 = -0.8, T2 = 0.75, T3 = 1.2, T4 = 0.3 (m/s)
// and then s = 0 forces the step's height change to zero, s = +1 uses b = 1.15 and s = -1
// b = 0.58 in the vertical axis of Eq. (12).
//
// F is, in the paper, "E_vz, the vertical velocity error at the end of the step"; footnav
// reads it so (F = E_vz). With a sound integration |E_vz| stays far below 0.8 m/s, so the
// paper's down rule can never fire and a descent would be erased by the s = 0 branch. footnav
// therefore adds the mirror image of the paper's own up rule "V_zmax > T3":
//   s = -1 also when V_zmin < -T3  (the foot drops faster than it ever rises on level ground)
// (descent_rule = false gives the printed rule alone).
#pragma once

#include "footnav/core/math/real.hpp"

namespace footnav::core {

struct HeightCompensatorSettings {
  bool enabled = true;
  bool descent_rule = true;  ///< add s = -1 when V_zmin < -T3 (see above)
  real t1_mps = real(-0.8);  ///< m/s, Eq. (13)
  real t2_mps = real(0.75);  ///< m/s, Eq. (13)
  real t3_mps = real(1.2);   ///< m/s, Eq. (13)
  real t4_mps = real(0.3);   ///< m/s, Eq. (13)
  real b_up = real(1.15);    ///< Eq. (12) gain on z for s = +1
  real b_down = real(0.58);  ///< Eq. (12) gain on z for s = -1
};

class HeightCompensator {
 public:
  explicit HeightCompensator(const HeightCompensatorSettings& settings = {}) : settings_(settings) {}

  /// Eq. (13): the height class of a step from its vertical velocities (m/s).
  int classify(real vz_end_error_mps, real vz_max_mps, real vz_min_mps) const;
  /// The vertical b of Eq. (12) for a class (the horizontal b is used for level steps).
  real vertical_gain(int height_class, real b_level) const;
  const HeightCompensatorSettings& settings() const { return settings_; }

 private:
  HeightCompensatorSettings settings_;
};

}  // namespace footnav::core
