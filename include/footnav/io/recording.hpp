// A recording as read from a file: the samples in SI units plus what the reader noticed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::io {

/// What a reader counted on its way through a file. None of these stops the reading; the
/// tracker decides what to do with repeats, gaps and NaN (a NaN field is a sensor fault).
struct ReadStats {
  size_t repeated_timestamps = 0;  ///< samples whose time equals the previous sample's
  size_t gaps = 0;                 ///< steps with dt > 1.5 x the nominal period
  double max_dt_s = 0;             ///< s, the largest step between two samples
  size_t nan_fields = 0;           ///< numeric fields that read as NaN (sensor faults)
  size_t saturated_samples = 0;    ///< samples at the sensor's range (where the range is known)
  size_t dropped_lines = 0;        ///< data lines not turned into samples (see warnings)
  std::vector<std::string> warnings;  ///< "file:line: ..." for each thing worth telling
};

struct Recording {
  std::vector<core::ImuSample> samples;  ///< in time order (non-decreasing t_s)
  std::string format;                    ///< the format name, see format_names()
  double nominal_rate_hz = 0;  ///< Hz, from the file's metadata or else the median dt
  bool has_mag = false;        ///< the file has magnetometer columns
  /// rad/s: the gyro's full scale where the file states its configuration before the first
  /// sample (raw-counts-csv: gyro_fs_dps or gyro_config); 0 where it does not.
  double gyro_range_rad_s = 0;
  ReadStats stats;
};

}  // namespace footnav::io
