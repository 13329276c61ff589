// GeoJSON of a track: RFC 7946 FeatureCollection, coordinates [lon, lat, height] in WGS84
// (the RFC's only datum, so no "crs" member).
#include "footnav/io/geojson_writer.hpp"

#include <cstdio>

#include "footnav/io/atomic_file.hpp"

namespace footnav::io {

namespace {

/// A JSON string literal.
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// [lon, lat, height]: 1e-9 deg is 0.1 mm, below what a foot track can tell; height to 1 mm.
void write_position(AtomicFileWriter& w, const Geodetic& g) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%.9f,%.9f,%.3f]", g.lon_deg, g.lat_deg, g.height_m);
  w.write(buf);
}

}  // namespace

Status write_geojson(const std::string& path, const MapTrack& track, const LocalTangentPlane& plane) {
  auto opened = AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  AtomicFileWriter& w = opened.value();
  char buf[128];
  w.write("{\"type\":\"FeatureCollection\",\"features\":[\n");
  // The trajectory, with the time of each of its points alongside.
  w.write("{\"type\":\"Feature\",\"properties\":{\"kind\":\"track\",\"name\":");
  w.write(json_string(track.name));
  w.write(",\"times_s\":[");
  for (size_t i = 0; i < track.line.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.6f", i ? "," : "", track.line[i].t_s);
    w.write(buf);
  }
  w.write("]},\"geometry\":{\"type\":\"LineString\",\"coordinates\":[");
  for (size_t i = 0; i < track.line.size(); ++i) {
    if (i) w.put(',');
    const MapPoint& p = track.line[i];
    write_position(w, plane.to_geodetic(p.x_m, p.y_m, p.z_m));
  }
  w.write("]}}");
  for (const MapStep& s : track.steps) {
    w.write(",\n{\"type\":\"Feature\",\"properties\":{\"kind\":\"step\",");
    std::snprintf(buf, sizeof buf, "\"step\":%u,\"t_s\":%.6f,\"t_start_s\":%.6f,\"height_m\":%.3f,\"floor\":",
                  s.index, s.t_end_s, s.t_start_s, s.z_m);
    w.write(buf);
    if (s.floor)
      w.write_int(*s.floor);
    else
      w.write("null");
    w.write("},\"geometry\":{\"type\":\"Point\",\"coordinates\":");
    write_position(w, plane.to_geodetic(s.x_m, s.y_m, s.z_m));
    w.write("}}");
  }
  w.write("\n]}\n");
  return w.commit();
}

}  // namespace footnav::io
