#include "footnav/core/paper/heading_fusion.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

void HeadingFusion::reset(real heading_rad) {
  h_ = wrap_angle(heading_rad);
  integral_ = 0;
  last_correction_ = 0;
  since_timed_fusion_s_ = 0;
  diag_ = HeadingFusionDiagnostics{};
}

real HeadingFusion::update(real y, real c, real dt_s) {
  since_timed_fusion_s_ += dt_s;
  diag_.error_limited = false;
  diag_.compass_rejected = false;
  real e = wrap_angle(c - h_);  // Eq. (7), against the previous fused heading
  const real t1 = settings_.error_limit_rad;
  if (std::fabs(e) > t1) {
    if (settings_.outlier_policy == CompassOutlierPolicy::kReject) {
      diag_.compass_rejected = true;
      return update_gyro_only(y);
    }
    e = e > 0 ? t1 : -t1;  // Eq. (8), first limit
    diag_.error_limited = true;
  }
  integral_ += settings_.ki_per_s * e * dt_s;
  const real t2 = settings_.integral_limit_rad;
  if (integral_ > t2) integral_ = t2;  // Eq. (8), second limit
  if (integral_ < -t2) integral_ = -t2;
  last_correction_ = settings_.kp * e + integral_;
  h_ = wrap_angle(y + last_correction_);
  diag_.error_rad = e;
  diag_.integral_rad = integral_;
  return h_;
}

real HeadingFusion::update_gyro_only(real y) {
  h_ = wrap_angle(y + last_correction_);
  return h_;
}

void HeadingFusion::timed_fusion_done() {
  integral_ = 0;
  last_correction_ = 0;
  since_timed_fusion_s_ = 0;
}

}  // namespace footnav::core
