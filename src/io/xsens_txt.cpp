// Xsens MT Manager text export as in the IPOL step-counting data (xsens-txt): line 1
// "Acquisition frequency: 100 Hz", line 2 a tab-separated header (PacketCounter, Acc_X..Z
// in m/s^2, Gyr_X..Z in rad/s, optional Mag_X..Z in Xsens units: normalised to the field
// at calibration). Time = PacketCounter / rate, so lost packets show as gaps.
#include <cmath>

#include "readers.hpp"
#include "table_reader.hpp"

namespace footnav::io::detail {

namespace {
// Xsens magnetometer output is "arbitrary units, normalised to the Earth's field" (MT
// manual); 1 a.u. is taken as 50 uT, a mid-latitude field, so magnitudes are plausible.
// Only the direction is exact.
constexpr double kXsensMagUnit_uT = 50;
}

Result<Recording> read_xsens_txt(const std::string& path, const SampleStream* stream) {
  auto file = read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  constexpr const char* hint = "'Acquisition frequency: <rate> Hz' then a tab-separated header";
  if (auto e = check_text(path, data, hint)) return *e;
  LineReader lines(data);
  Line l1, l2;
  lines.next(l1);
  constexpr std::string_view key = "Acquisition frequency:";
  const std::string_view t1 = trim(l1.text);
  double rate = 0;
  if (t1.substr(0, key.size()) != key)
    return IoError{path, 1, 1, std::string("expected ") + hint};
  std::string_view num = trim(t1.substr(key.size()));
  if (num.size() > 2 && num.substr(num.size() - 2) == "Hz") num = trim(num.substr(0, num.size() - 2));
  if (!parse_double(num, rate) || !(rate > 0))
    return IoError{path, 1, key.size() + 1,
                   "non-numeric rate " + quote_field(num) + ", expected a number of Hz"};
  if (!lines.next(l2)) return IoError{path, 2, 0, "missing the header line"};
  std::vector<std::string_view> names;
  split(l2.text, '\t', names);
  TableSpec spec;
  spec.delimiter = '\t';
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string_view n = trim(names[i]);
    spec.names.emplace_back(n);
    if (n == "PacketCounter") {
      spec.time = {int(i), 1 / rate, -1};
      continue;
    }
    if (n.size() != 5 || n[3] != '_' || n[4] < 'X' || n[4] > 'Z') continue;
    const int k = n[4] - 'X';
    const std::string_view q = n.substr(0, 3);
    if (q == "Acc") spec.accel[k] = {int(i), 1, -1};
    if (q == "Gyr") spec.gyro[k] = {int(i), 1, -1};
    if (q == "Mag") spec.mag[k] = {int(i), kXsensMagUnit_uT, -1};
  }
  if (spec.time.index < 0) return IoError{path, 2, 0, "missing column 'PacketCounter'"};
  for (int k = 0; k < 3; ++k)
    if (spec.accel[k].index < 0 || spec.gyro[k].index < 0)
      return IoError{path, 2, 0,
                     std::string("missing column Acc_") + char('X' + k) + " or Gyr_" + char('X' + k)};
  if (spec.mag[0].index < 0 || spec.mag[1].index < 0 || spec.mag[2].index < 0)
    spec.mag[0].index = spec.mag[1].index = spec.mag[2].index = -1;
  RecordingBuilder b(path, "xsens-txt", stream, &file.value());
  b.set_nominal_rate(rate);
  return read_table(data, 2, spec, b);
}

}  // namespace footnav::io::detail
