// x-io Technologies CSV exports, by header names such as "Gyroscope X (deg/s)":
// - NGIMU (xio-ngimu-csv): "Time (s)" column, nominally 400 Hz, repeats and gaps in time.
// - x-IMU (ximu-csv): "Packet number" first, no time column: time = row / 256 Hz (x-IMU
//   user manual: calibrated data at 256 Hz).
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "readers.hpp"
#include "table_reader.hpp"

namespace footnav::io::detail {

namespace {

/// Scale of a "(unit)" suffix to SI, 0 when unknown.
double unit_scale(std::string_view unit) {
  if (unit == "g") return core::kStandardGravity_mps2;
  if (unit == "m/s^2" || unit == "m/s2") return 1;
  if (unit == "deg/s" || unit == "dps" || unit == "°/s") return core::kDegToRad;
  if (unit == "rad/s") return 1;
  if (unit == "G" || unit == "gauss" || unit == "Ga") return core::kGaussToMicrotesla;
  if (unit == "uT" || unit == "µT") return 1;
  if (unit == "mG") return core::kGaussToMicrotesla / 1000;
  if (unit == "s") return 1;
  if (unit == "ms") return 1e-3;
  return 0;
}

Result<Recording> read_xio(const std::string& path, bool ximu, const SampleStream* stream) {
  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  const char* hint = ximu ? "an x-IMU header 'Packet number,Gyroscope X (deg/s),...'"
                          : "an NGIMU header 'Time (s),Gyroscope X (deg/s),...'";
  if (auto e = check_text(path, data, hint)) return *e;
  LineReader lines(data);
  Line header;
  lines.next(header);
  std::vector<std::string_view> names;
  split(header.text, ',', names);

  TableSpec spec;
  spec.delimiter = ',';
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string_view n = trim(names[i]);
    spec.names.emplace_back(n);
    std::string_view unit;
    std::string_view base = n;
    const size_t open = n.rfind('(');
    if (open != std::string_view::npos && n.back() == ')') {
      unit = n.substr(open + 1, n.size() - open - 2);
      base = trim(n.substr(0, open));
    }
    ColumnPick* group = nullptr;
    if (base.substr(0, 9) == "Gyroscope") group = spec.gyro;
    else if (base.substr(0, 13) == "Accelerometer") group = spec.accel;
    else if (base.substr(0, 12) == "Magnetometer") group = spec.mag;
    else if (!ximu && base == "Time") {
      spec.time.index = int(i);
      spec.time.scale = unit.empty() ? 1 : unit_scale(unit);
      if (spec.time.scale == 0)
        return IoError{path, 1, 0, "unknown time unit '" + std::string(unit) + "', expected s or ms"};
      continue;
    }
    if (group == nullptr || base.size() < 2) continue;
    const char axis = base.back();
    if (axis < 'X' || axis > 'Z') continue;
    const double scale = unit_scale(unit);
    if (scale == 0)
      return IoError{path, 1, 0,
                     "unknown unit '" + std::string(unit) + "' in column '" + std::string(n) + "'"};
    group[axis - 'X'] = ColumnPick{int(i), scale, -1};
  }
  for (int k = 0; k < 3; ++k) {
    if (spec.gyro[k].index < 0 || spec.accel[k].index < 0)
      return IoError{path, 1, 0,
                     std::string("missing gyroscope or accelerometer column for axis ") +
                         char('X' + k) + ", expected " + hint};
  }
  const int mags = (spec.mag[0].index >= 0) + (spec.mag[1].index >= 0) + (spec.mag[2].index >= 0);
  if (mags != 3) spec.mag[0].index = spec.mag[1].index = spec.mag[2].index = -1;

  RecordingBuilder b(path, ximu ? "ximu-csv" : "xio-ngimu-csv", stream, &file.value());
  if (ximu) {
    spec.rate_hz = 256;
    b.set_nominal_rate(256);
  } else {
    if (spec.time.index < 0)
      return IoError{path, 1, 0, std::string("missing column 'Time (s)', expected ") + hint};
    // NGIMU datasheet: accelerometer +/-16 g, gyroscope +/-2000 deg/s.
    b.set_range(16 * core::kStandardGravity_mps2, 2000 * core::kDegToRad);
  }
  return read_table(data, 1, spec, b);
}

}  // namespace

Result<Recording> read_xio_ngimu_csv(const std::string& path, const SampleStream* stream) {
  return read_xio(path, false, stream);
}
Result<Recording> read_ximu_csv(const std::string& path, const SampleStream* stream) {
  return read_xio(path, true, stream);
}

}  // namespace footnav::io::detail
