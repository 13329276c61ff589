// footnav track --geojson / --gpx: a simulated rectangle walk on the map. The geodetic
// polyline must have the lengths of the track it came from, the step points the steps, the
// files must parse (JSON, XML), and a bad --origin is one line and a non-zero exit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../report/xml_check.hpp"
#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using footnav::test::run_footnav;
using footnav::test::scratch_dir;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Enu {
  double x, y, z;
};

/// Trajectory CSV rows by time (ns, to match times printed to different precisions).
std::map<long long, Enu> trajectory(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // header
  std::map<long long, Enu> out;
  while (std::getline(in, line)) {
    double t, x, y, z;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &y, &z) == 4) out[std::llround(t * 1e6)] = {x, y, z};
  }
  return out;
}

/// Great-circle distance by the haversine formula on a sphere of radius r_m.
double haversine_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg, double r_m) {
  const double dlat = (lat2_deg - lat1_deg) * kDeg, dlon = (lon2_deg - lon1_deg) * kDeg;
  const double a = std::pow(std::sin(dlat / 2), 2) +
                   std::cos(lat1_deg * kDeg) * std::cos(lat2_deg * kDeg) * std::pow(std::sin(dlon / 2), 2);
  return 2 * r_m * std::asin(std::sqrt(a));
}

/// The radius of the sphere that has the WGS84 ellipsoid's lengths at latitude lat in the
/// direction of a segment (dlat, dlon): meridian radius M north-south, prime-vertical N
/// east-west, 1/R^2 = cos^2(a)/M^2 + sin^2(a)/N^2 between (a the azimuth on the ellipsoid).
double local_radius_m(double lat_deg, double dlat_deg, double dlon_deg) {
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double s = std::sin(lat_deg * kDeg);
  const double w = std::sqrt(1 - e2 * s * s);
  const double m = a * (1 - e2) / (w * w * w), n = a / w;
  const double north = m * dlat_deg, east = n * std::cos(lat_deg * kDeg) * dlon_deg;
  const double az = std::atan2(east, north);
  return 1 / std::sqrt(std::pow(std::cos(az) / m, 2) + std::pow(std::sin(az) / n, 2));
}

/// Initial bearing from point 1 to point 2, deg clockwise from north in 0..360.
double bearing_deg(double lat1, double lon1, double lat2, double lon2) {
  const double p1 = lat1 * kDeg, p2 = lat2 * kDeg, dl = (lon2 - lon1) * kDeg;
  const double b = std::atan2(std::sin(dl) * std::cos(p2),
                              std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl));
  return std::fmod(b / kDeg + 360, 360);
}

class MapsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir("maps");
    rec_ = (dir_ / "walk.csv").string();
    const auto sim = run_footnav("simulate --scenario rectangle --seed 3 -q -o " + rec_, dir_);
    ASSERT_EQ(sim.status, 0) << sim.output;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Tracks the walk into the trajectory, steps, GeoJSON and GPX for one --origin.
  void track(const std::string& origin, const std::string& extra = "") {
    const auto r = run_footnav("track " + rec_ + " -q -o " + path("traj.csv") + " --steps " + path("steps.csv") +
                                   " --geojson " + path("walk.geojson") + " --gpx " + path("walk.gpx") +
                                   " --origin " + origin + " " + extra,
                               dir_);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
  std::string rec_;
};

TEST_F(MapsCli, GeodeticLengthsAreTheTracksLengths) {
  // The equator (where the meridian and prime-vertical radii differ most) and a mid latitude
  // with the frame turned.
  for (const std::string origin : {"1.2903,103.8519", "48.137,11.575,30", "-33.8568,151.2153,-120"}) {
    SCOPED_TRACE(origin);
    track(origin);
    std::ifstream in(path("walk.geojson"));
    const json doc = json::parse(in);  // throws, failing the test, on anything that is not JSON
    ASSERT_EQ(doc["type"], "FeatureCollection");
    const json& line = doc["features"][0];
    ASSERT_EQ(line["geometry"]["type"], "LineString");
    const json& coords = line["geometry"]["coordinates"];
    const json& times = line["properties"]["times_s"];
    ASSERT_EQ(coords.size(), times.size());
    ASSERT_GT(coords.size(), 50u);

    const auto traj = trajectory(path("traj.csv"));
    double enu_total = 0, geo_total = 0;
    size_t checked = 0;
    for (size_t i = 1; i < coords.size(); ++i) {
      ASSERT_EQ(coords[i].size(), 3u) << "[lon, lat, height]";
      const auto a = traj.find(std::llround(times[i - 1].get<double>() * 1e6));
      const auto b = traj.find(std::llround(times[i].get<double>() * 1e6));
      ASSERT_TRUE(a != traj.end() && b != traj.end()) << "a line point that is not a pose, at " << times[i];
      const double enu = std::hypot(b->second.x - a->second.x, b->second.y - a->second.y);
      const double lon1 = coords[i - 1][0], lat1 = coords[i - 1][1], lon2 = coords[i][0], lat2 = coords[i][1];
      const double r = local_radius_m((lat1 + lat2) / 2, lat2 - lat1, lon2 - lon1);
      const double geo = haversine_m(lat1, lon1, lat2, lon2, r);
      enu_total += enu;
      geo_total += geo;
      // 0.1 %, plus the 1e-9 deg (0.1 mm) the coordinates are written to.
      if (enu > 0.1) {
        EXPECT_NEAR(geo, enu, 1e-3 * enu + 2e-4) << "segment " << i;
        ++checked;
      }
    }
    EXPECT_GT(checked, 50u);
    EXPECT_GT(enu_total, 20.0) << "the rectangle is 26 m round";
    EXPECT_NEAR(geo_total, enu_total, 1e-3 * enu_total);
    // The height is the track's (the origin on the ellipsoid): a flat walk stays near 0 m.
    for (const json& c : coords) EXPECT_LT(std::abs(c[2].get<double>()), 0.2);
  }
}

TEST_F(MapsCli, StepsArePointsWithTimeHeightAndFloor) {
  track("48.137,11.575");
  std::ifstream in(path("walk.geojson"));
  const json doc = json::parse(in);
  std::vector<json> steps;
  for (const json& f : doc["features"])
    if (f["geometry"]["type"] == "Point") steps.push_back(f);
  // The steps CSV: index,t_start_s,t_end_s,...
  std::ifstream sc(path("steps.csv"));
  std::string line;
  std::getline(sc, line);
  std::vector<double> t_end;
  while (std::getline(sc, line)) {
    int index;
    double t0, t1;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf", &index, &t0, &t1), 3);
    t_end.push_back(t1);
  }
  ASSERT_EQ(steps.size(), t_end.size());
  ASSERT_GT(steps.size(), 20u);
  for (size_t i = 0; i < steps.size(); ++i) {
    const json& p = steps[i]["properties"];
    EXPECT_EQ(p["step"].get<size_t>(), i + 1);
    EXPECT_NEAR(p["t_s"].get<double>(), t_end[i], 1e-6);
    EXPECT_LT(std::abs(p["height_m"].get<double>()), 0.2);
    EXPECT_EQ(p["floor"], 0) << "a flat walk is on the floor it started on";
    EXPECT_EQ(steps[i]["geometry"]["coordinates"].size(), 3u);
  }
}

TEST_F(MapsCli, NorthDegTurnsTheTrackFrame) {
  // The simulated walk sets off along the frame's +x. With north 0, +x is east; with 90
  // (+y at bearing 90), +x points south.
  for (const auto& [origin, expected] : std::vector<std::pair<std::string, double>>{
           {"48.137,11.575", 90}, {"48.137,11.575,90", 180}, {"48.137,11.575,-45", 45}}) {
    SCOPED_TRACE(origin);
    track(origin);
    std::ifstream in(path("walk.geojson"));
    const json doc = json::parse(in);
    const json& start = doc["features"][0]["geometry"]["coordinates"][0];
    const json& third_step = doc["features"][3]["geometry"]["coordinates"];
    const double b = bearing_deg(start[1], start[0], third_step[1], third_step[0]);
    EXPECT_NEAR(std::remainder(b - expected, 360), 0, 10) << b;
  }
}

TEST_F(MapsCli, GpxIsWellFormedWithATrackAndAWaypointPerStep) {
  track("48.137,11.575", "--start-time 2026-05-01T09:30:00Z");
  const std::string gpx = slurp(path("walk.gpx"));
  EXPECT_EQ(footnav::test::xml_fault(gpx), "");
  EXPECT_NE(gpx.find("<gpx version=\"1.1\""), std::string::npos);
  EXPECT_NE(gpx.find("xmlns=\"http://www.topografix.com/GPX/1/1\""), std::string::npos);
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = gpx.find(what); at != std::string::npos; at = gpx.find(what, at + 1)) ++n;
    return n;
  };
  std::ifstream in(path("walk.geojson"));
  const json doc = json::parse(in);
  EXPECT_EQ(count("<trkpt "), doc["features"][0]["geometry"]["coordinates"].size());
  EXPECT_EQ(count("<wpt "), doc["features"].size() - 1);
  EXPECT_EQ(count("<ele>"), count("<trkpt ") + count("<wpt "));
  EXPECT_EQ(count("<time>"), count("<trkpt ") + count("<wpt "));
  // The schema's order: every waypoint before the track.
  EXPECT_LT(gpx.rfind("<wpt "), gpx.find("<trk>"));
  // The first track point: the start, at the start time.
  const size_t first = gpx.find("<trkpt ");
  double lat = 0, lon = 0;
  ASSERT_EQ(std::sscanf(gpx.c_str() + first, "<trkpt lat=\"%lf\" lon=\"%lf\"", &lat, &lon), 2);
  EXPECT_NEAR(lat, 48.137, 1e-7);
  EXPECT_NEAR(lon, 11.575, 1e-7);
  EXPECT_NE(gpx.find("<time>2026-05-01T09:30:00.000Z</time>", first), std::string::npos);
}

TEST_F(MapsCli, BadOriginIsOneLineAndNoFile) {
  for (const std::string origin : {"91,3", "48.1", "north,south", "48,11,400", "48,181", "'48,11,'"}) {
    SCOPED_TRACE(origin);
    const auto r = run_footnav("track " + rec_ + " -q --geojson " + path("bad.geojson") + " --origin " + origin, dir_);
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find("--origin"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("expected LAT,LON"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("bad.geojson")));
  }
  const auto none = run_footnav("track " + rec_ + " -q --gpx " + path("bad.gpx"), dir_);
  EXPECT_NE(none.status, 0);
  EXPECT_EQ(std::count(none.output.begin(), none.output.end(), '\n'), 1) << none.output;
  EXPECT_FALSE(fs::exists(path("bad.gpx")));
  const auto time = run_footnav("track " + rec_ + " -q --gpx " + path("bad.gpx") +
                                    " --origin 48,11 --start-time yesterday", dir_);
  EXPECT_NE(time.status, 0);
  EXPECT_NE(time.output.find("--start-time"), std::string::npos) << time.output;
}

TEST(MapsCliFloors, StepsCountFloorsFromTheStartAndNoneOnTheStairs) {
  // paper-4: up two flights to the floor above, a lap there, and back down the same way.
  const fs::path d = scratch_dir("maps_floors");
  const std::string rec = (d / "walk.csv").string(), map = (d / "walk.geojson").string();
  ASSERT_EQ(run_footnav("simulate --scenario paper-4 --seed 1 -q -o " + rec, d).status, 0);
  const auto r = run_footnav("track " + rec + " -q --geojson " + map + " --origin 48.137,11.575", d);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(map);
  const json doc = json::parse(in);
  std::string floors;  // one character per step: its floor, or '.' on the stairs
  for (const json& f : doc["features"]) {
    if (f["geometry"]["type"] != "Point") continue;
    const json& fl = f["properties"]["floor"];
    floors += fl.is_null() ? '.' : char('0' + fl.get<int>());
  }
  ASSERT_EQ(floors.size(), 110u) << floors;
  EXPECT_EQ(floors.front(), '0') << floors;
  EXPECT_EQ(floors.back(), '0') << floors;
  EXPECT_GT(std::count(floors.begin(), floors.end(), '1'), 60) << floors;
  EXPECT_GT(std::count(floors.begin(), floors.end(), '.'), 10) << floors;  // 48 risers
  EXPECT_EQ(floors.find_first_not_of("01."), std::string::npos) << floors;
  // Up once and down once: 0... then stairs, 1..., stairs, 0...
  std::string runs;
  for (const char c : floors)
    if (runs.empty() || runs.back() != c) runs += c;
  EXPECT_EQ(runs, "0.1.0") << floors;
  fs::remove_all(d);
}

}  // namespace
