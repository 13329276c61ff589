// The footnav CSV line by line: header by names, then data lines into samples.
#include "footnav/io/footnav_csv_lines.hpp"

#include <algorithm>
#include <cmath>

#include "text_scan.hpp"

namespace footnav::io {

namespace {

/// Calls f(index, field) for each ','-separated field; stops early when f returns false.
template <class F>
void for_each_field(std::string_view line, F&& f) {
  size_t start = 0;
  for (int i = 0;; ++i) {
    const size_t at = line.find(',', start);
    const std::string_view field =
        line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start);
    if (!f(i, field) || at == std::string_view::npos) return;
    start = at + 1;
  }
}

}  // namespace

bool parse_footnav_csv_comment(std::string_view line, FootnavCsvMetadata* meta, const char** reason) {
  const std::string_view body = detail::trim(detail::trim(line).substr(1));
  constexpr std::string_view rate_key = "nominal_rate_hz=", range_key = "gyro_range_rad_s=";
  double v = 0;
  if (body.substr(0, rate_key.size()) == rate_key) {
    if (detail::parse_double(body.substr(rate_key.size()), v) && v > 0) meta->nominal_rate_hz = v;
  } else if (body.substr(0, range_key.size()) == range_key) {
    if (!detail::parse_double(detail::trim(body.substr(range_key.size())), v) || !(v > 0) || !std::isfinite(v)) {
      *reason = "gyro_range_rad_s must be a positive number (rad/s, the gyro's full scale)";
      return false;
    }
    meta->gyro_range_rad_s = v;
  }
  return true;
}

FootnavCsvLineKind FootnavCsvLineParser::parse_header(std::string_view line, const char** reason) {
  std::array<int, kFootnavCsvColumns.size()> index;
  index.fill(-1);
  for_each_field(line, [&](int i, std::string_view field) {
    const std::string_view name = detail::trim(field);
    for (size_t k = 0; k < index.size(); ++k)
      if (name == kFootnavCsvColumns[k] && index[k] < 0) index[k] = i;
    return true;
  });
  for (size_t k = 0; k < 7; ++k) {
    if (index[k] < 0) {
      *reason = "expected the header 't_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,"
                "gyro_y_radps,gyro_z_radps[,mag_x_uT,mag_y_uT,mag_z_uT]'";
      return FootnavCsvLineKind::bad;
    }
  }
  const int mag = (index[7] >= 0) + (index[8] >= 0) + (index[9] >= 0);
  if (mag != 0 && mag != 3) {
    *reason = "magnetometer columns incomplete: expected all of mag_x_uT, mag_y_uT, mag_z_uT or none";
    return FootnavCsvLineKind::bad;
  }
  index_ = index;
  needed_ = 0;
  for (int i : index_) needed_ = std::max(needed_, i + 1);
  header_seen_ = true;
  return FootnavCsvLineKind::header;
}

FootnavCsvLineKind FootnavCsvLineParser::parse(std::string_view line, core::ImuSample* out,
                                               const char** reason, size_t* column) {
  static const char* unused = nullptr;
  if (reason == nullptr) reason = &unused;
  if (column != nullptr) *column = 0;
  const std::string_view t = detail::trim(line);
  if (t.empty()) return FootnavCsvLineKind::blank;
  if (t.front() == '#')
    return parse_footnav_csv_comment(t, &meta_, reason) ? FootnavCsvLineKind::comment : FootnavCsvLineKind::bad;
  // The header is recognised wherever it comes: a writer that restarts sends it again.
  if (detail::trim(t.substr(0, t.find(','))) == kFootnavCsvColumns[0]) return parse_header(t, reason);
  if (!header_seen_) {
    *reason = "expected the header 't_s,accel_x_mps2,...' before the data";
    return FootnavCsvLineKind::bad;
  }

  double v[kFootnavCsvColumns.size()];
  for (double& x : v) x = std::nan("");
  int fields = 0;
  const char* failed = nullptr;
  for_each_field(line, [&](int i, std::string_view field) {
    fields = i + 1;
    if (i >= needed_) return false;
    for (size_t k = 0; k < index_.size(); ++k) {
      if (index_[k] != i) continue;
      if (!detail::parse_double(field, v[k])) {
        failed = "expected a number";
        if (column != nullptr) *column = size_t(field.data() - line.data()) + 1;
        return false;
      }
    }
    return true;
  });
  if (failed != nullptr) {
    *reason = failed;
    return FootnavCsvLineKind::bad;
  }
  if (fields < needed_) {
    *reason = "missing fields: fewer than the header names";
    return FootnavCsvLineKind::bad;
  }
  if (!std::isfinite(v[0])) {
    *reason = "t_s must be a finite number (s)";
    return FootnavCsvLineKind::bad;
  }
  core::ImuSample s;
  s.t_s = v[0];
  s.accel_b = {core::real(v[1]), core::real(v[2]), core::real(v[3])};
  s.gyro_b = {core::real(v[4]), core::real(v[5]), core::real(v[6])};
  if (has_mag_columns()) {
    s.mag_b = {core::real(v[7]), core::real(v[8]), core::real(v[9])};
    s.has_mag = true;  // a "nan" field is a sensor fault, as the file reader has it
  }
  if (out != nullptr) *out = s;
  return FootnavCsvLineKind::sample;
}

}  // namespace footnav::io
