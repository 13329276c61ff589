// numpy arrays in: the checks on shapes and values, and the conversion to core::ImuSample.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "footnav/core/sample.hpp"

namespace footnav::python {

namespace py = pybind11;

/// t (N,) s; accel (N, 3) m/s^2 and gyro (N, 3) rad/s in the body frame; mag (N, 3) uT or
/// None. Any real dtype and memory layout is accepted (converted to float64). Throws
/// py::value_error on a wrong shape, on N = 0 and, when check_finite, on the first NaN/Inf of
/// t, accel or gyro (a NaN magnetometer row is a sensor fault the tracker handles: that sample
/// uses the gyro heading and summary["faults"]["nonfinite_mag"] counts it).
/// When `single` is true, the shapes (), (3,) of one sample are accepted too.
std::vector<core::ImuSample> samples_from_arrays(py::handle t, py::handle accel, py::handle gyro,
                                                 py::handle mag, bool check_finite,
                                                 bool single = false);

}  // namespace footnav::python
