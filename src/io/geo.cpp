// WGS84 geodesy for the maps: geodetic <-> ECEF and the local tangent plane (ENU).
#include "footnav/io/geo.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "text_scan.hpp"

namespace footnav::io {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr double kE2 = kWgs84F * (2 - kWgs84F);  ///< first eccentricity squared

/// Prime-vertical radius of curvature at a latitude, m.
double prime_vertical_m(double sin_lat) { return kWgs84A_m / std::sqrt(1 - kE2 * sin_lat * sin_lat); }

}  // namespace

Ecef ecef_from_geodetic(const Geodetic& g) {
  const double lat = g.lat_deg * kDeg, lon = g.lon_deg * kDeg;
  const double n = prime_vertical_m(std::sin(lat));
  return {(n + g.height_m) * std::cos(lat) * std::cos(lon), (n + g.height_m) * std::cos(lat) * std::sin(lon),
          (n * (1 - kE2) + g.height_m) * std::sin(lat)};
}

Geodetic geodetic_from_ecef(const Ecef& e) {
  // Fixed-point iteration on the latitude; from the spherical guess it gains about three
  // digits per round near the surface, so a few rounds reach the double's resolution.
  const double p = std::hypot(e.x_m, e.y_m);
  double lat = std::atan2(e.z_m, p * (1 - kE2));
  double h = 0;
  for (int i = 0; i < 10; ++i) {
    const double s = std::sin(lat), c = std::cos(lat);
    const double n = prime_vertical_m(s);
    // Height along the normal, well conditioned at any latitude (no division by cos).
    h = p * c + (e.z_m + kE2 * n * s) * s - n;
    const double next = std::atan2(e.z_m, p * (1 - kE2 * n / (n + h)));
    const bool done = std::abs(next - lat) < 1e-15;
    lat = next;
    if (done) break;
  }
  return {lat / kDeg, std::atan2(e.y_m, e.x_m) / kDeg, h};
}

bool parse_map_origin(std::string_view text, MapOrigin* origin, std::string* error) {
  const std::string expected = "expected LAT,LON[,NORTH_DEG] in degrees (e.g. 48.137,11.575 or 48.137,11.575,90)";
  std::vector<std::string_view> f;
  detail::split(text, ',', f);
  double v[3] = {0, 0, 0};
  bool ok = f.size() == 2 || f.size() == 3;
  for (size_t i = 0; ok && i < f.size(); ++i) ok = detail::parse_double(f[i], v[i]) && std::isfinite(v[i]);
  if (!ok) {
    *error = "--origin '" + std::string(text) + "': " + expected;
    return false;
  }
  char buf[160];
  if (v[0] < -90 || v[0] > 90) {
    std::snprintf(buf, sizeof buf, "latitude %.9g deg is outside -90..90", v[0]);
    *error = "--origin '" + std::string(text) + "': " + buf + ", " + expected;
    return false;
  }
  if (v[1] < -180 || v[1] > 180) {
    std::snprintf(buf, sizeof buf, "longitude %.9g deg is outside -180..180", v[1]);
    *error = "--origin '" + std::string(text) + "': " + buf + ", " + expected;
    return false;
  }
  if (v[2] < -360 || v[2] > 360) {
    std::snprintf(buf, sizeof buf, "NORTH_DEG %.9g is outside -360..360", v[2]);
    *error = "--origin '" + std::string(text) + "': " + buf + ", " + expected;
    return false;
  }
  origin->lat_deg = v[0];
  origin->lon_deg = v[1];
  origin->north_deg = v[2];
  return true;
}

LocalTangentPlane::LocalTangentPlane(const MapOrigin& origin)
    : origin_(origin),
      origin_ecef_(ecef_from_geodetic({origin.lat_deg, origin.lon_deg, origin.height_m})),
      sin_lat_(std::sin(origin.lat_deg * kDeg)),
      cos_lat_(std::cos(origin.lat_deg * kDeg)),
      sin_lon_(std::sin(origin.lon_deg * kDeg)),
      cos_lon_(std::cos(origin.lon_deg * kDeg)),
      sin_north_(std::sin(origin.north_deg * kDeg)),
      cos_north_(std::cos(origin.north_deg * kDeg)) {}

void LocalTangentPlane::enu_of_track(double x_m, double y_m, double* e_m, double* n_m) const {
  // +y at bearing b is (sin b, cos b) in (east, north); +x, 90 deg clockwise of it, (cos b, -sin b).
  *e_m = x_m * cos_north_ + y_m * sin_north_;
  *n_m = -x_m * sin_north_ + y_m * cos_north_;
}

Geodetic LocalTangentPlane::to_geodetic(double x_m, double y_m, double z_m) const {
  double e = 0, n = 0;
  enu_of_track(x_m, y_m, &e, &n);
  const double u = z_m;
  // ENU -> ECEF: the columns are the east, north and up unit vectors at the origin.
  const Ecef d{-sin_lon_ * e - sin_lat_ * cos_lon_ * n + cos_lat_ * cos_lon_ * u,
               cos_lon_ * e - sin_lat_ * sin_lon_ * n + cos_lat_ * sin_lon_ * u,
               cos_lat_ * n + sin_lat_ * u};
  return geodetic_from_ecef({origin_ecef_.x_m + d.x_m, origin_ecef_.y_m + d.y_m, origin_ecef_.z_m + d.z_m});
}

}  // namespace footnav::io
