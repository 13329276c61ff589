#include "footnav/pipeline/track.hpp"

#include <cmath>

namespace footnav::pipeline {

namespace {

double horizontal(const core::Vec3& d) { return std::hypot(double(d.x), double(d.y)); }

}  // namespace

TrackResult track(const std::vector<core::ImuSample>& samples, const TrackOptions& options) {
  core::PaperTrackerSettings settings = options.paper;
  settings.use_magnetometer = options.use_magnetometer && settings.use_magnetometer;
  if (options.mag_calibration) settings.mag_calibration = *options.mag_calibration;
  core::PaperTracker tracker(settings);

  TrackResult result;
  result.poses.reserve(samples.size());
  std::vector<core::real> dt_used;  // per pose, for replaying a step's correction
  dt_used.reserve(samples.size());
  if (options.record_diagnostics) result.diagnostics.reserve(samples.size());
  constexpr size_t kProgressEvery = size_t(1) << 16;
  for (const core::ImuSample& s : samples) {
    const core::TrackerOutput out = tracker.push(s);
    result.poses.push_back(out.pose);
    if (options.record_diagnostics) {
      const core::PaperTrackerDiagnostics& d = tracker.diagnostics();
      result.diagnostics.push_back({float(d.gyro_heading_rad), float(d.compass_heading_rad),
                                    float(d.fused_heading_rad), float(d.gait.accel_sq_filtered),
                                    float(d.gait.gyro_sq_filtered),
                                    settings.use_magnetometer && s.has_mag && d.initialised});
    }
    if (options.progress && result.poses.size() % kProgressEvery == 0)
      options.progress(result.poses.size(), samples.size());
    dt_used.push_back(out.dt_s);
    if (out.step_ended) {
      // Make the step's provisional poses final (the core emits the correction once).
      core::StepCorrector corrector;
      corrector.begin(out.correction);
      const size_t first = size_t(out.step.first_sample);
      const core::Vec3 start = out.step.p_start_w;
      for (size_t i = first; i < first + out.step.samples && i < result.poses.size(); ++i) {
        core::Pose& p = result.poses[i];
        core::Vec3 rel = p.p_w - start;
        corrector.apply(dt_used[i], rel, p.v_w);
        p.p_w = start + rel;
      }
      result.steps.push_back(out.step);
    }
  }

  if (options.progress) options.progress(samples.size(), samples.size());

  Summary& sum = result.summary;
  sum.samples = samples.size();
  if (!result.poses.empty()) {
    sum.duration_s = result.poses.back().t_s - result.poses.front().t_s;
    const core::Vec3 last = result.poses.back().p_w;
    sum.final_position_m = {double(last.x), double(last.y), double(last.z)};
    // First stance is the origin; the last stance is where the last step ended.
    const core::Vec3 end = result.steps.empty() ? core::Vec3{} : result.steps.back().p_end_w;
    const core::Vec3 d = end - result.poses.front().p_w;
    sum.return_error_2d_m = horizontal(d);
    sum.return_error_3d_m = std::sqrt(double(d.squared_norm()));
  }
  sum.steps = uint32_t(result.steps.size());
  for (const core::StepEvent& st : result.steps) sum.distance_2d_m += horizontal(st.p_end_w - st.p_start_w);
  sum.faults = tracker.faults();
  sum.c1_segments = tracker.gait_detector().c1_segments();
  sum.c2_segments = tracker.gait_detector().c2_segments();
  return result;
}

}  // namespace footnav::pipeline
