// Keyword arguments <-> the C++ settings structs (docs/python.md, "Settings").
//
// One scheme: a keyword is the C++ field name, and a field of a nested struct is the member
// name and the field name joined by "_": PaperTrackerSettings::gait.accel_threshold_mps2_sq
// is `gait_accel_threshold_mps2_sq`, EskfTrackerSettings::filter.gyro_noise_density is
// `filter_gyro_noise_density`. Which struct applies depends on the method ("paper": the
// PaperTrackerSettings; "eskf*": the EskfTrackerSettings). Defaults are the structs' own.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "footnav/pipeline/track.hpp"

namespace footnav::python {

namespace py = pybind11;

/// Sets the fields of `options` named in `kwargs` for options->method (which must be set).
/// Throws py::value_error naming an unknown keyword, a value of the wrong type or a
/// non-finite number. Besides the struct fields: use_magnetometer, smooth and
/// mag_calibration (a dict {"offset_uT": [3], "scale": [3], "soft_iron": [[3]x3]}).
void apply_settings(const py::dict& kwargs, pipeline::TrackOptions* options);

/// Every keyword `method` accepts with its default value.
py::dict default_settings(const std::string& method);

/// Throws py::value_error unless `method` is one of pipeline::method_names().
void check_method(const std::string& method);

}  // namespace footnav::python
