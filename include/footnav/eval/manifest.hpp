// The recordings manifest (schema footnav-manifest/1): which recordings to evaluate, how to read
// them, and what truth each has. Paths are resolved relative to the manifest's folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/eval/gait_event_truth.hpp"
#include "footnav/eval/result.hpp"

namespace footnav::eval {

inline constexpr std::string_view kManifestSchema = "footnav-manifest/1";

/// One truth entry; which fields are meaningful depends on `kind`.
struct TruthEntry {
  std::string kind;              ///< closed_loop, mocap, footprints, strides, height_direction
  std::string source;            ///< mocap: pyshoe-mat or gaitmap-mocap-csv
  std::filesystem::path path;    ///< mocap (gaitmap-mocap-csv) and footprints, resolved
  std::string marker;            ///< mocap (gaitmap-mocap-csv)
  std::string unit = "m";        ///< mocap (gaitmap-mocap-csv): mm or m
  double rate_hz = 0;            ///< mocap (gaitmap-mocap-csv), Hz
  uint32_t count = 0;            ///< strides
  int sign = 0;                  ///< height_direction: +1 up, -1 down
};

struct RecordingEntry {
  std::string id;
  std::filesystem::path path;  ///< resolved against the manifest's folder
  std::string format;          ///< an io format name, e.g. xio-ngimu-csv
  std::string sensor;          ///< gaitmap-csv: left_sensor or right_sensor; else empty
  std::vector<TruthEntry> truth;
  GaitEventsTruth gait_events;  ///< annotated gait events; source empty when none
  std::string foot;             ///< left, right, or empty (not said)
  std::string partner;          ///< the id of the other foot's recording of the same walk, or empty
};

struct Manifest {
  std::filesystem::path path;  ///< the manifest file itself
  std::vector<RecordingEntry> recordings;
};

/// The recording of `id`, or null.
const RecordingEntry* find_recording(const Manifest& manifest, const std::string& id);

/// Reads and checks a manifest file.
Result<Manifest> read_manifest(const std::filesystem::path& path);

/// The same from text; `file_name` only names the source in messages and `base_dir` resolves
/// the relative paths.
Result<Manifest> parse_manifest(std::string_view text, const std::string& file_name,
                                const std::filesystem::path& base_dir);

}  // namespace footnav::eval
