// Truth for a report: the simulator's truth CSV (footnav simulate --truth) or a pyshoe Vicon
// trial (.mat, its `gt`), brought into the estimate's frame for drawing, and its error metrics
// (those of footnav::eval, so a report and `footnav eval` agree).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "footnav/eval/metrics.hpp"
#include "footnav/eval/result.hpp"
#include "footnav/eval/trajectory.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::report {

struct Truth {
  std::string kind;             ///< "simulator" (truth CSV) or "pyshoe-mat"
  eval::Trajectory trajectory;  ///< as read, in the file's own times and origin
  uint32_t strides_true = 0;    ///< simulator: strides of the instrumented foot
};

/// Reads a truth file, by extension: .mat as pyshoe, else the simulator's truth CSV.
eval::Result<Truth> read_truth(const std::string& path);

/// The truth shifted to start where the estimate starts (time and position of the first pose),
/// for drawing over the estimate.
eval::Trajectory truth_for_drawing(const Truth& truth, const std::vector<core::Pose>& poses);

/// The error metrics of the estimate against the truth.
eval::MetricList truth_metrics(const Truth& truth, const pipeline::TrackResult& result);

}  // namespace footnav::report
