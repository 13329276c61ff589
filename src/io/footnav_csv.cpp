// footnav's own recording CSV: reader (by header names) and writer.
#include "footnav/io/footnav_csv.hpp"

#include <array>

#include "footnav/io/atomic_file.hpp"
#include "footnav/io/footnav_csv_lines.hpp"
#include "table_reader.hpp"

namespace footnav::io {

namespace {

constexpr const auto& kColumns = kFootnavCsvColumns;

constexpr std::string_view kHeaderHint =
    "a header line 't_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,"
    "gyro_z_radps[,mag_x_uT,mag_y_uT,mag_z_uT]'";

}  // namespace

Result<Recording> read_footnav_csv(const std::string& path) { return read_footnav_csv(path, nullptr); }

Result<Recording> read_footnav_csv(const std::string& path, const SampleStream* stream) {
  auto file = detail::read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  if (auto e = detail::check_text(path, data, kHeaderHint)) return *e;

  detail::RecordingBuilder builder(path, "footnav-csv", stream, &file.value());
  detail::LineReader lines(data);
  detail::Line line;
  size_t header_line = 0;
  std::vector<std::string_view> names;
  while (lines.next(line)) {
    const std::string_view t = detail::trim(line.text);
    if (t.empty()) continue;
    if (t.front() == '#') {  // "# key=value" metadata before the header
      FootnavCsvMetadata meta;
      const char* reason = "";
      if (!parse_footnav_csv_comment(t, &meta, &reason)) return IoError{path, line.number, 0, reason};
      if (meta.nominal_rate_hz > 0) builder.set_nominal_rate(meta.nominal_rate_hz);
      if (meta.gyro_range_rad_s > 0) {
        builder.set_stated_gyro_range(meta.gyro_range_rad_s);
        builder.set_range(0, meta.gyro_range_rad_s);
      }
      continue;
    }
    header_line = line.number;
    detail::split(line.text, ',', names);
    break;
  }
  if (header_line == 0)
    return IoError{path, 0, 0, "only comments, expected " + std::string(kHeaderHint)};

  detail::TableSpec spec;
  spec.delimiter = ',';
  spec.hash_comments = true;
  std::array<int, kColumns.size()> index;
  index.fill(-1);
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string_view n = detail::trim(names[i]);
    spec.names.emplace_back(n);
    for (size_t k = 0; k < kColumns.size(); ++k)
      if (n == kColumns[k] && index[k] < 0) index[k] = int(i);
  }
  for (size_t k = 0; k < 7; ++k)
    if (index[k] < 0)
      return IoError{path, header_line, 0,
                     "missing column '" + std::string(kColumns[k]) + "' in the header, expected " +
                         std::string(kHeaderHint)};
  const int mag_count = (index[7] >= 0) + (index[8] >= 0) + (index[9] >= 0);
  if (mag_count != 0 && mag_count != 3)
    return IoError{path, header_line, 0,
                   "magnetometer columns incomplete: expected all of mag_x_uT, mag_y_uT, mag_z_uT "
                   "or none"};
  spec.time.index = index[0];
  for (int i = 0; i < 3; ++i) {
    spec.accel[i].index = index[size_t(1 + i)];
    spec.gyro[i].index = index[size_t(4 + i)];
    spec.mag[i].index = index[size_t(7 + i)];
  }
  return detail::read_table(data, header_line, spec, builder);
}

Status write_recording_csv(const std::string& path, const std::vector<core::ImuSample>& samples,
                           double nominal_rate_hz, double gyro_range_rad_s) {
  auto opened = path == "-" ? AtomicFileWriter::standard_output() : AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  AtomicFileWriter& w = opened.value();
  bool has_mag = false;
  for (const auto& s : samples) has_mag = has_mag || s.has_mag;
  w.write("# footnav recording csv/1: SI units, body frame, accel is specific force\n");
  if (nominal_rate_hz > 0) {
    w.write("# nominal_rate_hz=");
    w.write_double(nominal_rate_hz);
    w.put('\n');
  }
  if (gyro_range_rad_s > 0) {
    w.write("# gyro_range_rad_s=");
    w.write_double(gyro_range_rad_s);
    w.put('\n');
  }
  w.write("t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps");
  w.write(has_mag ? ",mag_x_uT,mag_y_uT,mag_z_uT\n" : "\n");
  for (const auto& s : samples) {
    w.write_double(s.t_s);
    for (int i = 0; i < 3; ++i) {
      w.put(',');
      w.write_double(double(s.accel_b[i]));
    }
    for (int i = 0; i < 3; ++i) {
      w.put(',');
      w.write_double(double(s.gyro_b[i]));
    }
    if (has_mag) {
      for (int i = 0; i < 3; ++i) {
        w.put(',');
        if (s.has_mag)
          w.write_double(double(s.mag_b[i]));
        else
          w.write("nan");
      }
    }
    w.put('\n');
  }
  return w.commit();
}

}  // namespace footnav::io
