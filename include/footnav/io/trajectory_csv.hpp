// Outputs of the tracker (docs/formats.md):
//   trajectory: t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,stance,step
//   steps:      index,t_start_s,t_end_s,dx_m,dy_m,dz_m,x_end_m,y_end_m,z_end_m,height_class,heading_rad
//               [then the stride's columns of strides_csv.hpp]
// roll/pitch/yaw are Z-Y-X Euler angles of q_b_to_w (paper Eq. 3).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/error.hpp"

namespace footnav::io {

/// One row per pose; time to 1 ns, positions and velocities to 1 um(/s), angles to 1 urad.
Status write_trajectory_csv(const std::string& path, const std::vector<core::Pose>& poses);

/// The trajectory CSV row by row, for a stream of poses; all or nothing (AtomicFileWriter).
class TrajectoryCsvWriter {
 public:
  static Result<TrajectoryCsvWriter> open(const std::string& path);
  void add(const core::Pose& pose);
  Status commit() { return w_.commit(); }

 private:
  explicit TrajectoryCsvWriter(AtomicFileWriter w) : w_(std::move(w)) {}
  AtomicFileWriter w_;
};

/// The steps CSV row by row; with_strides: each row ends with its stride's columns
/// (strides_csv.hpp), empty for a step without one.
class StepsCsvWriter {
 public:
  static Result<StepsCsvWriter> open(const std::string& path, bool with_strides = false);
  void add(const core::StepEvent& step, const core::MeasuredStride* stride = nullptr);
  Status commit() { return w_.commit(); }

 private:
  StepsCsvWriter(AtomicFileWriter w, bool with_strides) : w_(std::move(w)), with_strides_(with_strides) {}
  AtomicFileWriter w_;
  bool with_strides_ = false;
};

/// Reads a trajectory CSV back; q_b_to_w is rebuilt from roll/pitch/yaw.
Result<std::vector<core::Pose>> read_trajectory_csv(const std::string& path);

/// One row per step; d = p_end_w - p_start_w.
Status write_steps_csv(const std::string& path, const std::vector<core::StepEvent>& steps);

}  // namespace footnav::io
