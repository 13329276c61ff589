// Any delimited table of numbers (generic-csv), described by ReadOptions: the field of each
// quantity ("t=0,ax=1,...") and its units. Leading lines whose first field is not a number
// are taken as a header; the delimiter is the first of ',', ';', tab found in the first data
// line, else runs of spaces.
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "readers.hpp"
#include "table_reader.hpp"

namespace footnav::io::detail {

Result<Recording> read_generic_csv(const std::string& path, const ReadOptions& o, const SampleStream* stream) {
  const std::string& where = path;  // option errors name the file they were given for
  if (o.columns.empty())
    return IoError{where, 0, 0, "generic-csv option columns is empty, expected e.g. 't=0,ax=1,ay=2,az=3,gx=4,gy=5,gz=6'"};
  double accel_scale, gyro_scale, mag_scale;
  if (o.accel_unit == "g") accel_scale = core::kStandardGravity_mps2;
  else if (o.accel_unit == "m/s2" || o.accel_unit == "m/s^2") accel_scale = 1;
  else return IoError{where, 0, 0, "generic-csv option accel_unit '" + o.accel_unit + "', expected g or m/s2"};
  if (o.gyro_unit == "deg/s") gyro_scale = core::kDegToRad;
  else if (o.gyro_unit == "rad/s") gyro_scale = 1;
  else return IoError{where, 0, 0, "generic-csv option gyro_unit '" + o.gyro_unit + "', expected deg/s or rad/s"};
  if (o.mag_unit == "gauss" || o.mag_unit == "G") mag_scale = core::kGaussToMicrotesla;
  else if (o.mag_unit == "uT") mag_scale = 1;
  else if (o.mag_unit == "mG") mag_scale = core::kGaussToMicrotesla / 1000;
  else return IoError{where, 0, 0, "generic-csv option mag_unit '" + o.mag_unit + "', expected gauss, uT or mG"};

  TableSpec spec;
  std::vector<std::string_view> items;
  split(o.columns, ',', items);
  for (const std::string_view item_raw : items) {
    const std::string_view item = trim(item_raw);
    const size_t eq = item.find('=');
    double idx;
    if (eq == std::string_view::npos || !parse_double(item.substr(eq + 1), idx) || idx < 0 ||
        idx != std::floor(idx) || idx > 10000)
      return IoError{where, 0, 0, "generic-csv option columns item " + quote_field(item) +
                                      ", expected name=field index, e.g. ax=1"};
    const std::string_view key = trim(item.substr(0, eq));
    const int i = int(idx);
    ColumnPick* p = nullptr;
    double scale = 1;
    if (key == "t") p = &spec.time, scale = o.time_scale;
    else if (key.size() == 2 && key[1] >= 'x' && key[1] <= 'z') {
      const int k = key[1] - 'x';
      if (key[0] == 'a') p = &spec.accel[k], scale = accel_scale;
      if (key[0] == 'g') p = &spec.gyro[k], scale = gyro_scale;
      if (key[0] == 'm') p = &spec.mag[k], scale = mag_scale;
    }
    if (p == nullptr)
      return IoError{where, 0, 0, "generic-csv option unknown columns name '" + std::string(key) +
                                      "', expected t, ax, ay, az, gx, gy, gz, mx, my, mz"};
    *p = {i, scale, -1};
  }
  for (int k = 0; k < 3; ++k)
    if (spec.accel[k].index < 0 || spec.gyro[k].index < 0)
      return IoError{where, 0, 0, "generic-csv option columns must name ax, ay, az, gx, gy and gz"};
  const int mags = (spec.mag[0].index >= 0) + (spec.mag[1].index >= 0) + (spec.mag[2].index >= 0);
  if (mags != 0 && mags != 3) return IoError{where, 0, 0, "generic-csv option columns must name all of mx, my, mz or none"};
  if (spec.time.index < 0) {
    if (!(o.rate_hz > 0))
      return IoError{where, 0, 0, "generic-csv option no time column (t=...) and no rate_hz, expected one of them"};
    spec.rate_hz = o.rate_hz;
  }

  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  if (auto e = check_text(path, data, "a table of numbers")) return *e;
  LineReader lines(data);
  Line l;
  size_t header_lines = 0;
  spec.delimiter = 0;
  while (lines.next(l)) {
    const std::string_view t = trim(l.text);
    if (t.empty() || t.front() == '#') {
      ++header_lines;
      continue;
    }
    const size_t cut = t.find_first_of(",;\t ");
    double v;
    if (!parse_double(t.substr(0, cut), v)) {
      ++header_lines;
      continue;
    }
    for (const char d : {',', ';', '\t'})
      if (t.find(d) != std::string_view::npos) {
        spec.delimiter = d;
        break;
      }
    break;
  }
  spec.hash_comments = true;
  RecordingBuilder b(path, "generic-csv", stream, &file.value());
  if (o.rate_hz > 0) b.set_nominal_rate(o.rate_hz);
  return read_table(data, header_lines, spec, b);
}

}  // namespace footnav::io::detail
