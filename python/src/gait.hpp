// Strides out: the columns of core::visit_stride as numpy arrays, the bout and walk summaries of
// pipeline::gait_json, and the gait analysis of the streaming Tracker on its final poses.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <vector>

#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/tracker/tracker_output.hpp"
#include "footnav/pipeline/pending_poses.hpp"

namespace footnav::python {

namespace py = pybind11;

/// {column: (K,) array} for the strides, one key per name of core::visit_stride, in its order:
/// int64 for the counts and sample indices (io::is_integer_stride_column), float64 for the rest
/// with NaN where a stride has no value (the first stride of a bout has no stride time).
py::dict stride_columns(const std::vector<core::MeasuredStride>& strides);

/// One stride as {column: value}: int for the counts and sample indices, float for the rest.
py::dict stride_row(const core::MeasuredStride& stride);

/// stride_columns() and, under "bouts" and "walk", the summaries of pipeline::gait_json (a list
/// of one dict per bout; the whole walk's dict, or None without strides).
py::dict gait_dict(const std::vector<core::MeasuredStride>& strides);

/// core::GaitAnalyzer on a method tracker's outputs: each sample waits for its final pose (the
/// paper chain's swing poses are provisional until the swing's correction), as in
/// pipeline::StreamTracker, so the strides are those of pipeline::track with gait on.
class GaitStream {
 public:
  explicit GaitStream(const core::GaitSettings& settings = {}) : analyzer_(settings) {}
  /// One pushed sample and the tracker's output for it; appends the strides that became final.
  void take(const core::ImuSample& sample, const core::TrackerOutput& out, std::vector<core::MeasuredStride>* ended);
  /// The end of the input: the poses of a swing that never ended go in as they are.
  void finish(std::vector<core::MeasuredStride>* ended);
  void reset();

 private:
  void analyse(const core::ImuSample& sample, const core::Pose& pose, std::vector<core::MeasuredStride>* ended);

  core::GaitAnalyzer analyzer_;
  pipeline::PendingPoses<core::ImuSample> pending_;
};

}  // namespace footnav::python
