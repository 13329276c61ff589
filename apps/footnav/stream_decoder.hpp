// Which line format footnav stream reads: the device's raw counts ("raw-counts-csv") or
// footnav's own SI recording ("footnav-csv", what `footnav simulate` writes). Decided from the
// first lines that say it (a header, or a raw counts data line, which needs no header), or
// forced. Until then both parsers see every line, so settings named by '#' lines are kept.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "footnav/io/footnav_csv_lines.hpp"
#include "footnav/io/raw_counts_csv.hpp"

namespace footnav::app {

enum class StreamFormat { automatic, footnav_csv, raw_counts };

/// "auto", "footnav-csv" or "raw-counts-csv" (the names of docs/formats.md); false otherwise.
bool parse_stream_format(const std::string& name, StreamFormat* format);
const char* stream_format_name(StreamFormat format);

class StreamDecoder {
 public:
  enum class Kind {
    sample,  ///< a data line, decoded
    header,  ///< the column header: the format is known
    other,   ///< a comment, metadata or blank line
    bad,     ///< a line that is not of the format (reason() says why)
  };

  StreamDecoder(StreamFormat format, const io::RawCountsConfig& raw_config)
      : format_(format), raw_(raw_config) {}

  Kind parse(std::string_view line, core::ImuSample* out);

  /// automatic until a line decided it.
  StreamFormat format() const { return format_; }
  /// Why the last bad line was bad (a constant string).
  const char* reason() const { return reason_; }
  /// What a good line looks like, for the message when none comes.
  std::string expected() const;
  const io::RawCountsParser& raw() const { return raw_; }
  const io::FootnavCsvLineParser& csv() const { return csv_; }

 private:
  StreamFormat format_;
  io::RawCountsParser raw_;
  io::FootnavCsvLineParser csv_;
  const char* reason_ = "";
};

}  // namespace footnav::app
