// The gait section of the report: the strides of pipeline::track with TrackOptions::gait, as
// plots of the parameters over the walk, stance and swing bars, histograms of stride length and
// stride time, the mean, SD and CV per bout and for the walk (pipeline::summarize_gait), and one
// table row per stride. All of it inside <section id="gait-section" data-strides="N">.
#pragma once

#include <string>

#include "footnav/pipeline/track.hpp"

namespace footnav::report {

/// The section as HTML (its <h2> `title` included); a walk without strides gets the section
/// saying so. Every id in it starts with `prefix` (two feet on one page: "left-", "right-").
std::string gait_section_html(const pipeline::TrackResult& result, const std::string& prefix = "",
                              const std::string& title = "Gait");

}  // namespace footnav::report
