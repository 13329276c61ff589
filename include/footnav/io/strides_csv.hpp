// The strides CSV of `footnav gait --csv` (docs/gait.md): one row per stride, the columns of
// core::visit_stride in order; a value a stride does not have (the first of a bout has no
// stride time) is an empty field. The same columns end each row of the steps CSV of
// `footnav track`, for the step whose swing the stride is.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/error.hpp"

namespace footnav::io {

/// True for the columns that are counts or sample indices (stride, bout, *_sample), written as
/// integers; the others are written to 1 us, 1 um, 1 urad (6 decimals of the SI unit).
bool is_integer_stride_column(std::string_view name);

/// "stride,bout,t_ms_s,...": the column names, without a line end.
std::string stride_csv_header();

/// The stride's values, each preceded by a comma; `stride` null: the same number of empty fields.
void write_stride_fields(AtomicFileWriter& w, const core::MeasuredStride* stride);

class StridesCsvWriter {
 public:
  static Result<StridesCsvWriter> open(const std::string& path);
  void add(const core::MeasuredStride& stride);
  Status commit() { return w_.commit(); }

 private:
  explicit StridesCsvWriter(AtomicFileWriter w) : w_(std::move(w)) {}
  AtomicFileWriter w_;
};

Status write_strides_csv(const std::string& path, const std::vector<core::MeasuredStride>& strides);

}  // namespace footnav::io
