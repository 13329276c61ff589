// The gait section of the report: the strides of pipeline::track with TrackOptions::gait, as
// plots of the parameters over the walk, stance and swing bars, histograms of stride length and
// stride time, the mean, SD and CV per bout and for the walk (pipeline::summarize_gait), and one
// table row per stride. All of it inside <section id="gait-section" data-strides="N">.
#pragma once

#include <string>

#include "footnav/pipeline/track.hpp"

namespace footnav::report {

/// The section as HTML (its <h2> included); a walk without strides gets the section saying so.
std::string gait_section_html(const pipeline::TrackResult& result);

}  // namespace footnav::report
