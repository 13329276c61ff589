#include "footnav/pipeline/stream_track.hpp"

#include <cmath>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "footnav/pipeline/rts_smoother.hpp"

namespace footnav::pipeline {

namespace {

double horizontal(const core::Vec3& d) { return std::hypot(double(d.x), double(d.y)); }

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
    last_end_w_ = s.p_end_w;
  }
  Summary& finish() {
    sum_.samples = poses_;
    if (poses_ > 0) {
      sum_.duration_s = last_.t_s - first_.t_s;
      sum_.final_position_m = {double(last_.p_w.x), double(last_.p_w.y), double(last_.p_w.z)};
      // First stance is the origin; the last stance is where the last step ended.
      const core::Vec3 end = sum_.steps == 0 ? core::Vec3{} : last_end_w_;
      const core::Vec3 d = end - first_.p_w;
      sum_.return_error_2d_m = horizontal(d);
      sum_.return_error_3d_m = std::sqrt(double(d.squared_norm()));
    }
    return sum_;
  }

 private:
  Summary sum_;
  uint64_t poses_ = 0;
  core::Pose first_, last_;
  core::Vec3 last_end_w_;
};

/// Where each ESKF step ended: the foot's position at the last stance sample before the next
/// step began (the zero-velocity updates have settled by then); the next step starts there.
/// Fed the poses in order, and each step at the sample where the tracker ended it.
class EskfStepEnds {
 public:
  template <class Emit>
  void step(const core::StepEvent& step, uint64_t index, Emit&& emit) {
    finish(emit);
    pending_ = step;
    search_from_ = index;
    have_end_ = false;
  }
  void pose(uint64_t index, const core::Pose& p) {
    if (!pending_ || index < search_from_) return;
    if (index == search_from_ || p.stance) {
      end_w_ = p.p_w;
      have_end_ = true;
    }
  }
  template <class Emit>
  void finish(Emit&& emit) {
    if (!pending_) return;
    core::StepEvent& s = *pending_;
    if (have_end_) s.p_end_w = end_w_;
    if (have_previous_) s.p_start_w = previous_end_w_;
    previous_end_w_ = s.p_end_w;
    have_previous_ = true;
    emit(s);
    pending_.reset();
  }

 private:
  std::optional<core::StepEvent> pending_;
  uint64_t search_from_ = 0;
  core::Vec3 end_w_;
  bool have_end_ = false;
  core::Vec3 previous_end_w_;
  bool have_previous_ = false;
};

}  // namespace

struct StreamTracker::Impl {
  TrackOptions options;
  TrackSink* sink = nullptr;
  std::string error;
  SummaryBuilder summary;
  Summary final_summary;
  uint64_t pushed = 0;
  bool finished = false;

  // The paper's methods: poses of the swing in progress wait for the step's correction.
  std::optional<core::PaperTracker> paper;
  bool paper_uses_mag = false;
  struct Pending {
    core::Pose pose;
    core::real dt_s;
    bool final;
  };
  std::deque<Pending> pending;
  uint64_t pending_first = 0;  ///< input index of pending.front()

  // The ESKF methods.
  std::optional<core::EskfTracker> eskf;
  EskfStepEnds step_ends;
  bool smooth = false;
  RtsSmoother smoother;
  std::vector<core::Pose> smooth_poses;           ///< every pose, when smoothing
  std::vector<int64_t> record_of;                 ///< per pose: its smoother record, or -1
  std::vector<std::pair<core::StepEvent, uint64_t>> smooth_steps;  ///< step, index it ended at

  void emit_pose(uint64_t index, const core::Pose& p) {
    summary.pose(p);
    sink->pose(index, p);
  }
  void emit_step(const core::StepEvent& s) {
    summary.step(s);
    sink->step(s);
  }

  void push_paper(const core::ImuSample& s, uint64_t index) {
    const core::TrackerOutput out = paper->push(s);
    if (options.record_diagnostics) {
      const core::PaperTrackerDiagnostics& d = paper->diagnostics();
      sink->diagnostics(index, {float(d.gyro_heading_rad), float(d.compass_heading_rad),
                                float(d.fused_heading_rad), float(d.gait.accel_sq_filtered),
                                float(d.gait.gyro_sq_filtered),
                                paper_uses_mag && s.has_mag && d.initialised});
    }
    pending.push_back({out.pose, out.dt_s, out.pose_final});
    if (out.swing_ended) {
      // Make the swing's provisional poses final (the core emits the correction once).
      core::StepCorrector corrector;
      corrector.begin(out.correction);
      const uint64_t first = out.step.first_sample;
      const uint64_t end = first + out.step.samples;
      const core::Vec3 start = out.step.p_start_w;
      for (uint64_t i = first; i < end && i < pending_first + pending.size(); ++i) {
        if (i < pending_first) continue;  // already out (cannot happen: swing poses wait)
        Pending& e = pending[size_t(i - pending_first)];
        core::Vec3 rel = e.pose.p_w - start;
        corrector.apply(e.dt_s, rel, e.pose.v_w);
        e.pose.p_w = start + rel;
        e.final = true;
      }
      if (out.step_ended) emit_step(out.step);
    }
    while (!pending.empty() && pending.front().final) {
      emit_pose(pending_first++, pending.front().pose);
      pending.pop_front();
    }
  }

  void push_eskf(const core::ImuSample& s, uint64_t index) {
    const core::EskfTrackerOutput out = eskf->push(s);
    if (smooth) {
      smooth_poses.push_back(out.pose);
      if (out.filter_running) {
        record_of.push_back(int64_t(smoother.size()));
        smoother.push(eskf->filter());
      } else {
        record_of.push_back(-1);
      }
      if (out.step_ended) smooth_steps.emplace_back(out.step, index);
      return;
    }
    if (out.step_ended) step_ends.step(out.step, index, [this](const core::StepEvent& e) { emit_step(e); });
    step_ends.pose(index, out.pose);
    emit_pose(index, out.pose);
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
    // The first step starts at its smoothed first sample; the others where the previous ended.
    if (!smooth_steps.empty() && smooth_steps.front().first.first_sample < smooth_poses.size())
      smooth_steps.front().first.p_start_w = smooth_poses[size_t(smooth_steps.front().first.first_sample)].p_w;
    size_t next_step = 0;
    auto emit = [this](const core::StepEvent& e) { emit_step(e); };
    for (size_t i = 0; i < smooth_poses.size(); ++i) {
      while (next_step < smooth_steps.size() && smooth_steps[next_step].second == i) {
        step_ends.step(smooth_steps[next_step].first, i, emit);
        ++next_step;
      }
      step_ends.pose(i, smooth_poses[i]);
      emit_pose(i, smooth_poses[i]);
    }
    for (; next_step < smooth_steps.size(); ++next_step)
      step_ends.step(smooth_steps[next_step].first, smooth_poses.size(), emit);
    step_ends.finish(emit);
  }
};

StreamTracker::StreamTracker(const TrackOptions& options, TrackSink* sink) : impl_(new Impl) {
  Impl& m = *impl_;
  m.options = options;
  m.sink = sink;
  core::ZeroVelocityStatistic statistic{};
  if (options.method == "paper" || options.method == "paper-adaptive") {
    core::PaperTrackerSettings settings = options.paper;
    if (options.method == "paper-adaptive") settings.adaptive_stance = true;
    settings.use_magnetometer = options.use_magnetometer && settings.use_magnetometer;
    if (options.mag_calibration) settings.mag_calibration = *options.mag_calibration;
    m.paper_uses_mag = settings.use_magnetometer;
    m.paper.emplace(settings);
  } else if (eskf_detector(options.method, &statistic)) {
    core::EskfTrackerSettings settings = options.eskf;
    eskf_detector(options.method, &settings.detector.statistic);
    m.eskf.emplace(settings);
    m.smooth = options.smooth || options.method == "eskf-smooth";
  } else {
    m.error = "unknown method `" + options.method +
              "` (expected one of paper, paper-adaptive, eskf, eskf-smooth, eskf-shoe, eskf-are, "
              "eskf-mag, eskf-mv, eskf-paperzv)";
  }
}

StreamTracker::~StreamTracker() = default;

const std::string& StreamTracker::error() const { return impl_->error; }

void StreamTracker::push(const core::ImuSample& sample) {
  Impl& m = *impl_;
  if (m.finished) return;
  const uint64_t index = m.pushed++;
  if (m.paper) m.push_paper(sample, index);
  if (m.eskf) m.push_eskf(sample, index);
}

void StreamTracker::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  auto emit = [&m](const core::StepEvent& e) { m.emit_step(e); };
  if (m.paper) {
    // A swing that never ended keeps its provisional poses.
    while (!m.pending.empty()) {
      m.emit_pose(m.pending_first++, m.pending.front().pose);
      m.pending.pop_front();
    }
  }
  if (m.eskf) {
    if (m.smooth)
      m.finish_smoothing();
    else
      m.step_ends.finish(emit);
  }
  m.final_summary = m.summary.finish();
  if (m.paper) {
    m.final_summary.faults = m.paper->faults();
    m.final_summary.c1_segments = m.paper->gait_detector().c1_segments();
    m.final_summary.c2_segments = m.paper->gait_detector().c2_segments();
  }
  if (m.eskf) {
    const core::EskfTrackerFaults& f = m.eskf->faults();
    m.final_summary.faults.nonfinite_samples = f.nonfinite_samples;
    m.final_summary.faults.repeated_timestamps = f.repeated_timestamps;
    m.final_summary.faults.backward_timestamps = f.backward_timestamps;
    m.final_summary.faults.gaps = f.gaps;
  }
}

const Summary& StreamTracker::summary() const { return impl_->final_summary; }

uint64_t StreamTracker::smoother_bytes() const {
  const Impl& m = *impl_;
  if (!m.smooth) return 0;
  return m.smoother.bytes() + m.smooth_poses.capacity() * sizeof(core::Pose) +
         m.record_of.capacity() * sizeof(int64_t);
}

}  // namespace footnav::pipeline
