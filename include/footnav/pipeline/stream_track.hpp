// Tracking on the host as a stream: samples go in one at a time, and each pose and each step
// comes out in order as soon as it is final. This is what `footnav track` runs on a file of any
// length: memory stays bounded by the longest swing (the paper's correction of a step needs its
// provisional poses), not by the recording. Only the offline smoother needs the whole walk; it
// then holds it and says how much (smoother_bytes()).
//
// pipeline::track() is this with a sink that collects everything into vectors.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footnav/pipeline/track.hpp"

namespace footnav::pipeline {

/// The summary of a whole run: figures from its final poses and steps, counters from the tracker.
Summary summarize(const std::vector<core::Pose>& poses, const std::vector<core::StepEvent>& steps,
                  const MethodTracker& tracker, const std::string& method, bool smooth);
/// The tracker's own figures (method, faults, swings, segments) into a summary.
void add_tracker_figures(const MethodTracker& tracker, const std::string& method, bool smooth, Summary* s);

/// Receives a StreamTracker's results, in order.
class TrackSink {
 public:
  virtual ~TrackSink() = default;
  /// The final pose of input sample `index` (0-based): one per sample, in order.
  virtual void pose(uint64_t index, const core::Pose& pose) = 0;
  /// A finished step, final (p_start_w, p_end_w corrected), in order.
  virtual void step(const core::StepEvent& step) = 0;
  /// A final stride's events and parameters, in order, when TrackOptions::gait: each comes
  /// after the pose it became final at.
  virtual void stride(const core::MeasuredStride& /*stride*/) {}
  /// What the tracker saw at sample `index`, when TrackOptions::record_diagnostics (paper
  /// methods). Called at push(), before that sample's pose.
  virtual void diagnostics(uint64_t /*index*/, const SampleDiagnostics& /*d*/) {}
};

class StreamTracker {
 public:
  /// `sink` must outlive the tracker. options.progress is not used here (the caller knows
  /// how far it is).
  StreamTracker(const TrackOptions& options, TrackSink* sink);
  ~StreamTracker();
  StreamTracker(const StreamTracker&) = delete;
  StreamTracker& operator=(const StreamTracker&) = delete;

  /// Empty, or why nothing can be tracked (an unknown method): push() then does nothing.
  const std::string& error() const;

  void push(const core::ImuSample& sample);

  /// The end of the input: emits what is still pending (the last step, the poses of a swing
  /// that never ended, everything when smoothing). Call once.
  void finish();

  /// Complete after finish().
  const Summary& summary() const;

  /// Bytes held for the whole-walk smoother so far (0 when not smoothing).
  uint64_t smoother_bytes() const;

  /// The causal ESKF tracker behind this stream, for updates between samples (the two feet's
  /// constraint); null for the paper's methods and when smoothing (the smoother would miss them).
  core::EskfTracker* eskf_tracker();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footnav::pipeline
