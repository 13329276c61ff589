#include "footnav/report/manifest_truth.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "footnav/eval/alignment.hpp"
#include "footnav/eval/gait_event_truth.hpp"
#include "footnav/eval/metrics.hpp"
#include "footnav/eval/stance.hpp"
#include "footnav/eval/truth_files.hpp"

namespace footnav::report {

namespace {

/// The mocap track on the estimate: both clocks start with the recording (as in eval), the
/// truth interpolated at the estimate's times gives the pairs of the fit.
eval::Trajectory mocap_on_estimate(eval::Trajectory ref, const pipeline::TrackResult& result) {
  if (ref.empty() || result.poses.empty()) return {};
  const double ref_t0 = ref.t_s.front(), est_t0 = result.poses.front().t_s;
  for (double& t : ref.t_s) t -= ref_t0;
  eval::Trajectory est = eval::from_poses(result.poses);
  for (double& t : est.t_s) t -= est_t0;
  const std::vector<core::Vec3> ref_at = eval::interpolate_at(ref, est.t_s);
  const eval::YawTranslation fit = eval::fit_yaw_translation(ref_at, est.p_w);
  for (size_t i = 0; i < ref.size(); ++i) {
    ref.p_w[i] = fit.apply(ref.p_w[i]);
    ref.t_s[i] += est_t0;
  }
  return ref;
}

/// The footprints on the stances of the same stride numbers, as footprint_metrics pairs them.
std::vector<core::Vec3> footprints_on_estimate(const eval::Footprints& gcp,
                                               const std::vector<core::Vec3>& stances,
                                               std::string* label) {
  std::vector<core::Vec3> floor, est, all;
  for (size_t i = 0; i < gcp.x_m.size() && i < gcp.y_m.size(); ++i) {
    const core::Vec3 p{gcp.x_m[i], gcp.negate_y ? -gcp.y_m[i] : gcp.y_m[i], 0};
    all.push_back(p);
    const uint32_t k = i < gcp.stride_numbers.size() ? gcp.stride_numbers[i] : UINT32_MAX;
    if (k >= stances.size()) continue;
    floor.push_back(p);
    est.push_back({stances[k].x, stances[k].y, 0});
  }
  const uint32_t detected = stances.empty() ? 0 : uint32_t(stances.size() - 1);
  *label = detected == gcp.strides_true
               ? fmt::format("footprints ({}), aligned on the stances of their strides", all.size())
               : fmt::format("footprints ({}), aligned by stride number although {} strides were "
                             "detected and {} walked: only roughly in place",
                             all.size(), detected, gcp.strides_true);
  const eval::YawTranslation fit = eval::fit_yaw_translation(floor, est);
  for (core::Vec3& p : all) {
    p = fit.apply(p);
    p.z = 0;
  }
  return all;
}

}  // namespace

void draw_truth_on_report(const DrawnTruth& truth, ReportData* data) {
  if (!truth.track.empty()) {
    data->truth = &truth.track;
    data->truth_label += (data->truth_label.empty() ? "" : ": ") + truth.track_label;
  }
  if (!truth.footprints.empty()) {
    data->footprints = &truth.footprints;
    data->footprints_label = truth.footprints_label;
  }
  if (!truth.gait_events.ic_s.empty() || !truth.gait_events.tc_s.empty()) {
    data->gait_events = &truth.gait_events;
    data->gait_events_label = truth.gait_events_label;
  }
  data->closed_loop_truth = truth.closed_loop;
}

eval::Result<DrawnTruth> manifest_truth_for_drawing(const eval::RecordingEntry& recording,
                                                    const pipeline::TrackResult& result) {
  using R = eval::Result<DrawnTruth>;
  DrawnTruth out;
  for (const eval::TruthEntry& truth : recording.truth) {
    if (truth.kind == "closed_loop") {
      out.closed_loop = true;
    } else if (truth.kind == "mocap") {
      eval::Result<eval::Trajectory> ref =
          truth.source == "pyshoe-mat"
              ? eval::read_pyshoe_truth(recording.path)
              : eval::read_mocap_csv(truth.path, truth.marker, truth.unit, truth.rate_hz);
      if (!ref) return R::failure(ref.error);
      out.track = mocap_on_estimate(std::move(ref.value), result);
      out.track_label = "mocap (" + truth.source + "), aligned on the estimate";
    } else if (truth.kind == "footprints") {
      eval::Result<eval::Footprints> gcp = eval::read_footprints_mat(truth.path);
      if (!gcp) return R::failure(gcp.error);
      out.footprints = footprints_on_estimate(
          gcp.value, eval::stance_positions(result.poses, result.steps), &out.footprints_label);
    }
  }
  if (!recording.gait_events.source.empty()) {
    const double period_s = eval::median_period_s(result.poses, [](const core::Pose& p) { return p.t_s; });
    eval::Result<eval::GaitEventTimes> events = eval::read_gait_event_truth(recording.gait_events, period_s);
    if (!events) return R::failure(events.error);
    out.gait_events = std::move(events.value);
    out.gait_events_label = "annotated contacts (" + recording.gait_events.source + ")";
  }
  return R::success(std::move(out));
}

}  // namespace footnav::report
