// Internal: the engine behind every text-table reader. A format reader finds its columns
// (from the header names or the fixed layout), fills a TableSpec with column indices and
// unit scales, and read_table() turns the rows into SI samples with the checks every
// format shares: missing column, non-numeric field, time going backwards, a cut-off last line.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/io/recording.hpp"
#include "footnav/io/error.hpp"
#include "text_scan.hpp"

namespace footnav::io::detail {

/// Collects samples and counts what ReadStats counts.
class RecordingBuilder {
 public:
  RecordingBuilder(std::string path, std::string format);

  /// Appends a sample; an error when its time is before the previous one.
  std::optional<IoError> add(const core::ImuSample& s, size_t line, size_t column);
  void drop_line(size_t line, const std::string& why);
  void warn(size_t line, const std::string& what);
  void count_nan(size_t n) { rec_.stats.nan_fields += n; }
  void set_nominal_rate(double hz) { rec_.nominal_rate_hz = hz; }
  void set_has_mag(bool has) { rec_.has_mag = has; }
  /// Full-scale ranges (m/s^2, rad/s) for counting saturated samples; 0 = unknown.
  void set_range(double accel_mps2, double gyro_radps) {
    accel_range_ = accel_mps2;
    gyro_range_ = gyro_radps;
  }
  void reserve(size_t n) { rec_.samples.reserve(n); }
  size_t size() const { return rec_.samples.size(); }
  const std::string& path() const { return path_; }

  /// The last line of the file, for the "header only" message.
  void set_last_line(size_t line) { last_line_ = line; }
  /// The recording; an error when there is no sample at all.
  Result<Recording> finish();

 private:
  std::string path_;
  Recording rec_;
  double accel_range_ = 0, gyro_range_ = 0;
  size_t last_line_ = 0;
};

/// One column taken into a sample: value = field * scale (+ NaN when its valid flag is 0).
struct ColumnPick {
  int index = -1;        ///< 0-based field index, -1 = not in this file
  double scale = 1;      ///< to SI
  int valid_index = -1;  ///< 0-based index of a 0/1 validity flag, -1 = none
};

struct TableSpec {
  char delimiter = ',';  ///< 0: runs of spaces and tabs
  bool hash_comments = false;       ///< lines starting with '#' are skipped
  std::string_view row_tag;         ///< if set, only rows whose first field equals it are data
  bool empty_field_is_nan = false;  ///< an empty field reads as NaN (exports with mixed rates)
  ColumnPick time;                  ///< index -1: time = data row number / rate_hz
  double rate_hz = 0;               ///< Hz, for time from the row number
  ColumnPick accel[3], gyro[3], mag[3];
  std::vector<std::string> names;  ///< column names for messages (may be empty)
};

/// Reads the data rows after line first_data_line (1-based line numbers: rows start at
/// first_data_line + 1... i.e. lines numbered <= header_lines are skipped).
Result<Recording> read_table(std::string_view data, size_t header_lines, const TableSpec& spec,
                             RecordingBuilder& builder);

/// "empty file" error for 0 bytes (and whitespace only), "binary" for non-text data.
std::optional<IoError> check_text(const std::string& path, std::string_view data,
                                  std::string_view expected);

}  // namespace footnav::io::detail
