#include "footnav/report/map_collector.hpp"

#include <cmath>

#include "footnav/io/geojson_writer.hpp"
#include "footnav/io/gpx_writer.hpp"
#include "footnav/report/floors.hpp"

namespace footnav::report {

namespace {

io::MapPoint point_of(const core::Pose& p) {
  return {p.t_s, double(p.p_w.x), double(p.p_w.y), double(p.p_w.z)};
}

/// Floor numbers from the stance heights: a step landing inside a level visit gets that floor,
/// counted from the floor the walk started on; a step on the stairs gets none.
void assign_floors(io::MapTrack* track, double t0_s, double z0_m) {
  std::vector<double> t{t0_s}, z{z0_m};
  for (const io::MapStep& s : track->steps) {
    t.push_back(s.t_end_s);
    z.push_back(s.z_m);
  }
  if (!changes_height(z)) {
    for (io::MapStep& s : track->steps) s.floor = 0;
    return;
  }
  const std::vector<Floor> floors = detect_floors(t, z);
  if (floors.empty()) return;
  auto floor_at = [&](double t_s) -> int {
    for (size_t f = 0; f < floors.size(); ++f)
      for (const FloorVisit& v : floors[f].visits)
        if (t_s >= v.t_start_s && t_s <= v.t_end_s) return int(f);
    return -1;
  };
  int start = floor_at(t0_s);
  if (start < 0) {  // started on the stairs: the floor nearest in height
    start = 0;
    for (size_t f = 1; f < floors.size(); ++f)
      if (std::abs(floors[f].height_m - z0_m) < std::abs(floors[size_t(start)].height_m - z0_m)) start = int(f);
  }
  for (io::MapStep& s : track->steps) {
    const int f = floor_at(s.t_end_s);
    if (f >= 0) s.floor = f - start;
  }
}

}  // namespace

void MapCollector::pose(const core::Pose& p) {
  bool keep = !have_last_;
  if (!keep && !track_.line.empty()) {
    const io::MapPoint& k = track_.line.back();
    const double d = std::sqrt(std::pow(double(p.p_w.x) - k.x_m, 2) + std::pow(double(p.p_w.y) - k.y_m, 2) +
                               std::pow(double(p.p_w.z) - k.z_m, 2));
    keep = d >= min_spacing_m_ || (in_swing_ && p.stance);  // far enough, or the landing
  }
  in_swing_ = !p.stance;
  if (keep) track_.line.push_back(point_of(p));
  last_ = p;
  have_last_ = true;
  last_kept_ = keep;
}

void MapCollector::step(const core::StepEvent& s) {
  io::MapStep m;
  m.index = s.index;
  m.t_start_s = s.t_start_s;
  m.t_end_s = s.t_end_s;
  m.x_m = double(s.p_end_w.x);
  m.y_m = double(s.p_end_w.y);
  m.z_m = double(s.p_end_w.z);
  track_.steps.push_back(m);
}

io::MapTrack MapCollector::finish(const std::string& name, double start_utc_s) {
  if (have_last_ && !last_kept_) track_.line.push_back(point_of(last_));
  track_.name = name;
  track_.start_utc_s = start_utc_s;
  if (!track_.line.empty()) assign_floors(&track_, track_.line.front().t_s, track_.line.front().z_m);
  return std::move(track_);
}

io::Status write_maps(const io::MapTrack& track, const io::MapOrigin& origin, const std::string& geojson_path,
                      const std::string& gpx_path) {
  const io::LocalTangentPlane plane(origin);
  if (!geojson_path.empty())
    if (io::Status st = io::write_geojson(geojson_path, track, plane); !st.ok()) return st;
  if (!gpx_path.empty())
    if (io::Status st = io::write_gpx(gpx_path, track, plane); !st.ok()) return st;
  return {};
}

}  // namespace footnav::report
