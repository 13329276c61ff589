// footnav's own recording CSV ("footnav-csv", docs/formats.md) one line at a time, for input
// that arrives as it is written (footnav stream): the header names the columns, in any order,
// and each data line after it becomes a sample. No allocation per line.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::io {

/// The format's column names: time, accelerometer, gyroscope, then the optional magnetometer.
inline constexpr std::array<std::string_view, 10> kFootnavCsvColumns = {
    "t_s",          "accel_x_mps2", "accel_y_mps2", "accel_z_mps2", "gyro_x_radps",
    "gyro_y_radps", "gyro_z_radps", "mag_x_uT",     "mag_y_uT",     "mag_z_uT"};

/// What one line of the format was.
enum class FootnavCsvLineKind {
  sample,   ///< a data line, decoded into the sample
  comment,  ///< a '#' line (metadata: parse_footnav_csv_comment)
  header,   ///< the column header
  blank,
  bad,      ///< not a line of the format here: the reason says why
};

/// The metadata a '#' line may hold: "# nominal_rate_hz=<Hz>", "# gyro_range_rad_s=<rad/s>"
/// (the gyro's full scale: readings there are clipped, docs/eskf.md "Clipped rates").
struct FootnavCsvMetadata {
  double nominal_rate_hz = 0;   ///< 0: not stated
  double gyro_range_rad_s = 0;  ///< 0: not stated
};

/// Reads one '#' line into *meta. False, with *reason, when it states a gyro range that is not
/// a positive number (a wrong range would misread the readings); a rate that is not one, and any
/// other comment, are no metadata.
bool parse_footnav_csv_comment(std::string_view line, FootnavCsvMetadata* meta, const char** reason);

class FootnavCsvLineParser {
 public:
  /// One line without its '\n'. For `sample` fills *out (NaN fields stay NaN, a sensor
  /// fault); for `bad` sets *reason (a constant string) and, when it is about one field, the
  /// 1-based character where that field starts in *column (else 0).
  FootnavCsvLineKind parse(std::string_view line, core::ImuSample* out, const char** reason,
                           size_t* column = nullptr);

  bool header_seen() const { return header_seen_; }
  bool has_mag_columns() const { return index_[7] >= 0; }
  /// Rate named by a "# nominal_rate_hz=" comment (Hz), 0 when none.
  double nominal_rate_hz() const { return meta_.nominal_rate_hz; }
  /// The gyro's range named by a "# gyro_range_rad_s=" comment (rad/s), 0 when none.
  double gyro_range_rad_s() const { return meta_.gyro_range_rad_s; }

 private:
  FootnavCsvLineKind parse_header(std::string_view line, const char** reason);

  std::array<int, kFootnavCsvColumns.size()> index_{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  int needed_ = 0;  ///< fields a data line must have: up to the last column used
  bool header_seen_ = false;
  FootnavCsvMetadata meta_;
};

}  // namespace footnav::io
