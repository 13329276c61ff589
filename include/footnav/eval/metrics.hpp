// The error metrics of each kind of truth, as pure functions on plain arrays.
//
// Each returns a small struct; to_metric_list() gives the named values in the fixed order used by
// the JSON and the tables (the names are the manifest evaluation's public vocabulary).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "footnav/core/math/vec3.hpp"
#include "footnav/eval/trajectory.hpp"

namespace footnav::eval {

/// Named metric values in report order. NaN marks a value that could not be computed.
using MetricList = std::vector<std::pair<std::string, double>>;

/// The value named `name`, or null.
const double* find_metric(const MetricList& m, const std::string& name);

/// `closed_loop`: the foot ends where it started.
struct ClosedLoopMetrics {
  double return_error_2d_m = 0;  ///< |final position - start| in x-y (the last pose: every method alike)
  double return_error_3d_m = 0;  ///< the same in 3D
  double path_length_m = 0;      ///< estimate's horizontal path length summed over strides
  double return_error_pct = 0;   ///< 100 * return_error_2d_m / path_length_m (NaN if no path)
};
/// start_w: the first pose; end_w: the last pose, so drift after the last step counts too.
ClosedLoopMetrics closed_loop_metrics(const core::Vec3& start_w, const core::Vec3& end_w, double path_length_m);
MetricList to_metric_list(const ClosedLoopMetrics& m);

/// pyshoe's published Vicon error (ARMSE): both trajectories shifted to start at 0, the estimate
/// turned by pyshoe_heading_alignment(), then mean_k sqrt((ex_k^2 + ey_k^2) / 2).
/// `estimate` and `truth` are sample-synchronous (same index = same time); pairs with a
/// non-finite point are skipped. NaN if no pair is valid.
double pyshoe_armse_2d(const std::vector<core::Vec3>& estimate, const std::vector<core::Vec3>& truth,
                       double min_distance_m = 0.8);

/// Absolute trajectory errors after the least-squares yaw + translation alignment.
struct AteMetrics {
  double ate_2d_m = 0;  ///< sqrt(mean |e_xy|^2)
  double ate_3d_m = 0;  ///< sqrt(mean |e|^2)
};
AteMetrics absolute_trajectory_error(const std::vector<core::Vec3>& estimate,
                                     const std::vector<core::Vec3>& truth);

/// `mocap`: truth positions at their own times (any rate); interpolated to the estimate's times.
/// Both time axes must share the same origin (callers shift them to the recording's start).
struct MocapMetrics {
  double armse_2d_m = 0;
  double ate_2d_m = 0;
  double ate_3d_m = 0;
  uint64_t matched_samples = 0;  ///< estimate samples inside the truth's time span
};
MocapMetrics mocap_metrics(const Trajectory& estimate, const Trajectory& truth);
MetricList to_metric_list(const MocapMetrics& m);

/// The mean over strides of |estimated stride| / |true stride| (horizontal), stride k going from
/// stance k to stance k + 1 in both lists; strides whose true length is under min_true_m (a turn
/// on the spot, a shuffle) or with a non-finite end are left out. NaN if none is left.
double stride_length_ratio(const std::vector<core::Vec3>& estimate_stances,
                           const std::vector<core::Vec3>& true_stances, double min_true_m = 0.2);

/// Footprints measured on the floor (the microstrain-footprints sidecar .mat).
///
/// Handedness: the source's own processing negates the GCP y axis, presumably because it
/// navigates in the sensor's z-down frame, whose x-y seen from above is the mirror image of ENU's.
/// Against footnav's ENU estimates the GCP fit as stored: on recordings 31 and 17 the footprint
/// RMSE is 0.34 m and 0.73 m as stored and 1.31 m and 5.8 m with y negated, while gaitmap's motion
/// capture (left foot left of the right one: right-handed) confirms that the estimates themselves
/// are not mirrored. Hence negate_y = false by default.
struct Footprints {
  std::vector<double> x_m, y_m;             ///< GCP_meters, m
  std::vector<uint32_t> stride_numbers;     ///< GCP_stride_numbers: 0 = start, k = after stride k
  uint32_t strides_true = 0;                ///< numberOfStrides
  bool negate_y = false;                    ///< mirror the GCP before comparing
};

/// `footprints`: footprint_rmse_m is the RMSE of stance k (k = the GCP's stride number) against
/// the GCP, after the least-squares 2D rigid alignment; NaN unless the detected stride count
/// equals strides_true.
struct FootprintMetrics {
  double footprint_rmse_m = 0;
  double stride_length_ratio = 0;  ///< between consecutive footprints; NaN unless the count is exact
  uint32_t strides_detected = 0;
  uint32_t strides_true = 0;
};
FootprintMetrics footprint_metrics(const std::vector<core::Vec3>& stances, const Footprints& gcp);
MetricList to_metric_list(const FootprintMetrics& m);

/// `strides`: the count of the instrumented foot's strides.
struct StrideMetrics {
  uint32_t strides_detected = 0;
  uint32_t strides_true = 0;
};
MetricList to_metric_list(const StrideMetrics& m);

/// `height_direction`: the walk goes up (sign +1) or down (-1).
struct HeightDirectionMetrics {
  double height_change_m = 0;    ///< last stance z minus first
  bool height_direction_ok = false;  ///< sign of the change matches (a zero change never does)
};
HeightDirectionMetrics height_direction_metrics(const std::vector<core::Vec3>& stances, int sign);
MetricList to_metric_list(const HeightDirectionMetrics& m);

}  // namespace footnav::eval
