#include "footnav/report/truth.hpp"

#include <algorithm>

#include "footnav/eval/sim_truth.hpp"
#include "footnav/eval/stance.hpp"
#include "footnav/eval/truth_files.hpp"
#include "footnav/io/truth_csv.hpp"

namespace footnav::report {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void shift_times_to_zero(eval::Trajectory* t) {
  if (t->empty()) return;
  const double t0 = t->t_s.front();
  for (double& v : t->t_s) v -= t0;
}

}  // namespace

eval::Result<Truth> read_truth(const std::string& path) {
  using R = eval::Result<Truth>;
  Truth truth;
  if (ends_with(path, ".mat")) {
    eval::Result<eval::Trajectory> t = eval::read_pyshoe_truth(path);
    if (!t) return R::failure(t.error);
    truth.kind = "pyshoe-mat";
    truth.trajectory = std::move(t.value);
  } else {
    auto rows = io::read_truth_csv(path);
    if (!rows) return R::failure(rows.error().to_string());
    truth.kind = "simulator";
    for (const io::TruthRow& r : rows.value()) {
      truth.trajectory.t_s.push_back(r.t_s);
      truth.trajectory.p_w.push_back(r.p_w);
      truth.strides_true = std::max(truth.strides_true, r.stride);
    }
  }
  if (truth.trajectory.empty()) return R::failure(path + ": no truth rows, expected at least one");
  return R::success(std::move(truth));
}

eval::Trajectory truth_for_drawing(const Truth& truth, const std::vector<core::Pose>& poses) {
  eval::Trajectory out = truth.trajectory;
  if (poses.empty() || out.empty()) return out;
  if (truth.kind == "pyshoe-mat") {
    // Sample-synchronous with the recording: same start.
    const double dt = poses.front().t_s - out.t_s.front();
    const core::Vec3 dp = poses.front().p_w - out.p_w.front();
    for (size_t i = 0; i < out.size(); ++i) out.t_s[i] += dt, out.p_w[i] += dp;
    return out;
  }
  // Simulator: same clock; the estimate's origin is the truth at the first sample.
  const std::vector<core::Vec3> at = eval::interpolate_at(out, {poses.front().t_s});
  const core::Vec3 ref = at.front().is_finite() ? at.front() : out.p_w.front();
  const core::Vec3 dp = poses.front().p_w - ref;
  for (core::Vec3& p : out.p_w) p += dp;
  return out;
}

eval::MetricList truth_metrics(const Truth& truth, const pipeline::TrackResult& result) {
  if (truth.kind == "pyshoe-mat") {
    eval::Trajectory est = eval::from_poses(result.poses);
    eval::Trajectory ref = truth.trajectory;
    shift_times_to_zero(&est);
    shift_times_to_zero(&ref);
    return eval::to_metric_list(eval::mocap_metrics(est, ref));
  }
  const std::vector<core::Vec3> st = eval::stance_positions(result.poses, result.steps);
  return eval::to_metric_list(eval::sim_truth_errors(eval::from_poses(result.poses), st,
                                                     uint32_t(result.steps.size()),
                                                     truth.trajectory, truth.strides_true));
}

}  // namespace footnav::report
