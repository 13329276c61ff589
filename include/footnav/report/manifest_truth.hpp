// A manifest recording's truth, brought into the estimate's frame for drawing: the motion
// capture track (pyshoe's Vicon `gt`, gaitmap's mocap CSV) and the footprints measured on the
// floor (MicroStrain's GCP_meters), and the annotated gait events (Xsens footsteps, gaitmap's
// mocap events) on the recording's clock. Read with footnav::eval's readers and aligned as its
// metrics align them (least-squares yaw and translation), only the other way round: the truth
// moves onto the estimate, so that the estimate is drawn as tracked.
#pragma once

#include <string>
#include <vector>

#include "footnav/core/math/vec3.hpp"
#include "footnav/eval/gait_event_metrics.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/result.hpp"
#include "footnav/eval/trajectory.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/html_report.hpp"

namespace footnav::report {

struct DrawnTruth {
  eval::Trajectory track;              ///< mocap in the estimate's frame and clock, or empty
  std::string track_label;             ///< e.g. "mocap (pyshoe-mat)"
  std::vector<core::Vec3> footprints;  ///< in the estimate's frame (z 0), or empty
  std::string footprints_label;        ///< says how they were aligned
  bool closed_loop = false;            ///< the manifest says the walk returns to its start
  eval::GaitEventTimes gait_events;    ///< annotated contacts on the recording's clock, or empty
  std::string gait_events_label;       ///< where they come from
};

/// Points the report at the truths it has (which must outlive it): the track (its label added to
/// the report's truth label), the footprints, the annotated gait events, the loop.
void draw_truth_on_report(const DrawnTruth& truth, ReportData* data);

/// The drawable truths of `recording`; a truth file that cannot be read is an error naming it.
eval::Result<DrawnTruth> manifest_truth_for_drawing(const eval::RecordingEntry& recording,
                                                    const pipeline::TrackResult& result);

}  // namespace footnav::report
