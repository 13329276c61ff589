#include "footnav/eval/trajectory.hpp"

#include <algorithm>
#include <limits>

namespace footnav::eval {

Trajectory from_poses(const std::vector<core::Pose>& poses) {
  Trajectory t;
  t.t_s.reserve(poses.size());
  t.p_w.reserve(poses.size());
  for (const core::Pose& p : poses) {
    t.t_s.push_back(p.t_s);
    t.p_w.push_back(p.p_w);
  }
  return t;
}

std::vector<core::Vec3> interpolate_at(const Trajectory& truth, const std::vector<double>& times) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  const core::Vec3 nan{kNan, kNan, kNan};
  std::vector<core::Vec3> out(times.size(), nan);
  const std::size_t n = std::min(truth.t_s.size(), truth.p_w.size());
  if (n == 0) return out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if (!(t >= truth.t_s.front() && t <= truth.t_s[n - 1])) continue;
    // First truth time strictly after t; the bracket is [hi-1, hi].
    const auto it = std::upper_bound(truth.t_s.begin(), truth.t_s.begin() + n, t);
    std::size_t hi = static_cast<std::size_t>(it - truth.t_s.begin());
    if (hi >= n) {  // t equals the last time
      out[i] = truth.p_w[n - 1];
      continue;
    }
    const std::size_t lo = hi - 1;
    const double span = truth.t_s[hi] - truth.t_s[lo];
    const double a = span > 0 ? (t - truth.t_s[lo]) / span : 0.0;
    const core::Vec3 p = truth.p_w[lo] * (1 - a) + truth.p_w[hi] * a;
    // A gap in the capture (NaN) stays a gap; exactly on a valid sample the other end is unused.
    if (a == 0.0 && truth.p_w[lo].is_finite()) out[i] = truth.p_w[lo];
    else if (p.is_finite()) out[i] = p;
  }
  return out;
}

std::vector<core::Vec3> relative_to_first(const std::vector<core::Vec3>& p) {
  std::vector<core::Vec3> out(p);
  if (p.empty()) return out;
  const core::Vec3 origin = p.front();
  for (core::Vec3& q : out) q -= origin;
  return out;
}

}  // namespace footnav::eval
