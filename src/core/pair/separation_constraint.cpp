#include "footnav/core/pair/separation_constraint.hpp"

#include <cmath>

namespace footnav::core {

namespace {

/// u^T P_pp u for the position block of P.
real position_variance_along(const EskfMatrix& P, const Vec3& u) {
  const real v[3] = {u.x, u.y, u.z};
  real s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += v[i] * P.a[kEskfP + i][kEskfP + j] * v[j];
  return s;
}

EskfVector position_row(const Vec3& u) {
  EskfVector h;
  h.a[kEskfP + 0][0] = u.x;
  h.a[kEskfP + 1][0] = u.y;
  h.a[kEskfP + 2][0] = u.z;
  return h;
}

}  // namespace

void SeparationConstraint::start(const PairFrame& frame) {
  if (started() || !frame.ready()) return;
  real reach = settings_.reach_m;
  if (!(reach > 0) && settings_.leg_length_m > 0) reach = settings_.reach_per_leg_length * settings_.leg_length_m;
  if (!(reach > 0)) {
    reach = settings_.reach_per_step * real(0.5) * frame.longest_step_m() + settings_.reach_margin_m;
    reach = reach < settings_.min_reach_m ? settings_.min_reach_m : reach;
    reach = reach > settings_.max_reach_m ? settings_.max_reach_m : reach;
  }
  diag_.reach_m = reach;
}

bool SeparationConstraint::apply(EskfTracker* left, EskfTracker* right, const PairFrame& frame) {
  if (!started() || !left->initialised() || !right->initialised()) return false;
  const Vec3 d_w = left->filter().p_w() - frame.right_to_left(right->filter().p_w());
  const real d = d_w.norm();
  const real reach = diag_.reach_m;
  if (!(d > reach)) return false;
  if (d - reach > diag_.max_excess_m) diag_.max_excess_m = d - reach;
  const Vec3 u = d_w * (1 / d);
  // d/d(p_right) of -R p_right is -R: its row is -(R^T u)^T in the right foot's own world.
  const Vec3 u_right = -frame.rotate_inverse(u);
  const real var_left = position_variance_along(left->filter().covariance(), u);
  const real var_right = position_variance_along(right->filter().covariance(), u_right);
  const real r = settings_.distance_std_m * settings_.distance_std_m;
  const real residual = reach - d;
  const bool ok_left = left->external_update(position_row(u), residual, r + var_right);
  const bool ok_right = right->external_update(position_row(u_right), residual, r + var_left);
  if (ok_left && ok_right) {
    ++diag_.updates;
  } else {
    ++diag_.rejected;
  }
  return true;
}

}  // namespace footnav::core
