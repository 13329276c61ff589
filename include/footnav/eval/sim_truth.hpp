// Errors of an estimate against the simulator's truth (footnav simulate writes both).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "footnav/eval/metrics.hpp"
#include "footnav/eval/trajectory.hpp"

namespace footnav::eval {

struct SimTruthErrors {
  /// Return-to-start error: (last stance - first stance of the estimate) minus (last - first
  /// position of the truth), so a truth that returns to start compares to zero. m.
  double return_x_m = 0, return_y_m = 0, return_2d_m = 0, return_z_m = 0, return_3d_m = 0;
  /// RMSE of the position, truth interpolated to the estimate's times, both trajectories with
  /// their origin at the estimate's first sample time. m.
  double position_rmse_2d_m = 0;
  double position_rmse_3d_m = 0;
  uint32_t steps_detected = 0;
  uint32_t strides_true = 0;
  /// The estimate's change of heading from its first to its last sample minus the truth's
  /// (yaw of Z-Y-X Euler angles, wrapped to +-180): the heading drift, whatever frame each
  /// starts in. deg; NaN unless set by heading_drift_deg().
  double heading_drift_deg = std::numeric_limits<double>::quiet_NaN();
};

double heading_drift_deg(const core::Quat& estimate_first, const core::Quat& estimate_last,
                         const core::Quat& truth_first, const core::Quat& truth_last);

/// `stances` as from stance_positions(); `strides_true` as from the truth's stride column.
SimTruthErrors sim_truth_errors(const Trajectory& estimate, const std::vector<core::Vec3>& stances,
                                uint32_t steps_detected, const Trajectory& truth,
                                uint32_t strides_true);
MetricList to_metric_list(const SimTruthErrors& e);

}  // namespace footnav::eval
