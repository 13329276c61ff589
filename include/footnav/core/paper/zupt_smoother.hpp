// Velocity integration over one step and the zero-velocity smoothing correction, paper Eq. (12).
//
// During a swing the world-frame acceleration (gravity removed) is integrated to velocity and
// position. When the foot is still again its true velocity is zero, so the velocity left over,
// E_v, is the error accumulated over the T samples of the swing. The paper models it as
//   E_v = E_v1 + E_v2,   E_v1 / E_v2 = a,   m = E_v1 / T,   n = E_v2 / T^2
//   v'_t = v_t - b (m t + n t^2),   t = 1..T
// Resolved sign: the paper prints "m t - n t^2", which at t = T removes E_v1 - E_v2 and leaves
// a velocity behind; with "+" and b = 1 the velocity at the end of the step is exactly zero.
//
// Position is integrated with the trapezoid rule, so the correction of position at sample k
// is a closed form in running sums of the sample periods:
//   dp_k = b (m A_k + n B_k),  A_k = sum_i dt_i (2i - 1) / 2,  B_k = sum_i dt_i (i^2 + (i-1)^2) / 2
// The smoother therefore keeps no per-sample buffer (constant memory on a microcontroller);
// a host that wants the corrected position of every sample replays the step with
// StepCorrector on the provisional poses it kept. Samples integrated before the first
// provisional pose (a lead, see mark_lead) are carried in the correction as their count and
// running sums, so that the replay starts where they end.
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct ZuptSmootherSettings {
  real a = real(0.2);  ///< E_v1 / E_v2, paper Eq. (12)
  real b = real(1.0);  ///< compensation gain of the horizontal axes, paper Eq. (12)
};

/// The per-axis correction of one step: c_t = m_eff * t + n_eff * t^2 (already times b),
/// plus an optional linear removal of the vertical displacement (height class 0, Eq. 13).
struct StepCorrection {
  Vec3 m_eff;                ///< b * m per axis, m/s per sample
  Vec3 n_eff;                ///< b * n per axis, m/s per sample^2
  Vec3 detrend_m;            ///< m, removed from the displacement in proportion t / T
  uint32_t samples = 0;      ///< T
  uint32_t lead_samples = 0; ///< of T, integrated before the first provisional pose
  real lead_sum_a = 0, lead_sum_b = 0;  ///< A and B of the header comment over the lead
};

class ZuptSmoother {
 public:
  explicit ZuptSmoother(const ZuptSmootherSettings& settings = {}) : settings_(settings) {}

  /// Starts a step at rest.
  void begin();
  /// One swing sample: motion acceleration (gravity removed, world frame) and its period.
  void add(const Vec3& accel_motion_w, real dt_s);

  /// The samples added so far precede the step's first provisional pose (see StepCorrection).
  void mark_lead() { lead_t_ = t_; lead_sum_a_ = sum_a_; lead_sum_b_ = sum_b_; }

  uint32_t samples() const { return t_; }
  uint32_t lead_samples() const { return lead_t_; }
  const Vec3& velocity_w() const { return v_; }      ///< uncorrected v_t, m/s
  const Vec3& displacement_w() const { return p_; }  ///< uncorrected, since begin(), m
  real vz_max_mps() const { return vz_max_; }        ///< largest vertical velocity so far
  real vz_min_mps() const { return vz_min_; }        ///< smallest vertical velocity so far

  /// Eq. (12) with gain b_xy on x and y and b_z on z: the correction to apply.
  StepCorrection correction(real b_xy, real b_z) const;
  /// The corrected displacement of the whole step under `c`.
  Vec3 corrected_displacement(const StepCorrection& c) const;

  const ZuptSmootherSettings& settings() const { return settings_; }

 private:
  ZuptSmootherSettings settings_;
  Vec3 v_, p_;
  uint32_t t_ = 0;
  real sum_a_ = 0, sum_b_ = 0;  ///< A_T and B_T of the header comment
  uint32_t lead_t_ = 0;
  real lead_sum_a_ = 0, lead_sum_b_ = 0;
  real vz_max_ = 0, vz_min_ = 0;
};

/// Replays a step's correction on the provisional samples of that step, in order.
class StepCorrector {
 public:
  void begin(const StepCorrection& c) {
    c_ = c;
    k_ = c.lead_samples;
    sum_a_ = c.lead_sum_a;
    sum_b_ = c.lead_sum_b;
  }
  /// Corrects one provisional sample (position relative to anything, velocity uncorrected).
  void apply(real dt_s, Vec3& p_w, Vec3& v_w);

 private:
  StepCorrection c_;
  uint32_t k_ = 0;
  real sum_a_ = 0, sum_b_ = 0;
};

}  // namespace footnav::core
