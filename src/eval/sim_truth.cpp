#include "footnav/eval/sim_truth.hpp"

#include "footnav/core/math/conventions.hpp"

#include <cmath>
#include <limits>

namespace footnav::eval {

SimTruthErrors sim_truth_errors(const Trajectory& estimate, const std::vector<core::Vec3>& stances,
                                uint32_t steps_detected, const Trajectory& truth,
                                uint32_t strides_true) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  SimTruthErrors e;
  e.steps_detected = steps_detected;
  e.strides_true = strides_true;

  core::Vec3 est_return, truth_return;
  if (!stances.empty()) est_return = stances.back() - stances.front();
  if (!truth.p_w.empty()) truth_return = truth.p_w.back() - truth.p_w.front();
  const core::Vec3 d = est_return - truth_return;
  e.return_x_m = d.x;
  e.return_y_m = d.y;
  e.return_z_m = d.z;
  e.return_2d_m = std::hypot(d.x, d.y);
  e.return_3d_m = d.norm();

  // Origin at the estimate's first sample for both; truth interpolated to the estimate's times.
  const std::vector<core::Vec3> truth_at = interpolate_at(truth, estimate.t_s);
  e.position_rmse_2d_m = e.position_rmse_3d_m = kNan;
  if (truth_at.empty() || !truth_at.front().is_finite()) return e;
  const core::Vec3 est0 = estimate.p_w.front(), truth0 = truth_at.front();
  double sum_2d = 0, sum_z = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < truth_at.size() && k < estimate.p_w.size(); ++k) {
    if (!truth_at[k].is_finite() || !estimate.p_w[k].is_finite()) continue;
    const core::Vec3 r = (estimate.p_w[k] - est0) - (truth_at[k] - truth0);
    sum_2d += r.x * r.x + r.y * r.y;
    sum_z += r.z * r.z;
    ++n;
  }
  if (n > 0) {
    e.position_rmse_2d_m = std::sqrt(sum_2d / double(n));
    e.position_rmse_3d_m = std::sqrt((sum_2d + sum_z) / double(n));
  }
  return e;
}

MetricList to_metric_list(const SimTruthErrors& e) {
  MetricList list = {{"return_x_m", e.return_x_m},
          {"return_y_m", e.return_y_m},
          {"return_2d_m", e.return_2d_m},
          {"return_z_m", e.return_z_m},
          {"return_3d_m", e.return_3d_m},
          {"position_rmse_2d_m", e.position_rmse_2d_m},
          {"position_rmse_3d_m", e.position_rmse_3d_m},
          {"steps_detected", double(e.steps_detected)},
          {"strides_true", double(e.strides_true)}};
  if (!std::isnan(e.heading_drift_deg)) list.emplace_back("heading_drift_deg", e.heading_drift_deg);
  return list;
}

double heading_drift_deg(const core::Quat& estimate_first, const core::Quat& estimate_last,
                         const core::Quat& truth_first, const core::Quat& truth_last) {
  const double est = estimate_last.to_euler().yaw - estimate_first.to_euler().yaw;
  const double truth = truth_last.to_euler().yaw - truth_first.to_euler().yaw;
  return double(core::wrap_angle(core::real(est - truth))) / double(core::kDegToRad);
}

}  // namespace footnav::eval
