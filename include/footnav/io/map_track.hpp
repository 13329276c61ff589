// A track as the map writers take it (GeoJSON, GPX): points of the trajectory, already thinned
// to what a map needs, and one point per step, all in the tracker's frame (m).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace footnav::io {

struct MapPoint {
  double t_s = 0;                 ///< s, the recording's clock
  double x_m = 0, y_m = 0, z_m = 0;  ///< m, tracker frame
};

struct MapStep {
  uint32_t index = 0;             ///< 1-based
  double t_start_s = 0, t_end_s = 0;  ///< s: the swing
  double x_m = 0, y_m = 0, z_m = 0;   ///< m, where the foot landed
  std::optional<int> floor;       ///< floor number (0: the walk's first), none on stairs
};

struct MapTrack {
  std::string name;               ///< shown by map programs (the recording's path)
  std::vector<MapPoint> line;     ///< the trajectory, in time order
  std::vector<MapStep> steps;
  /// s since 1970-01-01T00:00:00Z of the recording's t = 0 s (GPX times; 0: the epoch itself).
  double start_utc_s = 0;
};

}  // namespace footnav::io
