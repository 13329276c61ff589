#include "arrays.hpp"

#include <cmath>
#include <string>

namespace footnav::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// h as a C-contiguous float64 array, or a ValueError saying what `name` should have been.
Array as_array(py::handle h, const char* name) {
  if (h.is_none()) throw py::value_error(std::string(name) + ": expected an array, got None");
  // A string would convert to a 0-d array of characters: refuse it up front.
  if (py::isinstance<py::str>(h) || py::isinstance<py::bytes>(h))
    throw py::value_error(std::string(name) + ": expected an array of numbers, got a string");
  const py::array raw = py::array::ensure(h);
  if (!raw) throw py::value_error(std::string(name) + ": expected an array of numbers");
  const char kind = raw.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(std::string(name) + ": expected real numbers, got dtype " +
                          py::cast<std::string>(py::str(raw.dtype())));
  return Array::ensure(raw);
}

/// Checks a vector array against n rows: (n, 3), or (3,) for one sample when single.
Array vectors(py::handle h, const char* name, py::ssize_t n, bool single) {
  Array a = as_array(h, name);
  const bool one = single && a.ndim() == 1 && a.shape(0) == 3 && n == 1;
  if (!one && !(a.ndim() == 2 && a.shape(0) == n && a.shape(1) == 3))
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(n) +
                          ", 3) to match t, got " + shape_text(a));
  return a;
}

void check_finite_values(const Array& a, const char* name, bool rows3) {
  const double* d = a.data();
  const py::ssize_t size = a.size();
  for (py::ssize_t i = 0; i < size; ++i) {
    if (std::isfinite(d[i])) continue;
    const std::string where = rows3 && a.ndim() == 2
                                  ? std::to_string(i / 3) + ", " + std::to_string(i % 3)
                                  : std::to_string(i);
    throw py::value_error(std::string(name) + "[" + where + "] is " + (std::isnan(d[i]) ? "NaN" : "infinite") +
                          "; expected finite values (pass check_finite=False to let the tracker "
                          "skip such samples and count them in summary[\"faults\"])");
  }
}

}  // namespace

SampleArrays::SampleArrays(py::handle t, py::handle accel, py::handle gyro, py::handle mag,
                           bool check_finite, bool single) {
  Array ta = as_array(t, "t");
  if (single && ta.ndim() == 0) ta = Array::ensure(ta.reshape({1}));
  if (ta.ndim() != 1)
    throw py::value_error("t: expected a 1-D array of times (s), got shape " + shape_text(ta));
  const py::ssize_t n = ta.shape(0);
  if (n == 0) throw py::value_error("t: expected at least one sample, got an empty array");
  const Array aa = vectors(accel, "accel", n, single);
  const Array ga = vectors(gyro, "gyro", n, single);
  const bool has_mag = !mag.is_none();
  Array ma;
  if (has_mag) ma = vectors(mag, "mag", n, single);
  if (check_finite) {
    check_finite_values(ta, "t", false);
    check_finite_values(aa, "accel", true);
    check_finite_values(ga, "gyro", true);
  }
  keep_[0] = ta;
  keep_[1] = aa;
  keep_[2] = ga;
  n_ = static_cast<size_t>(n);
  t_ = ta.data();
  a_ = aa.data();
  g_ = ga.data();
  if (has_mag) {
    keep_[3] = ma;
    m_ = ma.data();
  }
}

std::vector<core::ImuSample> samples_from_arrays(py::handle t, py::handle accel, py::handle gyro,
                                                 py::handle mag, bool check_finite, bool single) {
  const SampleArrays arrays(t, accel, gyro, mag, check_finite, single);
  // Filled in one pass (reserve, then push_back): a sized vector would zero the memory first.
  std::vector<core::ImuSample> samples;
  samples.reserve(arrays.size());
  core::ImuSample s;
  for (size_t i = 0; i < arrays.size(); ++i) {
    arrays.at(i, &s);
    samples.push_back(s);
  }
  return samples;
}

}  // namespace footnav::python
