// The gait events of a tracked recording: core::GaitEventDetector streamed over the samples
// with the tracker's stance flag of each (poses are one per sample), as the device would run it.
#pragma once

#include <vector>

#include "footnav/core/gait/gait_event_detector.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/eval/gait_event_metrics.hpp"

namespace footnav::eval {

/// Every stride the detector emits, in order. `poses` must hold one pose per sample.
std::vector<core::GaitStride> detect_gait_strides(const std::vector<core::ImuSample>& samples,
                                                  const std::vector<core::Pose>& poses,
                                                  const core::GaitEventSettings& settings = {});

/// Their initial and terminal contact times.
GaitEventTimes event_times(const std::vector<core::GaitStride>& strides);

}  // namespace footnav::eval
