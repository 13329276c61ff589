#include "footnav/core/paper/paper_stance.hpp"

namespace footnav::core {

void GaitStance::reset() {
  gait_.reset();
  startup_.reset();
}

bool GaitStance::still_without_attitude(const Vec3& accel_b, const Vec3& gyro_b, real dt_s) {
  return startup_.update(Vec3{0, 0, accel_b.norm()}, gyro_b, dt_s);
}

bool GaitStance::update(const Vec3&, const Vec3& accel_w, const Vec3& gyro_b, real dt_s) {
  return gait_.update(accel_w, gyro_b, dt_s);  // Eq. (9-11)
}

void AdaptiveStance::reset() {
  zv_.reset();
  lead_head_ = lead_count_ = 0;
}

bool AdaptiveStance::update(const Vec3& accel_b, const Vec3&, const Vec3& gyro_b, real dt_s) {
  return zv_.update(accel_b, gyro_b, dt_s);
}

void AdaptiveStance::stance_sample(const Vec3& accel_motion_w, real dt_s) {
  if (!(lead_s_ > 0) || !(dt_s > 0)) return;
  lead_accel_w_[lead_head_] = accel_motion_w;
  lead_dt_[lead_head_] = dt_s;
  lead_head_ = (lead_head_ + 1) % kLeadCapacity;
  if (lead_count_ < kLeadCapacity) ++lead_count_;
}

void AdaptiveStance::begin_swing(ZuptSmoother* zupt) {
  // The newest stance samples spanning half the detector's window, oldest first.
  const real lead_s = lead_s_;
  int n = 0;
  real span = 0;
  while (n < lead_count_) {
    const int idx = (lead_head_ - 1 - n + kLeadCapacity) % kLeadCapacity;
    if (span + lead_dt_[idx] > lead_s * real(1.0001)) break;
    span += lead_dt_[idx];
    ++n;
  }
  for (int k = 0; k < n; ++k) {
    const int idx = (lead_head_ - n + k + kLeadCapacity) % kLeadCapacity;
    zupt->add(lead_accel_w_[idx], lead_dt_[idx]);
  }
  zupt->mark_lead();
  lead_head_ = lead_count_ = 0;
}

}  // namespace footnav::core
