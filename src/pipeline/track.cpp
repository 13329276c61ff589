#include "footnav/pipeline/track.hpp"

#include "footnav/pipeline/stream_track.hpp"

namespace footnav::pipeline {

namespace {

constexpr size_t kProgressEvery = size_t(1) << 16;

/// Keeps everything a StreamTracker emits.
class CollectSink : public TrackSink {
 public:
  CollectSink(TrackResult* result, size_t samples, bool diagnostics) : result_(result) {
    result_->poses.reserve(samples);
    if (diagnostics) result_->diagnostics.reserve(samples);
  }
  void pose(uint64_t, const core::Pose& p) override { result_->poses.push_back(p); }
  void step(const core::StepEvent& s) override { result_->steps.push_back(s); }
  void stride(const core::MeasuredStride& s) override { result_->strides.push_back(s); }
  void diagnostics(uint64_t, const SampleDiagnostics& d) override { result_->diagnostics.push_back(d); }

 private:
  TrackResult* result_;
};

}  // namespace

void take_stated_gyro_range(double stated_rad_s, TrackOptions* options) {
  for (core::real* range : {&options->eskf.gate.gyro_full_scale_rad_s, &options->paper.gate.gyro_full_scale_rad_s})
    if (*range < 0 && stated_rad_s > 0) *range = core::real(stated_rad_s);
}

TrackResult track(size_t count, const SampleAt& sample_at, const TrackOptions& options) {
  TrackResult result;
  CollectSink sink(&result, count, options.record_diagnostics);
  StreamTracker tracker(options, &sink);
  if (!tracker.error().empty()) {
    result.error = tracker.error();
    return result;
  }
  core::ImuSample s;
  for (size_t i = 0; i < count; ++i) {
    sample_at(i, &s);
    tracker.push(s);
    if (options.progress && (i + 1) % kProgressEvery == 0) options.progress(i + 1, count);
  }
  if (options.progress) options.progress(count, count);
  tracker.finish();
  result.summary = tracker.summary();
  return result;
}

TrackResult track(const std::vector<core::ImuSample>& samples, const TrackOptions& options) {
  return track(samples.size(), [&samples](size_t i, core::ImuSample* s) { *s = samples[i]; }, options);
}

}  // namespace footnav::pipeline
