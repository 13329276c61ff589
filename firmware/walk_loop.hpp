// The device's tracking loop, free of the board: every sample pushed through the tracker, each
// step handed on as it becomes final, finish() at the end of the input. The walk image runs it
// on the Cortex-M3 (tracker_report.hpp); the host runs the very same loop for every method of
// the registry (tests/pipeline/contract_test.cpp).
#pragma once

#include <cstdint>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::fw {

/// push(i) pushes sample i and returns the tracker's output; on_step(step) is called with each
/// final step, in order. Returns the last pose.
template <class Tracker, class Push, class OnStep>
core::Pose walk_loop(Tracker& tracker, uint32_t samples, Push&& push, OnStep&& on_step) {
  core::Pose last;
  for (uint32_t i = 0; i < samples; ++i) {
    const auto out = push(i);
    last = out.pose;
    if (out.step_ended) on_step(out.step);
  }
  const auto end = tracker.finish();  // the last step, if it waited for its stance to end
  if (end.step_ended) on_step(end.step);
  return last;
}

}  // namespace footnav::fw
