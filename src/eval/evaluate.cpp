#include "footnav/eval/evaluate.hpp"

#include <algorithm>
#include <limits>

#include "footnav/eval/stance.hpp"
#include "footnav/eval/trajectory.hpp"
#include "footnav/eval/truth_files.hpp"

namespace footnav::eval {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void append(MetricList* out, const MetricList& more) {
  for (const auto& kv : more) {
    const bool seen = std::any_of(out->begin(), out->end(),
                                  [&](const auto& existing) { return existing.first == kv.first; });
    if (!seen) out->push_back(kv);
  }
}

void shift_times_to_zero(Trajectory* t) {
  if (t->empty()) return;
  const double t0 = t->t_s.front();
  for (double& t_s : t->t_s) t_s -= t0;
}

}  // namespace

Result<MetricList> evaluate_truths(const RecordingEntry& recording,
                                   const std::vector<core::Pose>& poses,
                                   const std::vector<core::StepEvent>& steps) {
  using R = Result<MetricList>;
  const std::vector<core::Vec3> stances = stance_positions(poses, steps);
  MetricList out;
  for (const TruthEntry& truth : recording.truth) {
    if (truth.kind == "closed_loop") {
      const core::Vec3 start_w = poses.empty() ? core::Vec3{} : poses.front().p_w;
      const core::Vec3 end_w = poses.empty() ? core::Vec3{} : poses.back().p_w;
      append(&out, to_metric_list(closed_loop_metrics(start_w, end_w, path_length_2d(steps))));
    } else if (truth.kind == "mocap") {
      Result<Trajectory> ref = truth.source == "pyshoe-mat"
                                   ? read_pyshoe_truth(recording.path)
                                   : read_mocap_csv(truth.path, truth.marker, truth.unit,
                                                    truth.rate_hz);
      if (!ref) return R::failure(ref.error);
      Trajectory est = from_poses(poses);
      const double t0_s = est.empty() ? 0 : est.t_s.front();
      shift_times_to_zero(&est);
      shift_times_to_zero(&ref.value);
      append(&out, to_metric_list(mocap_metrics(est, ref.value)));
      // The truth where the foot stood at the estimate's stances: stride k from stance k to k + 1.
      std::vector<double> stance_t{0.0};
      for (const core::StepEvent& s : steps)
        stance_t.push_back(s.p_end_sample < poses.size() ? poses[s.p_end_sample].t_s - t0_s : kNan);
      append(&out, {{"stride_length_ratio", stride_length_ratio(stances, interpolate_at(ref.value, stance_t))}});
      if (truth.source == "pyshoe-mat") {
        Result<double> best = read_pyshoe_best_tuned_armse(recording.path);
        if (!best) return R::failure(best.error);
        const double* armse = find_metric(out, "armse_2d_m");
        append(&out, {{"pyshoe_best_armse_m", best.value},
                      {"armse_over_pyshoe_best",
                       armse == nullptr ? kNan : *armse / best.value}});
      }
    } else if (truth.kind == "footprints") {
      Result<Footprints> gcp = read_footprints_mat(truth.path);
      if (!gcp) return R::failure(gcp.error);
      append(&out, to_metric_list(footprint_metrics(stances, gcp.value)));
    } else if (truth.kind == "strides") {
      append(&out, to_metric_list(StrideMetrics{uint32_t(steps.size()), truth.count}));
    } else if (truth.kind == "height_direction") {
      append(&out, to_metric_list(height_direction_metrics(stances, truth.sign)));
    } else {
      return R::failure(recording.id + ": unknown truth kind `" + truth.kind + "`");
    }
  }
  return R::success(std::move(out));
}

}  // namespace footnav::eval
