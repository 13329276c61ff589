// The rolling contact's lever arm (rolling_pivot.hpp).
#include "footnav/core/eskf/rolling_pivot.hpp"

#include <cmath>

#include "footnav/core/math/small_matrix.hpp"

namespace footnav::core {

void RollingPivot::reset() {
  ata_ = Mat3{};
  atb_ = prev_w_w_ = Vec3{};
  stance_s_ = 0;
  height_m_ = settings_.prior_height_m;
}

void RollingPivot::add(const Vec3& w_w, const Vec3& accel_w, real dt_s, bool first_of_stance) {
  const Vec3 prev = prev_w_w_;
  prev_w_w_ = w_w;
  if (first_of_stance || !(dt_s > 0)) return;
  if (!takes_accel(w_w)) return;
  const Vec3 alpha_w = (w_w - prev) / dt_s;
  const Mat3 ws = Mat3::skew(w_w);
  const Mat3 m = Mat3::skew(alpha_w) + ws * ws;
  const real keep = real(1) - dt_s / settings_.forget_s;  // exp(-dt / forget) to first order
  const Mat3 mt = m.transposed();
  ata_ = ata_ * keep + mt * m;
  atb_ = atb_ * keep + mt * accel_w;
  stance_s_ += dt_s;
}

void RollingPivot::solve() {
  if (stance_s_ < settings_.min_stance_s) return;
  Mat3 inv;
  if (!invert3(ata_, &inv)) return;
  real h = (inv * atb_).z;
  if (!std::isfinite(h)) return;
  h = std::fabs(h) < settings_.max_height_m ? h : (h > 0 ? 1 : -1) * settings_.max_height_m;
  height_m_ = (stance_s_ * h + settings_.prior_s * settings_.prior_height_m) / (stance_s_ + settings_.prior_s);
}

}  // namespace footnav::core
