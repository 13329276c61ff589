#include "footnav/pipeline/track.hpp"

#include <algorithm>
#include <cmath>

#include "footnav/pipeline/rts_smoother.hpp"

namespace footnav::pipeline {

namespace {

constexpr size_t kProgressEvery = size_t(1) << 16;

double horizontal(const core::Vec3& d) { return std::hypot(double(d.x), double(d.y)); }

void summarise(const std::vector<core::ImuSample>& samples, TrackResult* result) {
  Summary& sum = result->summary;
  sum.samples = samples.size();
  if (!result->poses.empty()) {
    sum.duration_s = result->poses.back().t_s - result->poses.front().t_s;
    const core::Vec3 last = result->poses.back().p_w;
    sum.final_position_m = {double(last.x), double(last.y), double(last.z)};
    // First stance is the origin; the last stance is where the last step ended.
    const core::Vec3 end = result->steps.empty() ? core::Vec3{} : result->steps.back().p_end_w;
    const core::Vec3 d = end - result->poses.front().p_w;
    sum.return_error_2d_m = horizontal(d);
    sum.return_error_3d_m = std::sqrt(double(d.squared_norm()));
  }
  sum.steps = uint32_t(result->steps.size());
  for (const core::StepEvent& st : result->steps) sum.distance_2d_m += horizontal(st.p_end_w - st.p_start_w);
}

TrackResult track_paper(const std::vector<core::ImuSample>& samples, const TrackOptions& options) {
  core::PaperTrackerSettings settings = options.paper;
  if (options.method == "paper-adaptive") settings.adaptive_stance = true;
  settings.use_magnetometer = options.use_magnetometer && settings.use_magnetometer;
  if (options.mag_calibration) settings.mag_calibration = *options.mag_calibration;
  core::PaperTracker tracker(settings);

  TrackResult result;
  result.poses.reserve(samples.size());
  std::vector<core::real> dt_used;  // per pose, for replaying a step's correction
  dt_used.reserve(samples.size());
  if (options.record_diagnostics) result.diagnostics.reserve(samples.size());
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
  summarise(samples, &result);
  result.summary.faults = tracker.faults();
  result.summary.c1_segments = tracker.gait_detector().c1_segments();
  result.summary.c2_segments = tracker.gait_detector().c2_segments();
  return result;
}

/// "eskf", "eskf-<detector>": the detector variant, or false if the name is not an ESKF method.
bool eskf_detector(const std::string& method, core::ZeroVelocityStatistic* statistic) {
  using S = core::ZeroVelocityStatistic;
  if (method == "eskf" || method == "eskf-smooth") return true;
  static const std::pair<const char*, S> kVariants[] = {
      {"eskf-shoe", S::kShoe}, {"eskf-are", S::kAre}, {"eskf-mag", S::kMag},
      {"eskf-mv", S::kMv},     {"eskf-paperzv", S::kPaper}};
  for (const auto& [name, s] : kVariants) {
    if (method == name) {
      *statistic = s;
      return true;
    }
  }
  return false;
}

TrackResult track_eskf(const std::vector<core::ImuSample>& samples, const TrackOptions& options,
                       bool smooth) {
  core::EskfTrackerSettings settings = options.eskf;
  eskf_detector(options.method, &settings.detector.statistic);
  core::EskfTracker tracker(settings);

  TrackResult result;
  result.poses.reserve(samples.size());
  RtsSmoother smoother;
  std::vector<int64_t> record_of;  // per pose: its smoother record, or -1
  if (smooth) {
    smoother.reserve(samples.size());
    record_of.reserve(samples.size());
  }
  for (const core::ImuSample& s : samples) {
    const core::EskfTrackerOutput out = tracker.push(s);
    result.poses.push_back(out.pose);
    if (smooth) {
      if (out.filter_running) {
        record_of.push_back(int64_t(smoother.size()));
        smoother.push(tracker.filter());
      } else {
        record_of.push_back(-1);
      }
    }
    if (out.step_ended) result.steps.push_back(out.step);
    if (options.progress && result.poses.size() % kProgressEvery == 0)
      options.progress(result.poses.size(), samples.size());
  }
  if (options.progress) options.progress(samples.size(), samples.size());

  if (smooth) {
    const std::vector<SmoothedState> sm = smoother.smooth();
    const SmoothedState* last = nullptr;
    for (size_t i = 0; i < result.poses.size(); ++i) {
      if (record_of[i] >= 0) last = &sm[size_t(record_of[i])];
      if (last == nullptr) continue;  // before the filter started: the origin
      core::Pose& p = result.poses[i];
      p.p_w = last->p_w;
      p.v_w = record_of[i] >= 0 ? last->v_w : p.v_w;
      p.q_b_to_w = last->q_b_to_w;
    }
  }

  // Where each step ended: the foot's position at the end of the stance that follows it
  // (the zero-velocity updates have settled by then); the next step starts there.
  for (size_t k = 0; k < result.steps.size(); ++k) {
    core::StepEvent& st = result.steps[k];
    const size_t end = k + 1 < result.steps.size() ? size_t(result.steps[k + 1].first_sample)
                                                    : result.poses.size();
    size_t last_stance = size_t(st.first_sample + st.samples);
    for (size_t i = last_stance; i < end && i < result.poses.size(); ++i)
      if (result.poses[i].stance) last_stance = i;
    if (last_stance < result.poses.size()) st.p_end_w = result.poses[last_stance].p_w;
    if (smooth && size_t(st.first_sample) < result.poses.size())
      st.p_start_w = result.poses[size_t(st.first_sample)].p_w;
  }
  for (size_t k = 1; k < result.steps.size(); ++k) result.steps[k].p_start_w = result.steps[k - 1].p_end_w;

  summarise(samples, &result);
  const core::EskfTrackerFaults& f = tracker.faults();
  result.summary.faults.nonfinite_samples = f.nonfinite_samples;
  result.summary.faults.repeated_timestamps = f.repeated_timestamps;
  result.summary.faults.backward_timestamps = f.backward_timestamps;
  result.summary.faults.gaps = f.gaps;
  return result;
}

}  // namespace

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> kNames = {"paper",    "paper-adaptive", "eskf", "eskf-smooth",
                                                  "eskf-shoe", "eskf-are", "eskf-mag",
                                                  "eskf-mv",  "eskf-paperzv"};
  return kNames;
}

bool is_method(const std::string& name) {
  const auto& n = method_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

TrackResult track(const std::vector<core::ImuSample>& samples, const TrackOptions& options) {
  if (options.method == "paper" || options.method == "paper-adaptive") return track_paper(samples, options);
  core::ZeroVelocityStatistic unused{};
  if (eskf_detector(options.method, &unused))
    return track_eskf(samples, options, options.smooth || options.method == "eskf-smooth");
  TrackResult result;
  result.error = "unknown method `" + options.method + "` (expected one of paper, paper-adaptive, eskf, eskf-smooth, "
                 "eskf-shoe, eskf-are, eskf-mag, eskf-mv, eskf-paperzv)";
  return result;
}

}  // namespace footnav::pipeline
