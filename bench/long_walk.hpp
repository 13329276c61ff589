// The walks the benchmarks run on: simulated, with the sensor errors of the default model, so
// every detector and filter branch is taken as on a real foot. Built once per process.
#pragma once

#include <string>
#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::bench {

inline constexpr double kRate_hz = 400;  ///< Hz, the rate of the specification's one-hour file

/// Laps of an 8 x 5 m rectangle with a short stand after each, for about duration_s at rate_hz.
std::vector<core::ImuSample> long_walk(double duration_s, double rate_hz = kRate_hz);

/// A two-minute walk (48,000 samples at 400 Hz) for the per-sample benchmarks, made once.
const std::vector<core::ImuSample>& short_walk();

/// A footnav-csv file of long_walk(duration_s) in the temporary folder, written once per
/// process and removed at exit; "" if it could not be written.
const std::string& walk_file(double duration_s);

/// The shared real recordings folder (FOOTNAV_DATA, else the folder the build was configured
/// with), or "" when absent.
std::string data_dir();

}  // namespace footnav::bench
