// The plots of a tracked walk as SVG: top view, height against time with the floors, heading
// (the paper's gyro, compass, fused of Eq. 7, or the ESKF's yaw) and the gait segmentation
// (Eq. 9 to 11, or the ESKF's zero-velocity statistic). Each function
// returns one <svg> element; track_plot_document() is the stand-alone file of `track --plot`.
// Everything is computed from all samples; only the drawn lines are decimated (decimate.hpp).
#pragma once

#include <string>
#include <vector>

#include "footnav/core/detectors/gait_detector.hpp"
#include "footnav/eval/trajectory.hpp"
#include "footnav/eval/gait_event_metrics.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/floors.hpp"

namespace footnav::report {

struct TopViewOptions {
  double width_px = 720, height_px = 560;
  bool axes = true;           ///< grid, ticks, legend, scale bar and north arrow
  bool step_markers = true;   ///< a dot where each step ended (class "step-marker")
  double tolerance_px = 0.4;  ///< px, how far a drawn line may stray from the track
  std::string id = "topview";
};

/// Top view, x east and y north at one scale for both axes, start and end marked.
/// `truth` (may be null) is drawn dashed, already in the estimate's frame; `footprints` (may be
/// null), measured on the floor and in the estimate's frame, as open squares.
std::string top_view_svg(const pipeline::TrackResult& result, const eval::Trajectory* truth,
                         const TopViewOptions& options = {},
                         const std::vector<core::Vec3>* footprints = nullptr);

/// Height against time since the first sample, floors drawn as bands and dashed levels.
std::string height_svg(const pipeline::TrackResult& result, const std::vector<Floor>& floors,
                       const eval::Trajectory* truth, double width_px = 720,
                       double height_px = 260, const std::string& id = "height");

/// Heading in degrees, each series unwrapped (no jump at +-180): the paper's gyro, compass and
/// fused heading, or an ESKF method's filter yaw (needs result.diagnostics).
std::string heading_svg(const pipeline::TrackResult& result, double width_px = 720,
                        double height_px = 260, const std::string& id = "heading");

/// The stance detector's figures on log axes, with the stance intervals shaded, between t_lo_s
/// and t_hi_s (s since the first sample; t_hi_s <= t_lo_s: the whole walk): for the paper's
/// chain a_f^2 and w_f^2 against T_a and T_w (C1, C2), for an ESKF method the zero-velocity
/// statistic T against the threshold in force. A title in the plot says which. `events` (may be
/// null): annotated contacts on the recording's clock, drawn as marks over the plot.
std::string gait_svg(const pipeline::TrackResult& result, const core::GaitDetectorSettings& gait,
                     double t_lo_s, double t_hi_s, double width_px = 720, double height_px = 340,
                     const std::string& id = "gait", const eval::GaitEventTimes* events = nullptr);

/// The stance positions (stance 0 = first pose, then each step's end).
std::vector<core::Vec3> stances(const pipeline::TrackResult& result);

/// Floors of the walk from its stances (empty when the walk stays on one level).
std::vector<Floor> floors_of(const pipeline::TrackResult& result, const FloorSettings& s = {});

/// The stand-alone SVG document of `footnav track --plot`: the top view and, when the walk
/// changes height, the height profile with the floors below it.
std::string track_plot_document(const pipeline::TrackResult& result, const std::string& title);

}  // namespace footnav::report
