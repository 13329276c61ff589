// footnav's own recording CSV (docs/formats.md, "footnav-csv"):
//   t_s,accel_x_mps2,accel_y_mps2,accel_z_mps2,gyro_x_radps,gyro_y_radps,gyro_z_radps[,mag_x_uT,mag_y_uT,mag_z_uT]
// Lines starting with '#' are comments or "# key=value" metadata; "nan" marks a sensor fault.
#pragma once

#include <string>
#include <vector>

#include "footnav/core/tracker/sample.hpp"
#include "footnav/io/error.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/io/recording.hpp"

namespace footnav::io {

/// Reads a footnav CSV. Columns are found by their header names, in any order; the
/// magnetometer columns are optional (all three or none). CRLF line ends are accepted.
Result<Recording> read_footnav_csv(const std::string& path);
/// Streamed (see stream_recording): the samples go to `stream` in chunks, none are kept.
Result<Recording> read_footnav_csv(const std::string& path, const SampleStream* stream);

/// Writes samples as a footnav CSV through a temporary file (all or nothing). The
/// magnetometer columns are written when any sample has_mag; others get "nan" there.
/// nominal_rate_hz > 0 is stored as "# nominal_rate_hz=..." metadata, gyro_range_rad_s > 0 as
/// "# gyro_range_rad_s=...". Path "-" is standard output (written as it goes).
Status write_recording_csv(const std::string& path, const std::vector<core::ImuSample>& samples,
                           double nominal_rate_hz = 0, double gyro_range_rad_s = 0);

}  // namespace footnav::io
