// One entry point for every recording format footnav reads (docs/formats.md). Each reader
// converts to SI at this boundary (g -> m/s^2 with 9.80665, deg/s -> rad/s, gauss -> uT)
// and uses the file's own timestamps.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "footnav/io/error.hpp"
#include "footnav/io/recording.hpp"

namespace footnav::io {

struct ReadOptions {
  /// "auto" (recognise the file by content, header and extension), a name from
  /// format_names(), or "generic-csv" (then columns below is required).
  std::string format = "auto";
  /// Which sensor of a multi-sensor file: gaitmap-csv "left_sensor" (default) or "right_sensor".
  std::string sensor;

  // generic-csv only.
  /// Field indices (0-based): "t=0,ax=1,ay=2,az=3,gx=4,gy=5,gz=6[,mx=7,my=8,mz=9]"; without
  /// t, time = row number / rate_hz.
  std::string columns;
  std::string accel_unit = "m/s2";  ///< "g" or "m/s2"
  std::string gyro_unit = "rad/s";  ///< "deg/s" or "rad/s"
  std::string mag_unit = "uT";      ///< "gauss", "uT" or "mG"
  double rate_hz = 0;               ///< Hz, needed when there is no time column
  double time_scale = 1;            ///< s per unit of the time column (1e-3 for ms)
};

/// Reads any supported recording.
Result<Recording> read_recording(const std::string& path, const ReadOptions& options = {});

/// Receives samples in time order, in chunks of up to 4096 (stream_recording).
using SampleChunkFn = std::function<void(const core::ImuSample* samples, size_t count)>;

/// Receives, once and before the first chunk, what the reader knows ahead of the samples: the
/// format and gyro_range_rad_s (stated before the first sample); nominal_rate_hz and has_mag
/// where already known (else 0, false); no samples or stats.
using RecordingStartFn = std::function<void(const Recording& start)>;

/// The receivers of a streamed read.
struct SampleStream {
  SampleChunkFn on_samples;
  RecordingStartFn on_start;  ///< may be empty
};

/// read_recording() that hands the samples over in chunks as they are parsed instead of
/// keeping them, so that a text recording of any length is read in bounded memory (a .mat
/// file is read whole, then handed over). The Recording returned has no samples; its format,
/// rate and stats are those read_recording() gives. On an error, chunks already delivered are
/// void: the caller must drop what it made of them. `on_start` (if given) comes before the
/// first chunk, e.g. to set a tracker up with the gyro's range the file states.
Result<Recording> stream_recording(const std::string& path, const ReadOptions& options,
                                   const SampleChunkFn& on_samples,
                                   const RecordingStartFn& on_start = {});

/// The format "auto" would choose for this file, or an error saying why none fits.
Result<std::string> detect_format(const std::string& path);

/// Every accepted format name (without "auto").
std::vector<std::string> format_names();

}  // namespace footnav::io
