// The report of two feet tracked together (pipeline/track_pair.hpp): one self-contained HTML
// page with the pair's figures (clock, frame, constraint, separation, steps), the top view of
// both feet and the body, the separation over time, the steps between the feet (per foot mean,
// SD and n, and one row per step), and each foot's own summary, heading, gait segmentation
// and gait section. On load a short script writes what the page holds into
// <pre id="selfcheck"> (landing points per foot, step rows, plots), which the browser test reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "footnav/core/detectors/gait_detector.hpp"
#include "footnav/pipeline/track_pair.hpp"

namespace footnav::report {

/// n, mean and SD (n - 1) of the finite values of one step column; mean and SD NaN when n = 0,
/// SD 0 when n = 1.
struct StepColumnStats {
  int n = 0;
  double mean = pipeline::kNoFigure, sd = pipeline::kNoFigure;
};

/// The pair's figures, as `footnav track --left --right --summary` writes them under "pair".
struct PairFigures {
  bool clock_estimated = false;
  double clock_offset_s = 0, clock_offset_std_s = 0, clock_drift = 0, clock_drift_std = 0;
  int clock_windows = 0;
  bool frame_ready = false;
  double frame_ready_t_s = pipeline::kNoFigure;
  double yaw_right_to_left_deg = 0;
  core::real step_reach_m = 0;  ///< m, in force at the end (0: the frame was not found)
  uint32_t constraint_updates = 0, constraint_rejected = 0;
  core::real max_normalised_separation = 0;  ///< the largest separation / reach left after the constraint
  double max_separation_m = 0;
  size_t steps = 0;
  int straight_steps = 0;
  int crossed_steps = 0;  ///< straight steps with a negative stride width
  /// Index 0: the left foot's steps, 1: the right's, 2: both.
  StepColumnStats step_length_m[3], stride_width_m[3], double_support_s[3];
};

PairFigures pair_figures(const pipeline::PairResult& r);

/// The statistics of one step column over the steps of `foot` (or of both: nullptr).
StepColumnStats step_column_stats(const std::vector<pipeline::PairStep>& steps,
                                  double pipeline::PairStep::*field, const core::Foot* foot);

struct PairReportData {
  std::string title;
  std::string left_path, right_path;
  std::string left_format, right_format;
  std::string method = "paper";
  const pipeline::PairResult* result = nullptr;  ///< with diagnostics and strides for each foot's sections
  core::GaitDetectorSettings gait;               ///< the thresholds the trackers used
  std::vector<std::string> warnings;             ///< from the readers
};

/// The whole page as text.
std::string pair_html_report(const PairReportData& data);

}  // namespace footnav::report
