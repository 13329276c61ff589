// GPX 1.1 of a track. The schema's order: waypoints (the steps) before the track.
#include "footnav/io/gpx_writer.hpp"

#include <cstdio>

#include "footnav/io/atomic_file.hpp"
#include "footnav/io/utc_time.hpp"

namespace footnav::io {

namespace {

std::string xml_text(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t') out += c;
    }
  }
  return out;
}

/// lat="..." lon="..."><ele>..</ele><time>..</time>: opening tag's end and the common children.
void write_point(AtomicFileWriter& w, const char* element, const Geodetic& g, double utc_s) {
  char buf[192];
  std::snprintf(buf, sizeof buf, "<%s lat=\"%.9f\" lon=\"%.9f\"><ele>%.3f</ele><time>", element, g.lat_deg,
                g.lon_deg, g.height_m);
  w.write(buf);
  w.write(utc_time_text(utc_s));
  w.write("</time>");
}

}  // namespace

Status write_gpx(const std::string& path, const MapTrack& track, const LocalTangentPlane& plane) {
  auto opened = AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  AtomicFileWriter& w = opened.value();
  w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<gpx version=\"1.1\" creator=\"footnav\" xmlns=\"http://www.topografix.com/GPX/1/1\">\n");
  w.write("<metadata><name>" + xml_text(track.name) + "</name></metadata>\n");
  char buf[96];
  for (const MapStep& s : track.steps) {
    write_point(w, "wpt", plane.to_geodetic(s.x_m, s.y_m, s.z_m), track.start_utc_s + s.t_end_s);
    std::snprintf(buf, sizeof buf, "<name>step %u</name>", s.index);
    w.write(buf);
    if (s.floor) {
      std::snprintf(buf, sizeof buf, "<desc>floor %d</desc>", *s.floor);
      w.write(buf);
    }
    w.write("<type>step</type></wpt>\n");
  }
  w.write("<trk><name>" + xml_text(track.name) + "</name><trkseg>\n");
  for (const MapPoint& p : track.line) {
    write_point(w, "trkpt", plane.to_geodetic(p.x_m, p.y_m, p.z_m), track.start_utc_s + p.t_s);
    w.write("</trkpt>\n");
  }
  w.write("</trkseg></trk>\n</gpx>\n");
  return w.commit();
}

}  // namespace footnav::io
