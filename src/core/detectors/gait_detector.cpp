#include "footnav/core/detectors/gait_detector.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

void GaitDetector::reset() {
  diag_ = GaitDiagnostics{};
  primed_ = false;
  stance_ = true;
  candidate_s_ = 0;
  c1_segments_ = c2_segments_ = c_segments_ = 0;
}

bool GaitDetector::update(const Vec3& accel_w, const Vec3& gyro_b, real dt_s) {
  const Vec3 motion_w = accel_w + kGravity_w;  // gravity removed
  const real a2 = motion_w.squared_norm();
  const real w2 = gyro_b.squared_norm();
  if (!primed_) {
    diag_.accel_sq_filtered = a2;
    diag_.gyro_sq_filtered = w2;
    primed_ = true;
  } else {
    if (dt_s != alpha_dt_s_) {
      alpha_ = 1 - std::exp(-2 * kPi * settings_.lowpass_cutoff_hz * dt_s);
      alpha_dt_s_ = dt_s;
    }
    const real alpha = alpha_;
    diag_.accel_sq_filtered += alpha * (a2 - diag_.accel_sq_filtered);
    diag_.gyro_sq_filtered += alpha * (w2 - diag_.gyro_sq_filtered);
  }
  const bool c1 = diag_.accel_sq_filtered > settings_.accel_threshold_mps2_sq;  // Eq. (9)
  const bool c2 = diag_.gyro_sq_filtered > settings_.gyro_threshold_rad_s_sq;   // Eq. (10)
  const bool c = c1 || c2;                                                       // Eq. (11)
  if (c1 && !diag_.c1) ++c1_segments_;
  if (c2 && !diag_.c2) ++c2_segments_;
  if (c && !diag_.c) ++c_segments_;
  diag_.c1 = c1;
  diag_.c2 = c2;
  diag_.c = c;

  // Duration rules: the decision flips only after it has held for the minimum time.
  const bool want_stance = !c;
  if (want_stance == stance_) {
    candidate_s_ = 0;
  } else {
    candidate_s_ += dt_s;
    const real needed = want_stance ? settings_.min_stance_s : settings_.min_swing_s;
    if (candidate_s_ >= needed) {
      stance_ = want_stance;
      candidate_s_ = 0;
    }
  }
  return stance_;
}

}  // namespace footnav::core
