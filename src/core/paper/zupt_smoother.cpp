#include "footnav/core/paper/zupt_smoother.hpp"

namespace footnav::core {

void ZuptSmoother::begin() {
  v_ = p_ = Vec3{};
  t_ = 0;
  sum_a_ = sum_b_ = 0;
  lead_t_ = 0;
  lead_sum_a_ = lead_sum_b_ = 0;
  vz_max_ = vz_min_ = 0;
}

void ZuptSmoother::add(const Vec3& accel_motion_w, real dt_s) {
  const Vec3 v_prev = v_;
  v_ += accel_motion_w * dt_s;
  p_ += (v_ + v_prev) * (dt_s / 2);
  ++t_;
  const real i = real(t_);
  sum_a_ += dt_s * (2 * i - 1) / 2;
  sum_b_ += dt_s * (i * i + (i - 1) * (i - 1)) / 2;
  if (v_.z > vz_max_) vz_max_ = v_.z;
  if (v_.z < vz_min_) vz_min_ = v_.z;
}

StepCorrection ZuptSmoother::correction(real b_xy, real b_z) const {
  StepCorrection c;
  c.samples = t_;
  c.lead_samples = lead_t_;
  c.lead_sum_a = lead_sum_a_;
  c.lead_sum_b = lead_sum_b_;
  if (t_ == 0) return c;
  const real a = settings_.a;
  const real T = real(t_);
  const Vec3 e1 = v_ * (a / (1 + a));  // E_v1
  const Vec3 e2 = v_ * (1 / (1 + a));  // E_v2
  const Vec3 b{b_xy, b_xy, b_z};
  for (int j = 0; j < 3; ++j) {
    c.m_eff[j] = b[j] * e1[j] / T;
    c.n_eff[j] = b[j] * e2[j] / (T * T);
  }
  return c;
}

Vec3 ZuptSmoother::corrected_displacement(const StepCorrection& c) const {
  Vec3 d;
  for (int j = 0; j < 3; ++j)
    d[j] = p_[j] - (c.m_eff[j] * sum_a_ + c.n_eff[j] * sum_b_);
  d -= c.detrend_m;
  return d;
}

void StepCorrector::apply(real dt_s, Vec3& p_w, Vec3& v_w) {
  ++k_;
  const real i = real(k_);
  sum_a_ += dt_s * (2 * i - 1) / 2;
  sum_b_ += dt_s * (i * i + (i - 1) * (i - 1)) / 2;
  const real k = real(k_);
  for (int j = 0; j < 3; ++j) {
    p_w[j] -= (c_.m_eff[j] * sum_a_ + c_.n_eff[j] * sum_b_);
    v_w[j] -= c_.m_eff[j] * k + c_.n_eff[j] * k * k;
  }
  if (c_.samples > 0) p_w -= c_.detrend_m * (k / real(c_.samples));
}

}  // namespace footnav::core
