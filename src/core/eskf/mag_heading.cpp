// The compass in stance, where the field is steady and the building's (mag_heading.hpp).
#include "footnav/core/eskf/mag_heading.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

namespace {

real spread(real sum, real sum_sq, uint32_t n) {
  const real mean = sum / real(n);
  const real var = sum_sq / real(n) - mean * mean;
  return var > 0 ? std::sqrt(var) : 0;
}

}  // namespace

void MagHeadingAid::reset() {
  diag_ = MagHeadingDiagnostics{};
  candidate_count_ = 0;
  candidate_strength_ = candidate_dip_ = candidate_heading_ = 0;
  begin_stance();
}

void MagHeadingAid::begin_stance() {
  sum_w_ = Vec3{};
  sum_strength_ = sum_strength_sq_ = stance_s_ = 0;
  sum_dip_cos_ = sum_dip_sin_ = 0;
  n_ = 0;
}

void MagHeadingAid::add(const Vec3& field_w, real dt_s) {
  if (!field_w.is_finite()) return;
  const real strength = std::sqrt(field_w.squared_norm());
  if (!(strength > 0)) return;
  sum_w_ += field_w;
  sum_strength_ += strength;
  sum_strength_sq_ += strength * strength;
  // The dip, below the horizontal (north of the equator the field points down: negative z in
  // ENU), as its cos and sin; the angle itself once per stance (end_stance).
  sum_dip_cos_ += std::sqrt(field_w.x * field_w.x + field_w.y * field_w.y) / strength;
  sum_dip_sin_ += -field_w.z / strength;
  stance_s_ += dt_s;
  ++n_;
}

void MagHeadingAid::shift_reference(real delta_rad) {
  if (diag_.reference_set) diag_.reference_heading_rad = wrap_angle(diag_.reference_heading_rad + delta_rad);
}

MagHeadingMeasurement MagHeadingAid::end_stance() {
  const MagHeadingSettings& st = settings_;
  MagHeadingMeasurement out;
  if (n_ < 2 || stance_s_ < st.min_stance_s) return out;
  const real strength = sum_strength_ / real(n_);
  // The dips' mean direction and their spread from its mean resultant length R (<= 1).
  const real dip = std::atan2(sum_dip_sin_, sum_dip_cos_);
  const real r = std::sqrt(sum_dip_sin_ * sum_dip_sin_ + sum_dip_cos_ * sum_dip_cos_) / real(n_);
  const real dip_spread = r < 1 ? std::sqrt(-2 * std::log(r)) : 0;
  out.field_w = sum_w_ / real(n_);
  out.heading_rad = std::atan2(out.field_w.y, out.field_w.x);
  if (spread(sum_strength_, sum_strength_sq_, n_) > st.max_strength_spread * strength ||
      dip_spread > st.max_dip_spread_rad) {
    out.verdict = MagStance::kUnsteady;
    ++diag_.unsteady;
    return out;
  }
  if (!diag_.reference_set) {
    // The reference: the mean of the first steady stances, where the gyro's heading is still
    // as good as it gets.
    const real k = real(1) / real(candidate_count_ + 1);
    candidate_strength_ += k * (strength - candidate_strength_);
    candidate_dip_ += k * (dip - candidate_dip_);
    candidate_heading_ = wrap_angle(candidate_heading_ + k * wrap_angle(out.heading_rad - candidate_heading_));
    ++candidate_count_;
    if (candidate_count_ >= st.reference_stances) {
      diag_.reference_set = true;
      diag_.reference_strength = candidate_strength_;
      diag_.reference_dip_rad = candidate_dip_;
      diag_.reference_heading_rad = candidate_heading_;
    }
    out.verdict = MagStance::kLearning;
    ++diag_.learning;
    return out;
  }
  const bool undisturbed =
      std::fabs(strength - diag_.reference_strength) <= st.strength_tolerance * diag_.reference_strength &&
      std::fabs(dip - diag_.reference_dip_rad) <= st.dip_tolerance_rad;
  // Slow changes of the building's field (another floor) move the reference's strength and dip.
  diag_.reference_strength += st.reference_follow * (strength - diag_.reference_strength);
  diag_.reference_dip_rad += st.reference_follow * (dip - diag_.reference_dip_rad);
  out.reference_rad = diag_.reference_heading_rad;
  if (!undisturbed) {
    out.verdict = MagStance::kDisturbed;
    ++diag_.disturbed;
    return out;
  }
  out.verdict = MagStance::kHeading;
  ++diag_.headings;
  return out;
}

}  // namespace footnav::core
