// WGS84 geodesy of the maps: known points, round trips, the tangent plane's directions and
// the --origin text.
#include "footnav/io/geo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "footnav/io/utc_time.hpp"

namespace footnav::io {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180;

TEST(Geo, KnownEcefPoints) {
  const Ecef e0 = ecef_from_geodetic({0, 0, 0});
  EXPECT_NEAR(e0.x_m, kWgs84A_m, 1e-6);
  EXPECT_NEAR(e0.y_m, 0, 1e-6);
  EXPECT_NEAR(e0.z_m, 0, 1e-6);
  const Ecef pole = ecef_from_geodetic({90, 0, 100});
  EXPECT_NEAR(pole.x_m, 0, 1e-6);
  EXPECT_NEAR(pole.z_m, 6356752.314245 + 100, 1e-5);  // WGS84's semi-minor axis, + 100 m
  const Ecef east = ecef_from_geodetic({0, 90, 0});
  EXPECT_NEAR(east.y_m, kWgs84A_m, 1e-6);
}

TEST(Geo, GeodeticEcefRoundTrip) {
  for (double lat : {-89.9, -60.0, -33.8568, 0.0, 1.2903, 45.0, 48.137, 78.2, 89.99})
    for (double lon : {-179.5, -73.98, 0.0, 11.575, 103.85, 180.0})
      for (double h : {-100.0, 0.0, 8848.0}) {
        const Geodetic g = geodetic_from_ecef(ecef_from_geodetic({lat, lon, h}));
        EXPECT_NEAR(g.lat_deg, lat, 1e-11) << lat << " " << lon << " " << h;
        EXPECT_NEAR(std::remainder(g.lon_deg - lon, 360), 0, 1e-11);
        EXPECT_NEAR(g.height_m, h, 1e-6);
      }
}

TEST(Geo, TangentPlaneNorthAndEastAreTheEllipsoidsRadii) {
  const double f = 1 / 298.257223563, e2 = f * (2 - f);  // WGS84, independent of the header
  for (double lat : {0.0, 48.137, -70.0}) {
    const LocalTangentPlane plane({lat, 11.575, 0, 0});
    const double s = std::sin(lat * kDeg), w = std::sqrt(1 - e2 * s * s);
    const double m = 6378137.0 * (1 - e2) / (w * w * w), n = 6378137.0 / w;
    // 10 m north: the latitude grows by 10 / M rad; 10 m east: the longitude by 10 / (N cos lat).
    const Geodetic north = plane.to_geodetic(0, 10, 0);
    EXPECT_NEAR((north.lat_deg - lat) * kDeg * m, 10, 1e-5);
    EXPECT_NEAR(north.lon_deg, 11.575, 1e-12);
    const Geodetic east = plane.to_geodetic(10, 0, 0);
    EXPECT_NEAR((east.lon_deg - 11.575) * kDeg * n * std::cos(lat * kDeg), 10, 1e-5);
    EXPECT_NEAR(east.lat_deg, lat, 1e-9);
    // Up is up; and the plane leaves the curved surface by d^2 / 2R (7.8 cm at 1 km).
    EXPECT_NEAR(plane.to_geodetic(0, 0, 3).height_m, 3, 1e-6);
    EXPECT_NEAR(plane.to_geodetic(0, 1000, 0).height_m, 1000.0 * 1000 / (2 * m), 2e-3);
  }
}

TEST(Geo, NorthDegIsTheBearingOfTheTracksY) {
  const LocalTangentPlane turned({48.0, 11.0, 90, 0});
  double e = 0, n = 0;
  turned.enu_of_track(0, 1, &e, &n);  // +y at bearing 90: east
  EXPECT_NEAR(e, 1, 1e-12);
  EXPECT_NEAR(n, 0, 1e-12);
  turned.enu_of_track(1, 0, &e, &n);  // +x at bearing 180: south
  EXPECT_NEAR(e, 0, 1e-12);
  EXPECT_NEAR(n, -1, 1e-12);
  const LocalTangentPlane plain({48.0, 11.0, 0, 0});
  plain.enu_of_track(2, 3, &e, &n);
  EXPECT_DOUBLE_EQ(e, 2);
  EXPECT_DOUBLE_EQ(n, 3);
}

TEST(Geo, OriginText) {
  MapOrigin o;
  std::string error;
  ASSERT_TRUE(parse_map_origin("48.137, 11.575", &o, &error)) << error;
  EXPECT_DOUBLE_EQ(o.lat_deg, 48.137);
  EXPECT_DOUBLE_EQ(o.lon_deg, 11.575);
  EXPECT_DOUBLE_EQ(o.north_deg, 0);
  ASSERT_TRUE(parse_map_origin("-33.8568,151.2153,-120", &o, &error)) << error;
  EXPECT_DOUBLE_EQ(o.north_deg, -120);
  for (const char* bad : {"", "48", "48,", "48,11,", "a,b", "91,0", "0,-181", "0,0,361", "1,2,3,4", "nan,0"}) {
    error.clear();
    EXPECT_FALSE(parse_map_origin(bad, &o, &error)) << bad;
    EXPECT_NE(error.find("expected LAT,LON[,NORTH_DEG]"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
}

TEST(UtcTime, TextAndBack) {
  EXPECT_EQ(utc_time_text(0), "1970-01-01T00:00:00.000Z");
  double t = 0;
  ASSERT_TRUE(parse_utc_time("2026-05-01T09:30:00.250Z", &t));
  EXPECT_EQ(utc_time_text(t), "2026-05-01T09:30:00.250Z");
  EXPECT_EQ(utc_time_text(t + 59.9996), "2026-05-01T09:31:00.250Z");
  for (const char* bad : {"", "2026-05-01", "2026-05-01T09:30:00", "2026-13-01T00:00:00Z", "2026-04-31T00:00:00Z",
                          "yesterday", "2026-05-01T09:30:00Zjunk"})
    EXPECT_FALSE(parse_utc_time(bad, &t)) << bad;
}

}  // namespace
}  // namespace footnav::io
