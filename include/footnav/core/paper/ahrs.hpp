// Quaternion attitude filter with time-shared accelerometer fusion (paper Sec. 3.2).
//
// A Mahony-style complementary filter (the paper's refs [12, 13]): the gyro is integrated as
// q <- q * exp(w dt / 2); while the foot is still the accelerometer's direction corrects roll
// and pitch through a PI term, e = a_hat x v_hat with v_hat = R^T z_w the predicted "up".
// During swing the accelerometer does not measure gravity, so the correction is off and
// the attitude comes from the gyro alone: the paper's time-shared fusion.
#pragma once

#include "footnav/core/math/quat.hpp"

namespace footnav::core {

struct AhrsSettings {
  real kp_rad_s = real(2.0);      ///< rad/s per unit error: proportional gain, stance only
  real ki_rad_s2 = real(0.01);    ///< rad/s^2 per unit error: gyro bias integral, stance only
  real max_bias_rad_s = real(0.1);  ///< rad/s: bound of the integral (bias) term
  /// The accelerometer is trusted only when | |a| - g | is below this (m/s^2).
  real accel_norm_tolerance_mps2 = real(1.0);
};

struct AhrsDiagnostics {
  Vec3 error_b;           ///< last accelerometer error vector (dimensionless)
  bool accel_used = false;  ///< whether the last update fused the accelerometer
};

class Ahrs {
 public:
  explicit Ahrs(const AhrsSettings& settings = {}) : settings_(settings) {}

  void reset(const Quat& q_b_to_w = Quat::identity());
  void set_settings(const AhrsSettings& s) { settings_ = s; }
  /// One step: gyro (rad/s, bias not removed), accel (m/s^2), dt (s), and whether the
  /// accelerometer may correct the attitude (the foot is still).
  void update(const Vec3& gyro_b, const Vec3& accel_b, real dt_s, bool fuse_accel);
  /// Replaces the attitude (timed fusion, paper Eq. 6), keeping the bias estimate.
  void set_attitude(const Quat& q_b_to_w) { q_ = q_b_to_w.normalized(); }
  void set_gyro_bias(const Vec3& bias_b) { bias_b_ = bias_b; }

  const Quat& attitude() const { return q_; }
  const Vec3& gyro_bias() const { return bias_b_; }
  const AhrsDiagnostics& diagnostics() const { return diag_; }

 private:
  AhrsSettings settings_;
  Quat q_;
  Vec3 bias_b_;          ///< rad/s, gyro bias estimate (initial estimate + integral term)
  AhrsDiagnostics diag_;
};

}  // namespace footnav::core
