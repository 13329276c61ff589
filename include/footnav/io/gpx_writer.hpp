// A track as GPX 1.1 (topografix.com/GPX/1/1): a waypoint per step and one track segment of
// the trajectory, each point with its height and time.
#pragma once

#include <string>

#include "footnav/io/error.hpp"
#include "footnav/io/geo.hpp"
#include "footnav/io/map_track.hpp"

namespace footnav::io {

/// Through a temporary file, renamed into place when complete.
Status write_gpx(const std::string& path, const MapTrack& track, const LocalTangentPlane& plane);

}  // namespace footnav::io
