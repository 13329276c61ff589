// Internal: the engine behind every text-table reader. A format reader finds its columns
// (from the header names or the fixed layout), fills a TableSpec with column indices and
// unit scales, and read_table() turns the rows into SI samples with the checks every
// format shares: missing column, non-numeric field, time going backwards, a cut-off last line.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/io/read_recording.hpp"
#include "footnav/io/recording.hpp"
#include "footnav/io/error.hpp"
#include "text_scan.hpp"

namespace footnav::io::detail {

/// Collects samples and counts what ReadStats counts. Streamed (a chunk function given), it
/// hands the samples over in chunks instead of keeping them, and gives back the file's pages
/// behind the scan.
class RecordingBuilder {
 public:
  RecordingBuilder(std::string path, std::string format, const SampleStream* stream = nullptr,
                   const FileData* source = nullptr);

  /// Appends a sample; an error when its time is before the previous one.
  std::optional<IoError> add(const core::ImuSample& s, size_t line, size_t column);
  /// Streamed: hands over a full chunk; scan_pos is where the scan of the source has come to.
  void maybe_flush(const char* scan_pos) {
    if (stream_ != nullptr && rec_.samples.size() >= kChunk) flush(scan_pos);
  }
  bool streamed() const { return stream_ != nullptr; }
  void drop_line(size_t line, const std::string& why);
  /// The last line of a file that has no line end: dropped with one warning whether it parses
  /// or not, since the file may end inside one of its numbers (a shortened number still
  /// parses, as a wrong value). `why` is the parse failure, if there was one.
  void drop_cut_off_line(size_t line, const std::string& why = {});
  void warn(size_t line, const std::string& what);
  void count_nan(size_t n) { rec_.stats.nan_fields += n; }
  void set_nominal_rate(double hz) { rec_.nominal_rate_hz = hz; }
  void set_has_mag(bool has) { rec_.has_mag = has; }
  /// Full-scale ranges (m/s^2, rad/s) for counting saturated samples; 0 = unknown.
  void set_range(double accel_mps2, double gyro_radps) {
    accel_range_ = accel_mps2;
    gyro_range_ = gyro_radps;
  }
  /// rad/s: the gyro's full scale as the file states it (Recording::gyro_range_rad_s), before
  /// the first sample so that a stream's start carries it.
  void set_stated_gyro_range(double radps) { rec_.gyro_range_rad_s = radps; }
  void reserve(size_t n) {
    if (stream_ == nullptr) rec_.samples.reserve(n);
  }
  size_t size() const { return count_; }
  const std::string& path() const { return path_; }

  /// The last line of the file, for the "header only" message.
  void set_last_line(size_t line) { last_line_ = line; }
  /// The recording (without samples when streamed); an error when there is no sample at all.
  Result<Recording> finish();

 private:
  static constexpr size_t kChunk = 4096;
  /// Intervals that decide the nominal rate when the file states none: the median of the
  /// first kRateIntervals positive ones (robust to the repeats and gaps of real logs).
  static constexpr size_t kRateIntervals = 4096;
  void flush(const char* scan_pos);
  void decide_rate();

  std::string path_;
  Recording rec_;
  const SampleStream* stream_ = nullptr;
  const FileData* source_ = nullptr;
  double accel_range_ = 0, gyro_range_ = 0;
  bool started_ = false;  ///< the stream's start was given
  size_t last_line_ = 0;
  size_t count_ = 0;
  double last_t_s_ = 0;
  bool rate_decided_ = false;
  double gap_limit_s_ = 0;         ///< s: an interval above it is a gap (1.5 nominal periods)
  std::vector<double> early_dt_;   ///< positive intervals before the rate is decided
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

/// The warning for a last line without line end; `why` is its parse failure, if any.
std::string cut_off_line_message(const std::string& why = {});

/// "empty file" error for 0 bytes (and whitespace only), "binary" for non-text data.
std::optional<IoError> check_text(const std::string& path, std::string_view data,
                                  std::string_view expected);

}  // namespace footnav::io::detail
