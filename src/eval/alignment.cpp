#include "footnav/eval/alignment.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::eval {

namespace {
core::Vec3 rotate_z(const core::Vec3& p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * p.x - s * p.y, s * p.x + c * p.y, p.z};
}
}  // namespace

core::Vec3 YawTranslation::apply(const core::Vec3& p) const {
  return rotate_z(p, yaw_rad) + translation;
}

YawTranslation fit_yaw_translation(const std::vector<core::Vec3>& src,
                                   const std::vector<core::Vec3>& dst) {
  const std::size_t n = src.size() < dst.size() ? src.size() : dst.size();
  core::Vec3 mean_src, mean_dst;
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!src[k].is_finite() || !dst[k].is_finite()) continue;
    mean_src += src[k];
    mean_dst += dst[k];
    ++count;
  }
  YawTranslation fit;
  if (count == 0) return fit;
  mean_src = mean_src / double(count);
  mean_dst = mean_dst / double(count);
  // Umeyama with d = 2 and unit scale: yaw = atan2(sum a x b, sum a . b) of the centred pairs.
  double sum_dot = 0, sum_cross = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!src[k].is_finite() || !dst[k].is_finite()) continue;
    const core::Vec3 a = src[k] - mean_src, b = dst[k] - mean_dst;
    sum_dot += a.x * b.x + a.y * b.y;
    sum_cross += a.x * b.y - a.y * b.x;
  }
  fit.yaw_rad = (sum_dot == 0 && sum_cross == 0) ? 0.0 : std::atan2(sum_cross, sum_dot);
  fit.translation = mean_dst - rotate_z(mean_src, fit.yaw_rad);
  return fit;
}

std::vector<core::Vec3> pyshoe_heading_alignment(const std::vector<core::Vec3>& estimate,
                                                 const std::vector<core::Vec3>& truth,
                                                 double min_distance_m) {
  std::vector<core::Vec3> out(estimate);
  const std::size_t n = estimate.size() < truth.size() ? estimate.size() : truth.size();
  if (n < 2) return out;
  // pyshoe's align_plots: d_j = |est_{j+1} - est_0| (its cumsum of diffs), ind = the first j with
  // d_j >= min_distance_m, else sample 300 ("an arbitrary point ... this isn't a good
  // trajectory"); the estimate turns so that its direction to est_ind is the truth's to truth_ind.
  std::size_t ind = n;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const core::Vec3 d = estimate[j + 1] - estimate[0];
    if (std::hypot(d.x, d.y) >= min_distance_m) {
      ind = j;
      break;
    }
  }
  if (ind == n) ind = std::min<std::size_t>(kPyshoeFallbackSample, n - 1);
  const core::Vec3 e = estimate[ind] - estimate[0], g = truth[ind] - truth[0];
  if (!e.is_finite() || !g.is_finite() || (e.x == 0 && e.y == 0) || (g.x == 0 && g.y == 0)) return out;
  const double yaw = std::atan2(g.y, g.x) - std::atan2(e.y, e.x);
  for (core::Vec3& p : out) p = rotate_z(p, yaw);
  return out;
}

}  // namespace footnav::eval
