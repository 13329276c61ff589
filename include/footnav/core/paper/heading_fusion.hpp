// Feature-level heading fusion: the compass heading corrects the AHRS heading through a
// bounded PI term, paper Eq. (7) and (8). Roll and pitch are never touched, so magnetic
// errors cannot leak into them.
//
//   Eq. (7)  E_i = c_i - h_{i-1}           (resolved: the printed E_i = c_i - h_i is implicit)
//            I_i = I_{i-1} + ki * E_i * dt / 6 ms
//            h_i = y_i + kp * E_i + I_i
//   Eq. (8)  |E_i| <= T1, |I_i| <= T2       (clamped: the paper's "限幅")
// where c is the compass heading, y the gyro (AHRS) heading and h the fused heading; every
// difference is taken on the circle. The paper's ki = 0.0002 is per fusion at its 6 ms period;
// it is stored per second (ki / 0.006 s) so that the loop behaves the same at any rate. kp
// multiplies an error, not an accumulation, and needs no conversion.
//
// Timed fusion (every 2 min): the attitude quaternion is rebuilt from the fused Euler angles
// (Eq. 6), which clears the gyro's accumulated drift; the integral then lives in the
// quaternion and is reset here (else it would be counted twice).
#pragma once

#include "footnav/core/math/real.hpp"

namespace footnav::core {

enum class CompassOutlierPolicy {
  kClamp,   ///< the paper: |E| limited to T1
  kReject,  ///< an error beyond T1 is taken as a magnetic disturbance and skipped
};

struct HeadingFusionSettings {
  real kp = real(0.065);                       ///< dimensionless, paper Eq. (7)
  real ki_per_s = real(0.0002 / 0.006);        ///< 1/s, paper Eq. (7): 0.0002 per 6 ms fusion
  real error_limit_rad = real(20.0 * 3.14159265358979323846 / 180);     ///< T1 = 20 deg, Eq. (8)
  real integral_limit_rad = real(6.0 * 3.14159265358979323846 / 180);   ///< T2 = 6 deg, Eq. (8)
  CompassOutlierPolicy outlier_policy = CompassOutlierPolicy::kReject;
  real timed_fusion_period_s = 120;            ///< s: quaternion reset period (paper: 2 min)
};

struct HeadingFusionDiagnostics {
  real error_rad = 0;      ///< E_i after the limit
  real integral_rad = 0;   ///< I_i
  bool error_limited = false;
  bool compass_rejected = false;
};

class HeadingFusion {
 public:
  explicit HeadingFusion(const HeadingFusionSettings& settings = {}) : settings_(settings) {}

  /// Starts the fused heading at `heading_rad` with no integral.
  void reset(real heading_rad);
  /// One real-time fusion: gyro heading y, compass heading c (rad), elapsed time (s).
  /// Returns the fused heading h.
  real update(real gyro_heading_rad, real compass_heading_rad, real dt_s);
  /// No compass this sample: the fused heading follows the gyro with the last correction.
  real update_gyro_only(real gyro_heading_rad);
  /// True once timed_fusion_period_s has passed since the last timed fusion; the caller then
  /// rebuilds its quaternion with yaw = heading() and calls timed_fusion_done().
  bool timed_fusion_due() const { return since_timed_fusion_s_ >= settings_.timed_fusion_period_s; }
  void timed_fusion_done();

  real heading() const { return h_; }
  const HeadingFusionDiagnostics& diagnostics() const { return diag_; }
  const HeadingFusionSettings& settings() const { return settings_; }

 private:
  HeadingFusionSettings settings_;
  real h_ = 0;
  real integral_ = 0;
  real last_correction_ = 0;  ///< kp * E + I of the last fusion
  real since_timed_fusion_s_ = 0;
  HeadingFusionDiagnostics diag_;
};

}  // namespace footnav::core
