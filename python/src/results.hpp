// Results out: poses, steps, summaries and recordings as numpy arrays and dicts.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "footnav/io/recording.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::python {

namespace py = pybind11;

/// One step as a numpy record (the fields of core::StepEvent; vectors as 3 float64).
struct StepRecord {
  uint32_t index;           ///< 1-based step number
  double t_start_s;         ///< s, first moving sample
  double t_end_s;           ///< s, first stance sample after the swing
  uint64_t first_sample;    ///< index of the first moving sample
  uint32_t samples;         ///< samples of the swing
  double p_start_w[3];      ///< m, ENU, foot position at the start of the swing
  double p_end_w[3];        ///< m, ENU, corrected foot position at the end of the swing
  double velocity_error_w[3];  ///< m/s, ENU, velocity at the end of the swing before correction
  double vz_max_mps;        ///< m/s, V_zmax of the paper's Eq. (13)
  double vz_min_mps;        ///< m/s
  int32_t height_class;     ///< +1 up, -1 down, 0 level (Eq. 13)
  double heading_rad;       ///< rad, fused yaw at the end of the step
};

/// Registers the StepRecord dtype; call once from the module's init.
void register_step_dtype();

/// The steps as a structured array (length 0 when there are none).
py::array steps_array(const std::vector<core::StepEvent>& steps);

/// The summary: the fields of `footnav track --summary` (faults with every counter).
py::dict summary_dict(const pipeline::Summary& summary);

/// What footnav.track returns; each array has one row per input sample.
struct PyTrackResult {
  std::string method;
  py::array poses;       ///< (N,) records of core::Pose, the memory the arrays below view
  py::array t;           ///< (N,) s
  py::array position;    ///< (N, 3) m, ENU, p_w
  py::array velocity;    ///< (N, 3) m/s, ENU, v_w
  py::array quaternion;  ///< (N, 4) q_b_to_w, Hamilton, w x y z
  py::array stance;      ///< (N,) bool
  py::array step;        ///< (N,) uint32: steps ended at or before the sample
  py::array steps;       ///< structured, one record per step
  py::dict summary;
  py::object strides = py::none();  ///< the gait_dict() of the strides, when they were analysed
};

/// The arrays are views into one block of core::Pose records that the result owns (no copy
/// of the poses: on an hour at 400 Hz that is 140 MB less memory to fill).
PyTrackResult make_result(const std::string& method, std::vector<core::Pose>&& poses,
                          const std::vector<core::StepEvent>& steps, const pipeline::Summary& summary);

/// What footnav.read returns.
struct PyRecording {
  std::string path;
  std::string format;
  double nominal_rate_hz = 0;
  double gyro_range_rad_s = 0;  ///< rad/s, the gyro's full scale the file states (0: none)
  py::array t;      ///< (N,) s
  py::array accel;  ///< (N, 3) m/s^2, body frame, specific force
  py::array gyro;   ///< (N, 3) rad/s, body frame
  py::object mag;   ///< (N, 3) uT, body frame, or None
  py::dict stats;
};

PyRecording make_recording(const std::string& path, const io::Recording& rec);

}  // namespace footnav::python
