// A track as GeoJSON (RFC 7946): one FeatureCollection with a LineString of the trajectory
// and a Point per step, in WGS84 longitude, latitude, height order.
#pragma once

#include <string>

#include "footnav/io/error.hpp"
#include "footnav/io/geo.hpp"
#include "footnav/io/map_track.hpp"

namespace footnav::io {

/// Through a temporary file, renamed into place when complete.
Status write_geojson(const std::string& path, const MapTrack& track, const LocalTangentPlane& plane);

}  // namespace footnav::io
