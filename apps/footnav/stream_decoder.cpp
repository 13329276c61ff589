#include "stream_decoder.hpp"

namespace footnav::app {

namespace {

StreamDecoder::Kind from_raw(io::RawLineKind k) {
  switch (k) {
    case io::RawLineKind::sample: return StreamDecoder::Kind::sample;
    case io::RawLineKind::header: return StreamDecoder::Kind::header;
    case io::RawLineKind::bad: return StreamDecoder::Kind::bad;
    default: return StreamDecoder::Kind::other;
  }
}

StreamDecoder::Kind from_csv(io::FootnavCsvLineKind k) {
  switch (k) {
    case io::FootnavCsvLineKind::sample: return StreamDecoder::Kind::sample;
    case io::FootnavCsvLineKind::header: return StreamDecoder::Kind::header;
    case io::FootnavCsvLineKind::bad: return StreamDecoder::Kind::bad;
    default: return StreamDecoder::Kind::other;
  }
}

}  // namespace

bool parse_stream_format(const std::string& name, StreamFormat* format) {
  if (name == "auto") *format = StreamFormat::automatic;
  else if (name == "footnav-csv") *format = StreamFormat::footnav_csv;
  else if (name == "raw-counts-csv") *format = StreamFormat::raw_counts;
  else return false;
  return true;
}

const char* stream_format_name(StreamFormat format) {
  switch (format) {
    case StreamFormat::footnav_csv: return "footnav-csv";
    case StreamFormat::raw_counts: return "raw-counts-csv";
    default: return "auto";
  }
}

StreamDecoder::Kind StreamDecoder::parse(std::string_view line, core::ImuSample* out) {
  reason_ = "";
  if (format_ == StreamFormat::raw_counts) return from_raw(raw_.parse(line, out, &reason_));
  if (format_ == StreamFormat::footnav_csv) return from_csv(csv_.parse(line, out, &reason_));

  // Not decided yet: the first header or raw counts data line decides. A footnav-csv data
  // line is never taken for raw counts: it has 7 or 10 fields, raw counts 8 or 11 integers.
  const char* raw_reason = "";
  const char* csv_reason = "";
  const Kind raw = from_raw(raw_.parse(line, out, &raw_reason));
  if (raw == Kind::sample || raw == Kind::header) {
    format_ = StreamFormat::raw_counts;
    return raw;
  }
  const Kind csv = from_csv(csv_.parse(line, nullptr, &csv_reason));
  if (csv == Kind::header) {
    format_ = StreamFormat::footnav_csv;
    return csv;
  }
  if (raw == Kind::bad && csv == Kind::bad) {
    reason_ = raw_reason;
    return Kind::bad;
  }
  return Kind::other;
}

std::string StreamDecoder::expected() const {
  const std::string raw =
      "raw-counts-csv lines (t_us and 7 MPU-6050 counts [and 3 HMC5883L counts], integers)";
  const std::string csv = "the footnav-csv header 't_s,accel_x_mps2,...' and its rows";
  switch (format_) {
    case StreamFormat::raw_counts: return raw;
    case StreamFormat::footnav_csv: return csv;
    default: return raw + " or " + csv;
  }
}

}  // namespace footnav::app
