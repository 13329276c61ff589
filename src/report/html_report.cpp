#include "footnav/report/html_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "footnav/pipeline/methods.hpp"
#include "footnav/report/decimate.hpp"
#include "footnav/report/gait_section.hpp"
#include "footnav/report/plots.hpp"
#include "footnav/report/svg.hpp"

namespace footnav::report {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

constexpr const char* kStyle = R"(
body{font-family:sans-serif;margin:0 auto;max-width:1000px;padding:12px 20px;color:#222;background:#fafafa}
h1{font-size:20px;margin:8px 0}h2{font-size:16px;margin:22px 0 6px;border-bottom:1px solid #ddd}
table{border-collapse:collapse;font-size:12px}td,th{padding:2px 8px;border-bottom:1px solid #eee;text-align:right}
th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}
.meta{color:#666;font-size:12px}.warn{color:#a40}
#view3d{border:1px solid #ccc;cursor:grab;background:#fbfbfb}
.scroll{max-height:420px;overflow-y:auto;display:inline-block;border:1px solid #ddd}
#selfcheck{font-size:10px;color:#999}
h3{font-size:14px;margin:14px 0 4px}.gait-grid{display:flex;flex-wrap:wrap;gap:6px}
)";

/// Coordinates as a flat JSON array [x0,y0,z0,x1,...], centimetre resolution.
void append_xyz(std::string& out, const std::vector<Point3>& p, const std::vector<size_t>& keep) {
  out += '[';
  bool first = true;
  for (size_t k : keep) {
    if (!first) out += ',';
    first = false;
    out += num(p[k].x, 2) + ',' + num(p[k].y, 2) + ',' + num(p[k].z, 2);
  }
  out += ']';
}

/// At most `max_points` points, by raising the RDP tolerance until they fit.
std::vector<size_t> decimate_to(const std::vector<Point3>& p, size_t max_points) {
  double tol = 0.01;  // m
  std::vector<size_t> keep = decimate_polyline(p, tol);
  while (keep.size() > max_points && tol < 1e3) keep = decimate_polyline(p, tol *= 2);
  return keep;
}

std::string row(const std::string& name, const std::string& value) {
  return "<tr><td>" + xml_escape(name) + "</td><td>" + xml_escape(value) + "</td></tr>";
}

}  // namespace

bool reads_as_loop(const pipeline::Summary& s, bool closed_loop_truth) {
  return closed_loop_truth ||
         (s.distance_2d_m > 0 && s.return_error_2d_m <= kClosedLoopFraction * s.distance_2d_m);
}

bool has_paper_segments(const pipeline::Summary& s) {
  const pipeline::MethodInfo* m = pipeline::find_method(s.method);
  return m != nullptr && m->settings == pipeline::SettingsKind::kPaper;
}

std::string_view report_style() { return kStyle; }

std::string summary_table_html(const pipeline::Summary& s, bool closed_loop_truth, const std::string& id) {
  std::string out;
  out += fmt::format("<table id=\"{}\" data-steps=\"{}\"><tbody>", xml_escape(id), s.steps);
  out += row("samples", std::to_string(s.samples));
  out += row("duration", num(s.duration_s, 2) + " s");
  out += row("steps", std::to_string(s.steps));
  out += row("distance (2D, over steps)", num(s.distance_2d_m, 2) + " m");
  out += row("final position (E, N, U)", num(s.final_position_m[0], 3) + ", " +
                                            num(s.final_position_m[1], 3) + ", " +
                                            num(s.final_position_m[2], 3) + " m");
  if (reads_as_loop(s, closed_loop_truth)) {
    out += row("return error 2D / 3D", num(s.return_error_2d_m, 3) + " / " + num(s.return_error_3d_m, 3) + " m");
    if (s.distance_2d_m > 0)
      out += row("return error / distance", num(100 * s.return_error_2d_m / s.distance_2d_m, 2) + " %");
  } else {
    // An open walk: where it ended is no error, only how far it went.
    out += row("start-to-end distance 2D / 3D (open walk)",
               num(s.return_error_2d_m, 3) + " / " + num(s.return_error_3d_m, 3) + " m");
  }
  if (has_paper_segments(s))
    out += row("motion segments by C1 / C2 (Eq. 9, 10)",
               std::to_string(s.c1_segments) + " / " + std::to_string(s.c2_segments));
  const auto& f = s.faults;
  out += row("bridged samples (non-finite, non-finite mag, repeated, backward, gaps)",
             fmt::format("{}, {}, {}, {}, {}", f.nonfinite_samples, f.nonfinite_mag,
                         f.repeated_timestamps, f.backward_timestamps, f.gaps));
  out += "</tbody></table>\n";
  return out;
}

std::string html_report(const ReportData& d) {
  static const pipeline::TrackResult kEmpty;
  const pipeline::TrackResult& r = d.result ? *d.result : kEmpty;
  const pipeline::Summary& s = r.summary;
  std::string out;
  out.reserve(1 << 20);
  out += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
  out += "<title>" + xml_escape(d.title) + "</title><style>" + kStyle + "</style></head><body>\n";
  out += "<h1>" + xml_escape(d.title) + "</h1>";
  out += fmt::format("<p class=\"meta\">{} &middot; format {} &middot; method {} &middot; footnav 0.1.0</p>\n",
                     xml_escape(d.recording_path), xml_escape(d.format), xml_escape(d.method));
  for (const std::string& w : d.warnings) out += "<p class=\"warn\">" + xml_escape(w) + "</p>";

  // Summary.
  out += "<h2>Summary</h2>";
  out += summary_table_html(s, d.closed_loop_truth, "summary");

  if (d.truth || !d.metrics.empty()) {
    out += "<h2>Errors against the truth</h2>";
    if (!d.truth_label.empty()) out += "<p class=\"meta\">truth: " + xml_escape(d.truth_label) + "</p>";
    out += "<table id=\"metrics\"><thead><tr><th>metric</th><th>value</th></tr></thead><tbody>";
    for (const auto& [name, v] : d.metrics) {
      const bool count = std::isfinite(v) && v == std::floor(v) && name.find("_m") == std::string::npos;
      out += row(name, !std::isfinite(v) ? "-" : count ? fmt::format("{:.0f}", v) : num(v, 3));
    }
    out += "</tbody></table>\n";
  }

  out += "<h2>Top view</h2>\n";
  if (!d.footprints_label.empty()) out += "<p class=\"meta\">" + xml_escape(d.footprints_label) + "</p>";
  out += top_view_svg(r, d.truth, TopViewOptions{}, d.footprints);
  out += "\n<h2>3D view</h2>\n<canvas id=\"view3d\" width=\"900\" height=\"520\"></canvas>\n";

  const std::vector<Floor> floors = floors_of(r);
  out += "<h2>Height</h2>\n";
  if (!floors.empty())
    out += fmt::format("<p class=\"meta\">{} floors detected from the stance heights</p>", floors.size());
  out += height_svg(r, floors, d.truth, 900, 260);
  out += "\n<h2>Heading</h2>\n";
  out += heading_svg(r, 900, 260);
  out += "\n<h2>Gait segmentation</h2>\n";
  if (d.gait_events)
    out += "<p class=\"meta\">" + xml_escape(d.gait_events_label) +
           ": initial contacts solid, terminal contacts dashed</p>";
  out += gait_svg(r, d.gait, 0, 0, 900, 340, "gait", d.gait_events);
  if (!r.steps.empty() && !r.poses.empty()) {
    // A closer look where the walk starts: single steps are visible there.
    const double t0 = r.poses.front().t_s;
    const double a = std::max(0.0, r.steps.front().t_start_s - t0 - 2);
    const double b = std::min(r.poses.back().t_s - t0, a + 15);
    if (b - a < 0.8 * s.duration_s) {
      out += fmt::format("<p class=\"meta\">detail: {} s to {} s</p>", num(a), num(b));
      out += gait_svg(r, d.gait, a, b, 900, 340, "gait-detail", d.gait_events);
    }
  }

  // Per-step table.
  out += "\n<h2>Steps</h2>\n<div class=\"scroll\"><table id=\"steps\"><thead><tr><th>step</th>"
         "<th>t start (s)</th><th>duration (s)</th><th>length 2D (m)</th><th>dz (m)</th>"
         "<th>heading (deg)</th><th>Vz max (m/s)</th><th>class (Eq. 13)</th><th>|E_v| (m/s)</th>"
         "</tr></thead><tbody>";
  const double t_origin = r.poses.empty() ? 0 : r.poses.front().t_s;
  for (const core::StepEvent& st : r.steps) {
    const core::Vec3 dp = st.p_end_w - st.p_start_w;
    out += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
                       "<td>{}</td><td>{}</td><td>{}</td></tr>",
                       st.index, num(st.t_start_s - t_origin, 2), num(st.t_end_s - st.t_start_s, 2),
                       num(std::hypot(double(dp.x), double(dp.y)), 3), num(dp.z, 3),
                       num(st.heading_rad * kRadToDeg, 1), num(st.vz_max_mps, 2),
                       st.height_class > 0 ? "up" : st.height_class < 0 ? "down" : "level",
                       num(st.velocity_error_w.norm(), 3));
  }
  out += "</tbody></table></div>\n";
  out += gait_section_html(r);

  // Data of the 3D view, decimated.
  std::vector<Point3> path;
  path.reserve(r.poses.size());
  for (const core::Pose& p : r.poses) path.push_back({p.p_w.x, p.p_w.y, p.p_w.z});
  out += "<script type=\"application/json\" id=\"track-data\">{\"path\":";
  append_xyz(out, path, decimate_to(path, d.max_points_3d));
  std::vector<Point3> st3;
  std::vector<size_t> all;
  for (const core::StepEvent& st : r.steps) {
    all.push_back(st3.size());
    st3.push_back({st.p_end_w.x, st.p_end_w.y, st.p_end_w.z});
  }
  out += ",\"steps\":";
  append_xyz(out, st3, all);
  if (d.truth) {
    std::vector<Point3> tp;
    for (const core::Vec3& p : d.truth->p_w) tp.push_back({p.x, p.y, p.z});
    out += ",\"truth\":";
    append_xyz(out, tp, decimate_to(tp, d.max_points_3d));
  }
  if (d.footprints) {
    std::vector<Point3> fp;
    std::vector<size_t> every;
    for (const core::Vec3& p : *d.footprints) every.push_back(fp.size()), fp.push_back({p.x, p.y, p.z});
    out += ",\"footprints\":";
    append_xyz(out, fp, every);
  }
  out += "}</script>\n<pre id=\"selfcheck\">page script did not run</pre>\n<script>\n";
  out += report_script();
  out += "\n</script>\n</body></html>\n";
  return out;
}

}  // namespace footnav::report
