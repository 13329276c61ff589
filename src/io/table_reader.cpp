#include "table_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace footnav::io::detail {

RecordingBuilder::RecordingBuilder(std::string path, std::string format,
                                   const SampleStream* stream, const FileData* source)
    : path_(std::move(path)), stream_(stream), source_(source) {
  rec_.format = std::move(format);
}

std::optional<IoError> RecordingBuilder::add(const core::ImuSample& s, size_t line, size_t column) {
  if (count_ > 0) {
    const double prev = last_t_s_;
    if (s.t_s < prev) {
      char buf[128];
      std::snprintf(buf, sizeof buf,
                    "time goes backwards: %.9g s after %.9g s, expected non-decreasing time",
                    s.t_s, prev);
      return IoError{path_, line, column, buf};
    }
    const double dt = s.t_s - prev;
    if (dt == 0) ++rec_.stats.repeated_timestamps;
    rec_.stats.max_dt_s = std::max(rec_.stats.max_dt_s, dt);
    if (rate_decided_) {
      if (gap_limit_s_ > 0 && dt > gap_limit_s_) ++rec_.stats.gaps;
    } else if (dt > 0) {
      early_dt_.push_back(dt);
      if (early_dt_.size() >= kRateIntervals) decide_rate();
    }
  }
  if (accel_range_ > 0 || gyro_range_ > 0) {
    bool sat = false;
    for (int i = 0; i < 3; ++i) {
      if (accel_range_ > 0 && std::abs(s.accel_b[i]) >= 0.999 * accel_range_) sat = true;
      if (gyro_range_ > 0 && std::abs(s.gyro_b[i]) >= 0.999 * gyro_range_) sat = true;
    }
    if (sat) ++rec_.stats.saturated_samples;
  }
  rec_.samples.push_back(s);
  last_t_s_ = s.t_s;
  ++count_;
  return std::nullopt;
}

void RecordingBuilder::decide_rate() {
  rate_decided_ = true;
  if (!(rec_.nominal_rate_hz > 0) && !early_dt_.empty()) {
    std::vector<double> dts = early_dt_;
    auto mid = dts.begin() + std::ptrdiff_t((dts.size() - 1) / 2);  // lower median
    std::nth_element(dts.begin(), mid, dts.end());
    if (*mid > 0) rec_.nominal_rate_hz = 1.0 / *mid;
  }
  if (rec_.nominal_rate_hz > 0) {
    gap_limit_s_ = 1.5 / rec_.nominal_rate_hz;
    for (double dt : early_dt_)
      if (dt > gap_limit_s_) ++rec_.stats.gaps;
  }
  early_dt_.clear();
  early_dt_.shrink_to_fit();
}

void RecordingBuilder::flush(const char* scan_pos) {
  if (!rec_.samples.empty()) {
    if (!started_ && stream_->on_start) {
      Recording start;
      start.format = rec_.format;
      start.nominal_rate_hz = rec_.nominal_rate_hz;
      start.has_mag = rec_.has_mag;
      start.gyro_range_rad_s = rec_.gyro_range_rad_s;
      stream_->on_start(start);
    }
    started_ = true;
    stream_->on_samples(rec_.samples.data(), rec_.samples.size());
  }
  rec_.samples.clear();
  if (source_ != nullptr && scan_pos != nullptr) source_->release_before(scan_pos);
}

void RecordingBuilder::warn(size_t line, const std::string& what) {
  rec_.stats.warnings.push_back(IoError{path_, line, 0, what}.to_string());
}

void RecordingBuilder::drop_line(size_t line, const std::string& why) {
  ++rec_.stats.dropped_lines;
  warn(line, "line dropped: " + why);
}

void RecordingBuilder::drop_cut_off_line(size_t line, const std::string& why) {
  drop_line(line, cut_off_line_message(why));
}

Result<Recording> RecordingBuilder::finish() {
  if (count_ == 0)
    return IoError{path_, last_line_, 0, "no data rows (header only?), expected at least one sample"};
  if (!rate_decided_) decide_rate();
  if (stream_ != nullptr) flush(nullptr);
  return std::move(rec_);
}

std::string cut_off_line_message(const std::string& why) {
  std::string s = "no line end after the last line (file cut off mid-write?): its sample is not tracked";
  if (!why.empty()) s += " (" + why + ")";
  return s;
}

std::optional<IoError> check_text(const std::string& path, std::string_view data,
                                  std::string_view expected) {
  if (is_blank(data))
    return IoError{path, 0, 0, "empty file, expected " + std::string(expected)};
  if (looks_binary(data))
    return IoError{path, 1, 0, "binary data, expected a text table: " + std::string(expected)};
  return std::nullopt;
}

namespace {

std::string column_label(const TableSpec& spec, int index) {
  std::string s = "field " + std::to_string(index + 1);
  if (index >= 0 && size_t(index) < spec.names.size() && !spec.names[size_t(index)].empty())
    s += " (" + spec.names[size_t(index)] + ")";
  return s;
}

int max_index(const TableSpec& spec) {
  int m = std::max(spec.time.index, spec.time.valid_index);
  for (const auto* g : {spec.accel, spec.gyro, spec.mag})
    for (int i = 0; i < 3; ++i) m = std::max({m, g[i].index, g[i].valid_index});
  return m;
}

/// The common case in one pass: every wanted field a plain number. Walks the line once with
/// from_chars (no splitting, no trimming); anything unusual returns false and the caller
/// takes the careful path, which also words the error.
bool fast_row(std::string_view line, char delim, int needed, const std::vector<char>& wanted,
              double* out) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (int i = 0; i < needed; ++i) {
    if (wanted[size_t(i)]) {
      if (p < end && *p == '+') ++p;
      const auto r = std::from_chars(p, end, out[i]);
      if (r.ec != std::errc()) return false;
      p = r.ptr;
      if (i + 1 < needed) {
        if (p >= end || *p != delim) return false;
        ++p;
      } else if (p < end && *p != delim) {
        return false;
      }
    } else if (i + 1 < needed) {
      const void* d = std::memchr(p, delim, size_t(end - p));
      if (d == nullptr) return false;
      p = static_cast<const char*>(d) + 1;
    }
  }
  return true;
}

/// 1-based character column where field `index` starts.
size_t field_column(std::string_view line, char delim, int index) {
  size_t pos = 0;
  for (int i = 0; i < index; ++i) {
    const size_t d = line.find(delim, pos);
    if (d == std::string_view::npos) return 0;
    pos = d + 1;
  }
  return pos + 1;
}

}  // namespace

Result<Recording> read_table(std::string_view data, size_t header_lines, const TableSpec& spec,
                             RecordingBuilder& b) {
  const int needed = max_index(spec) + 1;
  const bool has_mag = spec.mag[0].index >= 0;
  b.set_has_mag(has_mag);
  // A rough count of rows so the vector grows once (streamed: nothing is kept).
  if (!b.streamed()) b.reserve(size_t(std::count(data.begin(), data.end(), '\n')) + 1);

  LineReader lines(data);
  Line line;
  std::vector<std::string_view> f;
  f.reserve(64);
  size_t row = 0;

  // Which fields the fast path must parse, and whether it may be used at all.
  std::vector<char> wanted(size_t(std::max(needed, 1)), 0);
  bool fast_ok = spec.delimiter != 0 && spec.row_tag.empty() && !spec.empty_field_is_nan &&
                 spec.time.index >= 0;
  auto want = [&](const ColumnPick& c) {
    if (c.index >= 0) wanted[size_t(c.index)] = 1;
    if (c.valid_index >= 0) fast_ok = false;
  };
  want(spec.time);
  for (int i = 0; i < 3; ++i) {
    want(spec.accel[i]);
    want(spec.gyro[i]);
    if (has_mag) want(spec.mag[i]);
  }
  std::vector<double> vals(wanted.size());

  while (lines.next(line)) {
    if (line.number <= header_lines) continue;
    const std::string_view text = line.text;
    if (!line.terminated && !is_blank(text) && !(spec.hash_comments && trim(text).front() == '#')) {
      bool data_row = true;
      if (!spec.row_tag.empty()) {
        if (spec.delimiter == 0)
          split_ws(text, f, 2);
        else
          split(text, spec.delimiter, f, 2);
        // Cut inside the tag counts too: the first field is then a prefix of it.
        data_row = !f.empty() && spec.row_tag.substr(0, trim(f[0]).size()) == trim(f[0]);
      }
      if (data_row) b.drop_cut_off_line(line.number);
      continue;
    }
    if (fast_ok && !text.empty() && fast_row(text, spec.delimiter, needed, wanted, vals.data())) {
      core::ImuSample s;
      s.t_s = vals[size_t(spec.time.index)] * spec.time.scale;
      size_t nan_count = 0;
      auto pick = [&](const ColumnPick& c) {
        const double v = vals[size_t(c.index)];
        nan_count += std::isnan(v);
        return v * c.scale;
      };
      if (std::isfinite(s.t_s)) {
        s.accel_b = {pick(spec.accel[0]), pick(spec.accel[1]), pick(spec.accel[2])};
        s.gyro_b = {pick(spec.gyro[0]), pick(spec.gyro[1]), pick(spec.gyro[2])};
        if (has_mag) {
          s.mag_b = {pick(spec.mag[0]), pick(spec.mag[1]), pick(spec.mag[2])};
          s.has_mag = true;
        }
        b.count_nan(nan_count);
        if (auto e = b.add(s, line.number, field_column(text, spec.delimiter, spec.time.index)))
          return *e;
        b.maybe_flush(text.data());
        ++row;
        continue;
      }
    }
    if (is_blank(text)) continue;
    if (spec.hash_comments && trim(text).front() == '#') continue;
    if (spec.delimiter == 0)
      split_ws(text, f, size_t(needed) + 1);
    else
      split(text, spec.delimiter, f, size_t(needed) + 1);  // a huge line: no field list of it
    if (!spec.row_tag.empty() && (f.empty() || trim(f[0]) != spec.row_tag)) continue;

    // A bad row is an error (a last line without line end was dropped above).
    auto bad = [&](size_t column, const std::string& what) -> std::optional<IoError> {
      return IoError{b.path(), line.number, column, what};
    };
    auto col_of = [&](int i) { return size_t(f[size_t(i)].data() - text.data()) + 1; };

    if (int(f.size()) < needed) {
      // Name the first column that is missing.
      int missing = int(f.size());
      std::string what = "missing " + column_label(spec, missing) + ": found " +
                         std::to_string(f.size()) + " fields, expected at least " +
                         std::to_string(needed);
      if (auto e = bad(text.size() + 1, what)) return *e;
      continue;
    }

    size_t nan_count = 0;
    std::optional<IoError> err;
    auto get = [&](const ColumnPick& p, double& out) -> bool {
      if (p.index < 0) {
        out = std::nan("");
        return true;
      }
      const std::string_view field = f[size_t(p.index)];
      if (spec.empty_field_is_nan && is_blank(field)) {
        out = std::nan("");
        ++nan_count;
        return true;
      }
      double v;
      if (!parse_double(field, v)) {
        const std::string what = "non-numeric " + column_label(spec, p.index) + " " +
                                 quote_field(field) + ", expected a number";
        err = bad(col_of(p.index), what);
        return false;
      }
      if (p.valid_index >= 0) {
        double flag;
        if (parse_double(f[size_t(p.valid_index)], flag) && flag == 0) v = std::nan("");
      }
      if (std::isnan(v)) ++nan_count;
      out = v * p.scale;
      return true;
    };

    core::ImuSample s;
    double t = 0;
    if (spec.time.index >= 0) {
      if (!get(spec.time, t)) {
        if (err) return *err;
        continue;
      }
      if (!std::isfinite(t)) {
        b.drop_line(line.number, "time field is not a finite number");
        continue;
      }
    } else {
      t = double(row) / spec.rate_hz;
    }
    s.t_s = t;
    double v[9];
    bool ok = true;
    for (int i = 0; i < 3 && ok; ++i) ok = get(spec.accel[i], v[i]);
    for (int i = 0; i < 3 && ok; ++i) ok = get(spec.gyro[i], v[3 + i]);
    for (int i = 0; i < 3 && ok && has_mag; ++i) ok = get(spec.mag[i], v[6 + i]);
    if (!ok) {
      if (err) return *err;
      continue;
    }
    s.accel_b = {v[0], v[1], v[2]};
    s.gyro_b = {v[3], v[4], v[5]};
    if (has_mag) {
      s.mag_b = {v[6], v[7], v[8]};
      s.has_mag = true;
    }
    b.count_nan(nan_count);
    if (auto e = b.add(s, line.number, spec.time.index >= 0 ? col_of(spec.time.index) : 1))
      return *e;
    b.maybe_flush(text.data());
    ++row;
  }
  b.set_last_line(line.number);
  return b.finish();
}

}  // namespace footnav::io::detail
