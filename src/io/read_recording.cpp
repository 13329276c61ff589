// Format dispatch and recognition. Recognition looks at the first few KiB only: each
// format has a distinctive first line (or a .mat header), see docs/formats.md.
#include "footnav/io/read_recording.hpp"

#include "footnav/io/footnav_csv.hpp"
#include "footnav/io/raw_counts_csv.hpp"
#include "readers.hpp"
#include "text_scan.hpp"

namespace footnav::io {

std::vector<std::string> format_names() {
  return {"footnav-csv",  "xio-ngimu-csv", "ximu-csv",  "pyshoe-mat", "microstrain-csv",
          "openshoe-txt", "gaitmap-csv",   "xsens-txt", "raw-counts-csv", "generic-csv"};
}

Result<std::string> detect_format(const std::string& path) {
  // Mapped without paging it all in: only the start (and the end, for a blank file) is read.
  auto file = detail::read_whole_file(path, detail::FileAccess::kStreamed);
  if (!file) return file.error();
  const std::string_view all = file.value().view();
  if (detail::is_blank(all)) return IoError{path, 0, 0, "empty file, cannot recognise a format"};
  const std::string_view head = all.substr(0, 4096);
  if (head.substr(0, 6) == "MATLAB") return std::string("pyshoe-mat");
  if (detail::looks_binary(head))
    return IoError{path, 1, 0, "binary data that is not a MATLAB file: no known format"};

  // The first non-blank, non-comment line.
  detail::LineReader lines(head);
  detail::Line l;
  std::string_view first;
  while (lines.next(l)) {
    const std::string_view t = detail::trim(l.text);
    if (t.empty() || t.front() == '#') continue;
    first = t;
    break;
  }
  auto starts = [&](std::string_view p) { return first.substr(0, p.size()) == p; };
  auto has = [&](std::string_view p) { return first.find(p) != std::string_view::npos; };
  if (starts("Acquisition frequency:")) return std::string("xsens-txt");
  if (head.find("0xcb") != std::string_view::npos || starts("Inertial data"))
    return std::string("openshoe-txt");
  if (has("left_sensor") || has("right_sensor")) return std::string("gaitmap-csv");
  if (has(":scaledAccel") || has(":estCompensatedAccel") || has(":scaledGyro"))
    return std::string("microstrain-csv");
  if (starts("Packet number") && has("Gyroscope")) return std::string("ximu-csv");
  if (starts("Time (s)") && has("Gyroscope")) return std::string("xio-ngimu-csv");
  if (starts("t_s,") && has("accel_x_mps2")) return std::string("footnav-csv");
  if (starts("t_us,") && has("accel_x")) return std::string("raw-counts-csv");
  return IoError{path, 0, 0,
                 "unknown format (first line " + detail::quote_field(first) +
                     "): give the format, or generic-csv with columns"};
}

namespace {

Result<Recording> dispatch(const std::string& path, const ReadOptions& options, const SampleStream* stream) {
  std::string format = options.format.empty() ? "auto" : options.format;
  if (format == "auto") {
    if (!options.columns.empty()) {
      format = "generic-csv";
    } else {
      auto f = detect_format(path);
      if (!f) return f.error();
      format = f.value();
    }
  }
  if (format == "footnav-csv") return read_footnav_csv(path, stream);
  if (format == "xio-ngimu-csv") return detail::read_xio_ngimu_csv(path, stream);
  if (format == "ximu-csv") return detail::read_ximu_csv(path, stream);
  if (format == "pyshoe-mat") return detail::read_pyshoe_mat(path, stream);
  if (format == "microstrain-csv") return detail::read_microstrain_csv(path, stream);
  if (format == "openshoe-txt") return detail::read_openshoe_txt(path, stream);
  if (format == "gaitmap-csv") return detail::read_gaitmap_csv(path, options.sensor, stream);
  if (format == "xsens-txt") return detail::read_xsens_txt(path, stream);
  if (format == "raw-counts-csv") return read_raw_counts_csv(path, stream);
  if (format == "generic-csv") return detail::read_generic_csv(path, options, stream);
  std::string names;
  for (const auto& n : format_names()) names += (names.empty() ? "" : ", ") + n;
  return IoError{path, 0, 0, "unknown format '" + format + "', expected auto or one of " + names};
}

}  // namespace

Result<Recording> read_recording(const std::string& path, const ReadOptions& options) {
  return dispatch(path, options, nullptr);
}

Result<Recording> stream_recording(const std::string& path, const ReadOptions& options,
                                   const SampleChunkFn& on_samples, const RecordingStartFn& on_start) {
  const SampleStream stream{on_samples, on_start};
  return dispatch(path, options, &stream);
}

}  // namespace footnav::io
