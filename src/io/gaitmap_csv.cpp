// FAU MaD Lab gaitmap example data (gaitmap-csv): two header rows, "sensor" (left_sensor /
// right_sensor) and "axis" (acc_x..acc_z in m/s^2, gyr_x..gyr_z in deg/s), then an index
// column and the data. The index is a sample number at 204.8 Hz in imu_sample.csv (the
// NilsPod rate of the example) but seconds in the stair files: consecutive integers mean
// sample numbers, anything else is taken as seconds.
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "readers.hpp"
#include "table_reader.hpp"

namespace footnav::io::detail {

namespace {
constexpr double kGaitmapRate_hz = 204.8;
}

Result<Recording> read_gaitmap_csv(const std::string& path, const std::string& sensor_in, const SampleStream* stream) {
  const std::string sensor = sensor_in.empty() ? "left_sensor" : sensor_in;
  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  constexpr const char* hint = "two header rows 'sensor,left_sensor,...' and 'axis,acc_x,...'";
  if (auto e = check_text(path, data, hint)) return *e;
  LineReader lines(data);
  Line l1, l2;
  if (!lines.next(l1) || !lines.next(l2))
    return IoError{path, 1, 0, std::string("missing the second header row, expected ") + hint};
  std::vector<std::string_view> sensors, axes;
  split(l1.text, ',', sensors);
  split(l2.text, ',', axes);
  if (sensors.size() != axes.size())
    return IoError{path, 2, 0, "the two header rows have different numbers of fields"};

  TableSpec spec;
  spec.delimiter = ',';
  spec.time.index = 0;
  bool sensor_seen = false;
  for (size_t i = 1; i < sensors.size(); ++i) {
    spec.names.push_back(std::string(trim(sensors[i])) + "/" + std::string(trim(axes[i])));
    if (trim(sensors[i]) != sensor) continue;
    sensor_seen = true;
    const std::string_view a = trim(axes[i]);
    if (a.size() != 5 || a[3] != '_' || a[4] < 'x' || a[4] > 'z') continue;
    const int k = a[4] - 'x';
    if (a.substr(0, 3) == "acc") spec.accel[k] = {int(i), 1, -1};
    if (a.substr(0, 3) == "gyr") spec.gyro[k] = {int(i), core::kDegToRad, -1};
  }
  spec.names.insert(spec.names.begin(), "index");
  if (!sensor_seen)
    return IoError{path, 1, 0, "no columns of sensor '" + sensor +
                                   "', expected left_sensor or right_sensor"};
  for (int k = 0; k < 3; ++k)
    if (spec.accel[k].index < 0 || spec.gyro[k].index < 0)
      return IoError{path, 2, 0,
                     "sensor '" + sensor + "' lacks acc_" + char('x' + k) + " or gyr_" +
                         char('x' + k)};

  // Sample numbers or seconds? Look at the first rows' index.
  std::vector<double> idx;
  Line l;
  std::vector<std::string_view> f;
  while (idx.size() < 3 && lines.next(l)) {
    split(l.text, ',', f);
    double v;
    if (!f.empty() && parse_double(f[0], v)) idx.push_back(v);
  }
  bool sample_numbers = idx.size() >= 2;
  for (size_t i = 0; i < idx.size(); ++i)
    if (idx[i] != std::floor(idx[i]) || (i > 0 && idx[i] - idx[i - 1] != 1)) sample_numbers = false;
  RecordingBuilder b(path, "gaitmap-csv", stream, &file.value());
  if (sample_numbers) {
    spec.time.scale = 1 / kGaitmapRate_hz;
    b.set_nominal_rate(kGaitmapRate_hz);
  }
  return read_table(data, 2, spec, b);
}

}  // namespace footnav::io::detail
