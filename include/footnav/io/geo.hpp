// From the track's local frame to the Earth: WGS84 latitude, longitude and height through the
// local tangent plane at a given origin. The exact route: the track frame turned to east-north-
// up (ENU) by the bearing of its y axis, ENU -> Earth-centred Earth-fixed (ECEF) at the origin,
// ECEF -> geodetic on the WGS84 ellipsoid (iterated to well below a millimetre). A tracker's
// frame is ENU only when a magnetometer fixed its heading; otherwise its heading is where the
// walk started, and the bearing says where that was.
#pragma once

#include <string>
#include <string_view>

namespace footnav::io {

/// WGS84 (NIMA TR8350.2): semi-major axis and flattening.
inline constexpr double kWgs84A_m = 6378137.0;
inline constexpr double kWgs84F = 1.0 / 298.257223563;

struct Geodetic {
  double lat_deg = 0;   ///< geodetic latitude, deg north
  double lon_deg = 0;   ///< longitude, deg east
  double height_m = 0;  ///< m above the ellipsoid
};

struct Ecef {
  double x_m = 0, y_m = 0, z_m = 0;
};

Ecef ecef_from_geodetic(const Geodetic& g);
Geodetic geodetic_from_ecef(const Ecef& e);

/// Where the track's frame is on the Earth.
struct MapOrigin {
  double lat_deg = 0;
  double lon_deg = 0;
  /// deg clockwise from true north: the bearing of the track frame's +y axis (0: the frame
  /// is ENU, x east, y north). Its +x axis then points at north_deg + 90.
  double north_deg = 0;
  double height_m = 0;  ///< m above the ellipsoid of the track's z = 0
};

/// "LAT,LON[,NORTH_DEG]" in degrees; false with *error saying what was expected.
bool parse_map_origin(std::string_view text, MapOrigin* origin, std::string* error);

/// The tangent plane at one origin: track-frame metres -> geodetic.
class LocalTangentPlane {
 public:
  explicit LocalTangentPlane(const MapOrigin& origin);

  /// The track frame's (x, y, z), m, as east, north, up at the origin, m.
  void enu_of_track(double x_m, double y_m, double* e_m, double* n_m) const;
  /// The track frame's (x, y, z), m, on the Earth.
  Geodetic to_geodetic(double x_m, double y_m, double z_m) const;

 private:
  MapOrigin origin_;
  Ecef origin_ecef_;
  double sin_lat_, cos_lat_, sin_lon_, cos_lon_;
  double sin_north_, cos_north_;
};

}  // namespace footnav::io
