#include "footnav/pipeline/stream_track.hpp"

#include <cmath>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "footnav/pipeline/rts_smoother.hpp"
#include "footnav/pipeline/pending_poses.hpp"
#include "footnav/pipeline/swing_correction.hpp"

namespace footnav::pipeline {

namespace {

double horizontal(const core::Vec3& d) { return std::hypot(double(d.x), double(d.y)); }

/// Summary figures from the final poses and steps as they go by.
class SummaryBuilder {
 public:
  void pose(const core::Pose& p) {
    if (poses_ == 0) first_ = p;
    last_ = p;
    ++poses_;
  }
  void step(const core::StepEvent& s) {
    ++sum_.steps;
    sum_.distance_2d_m += horizontal(s.p_end_w - s.p_start_w);
  }
  Summary& finish() {
    sum_.samples = poses_;
    if (poses_ > 0) {
      sum_.duration_s = last_.t_s - first_.t_s;
      sum_.final_position_m = {double(last_.p_w.x), double(last_.p_w.y), double(last_.p_w.z)};
      // Where the foot ended against where it started, whatever came after the last step.
      const core::Vec3 d = last_.p_w - first_.p_w;
      sum_.return_error_2d_m = horizontal(d);
      sum_.return_error_3d_m = std::sqrt(double(d.squared_norm()));
    }
    return sum_;
  }

 private:
  Summary sum_;
  uint64_t poses_ = 0;
  core::Pose first_, last_;
};

}  // namespace

Summary summarize(const std::vector<core::Pose>& poses, const std::vector<core::StepEvent>& steps,
                  const MethodTracker& tracker, const std::string& method, bool smooth) {
  SummaryBuilder b;
  for (const core::Pose& p : poses) b.pose(p);
  for (const core::StepEvent& s : steps) b.step(s);
  Summary out = b.finish();
  add_tracker_figures(tracker, method, smooth, &out);
  return out;
}

void add_tracker_figures(const MethodTracker& tracker, const std::string& method, bool smooth, Summary* s) {
  s->method = method;
  s->smooth = smooth;
  s->faults = tracker.faults();
  s->short_swings = tracker.common_diagnostics().short_swings;
  s->in_place_swings = tracker.common_diagnostics().in_place_swings;
  tracker.add_to_summary(s);
}

struct StreamTracker::Impl {
  TrackOptions options;
  TrackSink* sink = nullptr;
  std::string error;
  SummaryBuilder summary;
  Summary final_summary;
  uint64_t pushed = 0;
  bool finished = false;
  std::unique_ptr<MethodTracker> tracker;

  // Provisional poses (a swing of the paper's chain) wait for their correction.
  struct Nothing {};
  PendingPoses<Nothing> pending;

  // Smoothing (offline): every pose and step is held until the end.
  bool smooth = false;
  RtsSmoother smoother;
  std::vector<core::Pose> smooth_poses;  ///< every pose
  std::vector<int64_t> record_of;        ///< per pose: its smoother record, or -1
  std::vector<core::StepEvent> smooth_steps;

  // Gait analysis runs on the final poses: each sample waits for its pose.
  std::unique_ptr<core::GaitAnalyzer> gait;
  std::deque<core::ImuSample> waiting;

  void emit_pose(uint64_t index, const core::Pose& p) {
    summary.pose(p);
    sink->pose(index, p);
    if (gait && !waiting.empty()) {
      const core::ImuSample s = waiting.front();
      waiting.pop_front();
      if (gait->update(s, p)) sink->stride(gait->stride());
    }
  }
  void emit_step(const core::StepEvent& s) {
    summary.step(s);
    sink->step(s);
  }

  void diagnostics(const core::ImuSample& s, uint64_t index) {
    SampleDiagnostics d;
    if (tracker->sample_diagnostics(s, &d)) sink->diagnostics(index, d);
  }

  void take(const core::TrackerOutput& out) {
    if (smooth) {
      smooth_poses.push_back(out.pose);
      if (out.advanced && tracker->filter() != nullptr) {
        record_of.push_back(int64_t(smoother.size()));
        smoother.push(*tracker->filter());
      } else {
        record_of.push_back(-1);
      }
      if (out.step_ended) smooth_steps.push_back(out.step);
      return;
    }
    pending.push(out, Nothing{});
    if (out.step_ended) emit_step(out.step);
    pending.pop_final([this](uint64_t i, const core::Pose& p, const Nothing&) { emit_pose(i, p); });
  }

  void finish_smoothing() {
    const std::vector<SmoothedState> sm = smoother.smooth();
    const SmoothedState* last = nullptr;
    for (size_t i = 0; i < smooth_poses.size(); ++i) {
      if (record_of[i] >= 0) last = &sm[size_t(record_of[i])];
      if (last == nullptr) continue;  // before the filter started: the origin
      core::Pose& p = smooth_poses[i];
      p.p_w = last->p_w;
      p.v_w = record_of[i] >= 0 ? last->v_w : p.v_w;
      p.q_b_to_w = last->q_b_to_w;
    }
    // The steps by the causal rule, on the smoothed poses.
    for (core::StepEvent& e : smooth_steps) {
      if (e.first_sample > 0 && e.first_sample <= smooth_poses.size())
        e.p_start_w = smooth_poses[size_t(e.first_sample - 1)].p_w;
      if (e.p_end_sample < smooth_poses.size()) e.p_end_w = smooth_poses[size_t(e.p_end_sample)].p_w;
    }
    size_t next_step = 0;
    for (size_t i = 0; i < smooth_poses.size(); ++i) {
      emit_pose(i, smooth_poses[i]);
      while (next_step < smooth_steps.size() && smooth_steps[next_step].p_end_sample <= i)
        emit_step(smooth_steps[next_step++]);
    }
    while (next_step < smooth_steps.size()) emit_step(smooth_steps[next_step++]);
  }
};

StreamTracker::StreamTracker(const TrackOptions& options, TrackSink* sink) : impl_(new Impl) {
  Impl& m = *impl_;
  m.options = options;
  m.sink = sink;
  const MethodInfo* method = find_method(options.method);
  if (method == nullptr) {
    m.error = method_error(options.method);
    return;
  }
  if (options.stance == StanceSource::kLabels) {
    if (method->settings != SettingsKind::kEskf) {
      m.error = "stance=labels: only the ESKF methods take their stance from outside, not " + options.method;
      return;
    }
    if (!options.stance_labels) {
      m.error = "stance=labels: no stored stance labels (footnav eval reads them from pyshoe's Vicon trials)";
      return;
    }
  }
  m.tracker = method->make(options);
  m.smooth = method->offline || (options.smooth && m.tracker->filter() != nullptr);
  if (m.smooth && m.tracker->filter() != nullptr && m.tracker->filter()->settings().covariance_interval_s > 0) {
    // The smoother reads one transition and one prior covariance per prediction.
    m.error = "the smoother needs filter_covariance_interval_s=0 (the covariance propagated every sample)";
    m.tracker.reset();
    return;
  }
  if (options.gait) m.gait = std::make_unique<core::GaitAnalyzer>(options.gait_settings);
}

StreamTracker::~StreamTracker() = default;

const std::string& StreamTracker::error() const { return impl_->error; }

void StreamTracker::push(const core::ImuSample& sample) {
  Impl& m = *impl_;
  if (m.finished || !m.tracker) return;
  const uint64_t index = m.pushed++;
  if (m.gait) m.waiting.push_back(sample);
  const core::TrackerOutput out = m.tracker->push(sample);
  if (m.options.record_diagnostics) m.diagnostics(sample, index);
  m.take(out);
}

void StreamTracker::finish() {
  Impl& m = *impl_;
  if (m.finished || !m.tracker) return;
  m.finished = true;
  const core::TrackerOutput last = m.tracker->finish();
  if (m.smooth) {
    if (last.step_ended) m.smooth_steps.push_back(last.step);
    m.finish_smoothing();
  } else {
    if (last.step_ended) m.emit_step(last.step);
    // A swing that never ended keeps its provisional poses.
    m.pending.pop_all([&m](uint64_t i, const core::Pose& p, const Impl::Nothing&) { m.emit_pose(i, p); });
  }
  m.final_summary = m.summary.finish();
  add_tracker_figures(*m.tracker, m.options.method, m.smooth, &m.final_summary);
}

core::EskfTracker* StreamTracker::eskf_tracker() {
  Impl& m = *impl_;
  if (!m.tracker || m.smooth) return nullptr;
  return m.tracker->eskf_tracker();
}

const Summary& StreamTracker::summary() const { return impl_->final_summary; }

uint64_t StreamTracker::smoother_bytes() const {
  const Impl& m = *impl_;
  if (!m.smooth) return 0;
  return m.smoother.bytes() + m.smooth_poses.capacity() * sizeof(core::Pose) +
         m.record_of.capacity() * sizeof(int64_t) + m.waiting.size() * sizeof(core::ImuSample);
}

}  // namespace footnav::pipeline
