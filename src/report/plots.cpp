#include "footnav/report/plots.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/eval/stance.hpp"
#include "footnav/report/decimate.hpp"
#include "footnav/report/svg.hpp"
#include "footnav/report/unwrap.hpp"

namespace footnav::report {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

/// Stance intervals [t0, t1] in s since t_origin, merged when closer than `min_gap_s`.
std::vector<std::pair<double, double>> stance_intervals(const std::vector<core::Pose>& poses,
                                                        double t_origin, double min_gap_s) {
  std::vector<std::pair<double, double>> out;
  for (size_t i = 0; i < poses.size(); ++i) {
    if (!poses[i].stance) continue;
    size_t j = i;
    while (j + 1 < poses.size() && poses[j + 1].stance) ++j;
    const double a = poses[i].t_s - t_origin, b = poses[j].t_s - t_origin;
    if (!out.empty() && a - out.back().second < min_gap_s)
      out.back().second = b;
    else
      out.push_back({a, b});
    i = j;
  }
  return out;
}

}  // namespace

std::vector<core::Vec3> stances(const pipeline::TrackResult& result) {
  return eval::stance_positions(result.poses, result.steps);
}

std::vector<Floor> floors_of(const pipeline::TrackResult& result, const FloorSettings& s) {
  std::vector<double> t, z;
  if (result.poses.empty()) return {};
  const double t0 = result.poses.front().t_s;
  t.push_back(0);
  z.push_back(result.poses.front().p_w.z);
  for (const core::StepEvent& st : result.steps) {
    t.push_back(st.t_end_s - t0);
    z.push_back(st.p_end_w.z);
  }
  if (!changes_height(z, s)) return {};
  return detect_floors(t, z, s);
}

std::string top_view_svg(const pipeline::TrackResult& result, const eval::Trajectory* truth,
                         const TopViewOptions& o, const std::vector<core::Vec3>* footprints) {
  std::string out = svg_open(o.width_px, o.height_px, o.id, "plot topview");
  // Extent of everything drawn.
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
    y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  };
  for (const core::Pose& p : result.poses) grow(p.p_w.x, p.p_w.y);
  if (truth)
    for (const core::Vec3& p : truth->p_w) grow(p.x, p.y);
  if (footprints)
    for (const core::Vec3& p : *footprints) grow(p.x, p.y);
  if (!std::isfinite(x_lo)) x_lo = y_lo = -1, x_hi = y_hi = 1;
  // At least 2 m across, 5 % margin, then one scale for both axes (px per m).
  const double cx = (x_lo + x_hi) / 2, cy = (y_lo + y_hi) / 2;
  const double dx = std::max(2.0, (x_hi - x_lo) * 1.1), dy = std::max(2.0, (y_hi - y_lo) * 1.1);
  PlotFrame f;
  f.left = o.axes ? 56 : 4;
  f.top = o.axes ? 26 : 4;
  f.width = o.width_px - f.left - (o.axes ? 14 : 4);
  f.height = o.height_px - f.top - (o.axes ? 44 : 4);
  const double scale = std::min(f.width / dx, f.height / dy);
  f.x_lo = cx - f.width / scale / 2, f.x_hi = cx + f.width / scale / 2;
  f.y_lo = cy - f.height / scale / 2, f.y_hi = cy + f.height / scale / 2;
  if (o.axes) {
    draw_axes(out, f, "x east (m)", "y north (m)");
  } else {
    out += fmt::format(R"(<rect x="0" y="0" width="{}" height="{}" fill="#fff" stroke="#ccc"/>)",
                       num(o.width_px), num(o.height_px));
  }
  if (truth) {
    std::vector<Point2> px;
    px.reserve(truth->size());
    for (const core::Vec3& p : truth->p_w) px.push_back({f.px(p.x), f.py(p.y)});
    std::vector<Point2> kept;
    for (size_t k : decimate_polyline(px, o.tolerance_px)) kept.push_back(px[k]);
    append_path(out, kept,
                R"(class="truth-path" fill="none" stroke="#888" stroke-width="1.5" stroke-dasharray="5 3")");
  }
  {
    std::vector<Point2> px;
    px.reserve(result.poses.size());
    for (const core::Pose& p : result.poses) px.push_back({f.px(p.p_w.x), f.py(p.p_w.y)});
    std::vector<Point2> kept;
    for (size_t k : decimate_polyline(px, o.tolerance_px)) kept.push_back(px[k]);
    append_path(out, kept,
                R"(class="track-path" fill="none" stroke="#1f5fbf" stroke-width="1.4" stroke-linejoin="round")");
  }
  if (footprints && !footprints->empty()) {
    out += R"(<g class="footprints" fill="none" stroke="#8a2be2" stroke-width="1.3">)";
    for (const core::Vec3& p : *footprints)
      if (p.is_finite())
        out += fmt::format(R"(<rect class="footprint" x="{}" y="{}" width="7" height="7"/>)",
                           num(f.px(p.x) - 3.5), num(f.py(p.y) - 3.5));
    out += "</g>";
  }
  if (o.step_markers && !result.steps.empty()) {
    out += R"(<g class="steps" fill="#1f5fbf" fill-opacity="0.55" stroke="none">)";
    for (const core::StepEvent& st : result.steps)
      out += fmt::format(R"(<circle class="step-marker" cx="{}" cy="{}" r="2.4"/>)",
                         num(f.px(st.p_end_w.x)), num(f.py(st.p_end_w.y)));
    out += "</g>";
  }
  if (!result.poses.empty()) {
    const core::Vec3 s = result.poses.front().p_w, e = result.poses.back().p_w;
    out += fmt::format(
        R"(<circle class="start-marker" cx="{}" cy="{}" r="6" fill="#2a2" stroke="#fff" stroke-width="1.5"><title>start</title></circle>)",
        num(f.px(s.x)), num(f.py(s.y)));
    out += fmt::format(
        R"(<rect class="end-marker" x="{}" y="{}" width="10" height="10" fill="#d22" stroke="#fff" stroke-width="1.5"><title>end</title></rect>)",
        num(f.px(e.x) - 5), num(f.py(e.y) - 5));
  }
  if (o.axes) {
    scale_bar_and_north(out, f, scale);
    std::vector<std::pair<std::string, std::string>> items{
        {"track", R"(stroke="#1f5fbf" stroke-width="2")"}};
    if (truth) items.push_back({"truth", R"(stroke="#888" stroke-width="2" stroke-dasharray="5 3")"});
    const bool fp = footprints && !footprints->empty();
    if (fp) items.push_back({"footprints", R"(stroke="#8a2be2" stroke-width="7")"});
    legend(out, f.left, 16, items);
    out += fmt::format(R"(<text x="{}" y="16" font-size="11" fill="#333">{} steps; start )"
                       R"(<tspan fill="#2a2">&#9679;</tspan> end <tspan fill="#d22">&#9632;</tspan></text>)",
                       num(f.left + (truth ? 150 : 80) + (fp ? 115 : 0)), result.steps.size());
  }
  out += "</svg>";
  return out;
}

std::string height_svg(const pipeline::TrackResult& result, const std::vector<Floor>& floors,
                       const eval::Trajectory* truth, double w, double h, const std::string& id) {
  std::string out = svg_open(w, h, id, "plot height");
  if (result.poses.empty()) return out + "</svg>";
  const double t0 = result.poses.front().t_s;
  std::vector<double> t, z;
  t.reserve(result.poses.size());
  z.reserve(result.poses.size());
  double z_lo = INFINITY, z_hi = -INFINITY;
  for (const core::Pose& p : result.poses) {
    t.push_back(p.t_s - t0);
    z.push_back(p.p_w.z);
    if (std::isfinite(z.back())) z_lo = std::min(z_lo, z.back()), z_hi = std::max(z_hi, z.back());
  }
  std::vector<double> tt, tz;
  if (truth) {
    for (size_t i = 0; i < truth->size(); ++i) {
      tt.push_back(truth->t_s[i] - t0);
      tz.push_back(truth->p_w[i].z);
      if (std::isfinite(tz.back())) z_lo = std::min(z_lo, tz.back()), z_hi = std::max(z_hi, tz.back());
    }
  }
  if (!std::isfinite(z_lo)) z_lo = 0, z_hi = 0;
  const double pad = std::max(0.25, (z_hi - z_lo) * 0.08);
  PlotFrame f;
  f.left = 56, f.top = 22, f.width = w - 70, f.height = h - 66;
  f.x_lo = 0, f.x_hi = std::max(1e-3, t.back());
  f.y_lo = z_lo - pad, f.y_hi = z_hi + pad;
  draw_axes(out, f, "time (s)", "height z (m)");
  int k = 0;
  for (const Floor& fl : floors) {
    for (const FloorVisit& v : fl.visits)
      out += fmt::format(
          R"(<rect class="floor-visit" x="{}" y="{}" width="{}" height="{}" fill="#f0b400" fill-opacity="0.18"/>)",
          num(f.px(v.t_start_s)), num(f.top), num(std::max(1.0, f.px(v.t_end_s) - f.px(v.t_start_s))),
          num(f.height));
    const double y = f.py(fl.height_m);
    out += fmt::format(
        R"(<line class="floor" x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#b07800" stroke-dasharray="6 3"/>)",
        num(f.left), num(y), num(f.left + f.width));
    out += fmt::format(R"(<text x="{}" y="{}" font-size="11" fill="#b07800" text-anchor="end">floor {}: {} m</text>)",
                       num(f.left + f.width - 4), num(y - 3), k++, num(fl.height_m, 2));
  }
  if (truth) append_series(out, f, tt, tz, R"(class="truth-path" fill="none" stroke="#888" stroke-dasharray="5 3")");
  append_series(out, f, t, z, R"(class="height-path" fill="none" stroke="#1f5fbf" stroke-width="1.3")");
  std::vector<std::pair<std::string, std::string>> items{{"height", R"(stroke="#1f5fbf" stroke-width="2")"}};
  if (truth) items.push_back({"truth", R"(stroke="#888" stroke-width="2" stroke-dasharray="5 3")"});
  if (!floors.empty()) items.push_back({"floors", R"(stroke="#b07800" stroke-dasharray="6 3")"});
  legend(out, f.left, 14, items);
  return out + "</svg>";
}

namespace {

bool has_diagnostics(const pipeline::TrackResult& result) {
  return !result.poses.empty() && result.diagnostics.size() == result.poses.size();
}

pipeline::DiagnosticsKind diagnostics_kind(const pipeline::TrackResult& result) {
  return has_diagnostics(result) ? result.diagnostics.front().kind : pipeline::DiagnosticsKind::kPaper;
}

}  // namespace

std::string heading_svg(const pipeline::TrackResult& result, double w, double h,
                        const std::string& id) {
  std::string out = svg_open(w, h, id, "plot heading");
  if (!has_diagnostics(result))
    return out + R"(<text x="10" y="20" font-size="12">no diagnostics recorded</text></svg>)";
  const bool eskf = diagnostics_kind(result) == pipeline::DiagnosticsKind::kEskf;
  const double t0 = result.poses.front().t_s;
  const size_t n = result.poses.size();
  std::vector<double> t(n), gyro(n), compass(n), fused(n);
  auto deg = [](float rad) {
    return std::isfinite(rad) ? double(core::wrap_angle(core::real(rad))) * kRadToDeg : NAN;
  };
  for (size_t i = 0; i < n; ++i) {
    const pipeline::SampleDiagnostics& d = result.diagnostics[i];
    t[i] = result.poses[i].t_s - t0;
    gyro[i] = deg(d.gyro_heading_rad);
    compass[i] = d.has_compass ? deg(d.compass_heading_rad) : NAN;
    fused[i] = deg(d.fused_heading_rad);
  }
  // Unwrapped, so that crossing +-180 deg is no jump; gyro and compass on the fused one's branch.
  fused = unwrap_degrees(fused);
  gyro = on_branch_of(unwrap_degrees(gyro), fused);
  compass = on_branch_of(unwrap_degrees(compass), fused);
  double lo = INFINITY, hi = -INFINITY;
  bool any_compass = false;
  for (const std::vector<double>* v : {&fused, &gyro, &compass})
    for (double x : *v)
      if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x), any_compass |= v == &compass;
  if (!std::isfinite(lo)) lo = -180, hi = 180;
  const double pad = std::max(10.0, (hi - lo) * 0.05);
  PlotFrame f;
  f.left = 56, f.top = 22, f.width = w - 70, f.height = h - 66;
  f.x_lo = 0, f.x_hi = std::max(1e-3, t.back());
  f.y_lo = lo - pad, f.y_hi = hi + pad;
  draw_axes(out, f, "time (s)", "heading from east, unwrapped (deg)");
  append_series(out, f, t, compass, R"(class="compass" fill="none" stroke="#e08a00" stroke-width="0.8" stroke-opacity="0.8")");
  append_series(out, f, t, gyro, R"(class="gyro" fill="none" stroke="#777" stroke-width="1")");
  append_series(out, f, t, fused, R"(class="fused" fill="none" stroke="#1f5fbf" stroke-width="1.3")");
  if (eskf) {
    legend(out, f.left, 14, {{"filter heading (ESKF yaw)", R"(stroke="#1f5fbf" stroke-width="2")"}});
    // The ESKF's compass is one heading update per trusted stance, not a per-sample heading.
    out += fmt::format(R"(<text class="compass-note" x="{}" y="14" font-size="11" fill="#666">)"
                       R"(no compass series: the ESKF keeps no per-sample compass heading</text>)",
                       num(f.left + 215));
  } else {
    legend(out, f.left, 14,
           {{"gyro (y, Eq. 7)", R"(stroke="#777" stroke-width="2")"},
            {"compass (c, Eq. 3-4)", R"(stroke="#e08a00" stroke-width="2")"},
            {"fused (h, Eq. 7)", R"(stroke="#1f5fbf" stroke-width="2")"}});
    if (!any_compass)
      out += fmt::format(R"(<text class="compass-note" x="{}" y="30" font-size="11" fill="#666">)"
                         R"(no compass heading in this recording</text>)",
                         num(f.left + 8));
  }
  return out + "</svg>";
}

namespace {

/// Stance intervals shaded over a frame.
void shade_stances(std::string& out, const PlotFrame& f,
                   const std::vector<std::pair<double, double>>& intervals) {
  out += "<g class=\"stance-shading\">";
  for (const auto& [s0, s1] : intervals) {
    if (s1 < f.x_lo || s0 > f.x_hi) continue;
    const double x0 = f.px(std::max(s0, f.x_lo)), x1 = f.px(std::min(s1, f.x_hi));
    out += fmt::format(R"(<rect class="stance" x="{}" y="{}" width="{}" height="{}" fill="#2a2" fill-opacity="0.13"/>)",
                       num(x0), num(f.top), num(std::max(0.5, x1 - x0)), num(f.height));
  }
  out += "</g>";
}

/// Annotated contacts as marks across the plot area (left 56, width w - 70, as the panels):
/// initial contacts solid, terminal contacts dashed; times on the recording's clock.
std::string gait_event_marks(const eval::GaitEventTimes& events, double t0, double t_lo, double t_hi, double w,
                             double h) {
  const double left = 56, width = w - 70;
  std::string out = R"(<g class="gait-events" stroke-width="1">)";
  const auto marks = [&](const std::vector<double>& times, const char* cls, const char* style) {
    for (double t : times) {
      const double x = t - t0;
      if (!(x >= t_lo && x <= t_hi)) continue;
      out += fmt::format(R"(<line class="{0}" x1="{2}" y1="38" x2="{2}" y2="{3}" {1}/>)", cls, style,
                         num(left + (x - t_lo) / (t_hi - t_lo) * width), num(h - 30));
    }
  };
  marks(events.ic_s, "truth-ic", R"(stroke="#8a2be2" stroke-opacity="0.7")");
  marks(events.tc_s, "truth-tc", R"(stroke="#e08a00" stroke-opacity="0.7" stroke-dasharray="3 3")");
  return out + "</g>";
}

/// The ESKF's zero-velocity statistic T and the threshold in force, on one log panel, with the
/// annotated contacts `events` (may be null) over it.
std::string eskf_gait_panel(const pipeline::TrackResult& result, double t_lo, double t_hi,
                            double w, double h, std::string out, const eval::GaitEventTimes* events) {
  const double t0 = result.poses.front().t_s;
  const size_t n = result.poses.size();
  std::vector<double> t(n), stat(n), thr(n);
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    const pipeline::SampleDiagnostics& d = result.diagnostics[i];
    t[i] = result.poses[i].t_s - t0;
    // Before the detector has a window both are 0: nothing to draw on a log axis.
    stat[i] = d.stance_statistic > 0 ? double(d.stance_statistic) : NAN;
    thr[i] = d.stance_threshold > 0 ? double(d.stance_threshold) : NAN;
    for (double v : {stat[i], thr[i]})
      if (std::isfinite(v) && t[i] >= t_lo && t[i] <= t_hi) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!std::isfinite(lo)) lo = 1, hi = 10;
  PlotFrame f;
  f.left = 56, f.top = 40, f.width = w - 70, f.height = h - 84;
  f.x_lo = t_lo, f.x_hi = t_hi, f.y_log = true;
  f.y_lo = std::pow(10.0, std::floor(std::log10(lo))), f.y_hi = std::pow(10.0, std::ceil(std::log10(hi)));
  if (!(f.y_hi > f.y_lo)) f.y_hi = f.y_lo * 10;
  out += fmt::format(R"(<text class="gait-title" x="56" y="30" font-size="12" fill="#333">)"
                     R"(ESKF zero-velocity detector ({}): statistic T and the threshold in force, log scale</text>)",
                     xml_escape(result.summary.method));
  draw_axes(out, f, "time (s)", "T (normalised)");
  shade_stances(out, f, stance_intervals(result.poses, t0, (t_hi - t_lo) / (w - 70)));
  append_series(out, f, t, stat, R"(class="statistic" fill="none" stroke="#1f5fbf" stroke-width="1")");
  append_series(out, f, t, thr, R"(class="threshold" fill="none" stroke="#d22" stroke-dasharray="6 3")");
  legend(out, 56, 14,
         {{"statistic T", R"(stroke="#1f5fbf" stroke-width="2")"},
          {"threshold", R"(stroke="#d22" stroke-dasharray="6 3")"},
          {"stance", R"(stroke="#2a2" stroke-opacity="0.4" stroke-width="8")"}});
  if (events) out += gait_event_marks(*events, t0, t_lo, t_hi, w, h);
  return out + "</svg>";
}

}  // namespace

std::string gait_svg(const pipeline::TrackResult& result, const core::GaitDetectorSettings& gait,
                     double t_lo, double t_hi, double w, double h, const std::string& id,
                     const eval::GaitEventTimes* events) {
  std::string out = svg_open(w, h, id, "plot gait");
  if (!has_diagnostics(result))
    return out + R"(<text x="10" y="20" font-size="12">no diagnostics recorded</text></svg>)";
  const double t0 = result.poses.front().t_s;
  const size_t n = result.poses.size();
  if (!(t_hi > t_lo)) t_lo = 0, t_hi = std::max(1e-3, result.poses.back().t_s - t0);
  if (diagnostics_kind(result) == pipeline::DiagnosticsKind::kEskf) {
    return eskf_gait_panel(result, t_lo, t_hi, w, h, std::move(out), events);
  }
  std::vector<double> t(n), a(n), g(n);
  for (size_t i = 0; i < n; ++i) {
    t[i] = result.poses[i].t_s - t0;
    a[i] = std::max(1e-4, double(result.diagnostics[i].accel_sq_filtered));
    g[i] = std::max(1e-5, double(result.diagnostics[i].gyro_sq_filtered));
  }
  const double title_h = 16;
  const double panel_h = (h - 30 - title_h - 2 * 40) / 2;
  const auto intervals = stance_intervals(result.poses, t0, (t_hi - t_lo) / (w - 70));
  struct Panel {
    const std::vector<double>* v;
    double threshold;
    double lo, hi;
    const char* title;
    const char* label;
    const char* cls;
  };
  const Panel panels[2] = {
      {&a, double(gait.accel_threshold_mps2_sq), 1e-2, 1e4, "a_f^2 ((m/s^2)^2)", "T_a (Eq. 9)", "accel"},
      {&g, double(gait.gyro_threshold_rad_s_sq), 1e-3, 1e3, "w_f^2 ((rad/s)^2)", "T_w (Eq. 10)", "gyro"}};
  out += R"(<text class="gait-title" x="56" y="30" font-size="12" fill="#333">)"
         R"(paper's C1 / C2 (Eq. 9, 10): filtered squares a_f^2 and w_f^2 against T_a and T_w, log scale</text>)";
  for (int p = 0; p < 2; ++p) {
    PlotFrame f;
    f.left = 56, f.top = 22 + title_h + p * (panel_h + 40), f.width = w - 70, f.height = panel_h;
    f.x_lo = t_lo, f.x_hi = t_hi, f.y_lo = panels[p].lo, f.y_hi = panels[p].hi, f.y_log = true;
    draw_axes(out, f, p == 1 ? "time (s)" : "", panels[p].title);
    shade_stances(out, f, intervals);
    append_series(out, f, t, *panels[p].v,
                  fmt::format(R"(class="{}" fill="none" stroke="#1f5fbf" stroke-width="1")", panels[p].cls));
    const double y = f.py(panels[p].threshold);
    out += fmt::format(
        R"(<line class="threshold" x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#d22" stroke-dasharray="6 3"/>)"
        R"(<text x="{3}" y="{4}" font-size="11" fill="#d22" text-anchor="end">{5} = {6}</text>)",
        num(f.left), num(y), num(f.left + f.width), num(f.left + f.width - 4), num(y - 3),
        panels[p].label, num(panels[p].threshold, 3));
  }
  legend(out, 56, 14,
         {{"filtered square", R"(stroke="#1f5fbf" stroke-width="2")"},
          {"threshold", R"(stroke="#d22" stroke-dasharray="6 3")"},
          {"stance (Eq. 11)", R"(stroke="#2a2" stroke-opacity="0.4" stroke-width="8")"}});
  if (events) out += gait_event_marks(*events, t0, t_lo, t_hi, w, h);
  return out + "</svg>";
}

std::string track_plot_document(const pipeline::TrackResult& result, const std::string& title) {
  const std::vector<Floor> floors = floors_of(result);
  bool vertical = !floors.empty();
  if (!vertical) {
    std::vector<double> z;
    for (const core::Vec3& s : stances(result)) z.push_back(s.z);
    vertical = changes_height(z);
  }
  const double w = 760, top_h = 600, height_h = vertical ? 280 : 0, title_h = 28;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="sans-serif">)",
      num(w), num(title_h + top_h + height_h));
  out += fmt::format(R"(<rect width="100%" height="100%" fill="#fafafa"/><text x="10" y="19" font-size="14">{}</text>)",
                     xml_escape(title));
  out += fmt::format("<g transform=\"translate(20,{})\">", num(title_h));
  out += top_view_svg(result, nullptr, TopViewOptions{w - 40, top_h});
  out += "</g>";
  if (vertical) {
    out += fmt::format("<g transform=\"translate(20,{})\">", num(title_h + top_h));
    out += height_svg(result, floors, nullptr, w - 40, height_h);
    out += "</g>";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace footnav::report
