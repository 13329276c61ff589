// The map files of a track (footnav track --geojson / --gpx, Python's footnav.track(geojson=,
// gpx=)): what they need is gathered from the tracker's output as it comes, thinned so that an
// hour's walk stays a few MB, and written at the end.
#pragma once

#include <string>
#include <vector>

#include "footnav/core/tracker/sample.hpp"
#include "footnav/io/error.hpp"
#include "footnav/io/geo.hpp"
#include "footnav/io/map_track.hpp"

namespace footnav::report {

class MapCollector {
 public:
  /// A trajectory point is kept when the foot is min_spacing_m from the last kept (3D), when
  /// it lands, and first and last: a swing of 1.4 m becomes about eight points.
  explicit MapCollector(double min_spacing_m = 0.2) : min_spacing_m_(min_spacing_m) {}

  void pose(const core::Pose& p);
  void step(const core::StepEvent& s);

  /// The track, with each step's floor (report/floors.hpp: level visits of the stance heights).
  io::MapTrack finish(const std::string& name, double start_utc_s);

 private:
  double min_spacing_m_;
  io::MapTrack track_;
  core::Pose last_;
  bool have_last_ = false, last_kept_ = false, in_swing_ = false;
};

/// Writes the files asked for (empty path: not wanted); the first error stops it.
io::Status write_maps(const io::MapTrack& track, const io::MapOrigin& origin, const std::string& geojson_path,
                      const std::string& gpx_path);

}  // namespace footnav::report
