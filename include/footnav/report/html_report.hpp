// The report of one recording: a single self-contained HTML page (styles, data and script
// inline, nothing fetched) with the summary, the error metrics when truth is given, the top
// view, an interactive 3D view (canvas, drag to rotate, wheel to zoom), height, heading, the
// gait segmentation, the per-step table and the gait section (gait_section.hpp: the strides of
// result->strides, tracked with TrackOptions::gait). On load the page checks itself and writes what it
// drew into <pre id="selfcheck"> (step markers, steps in the summary, inked 3D pixels), which
// the browser test reads.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "footnav/core/detectors/gait_detector.hpp"
#include "footnav/eval/metrics.hpp"
#include "footnav/eval/gait_event_metrics.hpp"
#include "footnav/eval/trajectory.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::report {

struct ReportData {
  std::string title;
  std::string recording_path;
  std::string format;
  std::string method = "paper";
  const pipeline::TrackResult* result = nullptr;  ///< with diagnostics for heading and gait, strides for the gait section
  core::GaitDetectorSettings gait;                ///< the thresholds the tracker used
  const eval::Trajectory* truth = nullptr;        ///< in the estimate's frame, or null
  std::string truth_label;                        ///< e.g. the truth file
  const std::vector<core::Vec3>* footprints = nullptr;  ///< measured on the floor, in the estimate's frame, or null
  std::string footprints_label;                   ///< how they were aligned
  const eval::GaitEventTimes* gait_events = nullptr;  ///< annotated contacts (recording's clock), or null
  std::string gait_events_label;                  ///< where they come from
  bool closed_loop_truth = false;                 ///< the walk is known to return to its start
  eval::MetricList metrics;                       ///< errors against the truth
  std::vector<std::string> warnings;              ///< from the reader
  size_t max_points_3d = 20000;                   ///< drawn 3D points at most (decimated)
};

/// A walk whose start and end are this fraction of its path length apart or less is taken to
/// be a loop (summary: "return error"); farther, it is an open walk ("start-to-end distance").
inline constexpr double kClosedLoopFraction = 0.05;

/// True when the summary reports a return error: the truth says the walk is a loop, or its
/// start and end are within kClosedLoopFraction of the path length (of a walk with steps).
bool reads_as_loop(const pipeline::Summary& s, bool closed_loop_truth);

/// True for the methods whose summary has the paper's C1 / C2 segment counts (its detector).
bool has_paper_segments(const pipeline::Summary& s);

/// The whole page as text.
std::string html_report(const ReportData& data);

/// The summary table of one tracked walk (<table id="id" data-steps="N">): samples, duration,
/// steps, distance, final position, return error or start-to-end distance, faults.
std::string summary_table_html(const pipeline::Summary& s, bool closed_loop_truth, const std::string& id);

/// The page's style sheet (the content of its <style>).
std::string_view report_style();

/// The JavaScript of the page (3D view and self-check), inlined at build time.
std::string_view report_script();

}  // namespace footnav::report
