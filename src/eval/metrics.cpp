#include "footnav/eval/metrics.hpp"

#include <cmath>
#include <limits>

#include "footnav/eval/alignment.hpp"

namespace footnav::eval {

const double* find_metric(const MetricList& m, const std::string& name) {
  for (const auto& kv : m) {
    if (kv.first == name) return &kv.second;
  }
  return nullptr;
}

namespace {
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// Keeps the index pairs where both points are finite, in order.
void valid_pairs(const std::vector<core::Vec3>& a, const std::vector<core::Vec3>& b,
                 std::vector<core::Vec3>* out_a, std::vector<core::Vec3>* out_b) {
  const std::size_t n = a.size() < b.size() ? a.size() : b.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!a[k].is_finite() || !b[k].is_finite()) continue;
    out_a->push_back(a[k]);
    out_b->push_back(b[k]);
  }
}
}  // namespace

ClosedLoopMetrics closed_loop_metrics(const core::Vec3& start_w, const core::Vec3& end_w, double path_length_m) {
  ClosedLoopMetrics m;
  m.path_length_m = path_length_m;
  const core::Vec3 d = end_w - start_w;
  m.return_error_2d_m = std::hypot(d.x, d.y);
  m.return_error_3d_m = d.norm();
  m.return_error_pct = path_length_m > 0 ? 100.0 * m.return_error_2d_m / path_length_m : kNan;
  return m;
}

MetricList to_metric_list(const ClosedLoopMetrics& m) {
  return {{"return_error_2d_m", m.return_error_2d_m},
          {"return_error_3d_m", m.return_error_3d_m},
          {"return_error_pct", m.return_error_pct},
          {"path_length_m", m.path_length_m}};
}

double pyshoe_armse_2d(const std::vector<core::Vec3>& estimate, const std::vector<core::Vec3>& truth,
                       double min_distance_m) {
  std::vector<core::Vec3> est, gt;
  valid_pairs(estimate, truth, &est, &gt);
  if (est.empty()) return kNan;
  est = relative_to_first(est);
  gt = relative_to_first(gt);
  est = pyshoe_heading_alignment(est, gt, min_distance_m);
  double sum = 0;
  for (std::size_t k = 0; k < est.size(); ++k) {
    const double ex = est[k].x - gt[k].x, ey = est[k].y - gt[k].y;
    sum += std::sqrt((ex * ex + ey * ey) / 2);  // RMS over the two horizontal axes
  }
  return sum / double(est.size());
}

AteMetrics absolute_trajectory_error(const std::vector<core::Vec3>& estimate,
                                     const std::vector<core::Vec3>& truth) {
  std::vector<core::Vec3> est, gt;
  valid_pairs(estimate, truth, &est, &gt);
  if (est.empty()) return {kNan, kNan};
  const YawTranslation fit = fit_yaw_translation(est, gt);
  double sum_2d = 0, sum_z = 0;
  for (std::size_t k = 0; k < est.size(); ++k) {
    const core::Vec3 e = fit.apply(est[k]) - gt[k];
    sum_2d += e.x * e.x + e.y * e.y;
    sum_z += e.z * e.z;
  }
  const double n = double(est.size());
  return {std::sqrt(sum_2d / n), std::sqrt((sum_2d + sum_z) / n)};
}

MocapMetrics mocap_metrics(const Trajectory& estimate, const Trajectory& truth) {
  const std::vector<core::Vec3> truth_at = interpolate_at(truth, estimate.t_s);
  MocapMetrics m;
  for (const core::Vec3& p : truth_at) m.matched_samples += p.is_finite() ? 1 : 0;
  m.armse_2d_m = pyshoe_armse_2d(estimate.p_w, truth_at);
  const AteMetrics ate = absolute_trajectory_error(estimate.p_w, truth_at);
  m.ate_2d_m = ate.ate_2d_m;
  m.ate_3d_m = ate.ate_3d_m;
  return m;
}

MetricList to_metric_list(const MocapMetrics& m) {
  return {{"armse_2d_m", m.armse_2d_m}, {"ate_2d_m", m.ate_2d_m}, {"ate_3d_m", m.ate_3d_m}};
}

double stride_length_ratio(const std::vector<core::Vec3>& est, const std::vector<core::Vec3>& truth,
                           double min_true_m) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k + 1 < est.size() && k + 1 < truth.size(); ++k) {
    if (!est[k].is_finite() || !est[k + 1].is_finite() || !truth[k].is_finite() || !truth[k + 1].is_finite())
      continue;
    const core::Vec3 e = est[k + 1] - est[k], t = truth[k + 1] - truth[k];
    const double true_m = std::hypot(t.x, t.y);
    if (!(true_m >= min_true_m)) continue;
    sum += std::hypot(e.x, e.y) / true_m;
    ++n;
  }
  return n > 0 ? sum / double(n) : kNan;
}

FootprintMetrics footprint_metrics(const std::vector<core::Vec3>& stances, const Footprints& gcp) {
  FootprintMetrics m;
  m.strides_detected = stances.empty() ? 0 : uint32_t(stances.size() - 1);
  m.strides_true = gcp.strides_true;
  m.footprint_rmse_m = kNan;
  m.stride_length_ratio = kNan;
  if (m.strides_detected != m.strides_true) return m;
  std::vector<core::Vec3> est, floor;
  const std::size_t n = gcp.stride_numbers.size();
  for (std::size_t i = 0; i < n && i < gcp.x_m.size() && i < gcp.y_m.size(); ++i) {
    const uint32_t k = gcp.stride_numbers[i];
    if (k >= stances.size()) continue;
    est.push_back({stances[k].x, stances[k].y, 0});
    floor.push_back({gcp.x_m[i], gcp.negate_y ? -gcp.y_m[i] : gcp.y_m[i], 0});
  }
  if (est.empty()) return m;
  m.footprint_rmse_m = absolute_trajectory_error(est, floor).ate_2d_m;
  // Consecutive footprints (a stride or more apart) against the stances of their strides.
  m.stride_length_ratio = stride_length_ratio(est, floor);
  return m;
}

MetricList to_metric_list(const FootprintMetrics& m) {
  return {{"footprint_rmse_m", m.footprint_rmse_m},
          {"stride_length_ratio", m.stride_length_ratio},
          {"strides_detected", double(m.strides_detected)},
          {"strides_true", double(m.strides_true)}};
}

MetricList to_metric_list(const StrideMetrics& m) {
  return {{"strides_detected", double(m.strides_detected)},
          {"strides_true", double(m.strides_true)}};
}

HeightDirectionMetrics height_direction_metrics(const std::vector<core::Vec3>& stances, int sign) {
  HeightDirectionMetrics m;
  if (stances.empty()) return m;
  m.height_change_m = stances.back().z - stances.front().z;
  m.height_direction_ok = (sign > 0 && m.height_change_m > 0) || (sign < 0 && m.height_change_m < 0);
  return m;
}

MetricList to_metric_list(const HeightDirectionMetrics& m) {
  return {{"height_change_m", m.height_change_m},
          {"height_direction_ok", m.height_direction_ok ? 1.0 : 0.0}};
}

}  // namespace footnav::eval
