#include "footnav/core/pair/separation_constraint.hpp"

#include <cmath>

namespace footnav::core {

namespace {

EskfVector position_row(const Vec3& u) {
  EskfVector h;
  h.a[kEskfP + 0][0] = u.x;
  h.a[kEskfP + 1][0] = u.y;
  h.a[kEskfP + 2][0] = u.z;
  return h;
}

real horizontal(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y); }

}  // namespace

SeparationConstraint::SeparationConstraint(const SeparationSettings& settings) : settings_(settings) {
  if (settings_.step_reach_m > 0) {
    diag_.step_reach_m = settings_.step_reach_m;
  } else if (settings_.leg_length_m > 0) {
    diag_.step_reach_m = settings_.step_reach_per_leg_length * settings_.leg_length_m;
  }
}

void SeparationConstraint::add_step(Foot foot, const Vec3& p_start_w, const Vec3& p_end_w, real heading_rad) {
  const Vec3 d = p_end_w - p_start_w;
  const real len = horizontal(d);
  strides_m_[stride_count_++ % SeparationSettings::kLearnStrides] = len;
  if (len > real(0.1)) {
    // The step's direction against the sensor's heading at its end: the mounting's turn on the
    // foot, the same in either world.
    const real off = std::atan2(d.y, d.x) - heading_rad;
    offset_sum_[int(foot)] += Vec3{std::cos(off), std::sin(off), 0};
    ++offset_count_[int(foot)];
  }
  if (settings_.step_reach_m > 0 || settings_.leg_length_m > 0) return;
  const uint32_t n_strides =
      stride_count_ < SeparationSettings::kLearnStrides ? stride_count_ : SeparationSettings::kLearnStrides;
  if (n_strides < 2) return;
  real longest = 0;
  for (uint32_t i = 0; i < n_strides; ++i) longest = strides_m_[i] > longest ? strides_m_[i] : longest;
  real reach = settings_.step_reach_per_half_stride * real(0.5) * longest;
  reach = reach < settings_.min_step_reach_m ? settings_.min_step_reach_m : reach;
  reach = reach > settings_.max_step_reach_m ? settings_.max_step_reach_m : reach;
  diag_.step_reach_m = reach;
}

void SeparationConstraint::walking_direction(const EskfTracker& left, const EskfTracker& right, const PairFrame& frame) {
  // Where each foot points now: its sensor's heading turned by the mounting its steps showed.
  // While the two agree the walker goes that way; otherwise (a turn) the across axis is not
  // known and the reach holds the same all round.
  straight_ = false;
  if (offset_count_[0] < 2 || offset_count_[1] < 2) return;
  const real fwd_left = left.filter().q_b_to_w().yaw() + std::atan2(offset_sum_[0].y, offset_sum_[0].x);
  const real fwd_right = right.filter().q_b_to_w().yaw() + frame.yaw_right_to_left_rad() +
                         std::atan2(offset_sum_[1].y, offset_sum_[1].x);
  const Vec3 l{std::cos(fwd_left), std::sin(fwd_left), 0}, r{std::cos(fwd_right), std::sin(fwd_right), 0};
  if (l.dot(r) < settings_.straight_min_cos) return;
  const Vec3 sum = l + r;
  const real n = horizontal(sum);
  along_w_ = Vec3{sum.x / n, sum.y / n, 0};
  across_w_ = Vec3{-along_w_.y, along_w_.x, 0};
  straight_ = true;
}

real SeparationConstraint::normalised(const Vec3& d_w) const {
  if (!(diag_.step_reach_m > 0)) return 0;  // no reach yet: nothing binds
  if (!straight_) {
    const real h = horizontal(d_w) / diag_.step_reach_m, v = d_w.z / settings_.vertical_reach_m;
    return std::sqrt(h * h + v * v);
  }
  const real a = d_w.dot(along_w_) / diag_.step_reach_m;
  const real c = (d_w.dot(across_w_) - settings_.lateral_centre_m) / settings_.lateral_reach_m;
  const real v = d_w.z / settings_.vertical_reach_m;
  return std::sqrt(a * a + c * c + v * v);
}

Vec3 SeparationConstraint::gradient(const Vec3& d_w, real g) const {
  const real A = diag_.step_reach_m, C = settings_.lateral_reach_m, V = settings_.vertical_reach_m;
  if (!straight_) return Vec3{d_w.x / (A * A), d_w.y / (A * A), d_w.z / (V * V)} * (1 / g);
  const real sa = d_w.dot(along_w_) / (A * A), sc = (d_w.dot(across_w_) - settings_.lateral_centre_m) / (C * C);
  return (along_w_ * sa + across_w_ * sc + Vec3{0, 0, d_w.z / (V * V)}) * (1 / g);
}

bool SeparationConstraint::apply(EskfTracker* left, EskfTracker* right, const PairFrame& frame) {
  if (!frame.ready() || !(diag_.step_reach_m > 0) || !left->initialised() ||
      !right->initialised())
    return false;
  if (settings_.double_support_only && !(left->in_stance() && right->in_stance())) return false;
  walking_direction(*left, *right, frame);
  const Vec3 d_w = left->filter().p_w() - frame.right_to_left(right->filter().p_w());
  const real g = normalised(d_w);
  if (!(g > 1)) {
    if (g > diag_.max_after) diag_.max_after = g;
    return false;
  }
  if (g > diag_.max_before) diag_.max_before = g;
  const Vec3 n_w = gradient(d_w, g);  // n = dg/dd
  const Vec3 n_right = -frame.rotate_inverse(n_w);  // d/d(p_right) of -R p_right
  const real var_left = left->filter().variance_along(kEskfP, n_w);
  const real var_right = right->filter().variance_along(kEskfP, n_right);
  const real r = settings_.distance_std_m * settings_.distance_std_m * n_w.squared_norm();
  const real residual = 1 - g;
  const bool ok_left = left->external_update(position_row(n_w), residual, r + var_right);
  const bool ok_right = right->external_update(position_row(n_right), residual, r + var_left);
  if (ok_left && ok_right) {
    ++diag_.updates;
  } else {
    ++diag_.rejected;
  }
  const real after = normalised(left->filter().p_w() - frame.right_to_left(right->filter().p_w()));
  if (after > diag_.max_after) diag_.max_after = after;
  return true;
}

}  // namespace footnav::core
