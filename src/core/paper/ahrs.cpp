#include "footnav/core/paper/ahrs.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

void Ahrs::reset(const Quat& q) {
  q_ = q.normalized();
  bias_b_ = Vec3{};
  diag_ = AhrsDiagnostics{};
}

void Ahrs::update(const Vec3& gyro_b, const Vec3& accel_b, real dt_s, bool fuse_accel) {
  Vec3 w = gyro_b - bias_b_;
  diag_.accel_used = false;
  diag_.error_b = Vec3{};
  const real a_norm = accel_b.norm();
  if (fuse_accel && std::fabs(a_norm - kStandardGravity_mps2) < settings_.accel_norm_tolerance_mps2) {
    const Vec3 a_hat = accel_b / a_norm;
    const Vec3 up_b = q_.rotate_inverse(Vec3{0, 0, 1});  // predicted accelerometer direction
    const Vec3 e = a_hat.cross(up_b);
    // Integral term: a bias estimate, bounded so a bad stance cannot run it away.
    Vec3 b = bias_b_ - e * (settings_.ki_rad_s2 * dt_s);
    for (int j = 0; j < 3; ++j) {
      if (b[j] > settings_.max_bias_rad_s) b[j] = settings_.max_bias_rad_s;
      if (b[j] < -settings_.max_bias_rad_s) b[j] = -settings_.max_bias_rad_s;
    }
    bias_b_ = b;
    w = gyro_b - bias_b_ + e * settings_.kp_rad_s;
    diag_.accel_used = true;
    diag_.error_b = e;
  }
  q_ = (q_ * Quat::from_rotation_vector(w * dt_s)).normalized();
}

}  // namespace footnav::core
