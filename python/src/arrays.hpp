// numpy arrays in: the checks on shapes and values, and the conversion to core::ImuSample.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::python {

namespace py = pybind11;

/// The arrays of a batch of samples, checked, and read in place: float64 C-contiguous input is
/// not copied (other dtypes and layouts are converted once).
/// t (N,) s; accel (N, 3) m/s^2 and gyro (N, 3) rad/s in the body frame; mag (N, 3) uT or
/// None. Throws py::value_error on a wrong shape, on N = 0 and, when check_finite, on the
/// first NaN/Inf of t, accel or gyro (a NaN magnetometer row is a sensor fault the tracker
/// handles: that sample uses the gyro heading and summary["faults"]["nonfinite_mag"] counts it).
/// When `single` is true, the shapes (), (3,) of one sample are accepted too.
class SampleArrays {
 public:
  SampleArrays(py::handle t, py::handle accel, py::handle gyro, py::handle mag, bool check_finite,
               bool single = false);
  size_t size() const { return n_; }
  /// Sample i; no Python object is touched (safe without the GIL).
  void at(size_t i, core::ImuSample* s) const {
    s->t_s = t_[i];
    s->accel_b = {core::real(a_[3 * i]), core::real(a_[3 * i + 1]), core::real(a_[3 * i + 2])};
    s->gyro_b = {core::real(g_[3 * i]), core::real(g_[3 * i + 1]), core::real(g_[3 * i + 2])};
    s->has_mag = m_ != nullptr;
    if (m_ != nullptr) s->mag_b = {core::real(m_[3 * i]), core::real(m_[3 * i + 1]), core::real(m_[3 * i + 2])};
  }

 private:
  py::array_t<double> keep_[4];  ///< owns what t_, a_, g_, m_ point into
  size_t n_ = 0;
  const double* t_ = nullptr;
  const double* a_ = nullptr;
  const double* g_ = nullptr;
  const double* m_ = nullptr;
};

/// The samples as a vector (the streaming Tracker's push).
std::vector<core::ImuSample> samples_from_arrays(py::handle t, py::handle accel, py::handle gyro,
                                                 py::handle mag, bool check_finite,
                                                 bool single = false);

}  // namespace footnav::python
