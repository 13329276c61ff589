#include "gait.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <string>

#include "footnav/io/strides_csv.hpp"
#include "footnav/pipeline/gait_summary.hpp"

namespace footnav::python {

namespace {

/// The column names of core::visit_stride, in order.
std::vector<std::string> stride_names() {
  std::vector<std::string> names;
  core::visit_stride(core::GaitStride{}, core::StrideParameters{},
                     [&names](const char* name, double) { names.emplace_back(name); });
  return names;
}

}  // namespace

py::dict stride_columns(const std::vector<core::MeasuredStride>& strides) {
  const std::vector<std::string> names = stride_names();
  std::vector<std::vector<double>> values(names.size());
  for (auto& v : values) v.reserve(strides.size());
  for (const core::MeasuredStride& s : strides) {
    size_t k = 0;
    core::visit_stride(s.events, s.parameters, [&values, &k](const char*, double v) { values[k++].push_back(v); });
  }
  py::dict out;
  for (size_t k = 0; k < names.size(); ++k) {
    const py::ssize_t n = py::ssize_t(strides.size());
    if (io::is_integer_stride_column(names[k])) {
      py::array_t<int64_t> a{n};
      int64_t* p = a.mutable_data();
      for (double v : values[k]) *p++ = int64_t(v);
      out[py::str(names[k])] = std::move(a);
    } else {
      py::array_t<double> a{n};
      double* p = a.mutable_data();
      for (double v : values[k]) *p++ = std::isfinite(v) ? v : NAN;
      out[py::str(names[k])] = std::move(a);
    }
  }
  return out;
}

py::dict stride_row(const core::MeasuredStride& stride) {
  py::dict row;
  core::visit_stride(stride.events, stride.parameters, [&row](const char* name, double v) {
    if (io::is_integer_stride_column(name))
      row[py::str(name)] = int64_t(v);
    else
      row[py::str(name)] = std::isfinite(v) ? v : NAN;
  });
  return row;
}

py::dict gait_dict(const std::vector<core::MeasuredStride>& strides) {
  py::dict out = stride_columns(strides);
  // The summaries as `footnav gait --json` writes them, through the same writer.
  const nlohmann::json doc = pipeline::gait_json(strides);
  const py::object loads = py::module_::import("json").attr("loads");
  out["bouts"] = loads(doc["bouts"].dump());
  out["walk"] = loads(doc["walk"].dump());
  return out;
}

void GaitStream::analyse(const core::ImuSample& sample, const core::Pose& pose,
                         std::vector<core::MeasuredStride>* ended) {
  if (analyzer_.update(sample, pose)) ended->push_back(analyzer_.stride());
}

void GaitStream::take(const core::ImuSample& sample, const core::TrackerOutput& out,
                      std::vector<core::MeasuredStride>* ended) {
  pending_.push(out, sample);
  pending_.pop_final([this, ended](uint64_t, const core::Pose& pose, const core::ImuSample& s) { analyse(s, pose, ended); });
}

void GaitStream::finish(std::vector<core::MeasuredStride>* ended) {
  pending_.pop_all([this, ended](uint64_t, const core::Pose& pose, const core::ImuSample& s) { analyse(s, pose, ended); });
}

void GaitStream::reset() {
  analyzer_.reset();
  pending_.clear();
}

}  // namespace footnav::python
