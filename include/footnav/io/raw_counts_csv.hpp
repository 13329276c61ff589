// The paper's sensors as they speak: a recording (or a live stream) of raw MPU-6050 and
// HMC5883L counts, one sample per line, decoded to SI with core::mpu6050 / core::hmc5883l.
//
//   # footnav raw counts csv/1
//   # accel_fs_g=8 gyro_fs_dps=2000 mag_lsb_per_gauss=1090 nominal_rate_hz=166.667
//   t_us,accel_x,accel_y,accel_z,temp,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z
//   0,12,-40,4096,-3920,-3,7,1,120,-340,410
//
// t_us is the board's microsecond clock (a uint32 that wraps after 4295 s: unwrapped here);
// the counts are the registers' signed values in the chips' own axes, the magnetometer in
// x, y, z order (the HMC5883L's registers hold X, Z, Y: the board reorders). The mag columns
// may be left out. docs/formats.md describes the format in full.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/core/sensors/hmc5883l.hpp"
#include "footnav/core/sensors/mpu6050.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/io/error.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/io/recording.hpp"

namespace footnav::io {

/// The chips' settings the counts were taken with.
struct RawCountsConfig {
  /// +-8 g: a walking foot peaks near 6 g (+-2 g, the power-on value, clips every heel strike).
  core::mpu6050::AccelRange accel = core::mpu6050::AccelRange::g8;
  /// +-2000 deg/s: the swing reaches ~800 deg/s.
  core::mpu6050::GyroRange gyro = core::mpu6050::GyroRange::dps2000;
  core::hmc5883l::Gain mag_gain = core::hmc5883l::Gain::ga1_3;  ///< 1090 LSB/G, the power-on gain
};

/// The header line of the format (with and without the magnetometer columns).
inline constexpr std::string_view kRawCountsHeader =
    "t_us,accel_x,accel_y,accel_z,temp,gyro_x,gyro_y,gyro_z,mag_x,mag_y,mag_z";
inline constexpr std::string_view kRawCountsHeaderNoMag =
    "t_us,accel_x,accel_y,accel_z,temp,gyro_x,gyro_y,gyro_z";

/// What one line of the format was.
enum class RawLineKind {
  sample,    ///< a data line, decoded into the sample
  metadata,  ///< a '#' line (settings it names are applied)
  header,    ///< the column header
  blank,
  bad,       ///< not a line of the format: the reason says why
};

/// Parses the format line by line, keeping what the lines before set: the chip settings from
/// the metadata, whether the magnetometer columns are there, the clock's wrap-arounds. No
/// allocation per line (the reason for a bad line is a constant string).
class RawCountsParser {
 public:
  explicit RawCountsParser(const RawCountsConfig& config = {}) : config_(config) {}

  /// One line without its '\n'. For `sample` fills *out; for `bad` sets *reason (and the
  /// 1-based character where the bad field starts in *column when it is about one field, else 0).
  RawLineKind parse(std::string_view line, core::ImuSample* out, const char** reason,
                    size_t* column = nullptr);

  const RawCountsConfig& config() const { return config_; }
  void set_config(const RawCountsConfig& c) { config_ = c; }
  /// Nominal rate named by the metadata (Hz), 0 when none.
  double nominal_rate_hz() const { return nominal_rate_hz_; }
  /// Which settings the metadata named (the others are the defaults).
  bool accel_named() const { return accel_named_; }
  bool gyro_named() const { return gyro_named_; }
  bool mag_named() const { return mag_named_; }
  bool has_mag_columns() const { return mag_columns_; }
  /// Data lines whose MPU-6050 counts were at the end of the range (clipped) / whose
  /// magnetometer read -4096 (overflow: that sample carries no field).
  uint64_t saturated_samples() const { return saturated_; }
  uint64_t mag_overflows() const { return mag_overflows_; }

 private:
  RawLineKind parse_metadata(std::string_view body, const char** reason);

  RawCountsConfig config_;
  double nominal_rate_hz_ = 0;
  bool accel_named_ = false, gyro_named_ = false, mag_named_ = false;
  bool mag_columns_ = true;  ///< until a header says otherwise, 8 or 11 fields are accepted
  bool header_seen_ = false;
  bool have_time_ = false;
  uint64_t last_raw_us_ = 0;
  uint64_t epoch_us_ = 0;  ///< 2^32 us per wrap of a 32-bit board clock
  uint64_t saturated_ = 0, mag_overflows_ = 0;
};

/// One sample as a data line of the format (no '\n'): the counts the chips would have read
/// (rounded, clipped to their ranges; a sample without field writes -4096). For writers and
/// for tests that play a device.
std::string format_raw_counts_line(const core::ImuSample& s, const RawCountsConfig& config,
                                   bool with_mag = true, double temperature_c = 25);

/// The metadata line that names `config` and the rate (no '\n').
std::string raw_counts_metadata_line(const RawCountsConfig& config, double nominal_rate_hz = 0);

/// Writes samples as a raw counts recording: the format line, the settings and the rate,
/// the header, then one line per sample (format_raw_counts_line), what a board would send.
/// Through a temporary file (all or nothing); path "-" is standard output.
Status write_raw_counts_csv(const std::string& path, const std::vector<core::ImuSample>& samples,
                            const RawCountsConfig& config, double nominal_rate_hz = 0);

/// Reads a whole raw counts recording ("raw-counts-csv").
Result<Recording> read_raw_counts_csv(const std::string& path);
/// Streamed (see stream_recording): the samples go to `stream` in chunks, none are kept.
Result<Recording> read_raw_counts_csv(const std::string& path, const SampleStream* stream);

}  // namespace footnav::io
