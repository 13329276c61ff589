// The summary of a tracked recording as JSON: the document of `footnav track --summary` (less
// its input block) and Python's TrackResult.summary, from one writer.
#pragma once

#include <nlohmann/json.hpp>

#include "footnav/pipeline/track.hpp"

namespace footnav::pipeline {

/// Every fault counter by name: the same keys for every method.
nlohmann::json faults_json(const core::TrackerFaults& faults);

nlohmann::json summary_json(const Summary& summary);

}  // namespace footnav::pipeline
