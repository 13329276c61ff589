#include "footnav/io/strides_csv.hpp"

#include <cmath>
#include <string_view>

namespace footnav::io {

bool is_integer_stride_column(std::string_view name) {
  return name == "stride" || name == "bout" || name == "turn_pivot" || (name.size() > 7 && name.substr(name.size() - 7) == "_sample");
}

namespace {

/// Counts and sample indices as integers, the rest to 1 us, 1 um, 1 urad; nothing for a value
/// the stride does not have.
void write_value(AtomicFileWriter& w, std::string_view name, double v) {
  if (!std::isfinite(v)) return;
  if (is_integer_stride_column(name))
    w.write_uint(uint64_t(v));
  else
    w.write_fixed(v, 6);
}

}  // namespace

std::string stride_csv_header() {
  std::string header;
  core::visit_stride(core::GaitStride{}, core::StrideParameters{}, [&header](const char* name, double) {
    if (!header.empty()) header += ',';
    header += name;
  });
  return header;
}

void write_stride_fields(AtomicFileWriter& w, const core::MeasuredStride* s) {
  const core::MeasuredStride none;
  core::visit_stride(s ? s->events : none.events, s ? s->parameters : none.parameters,
                     [&w, s](const char* name, double v) {
                       w.put(',');
                       if (s != nullptr) write_value(w, name, v);
                     });
}

Result<StridesCsvWriter> StridesCsvWriter::open(const std::string& path) {
  auto opened = AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  opened.value().write(stride_csv_header());
  opened.value().put('\n');
  return StridesCsvWriter(std::move(opened.value()));
}

void StridesCsvWriter::add(const core::MeasuredStride& stride) {
  // write_stride_fields leads every value with a comma: the row's first one is dropped.
  std::string row;
  AtomicFileWriter& w = w_;
  bool first = true;
  core::visit_stride(stride.events, stride.parameters, [&](const char* name, double v) {
    if (!first) w.put(',');
    first = false;
    if (!std::isfinite(v)) return;
    if (is_integer_stride_column(name))
      w.write_uint(uint64_t(v));
    else
      w.write_fixed(v, 6);
  });
  w.put('\n');
}

Status write_strides_csv(const std::string& path, const std::vector<core::MeasuredStride>& strides) {
  auto w = StridesCsvWriter::open(path);
  if (!w) return w.error();
  for (const auto& s : strides) w.value().add(s);
  return w.value().commit();
}

}  // namespace footnav::io
