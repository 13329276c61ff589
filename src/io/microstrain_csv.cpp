// LORD MicroStrain SensorConnect CSV export (microstrain-csv). Every channel is named
// "<device id>:<channel>" in the header; which channels a file holds depends on the
// device set-up, so the reader goes by the names:
//   scaledAccelX..Z (g), scaledGyroX..Z (rad/s), scaledMagX..Z (gauss)   (3DM-GX5 "IMU" data)
//   estCompensatedAccelX..Z (m/s^2, gravity included), estAngularRateX..Z (rad/s), each
//   with a "<channel>:valid" flag column                                   (the "EF" data)
// The scaled channels win when both are present. Time: the "Time" column in seconds
// (nanoseconds when the values are that large: other exports count ns since 1970).
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "readers.hpp"
#include "table_reader.hpp"

namespace footnav::io::detail {

Result<Recording> read_microstrain_csv(const std::string& path, const SampleStream* stream) {
  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  constexpr const char* hint = "a SensorConnect header 'Time,<id>:scaledAccelX,...'";
  if (auto e = check_text(path, data, hint)) return *e;
  LineReader lines(data);
  Line header;
  // SensorConnect may put a few "key,value" lines before the channel header: the header is
  // the first line that names a channel with ':'.
  size_t header_line = 0;
  std::vector<std::string_view> names;
  while (lines.next(header)) {
    split(header.text, ',', names);
    if (names.size() > 3 && header.text.find(':') != std::string_view::npos) {
      header_line = header.number;
      break;
    }
    if (header.number > 20) break;
  }
  if (header_line == 0) return IoError{path, 1, 0, std::string("no channel header, expected ") + hint};

  TableSpec spec;
  spec.delimiter = ',';
  spec.empty_field_is_nan = true;  // channels at different rates leave fields empty
  ColumnPick est_accel[3], est_gyro[3];
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string_view n = trim(names[i]);
    spec.names.emplace_back(n);
    if (n == "Time" || n == "time" || n == "Time (s)") {
      spec.time.index = int(i);
      continue;
    }
    const size_t colon = n.find(':');
    if (colon == std::string_view::npos) continue;
    std::string_view ch = n.substr(colon + 1);
    const bool valid = ch.size() > 6 && ch.substr(ch.size() - 6) == ":valid";
    if (valid) ch = ch.substr(0, ch.size() - 6);
    if (ch.empty()) continue;
    const char axis = ch.back();
    if (axis < 'X' || axis > 'Z') continue;
    const std::string_view base = ch.substr(0, ch.size() - 1);
    const int k = axis - 'X';
    ColumnPick* target = nullptr;
    double scale = 1;
    if (base == "scaledAccel") target = &spec.accel[k], scale = core::kStandardGravity_mps2;
    else if (base == "scaledGyro") target = &spec.gyro[k];
    else if (base == "scaledMag") target = &spec.mag[k], scale = core::kGaussToMicrotesla;
    else if (base == "estCompensatedAccel") target = &est_accel[k];
    else if (base == "estAngularRate") target = &est_gyro[k];
    if (target == nullptr) continue;
    if (valid) {
      target->valid_index = int(i);
    } else {
      target->index = int(i);
      target->scale = scale;
    }
  }
  if (spec.time.index < 0) return IoError{path, header_line, 0, "missing column 'Time'"};
  for (int k = 0; k < 3; ++k) {
    if (spec.accel[k].index < 0) spec.accel[k] = est_accel[k];
    if (spec.gyro[k].index < 0) spec.gyro[k] = est_gyro[k];
    if (spec.accel[k].index < 0 || spec.gyro[k].index < 0)
      return IoError{path, header_line, 0,
                     std::string("missing accelerometer or gyroscope channel for axis ") +
                         char('X' + k) +
                         ", expected scaledAccel/scaledGyro or estCompensatedAccel/estAngularRate"};
  }
  if (spec.mag[0].index < 0 || spec.mag[1].index < 0 || spec.mag[2].index < 0)
    spec.mag[0].index = spec.mag[1].index = spec.mag[2].index = -1;

  // Seconds or nanoseconds: look at the first data row's time.
  Line first;
  while (lines.next(first)) {
    if (is_blank(first.text)) continue;
    std::vector<std::string_view> f;
    split(first.text, ',', f);
    double t0;
    if (size_t(spec.time.index) < f.size() && parse_double(f[size_t(spec.time.index)], t0) &&
        std::abs(t0) > 1e14)
      spec.time.scale = 1e-9;
    break;
  }
  RecordingBuilder b(path, "microstrain-csv", stream, &file.value());
  return read_table(data, header_line, spec, b);
}

}  // namespace footnav::io::detail
