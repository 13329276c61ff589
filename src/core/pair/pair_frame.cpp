#include "footnav/core/pair/pair_frame.hpp"

#include <cmath>

namespace footnav::core {

namespace {
real horizontal(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y); }
}  // namespace

bool PairFrame::add_step(Foot foot, const Vec3& p_start_w, const Vec3& p_end_w) {
  if (ready_) return false;
  const int k = int(foot);
  const Vec3 d = p_end_w - p_start_w;
  if (count_[k] < settings_.steps) {
    net_[k] += d;
    const real len = horizontal(d);
    if (len > 0) unit_sum_[k] += Vec3{d.x, d.y, 0} * (1 / len);
    ++count_[k];
  }
  const bool enough = count_[0] >= settings_.steps && count_[1] >= settings_.steps &&
                      horizontal(net_[0]) >= settings_.min_net_m && horizontal(net_[1]) >= settings_.min_net_m;
  if (!enough) {
    // A shuffle that went nowhere: start counting again from the next steps.
    if (count_[k] >= settings_.steps && horizontal(net_[k]) < settings_.min_net_m) {
      net_[k] = unit_sum_[k] = Vec3{};
      count_[k] = 0;
    }
    return false;
  }
  const real heading_left = std::atan2(net_[0].y, net_[0].x);
  yaw_ = heading_left - std::atan2(net_[1].y, net_[1].x);
  // Each mean direction's variance: the steps' circular variance 2 (1 - R) over their number.
  real var = settings_.min_yaw_std_rad * settings_.min_yaw_std_rad;
  for (int f = 0; f < 2; ++f) {
    const real r = horizontal(unit_sum_[f]) / real(count_[f]);
    var += 2 * (1 - r) / real(count_[f]);
  }
  yaw_std_ = std::sqrt(var);
  cos_ = std::cos(yaw_);
  sin_ = std::sin(yaw_);
  // The right sensor started initial_separation_m to the right of the left one.
  const real s = settings_.initial_separation_m;
  t_ = Vec3{s * std::sin(heading_left), -s * std::cos(heading_left), 0};
  ready_ = true;
  return true;
}

Vec3 PairFrame::rotate(const Vec3& v) const { return {cos_ * v.x - sin_ * v.y, sin_ * v.x + cos_ * v.y, v.z}; }

Vec3 PairFrame::rotate_inverse(const Vec3& v) const { return {cos_ * v.x + sin_ * v.y, -sin_ * v.x + cos_ * v.y, v.z}; }

Quat PairFrame::right_to_left(const Quat& q) const {
  const Quat turn{std::cos(yaw_ / 2), 0, 0, std::sin(yaw_ / 2)};
  return turn * q;
}

}  // namespace footnav::core
