// Pairs each step of a stream with the stride of the same swing. Both come in order but from
// different rules (the tracker's step ends in the settled stance, the gait analysis' stride ic_after_s
// after the stance flag), so either may come first: each waits for the other, and one whose
// partner cannot come any more (the swing was no step, or no stride) goes on alone.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>

#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/tracker/sample.hpp"

namespace footnav::pipeline {

class StepStrideJoin {
 public:
  /// Called once per step, in order, with its stride or nullptr.
  using Emit = std::function<void(const core::StepEvent&, const core::MeasuredStride*)>;
  explicit StepStrideJoin(Emit emit) : emit_(std::move(emit)) {}

  void step(const core::StepEvent& step);
  void stride(const core::MeasuredStride& stride);
  /// The stream's final pose of sample `index` came: what waits too long goes on alone.
  void pose(uint64_t index);
  /// The end of the stream: every step left goes on without a stride.
  void finish();

 private:
  /// Samples after its end a step waits for its stride, and a stride for its step.
  static constexpr uint64_t kWaitSamples = 2048;
  void drain();

  Emit emit_;
  std::deque<core::StepEvent> steps_;
  std::deque<core::MeasuredStride> strides_;
};

}  // namespace footnav::pipeline
