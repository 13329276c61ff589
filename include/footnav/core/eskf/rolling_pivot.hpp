// Where the sensor sits over the point the foot rolls about, from the stance samples alone.
//
// In stance a foot rolls over heel and toe about a contact on the floor that stands still. For a
// rigid foot the sensor, at r_w from that contact, then accelerates at
//   a_w = alpha_w x r_w + w_w x (w_w x r_w) = (skew(alpha_w) + skew(w_w)^2) r_w,
// with w_w and its rate alpha_w from the gyro and a_w = R (f_b - ba_b) - g from the accelerometer:
// linear in r_w. The least-squares solution over the stance samples (normal equations with a
// forgetting time, fixed memory) gives the lever arm; its vertical component h is what matters
// for the zero-velocity update, since a contact that stands still lets the sensor above it move
// at w_w x (h up) (docs/eskf.md, "Rolling contact"). A sensor on the instep is found a few
// centimetres above the contact, one in the heel of the sole below it; on a foot that does not
// roll (crawling) no sample says anything and h stays at 0.
#pragma once

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct RollingPivotSettings {
  real forget_s = real(300);        ///< s of stance after which a sample weighs 1/e
  real min_stance_s = real(0.5);    ///< s of rolling stance before the samples' h is used
  real prior_height_m = real(0.05); ///< m: h before that (an instep mount), blended out as rolling stance accrues
  real prior_s = real(1);           ///< s of rolling stance the prior weighs as
  real max_height_m = real(0.15);   ///< m: |h| beyond is no foot
  real min_rate_rad_s = real(0.3);   ///< rad/s: quieter samples carry noise more than rolling
};

class RollingPivot {
 public:
  explicit RollingPivot(const RollingPivotSettings& settings = {}) : settings_(settings) { reset(); }

  void reset();
  /// One stance sample: world angular rate and acceleration (gravity removed), its interval.
  /// The first of a stance only starts the rate difference.
  void add(const Vec3& w_w, const Vec3& accel_w, real dt_s, bool first_of_stance);
  /// Whether add() reads the acceleration of a sample at this rate (a quieter one only starts
  /// the next rate difference): the caller may leave it out otherwise.
  bool takes_accel(const Vec3& w_w) const {
    return !(w_w.squared_norm() < settings_.min_rate_rad_s * settings_.min_rate_rad_s);
  }
  /// Solves the normal equations (once per stance: cheap enough, not per sample).
  void solve();
  /// m: the sensor's height over the rolling contact in use (0 until known).
  real height_m() const { return height_m_; }

 private:
  RollingPivotSettings settings_;
  Mat3 ata_;
  Vec3 atb_;
  Vec3 prev_w_w_;
  real stance_s_ = 0;
  real height_m_ = 0;
};

}  // namespace footnav::core
