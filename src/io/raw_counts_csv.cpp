// Raw MPU-6050 / HMC5883L counts, one sample per line: parser, line writer and file reader.
// The decoding itself is the core's (mpu6050.hpp, hmc5883l.hpp, datasheet references there).
#include "footnav/io/raw_counts_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "footnav/core/math/conventions.hpp"
#include "footnav/io/atomic_file.hpp"
#include "table_reader.hpp"
#include "text_scan.hpp"

namespace footnav::io {

namespace {

namespace mpu = core::mpu6050;
namespace hmc = core::hmc5883l;

constexpr size_t kFieldsNoMag = 8;
constexpr size_t kFieldsMag = 11;
constexpr uint64_t kWrap_us = uint64_t(1) << 32;  ///< a uint32 microsecond clock
constexpr uint64_t kMaxTime_us = uint64_t(1) << 53;  ///< exact in a double

constexpr std::array<std::string_view, kFieldsMag> kNames = {
    "t_us", "accel_x", "accel_y", "accel_z", "temp", "gyro_x", "gyro_y", "gyro_z",
    "mag_x", "mag_y", "mag_z"};

/// Splits on ',' into a fixed array; returns the number of fields, or max + 1 if more.
size_t split_fixed(std::string_view line, std::array<std::string_view, kFieldsMag>& out) {
  size_t n = 0, start = 0;
  while (true) {
    const size_t at = line.find(',', start);
    if (n == out.size()) return n + 1;
    out[n++] = line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start);
    if (at == std::string_view::npos) return n;
    start = at + 1;
  }
}

bool parse_int(std::string_view f, int64_t& v) {
  f = detail::trim(f);
  if (!f.empty() && f.front() == '+') f.remove_prefix(1);
  if (f.empty()) return false;
  int base = 10;
  if (f.size() > 2 && f[0] == '0' && (f[1] == 'x' || f[1] == 'X')) {
    f.remove_prefix(2);
    base = 16;
  }
  const auto r = std::from_chars(f.data(), f.data() + f.size(), v, base);
  return r.ec == std::errc() && r.ptr == f.data() + f.size();
}

int16_t to_counts(double v, double lsb_per_unit, int lo, int hi) {
  if (!std::isfinite(v)) return int16_t(v > 0 ? hi : lo);
  const double c = std::nearbyint(v * lsb_per_unit);
  return int16_t(c < lo ? lo : (c > hi ? hi : c));
}

double accel_lsb_per_mps2(mpu::AccelRange r) {
  return double(mpu::accel_lsb_per_g(r)) / double(core::kStandardGravity_mps2);
}
double gyro_lsb_per_rad_s(mpu::GyroRange r) {
  return double(mpu::gyro_lsb_per_dps(r)) / double(core::kDegToRad);
}
double mag_lsb_per_uT(hmc::Gain g) {
  return double(hmc::lsb_per_gauss(g)) / double(core::kGaussToMicrotesla);
}

}  // namespace

RawLineKind RawCountsParser::parse_metadata(std::string_view body, const char** reason) {
  // "key=value" words separated by spaces or commas; other words are free text.
  size_t i = 0;
  while (i < body.size()) {
    while (i < body.size() && (detail::is_space(body[i]) || body[i] == ',')) ++i;
    size_t j = i;
    while (j < body.size() && !detail::is_space(body[j]) && body[j] != ',') ++j;
    const std::string_view word = body.substr(i, j - i);
    i = j;
    const size_t eq = word.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string_view key = word.substr(0, eq), value = word.substr(eq + 1);
    int64_t n = 0;
    if (key == "accel_fs_g") {
      mpu::AccelRange r;
      if (!parse_int(value, n) || !mpu::accel_range_from_g(int(n), &r)) {
        *reason = "accel_fs_g must be 2, 4, 8 or 16 (g)";
        return RawLineKind::bad;
      }
      config_.accel = r;
      accel_named_ = true;
    } else if (key == "gyro_fs_dps") {
      mpu::GyroRange r;
      if (!parse_int(value, n) || !mpu::gyro_range_from_dps(int(n), &r)) {
        *reason = "gyro_fs_dps must be 250, 500, 1000 or 2000 (deg/s)";
        return RawLineKind::bad;
      }
      config_.gyro = r;
      gyro_named_ = true;
    } else if (key == "mag_lsb_per_gauss") {
      hmc::Gain g;
      if (!parse_int(value, n) || !hmc::gain_from_lsb_per_gauss(int(n), &g)) {
        *reason = "mag_lsb_per_gauss must be 1370, 1090, 820, 660, 440, 390, 330 or 230";
        return RawLineKind::bad;
      }
      config_.mag_gain = g;
      mag_named_ = true;
    } else if (key == "accel_config" || key == "gyro_config" || key == "hmc_config_b") {
      // The configuration registers as the board read them back [RM 4.4, 4.5; DS Table 9].
      if (!parse_int(value, n) || n < 0 || n > 255) {
        *reason = "a configuration register must be a byte (0..255 or 0x00..0xFF)";
        return RawLineKind::bad;
      }
      if (key == "accel_config") {
        config_.accel = mpu::accel_range_from_config(uint8_t(n));
        accel_named_ = true;
      } else if (key == "gyro_config") {
        config_.gyro = mpu::gyro_range_from_config(uint8_t(n));
        gyro_named_ = true;
      } else {
        config_.mag_gain = hmc::gain_from_config_b(uint8_t(n));
        mag_named_ = true;
      }
    } else if (key == "nominal_rate_hz") {
      double hz = 0;
      if (!detail::parse_double(value, hz) || !(hz > 0)) {
        *reason = "nominal_rate_hz must be a positive number (Hz)";
        return RawLineKind::bad;
      }
      nominal_rate_hz_ = hz;
    }
  }
  return RawLineKind::metadata;
}

RawLineKind RawCountsParser::parse(std::string_view line, core::ImuSample* out,
                                   const char** reason, size_t* column) {
  static const char* unused = nullptr;
  if (reason == nullptr) reason = &unused;
  if (column != nullptr) *column = 0;
  const std::string_view t = detail::trim(line);
  if (t.empty()) return RawLineKind::blank;
  if (t.front() == '#') return parse_metadata(t.substr(1), reason);

  std::array<std::string_view, kFieldsMag> f;
  const size_t n = split_fixed(t, f);
  if (detail::trim(f[0]) == kNames[0]) {
    bool names_ok = n == kFieldsNoMag || n == kFieldsMag;
    for (size_t k = 0; names_ok && k < n; ++k) names_ok = detail::trim(f[k]) == kNames[k];
    if (!names_ok) {
      *reason = "expected the header 't_us,accel_x,accel_y,accel_z,temp,gyro_x,gyro_y,gyro_z"
                "[,mag_x,mag_y,mag_z]'";
      return RawLineKind::bad;
    }
    mag_columns_ = n == kFieldsMag;
    header_seen_ = true;
    return RawLineKind::header;
  }
  const bool fields_ok = header_seen_ ? n == (mag_columns_ ? kFieldsMag : kFieldsNoMag)
                                      : (n == kFieldsMag || n == kFieldsNoMag);
  if (!fields_ok) {
    *reason = mag_columns_ ? "expected 11 integer fields (t_us, 7 MPU-6050 counts, 3 HMC5883L counts)"
                           : "expected 8 integer fields (t_us, 7 MPU-6050 counts)";
    return RawLineKind::bad;
  }
  std::array<int64_t, kFieldsMag> v{};
  for (size_t k = 0; k < n; ++k) {
    if (!parse_int(f[k], v[k])) {
      *reason = "expected an integer";
      if (column != nullptr) *column = size_t(f[k].data() - line.data()) + 1;
      return RawLineKind::bad;
    }
    const bool in_range = k == 0 ? (v[k] >= 0 && uint64_t(v[k]) < kMaxTime_us)
                          : k < kFieldsNoMag ? (v[k] >= -32768 && v[k] <= 32767)
                                             : ((v[k] >= -2048 && v[k] <= 2047) || v[k] == hmc::kOverflow);
    if (!in_range) {
      *reason = k == 0 ? "t_us must be a non-negative integer below 2^53"
                : k < kFieldsNoMag ? "an MPU-6050 count must be in -32768..32767"
                                   : "an HMC5883L count must be in -2048..2047 or -4096 (overflow)";
      if (column != nullptr) *column = size_t(f[k].data() - line.data()) + 1;
      return RawLineKind::bad;
    }
  }

  // A 32-bit board clock wraps after 4295 s: a big step back is a wrap, not a reset.
  const uint64_t raw_us = uint64_t(v[0]);
  if (have_time_ && raw_us < last_raw_us_ && last_raw_us_ < kWrap_us &&
      last_raw_us_ - raw_us > kWrap_us / 2)
    epoch_us_ += kWrap_us;
  have_time_ = true;
  last_raw_us_ = raw_us;

  mpu::RawBurst burst;
  for (int k = 0; k < 3; ++k) {
    burst.accel[k] = int16_t(v[size_t(1 + k)]);
    burst.gyro[k] = int16_t(v[size_t(5 + k)]);
  }
  burst.temperature = int16_t(v[4]);
  const mpu::Reading imu = mpu::decode(burst, config_.accel, config_.gyro);
  core::ImuSample s;
  s.t_s = double(epoch_us_ + raw_us) * 1e-6;
  s.accel_b = imu.accel_b;
  s.gyro_b = imu.gyro_b;
  if (imu.accel_saturated || imu.gyro_saturated) ++saturated_;
  if (n == kFieldsMag) {
    hmc::RawField raw;
    raw.x = int16_t(v[8]);
    raw.y = int16_t(v[9]);
    raw.z = int16_t(v[10]);
    const hmc::Reading mag = hmc::decode(raw, config_.mag_gain);
    s.mag_b = mag.mag_b;
    s.has_mag = !mag.overflow;
    if (mag.overflow) ++mag_overflows_;
  }
  if (out != nullptr) *out = s;
  return RawLineKind::sample;
}

std::string format_raw_counts_line(const core::ImuSample& s, const RawCountsConfig& config,
                                   bool with_mag, double temperature_c) {
  const double a = accel_lsb_per_mps2(config.accel), g = gyro_lsb_per_rad_s(config.gyro);
  const double m = mag_lsb_per_uT(config.mag_gain);
  const double t_us = std::isfinite(s.t_s) && s.t_s > 0 ? std::nearbyint(s.t_s * 1e6) : 0.0;
  char buf[160];
  int len = std::snprintf(
      buf, sizeof buf, "%llu,%d,%d,%d,%d,%d,%d,%d", static_cast<unsigned long long>(t_us),
      to_counts(double(s.accel_b.x), a, -32768, 32767), to_counts(double(s.accel_b.y), a, -32768, 32767),
      to_counts(double(s.accel_b.z), a, -32768, 32767),
      to_counts((temperature_c - 36.53) * 340, 1, -32768, 32767),  // [RM 4.18]
      to_counts(double(s.gyro_b.x), g, -32768, 32767), to_counts(double(s.gyro_b.y), g, -32768, 32767),
      to_counts(double(s.gyro_b.z), g, -32768, 32767));
  if (with_mag) {
    int mx = hmc::kOverflow, my = hmc::kOverflow, mz = hmc::kOverflow;
    if (s.has_mag && s.mag_b.is_finite()) {
      // Beyond the ADC's -2048..2047 the chip reports the overflow value [DS].
      auto c = [&](core::real uT) {
        const double x = std::nearbyint(double(uT) * m);
        return (x < -2048 || x > 2047) ? int(hmc::kOverflow) : int(x);
      };
      mx = c(s.mag_b.x);
      my = c(s.mag_b.y);
      mz = c(s.mag_b.z);
    }
    len += std::snprintf(buf + len, sizeof buf - size_t(len), ",%d,%d,%d", mx, my, mz);
  }
  return std::string(buf, size_t(len));
}

std::string raw_counts_metadata_line(const RawCountsConfig& config, double nominal_rate_hz) {
  char buf[160];
  int len = std::snprintf(buf, sizeof buf, "# accel_fs_g=%d gyro_fs_dps=%d mag_lsb_per_gauss=%d",
                          2 << int(config.accel), 250 << int(config.gyro),
                          int(std::lround(hmc::lsb_per_gauss(config.mag_gain))));
  if (nominal_rate_hz > 0)
    len += std::snprintf(buf + len, sizeof buf - size_t(len), " nominal_rate_hz=%.9g", nominal_rate_hz);
  return std::string(buf, size_t(len));
}

Status write_raw_counts_csv(const std::string& path, const std::vector<core::ImuSample>& samples,
                            const RawCountsConfig& config, double nominal_rate_hz) {
  auto opened = path == "-" ? AtomicFileWriter::standard_output() : AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  AtomicFileWriter& w = opened.value();
  bool has_mag = false;
  for (const auto& s : samples) has_mag = has_mag || s.has_mag;
  w.write("# footnav raw counts csv/1\n");
  w.write(raw_counts_metadata_line(config, nominal_rate_hz));
  w.put('\n');
  w.write(has_mag ? kRawCountsHeader : kRawCountsHeaderNoMag);
  w.put('\n');
  for (const auto& s : samples) {
    w.write(format_raw_counts_line(s, config, has_mag));
    w.put('\n');
  }
  return w.commit();
}

Result<Recording> read_raw_counts_csv(const std::string& path) { return read_raw_counts_csv(path, nullptr); }

Result<Recording> read_raw_counts_csv(const std::string& path, const SampleStream* stream) {
  auto file = detail::read_whole_file(path, detail::access_for(stream));
  if (!file) return file.error();
  const std::string_view data = file.value().view();
  constexpr std::string_view hint = "lines of raw counts under the header 't_us,accel_x,...'";
  if (auto e = detail::check_text(path, data, hint)) return *e;

  detail::RecordingBuilder builder(path, "raw-counts-csv", stream, &file.value());
  RawCountsParser parser;
  detail::LineReader lines(data);
  detail::Line line;
  bool any_mag_column = false;
  bool any_sample = false, range_change_told = false;
  mpu::GyroRange first_range = mpu::GyroRange::dps2000;
  while (lines.next(line)) {
    core::ImuSample s;
    const char* reason = "";
    size_t column = 0;
    switch (parser.parse(line.text, &s, &reason, &column)) {
      case RawLineKind::sample:
        // Without a line end the line may be cut inside its last count, which still parses.
        if (!line.terminated) {
          builder.drop_cut_off_line(line.number);
          break;
        }
        if (!any_sample) {
          // The range the file states ahead of its samples (the defaults are no statement).
          any_sample = true;
          first_range = parser.config().gyro;
          if (parser.gyro_named())
            builder.set_stated_gyro_range(double(mpu::gyro_full_scale_rad_s(first_range)));
        } else if (parser.config().gyro != first_range && !range_change_told) {
          range_change_told = true;
          builder.warn(line.number, "the gyro's range changes after the first sample: clipped "
                                    "readings are looked for at the range stated before it");
        }
        if (auto e = builder.add(s, line.number, 1)) return *e;
        builder.maybe_flush(line.text.data());
        any_mag_column = any_mag_column || parser.has_mag_columns();
        break;
      case RawLineKind::bad:
        // A board cut off mid-write leaves a partial last line: keep what came before.
        if (!line.terminated) {
          builder.drop_cut_off_line(line.number, reason);
          break;
        }
        return IoError{path, line.number, column, reason};
      case RawLineKind::metadata:
      case RawLineKind::header:
      case RawLineKind::blank:
        break;
    }
    builder.set_last_line(line.number);
  }
  if (!parser.accel_named() || !parser.gyro_named())
    builder.warn(0, "no accel_fs_g / gyro_fs_dps metadata: decoded as +-8 g and +-2000 deg/s");
  if (any_mag_column && !parser.mag_named())
    builder.warn(0, "no mag_lsb_per_gauss metadata: decoded at 1090 LSB/gauss");
  if (parser.mag_overflows() > 0)
    builder.warn(0, std::to_string(parser.mag_overflows()) +
                        " magnetometer readings overflowed (-4096): those samples carry no field");
  builder.set_has_mag(any_mag_column);
  if (parser.nominal_rate_hz() > 0) builder.set_nominal_rate(parser.nominal_rate_hz());
  auto rec = builder.finish();
  if (rec) rec.value().stats.saturated_samples = size_t(parser.saturated_samples());
  return rec;
}

}  // namespace footnav::io
