// JSON documents written by the subcommands: atomically, and with one shape per document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "footnav/core/sensors/mag_calibration.hpp"
#include "footnav/io/error.hpp"
#include "footnav/io/recording.hpp"
#include "footnav/pipeline/track.hpp"

namespace footnav::app {

/// Writes `doc` (pretty-printed) through a temporary file renamed into place.
io::Status write_json_file(const std::string& path, const nlohmann::json& doc);

/// The summary of a tracked recording: the fields of footnav track --summary.
nlohmann::json summary_json(const pipeline::Summary& summary, const io::ReadStats* stats);

/// Magnetometer calibration files: {"offset_uT": [x, y, z], "scale": [x, y, z], ...}.
nlohmann::json mag_calibration_json(const core::MagCalibration& cal);
io::Result<core::MagCalibration> read_mag_calibration(const std::string& path);

}  // namespace footnav::app
