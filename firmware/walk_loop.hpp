// The device's tracking loop, free of the board: every sample pushed through the tracker, each
// step handed on as it becomes final, finish() at the end of the input, and (optionally) gait
// analysis beside the tracker on its final poses. The walk image runs it on the Cortex-M3
// (tracker_report.hpp); the host runs the very same loop for every method of the registry
// (tests/pipeline/contract_test.cpp).
#pragma once

#include <cstdint>

#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/core/tracker/tracker_output.hpp"

namespace footnav::fw {

/// sample(i) gives sample i, push(sample) pushes it and returns the tracker's output;
/// on_step(step) is called with each final step, in order, then analyse(sample, output) with
/// every sample and the tracker's output for it (the order the host's stream keeps: a sample's
/// step before its pose). Returns the last pose.
template <class Tracker, class Sample, class Push, class OnStep, class Analyse>
core::Pose walk_loop(Tracker& tracker, uint32_t samples, Sample&& sample, Push&& push, OnStep&& on_step,
                     Analyse&& analyse) {
  core::Pose last;
  for (uint32_t i = 0; i < samples; ++i) {
    const core::ImuSample s = sample(i);
    const auto out = push(s);
    last = out.pose;
    if (out.step_ended) on_step(out.step);
    analyse(s, out);
  }
  const auto end = tracker.finish();  // the last step, if it waited for its stance to end
  if (end.step_ended) on_step(end.step);
  return last;
}

/// The loop without gait analysis.
template <class Tracker, class Sample, class Push, class OnStep>
core::Pose walk_loop(Tracker& tracker, uint32_t samples, Sample&& sample, Push&& push, OnStep&& on_step) {
  return walk_loop(tracker, samples, sample, push, on_step, [](const core::ImuSample&, const core::TrackerOutput&) {});
}

/// Gait analysis beside the tracker, on poses that are final when the tracker gives them (every
/// pose of the ESKF). A provisional pose (a swing of the paper method, corrected when the swing
/// ends) is not what the stride would be measured from: the host's stream holds such poses until
/// their correction, the device has no room to hold a swing's poses a second time. So the first
/// provisional pose stops the analysis here (stopped() tells), rather than measure strides from
/// uncorrected poses.
class WalkGait {
 public:
  explicit WalkGait(const core::GaitSettings& settings = {}) : analyzer_(settings) {}

  /// One sample and the tracker's output for it; true when a stride became final (stride()).
  bool update(const core::ImuSample& s, const core::TrackerOutput& out) {
    if (!out.pose_final) stopped_ = true;
    if (stopped_) return false;
    return analyzer_.update(s, out.pose);
  }
  bool stopped() const { return stopped_; }
  const core::MeasuredStride& stride() const { return analyzer_.stride(); }
  const core::GaitAnalyzer& analyzer() const { return analyzer_; }

 private:
  core::GaitAnalyzer analyzer_;
  bool stopped_ = false;
};

}  // namespace footnav::fw
