#include "footnav/report/pair_plots.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "footnav/report/decimate.hpp"
#include "footnav/report/svg.hpp"

namespace footnav::report {

namespace {

constexpr const char* kLeftColour = "#1f5fbf";
constexpr const char* kRightColour = "#d2691e";
constexpr const char* kBodyColour = "#2a9d3a";

/// One track's line through the frame, decimated to `tolerance_px`.
void track_path(std::string& out, const PlotFrame& f, const std::vector<core::Pose>& poses, const std::string& attrs) {
  std::vector<Point2> px;
  px.reserve(poses.size());
  for (const core::Pose& p : poses) px.push_back({f.px(p.p_w.x), f.py(p.p_w.y)});
  std::vector<Point2> kept;
  for (size_t k : decimate_polyline(px, 0.4)) kept.push_back(px[k]);
  append_path(out, kept, attrs);
}

}  // namespace

std::vector<core::Vec3> landing_points(const pipeline::PairResult& r) {
  std::vector<core::Vec3> out;
  out.reserve(r.steps.size());
  for (const pipeline::PairStep& s : r.steps) {
    const std::vector<core::MeasuredStride>& strides = s.foot == core::Foot::kLeft ? r.left.strides : r.right.strides;
    core::Vec3 p{core::real(NAN), core::real(NAN), core::real(NAN)};
    for (const core::MeasuredStride& m : strides)
      if (m.events.index == s.stride) {
        p = m.events.p_end_w;
        break;
      }
    out.push_back(p);
  }
  return out;
}

std::string pair_top_view_svg(const pipeline::PairResult& r, double w, double h, const std::string& id) {
  std::string out = svg_open(w, h, id, "plot topview pair-topview");
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  auto grow = [&](const core::Vec3& p) {
    if (!std::isfinite(double(p.x)) || !std::isfinite(double(p.y))) return;
    x_lo = std::min(x_lo, double(p.x)), x_hi = std::max(x_hi, double(p.x));
    y_lo = std::min(y_lo, double(p.y)), y_hi = std::max(y_hi, double(p.y));
  };
  for (const std::vector<core::Pose>* track : {&r.left.poses, &r.right.poses, &r.body})
    for (const core::Pose& p : *track) grow(p.p_w);
  if (!std::isfinite(x_lo)) x_lo = y_lo = -1, x_hi = y_hi = 1;
  // At least 2 m across, 5 % margin, one scale for both axes.
  const double cx = (x_lo + x_hi) / 2, cy = (y_lo + y_hi) / 2;
  const double dx = std::max(2.0, (x_hi - x_lo) * 1.1), dy = std::max(2.0, (y_hi - y_lo) * 1.1);
  PlotFrame f;
  f.left = 56, f.top = 26, f.width = w - f.left - 14, f.height = h - f.top - 44;
  const double scale = std::min(f.width / dx, f.height / dy);
  f.x_lo = cx - f.width / scale / 2, f.x_hi = cx + f.width / scale / 2;
  f.y_lo = cy - f.height / scale / 2, f.y_hi = cy + f.height / scale / 2;
  draw_axes(out, f, "x east (m)", "y north (m)");
  track_path(out, f, r.body,
             fmt::format(R"(class="body-path" fill="none" stroke="{}" stroke-width="1.2" stroke-dasharray="4 2")",
                         kBodyColour));
  track_path(out, f, r.left.poses,
             fmt::format(R"(class="left-path" fill="none" stroke="{}" stroke-width="1.3" stroke-linejoin="round")",
                         kLeftColour));
  track_path(out, f, r.right.poses,
             fmt::format(R"(class="right-path" fill="none" stroke="{}" stroke-width="1.3" stroke-linejoin="round")",
                         kRightColour));
  const std::vector<core::Vec3> landed = landing_points(r);
  out += R"(<g class="landings" fill-opacity="0.7" stroke="none">)";
  for (size_t i = 0; i < landed.size(); ++i) {
    if (!landed[i].is_finite()) continue;
    const bool left = r.steps[i].foot == core::Foot::kLeft;
    out += fmt::format(R"(<circle class="landing {}" cx="{}" cy="{}" r="2.6" fill="{}"/>)", left ? "left" : "right",
                       num(f.px(landed[i].x)), num(f.py(landed[i].y)), left ? kLeftColour : kRightColour);
  }
  out += "</g>";
  if (!r.body.empty()) {
    const core::Vec3 s = r.body.front().p_w;
    out += fmt::format(
        R"(<circle class="start-marker" cx="{}" cy="{}" r="6" fill="#2a2" stroke="#fff" stroke-width="1.5"><title>start</title></circle>)",
        num(f.px(s.x)), num(f.py(s.y)));
  }
  scale_bar_and_north(out, f, scale);
  legend(out, f.left, 16,
         {{"left foot", fmt::format(R"(stroke="{}" stroke-width="2")", kLeftColour)},
          {"right foot", fmt::format(R"(stroke="{}" stroke-width="2")", kRightColour)},
          {"body (mid-foot)", fmt::format(R"(stroke="{}" stroke-width="2" stroke-dasharray="4 2")", kBodyColour)}});
  size_t n_left = 0;
  for (const pipeline::PairStep& s : r.steps) n_left += s.foot == core::Foot::kLeft;
  out += fmt::format(R"(<text x="{}" y="16" font-size="11" fill="#333">steps: {} left, {} right; start <tspan fill="#2a2">&#9679;</tspan></text>)",
                     num(f.left + 330), n_left, r.steps.size() - n_left);
  return out + "</svg>";
}

std::string separation_svg(const pipeline::PairResult& r, double w, double h, const std::string& id) {
  std::string out = svg_open(w, h, id, "plot separation");
  const std::vector<core::Pose>& poses = r.left.poses;
  if (poses.empty() || r.separation_m.size() != poses.size())
    return out + R"(<text x="10" y="20" font-size="12">no separation</text></svg>)";
  const double t0 = poses.front().t_s;
  std::vector<double> t(poses.size());
  double hi = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    t[i] = poses[i].t_s - t0;
    if (std::isfinite(r.separation_m[i])) hi = std::max(hi, r.separation_m[i]);
  }
  const double reach = double(r.separation.step_reach_m);
  if (reach > 0) hi = std::max(hi, reach);
  PlotFrame f;
  f.left = 56, f.top = 22, f.width = w - 70, f.height = h - 66;
  f.x_lo = 0, f.x_hi = std::max(1e-3, t.back());
  f.y_lo = 0, f.y_hi = std::max(0.5, hi * 1.1);
  draw_axes(out, f, "time (s)", "separation of the feet (m)");
  append_series(out, f, t, r.separation_m,
                fmt::format(R"(class="separation-path" fill="none" stroke="{}" stroke-width="1.2")", kLeftColour));
  std::vector<std::pair<std::string, std::string>> items{
      {"|p_left - p_right|", fmt::format(R"(stroke="{}" stroke-width="2")", kLeftColour)}};
  if (reach > 0) {
    const double y = f.py(reach);
    out += fmt::format(
        R"(<line class="step-reach" x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#d22" stroke-dasharray="6 3"/>)"
        R"(<text x="{3}" y="{4}" font-size="11" fill="#d22" text-anchor="end">step reach {5} m</text>)",
        num(f.left), num(y), num(f.left + f.width), num(f.left + f.width - 4), num(y - 3), num(reach, 2));
    items.push_back({"step reach", R"(stroke="#d22" stroke-dasharray="6 3")"});
  }
  legend(out, f.left, 14, items);
  return out + "</svg>";
}

std::string pair_plot_document(const pipeline::PairResult& r, const std::string& title) {
  const double w = 760, top_h = 600, sep_h = 280, title_h = 28;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" width="{0}" height="{1}" viewBox="0 0 {0} {1}" font-family="sans-serif">)",
      num(w), num(title_h + top_h + sep_h));
  out += fmt::format(R"(<rect width="100%" height="100%" fill="#fafafa"/><text x="10" y="19" font-size="14">{}</text>)",
                     xml_escape(title));
  out += fmt::format("<g transform=\"translate(20,{})\">", num(title_h));
  out += pair_top_view_svg(r, w - 40, top_h);
  out += fmt::format("</g><g transform=\"translate(20,{})\">", num(title_h + top_h));
  out += separation_svg(r, w - 40, sep_h);
  out += "</g></svg>\n";
  return out;
}

}  // namespace footnav::report
