#include "footnav/report/svg.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "footnav/report/decimate.hpp"

namespace footnav::report {

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "0";
  std::string s = fmt::format("{:.{}f}", v, digits);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

double nice_step(double span, int count) {
  const double raw = span / std::max(1, count);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = nice_step(hi - lo, count);
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

double nice_length(double at_most) {
  if (!(at_most > 0) || !std::isfinite(at_most)) return 1;
  const double mag = std::pow(10.0, std::floor(std::log10(at_most)));
  const double r = at_most / mag;
  return (r >= 5 ? 5 : r >= 2 ? 2 : 1) * mag;
}

double PlotFrame::px(double x) const {
  return left + (x - x_lo) / (x_hi - x_lo) * width;
}

double PlotFrame::py(double y) const {
  if (y_log) {
    const double l = std::log10(std::clamp(y, y_lo, y_hi));
    return top + height - (l - std::log10(y_lo)) / (std::log10(y_hi) - std::log10(y_lo)) * height;
  }
  return top + height - (y - y_lo) / (y_hi - y_lo) * height;
}

void draw_axes(std::string& out, const PlotFrame& f, std::string_view x_title,
               std::string_view y_title) {
  out += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="#fff" stroke="#999"/>)",
                     num(f.left), num(f.top), num(f.width), num(f.height));
  out += R"(<g class="axes" font-size="11" fill="#444" stroke="none">)";
  for (double t : nice_ticks(f.x_lo, f.x_hi, int(f.width / 90))) {
    const double x = f.px(t);
    out += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{0}" y2="{2}" stroke="#e4e4e4"/>)", num(x),
                       num(f.top), num(f.top + f.height));
    out += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">{}</text>)", num(x),
                       num(f.top + f.height + 14), num(t, 3));
  }
  std::vector<double> yt;
  if (f.y_log) {
    for (double d = std::floor(std::log10(f.y_lo)); d <= std::log10(f.y_hi) + 1e-9; d += 1)
      if (std::pow(10.0, d) >= f.y_lo * (1 - 1e-9)) yt.push_back(std::pow(10.0, d));
  } else {
    yt = nice_ticks(f.y_lo, f.y_hi, std::max(2, int(f.height / 40)));
  }
  for (double t : yt) {
    const double y = f.py(t);
    out += fmt::format(R"(<line x1="{0}" y1="{1}" x2="{2}" y2="{1}" stroke="#e4e4e4"/>)",
                       num(f.left), num(y), num(f.left + f.width));
    out += fmt::format(R"(<text x="{}" y="{}" text-anchor="end">{}</text>)", num(f.left - 4),
                       num(y + 4), f.y_log ? fmt::format("{:g}", t) : num(t, 3));
  }
  out += fmt::format(R"(<text x="{}" y="{}" text-anchor="middle">{}</text>)",
                     num(f.left + f.width / 2), num(f.top + f.height + 30), xml_escape(x_title));
  out += fmt::format(R"~(<text transform="translate({},{}) rotate(-90)" text-anchor="middle">{}</text>)~",
                     num(f.left - 38), num(f.top + f.height / 2), xml_escape(y_title));
  out += "</g>";
}

void append_path(std::string& out, const std::vector<Point2>& points_px, std::string_view attrs) {
  std::string d;
  d.reserve(points_px.size() * 12);
  bool pen_down = false;
  for (const Point2& p : points_px) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      pen_down = false;
      continue;
    }
    d += pen_down ? 'L' : 'M';
    d += num(p.x);
    d += ',';
    d += num(p.y);
    pen_down = true;
  }
  if (d.empty()) return;
  out += "<path d=\"";
  out += d;
  out += "\" ";
  out += attrs;
  out += "/>";
}

std::string svg_open(double w, double h, const std::string& id, const std::string& cls) {
  return fmt::format(
      R"(<svg xmlns="http://www.w3.org/2000/svg" id="{}" class="{}" width="{}" height="{}" )"
      R"(viewBox="0 0 {} {}" font-family="sans-serif">)",
      xml_escape(id), cls, num(w), num(h), num(w), num(h));
}

void append_series(std::string& out, const PlotFrame& f, const std::vector<double>& t,
                   const std::vector<double>& v, std::string_view attrs) {
  std::vector<size_t> idx = min_max_buckets(t, v, size_t(std::max(1.0, f.width)));
  std::vector<Point2> run;
  std::vector<Point2> all;
  auto flush = [&] {
    for (size_t k : decimate_polyline(run, 0.4)) all.push_back(run[k]);
    all.push_back({NAN, NAN});
    run.clear();
  };
  for (size_t i : idx) {
    if (t[i] < f.x_lo || t[i] > f.x_hi) continue;
    if (std::isfinite(v[i]))
      run.push_back({f.px(t[i]), f.py(v[i])});
    else
      flush();
  }
  flush();
  append_path(out, all, attrs);
}

void scale_bar_and_north(std::string& out, const PlotFrame& f, double scale) {
  const double bar_m = nice_length(f.width / scale / 4);
  const double bx = f.left + 12, by = f.top + f.height - 14;
  out += fmt::format(
      R"(<g class="scale-bar"><rect x="{}" y="{}" width="{}" height="5" fill="#222"/>)"
      R"(<text x="{}" y="{}" font-size="11" text-anchor="middle">{} m</text></g>)",
      num(bx), num(by), num(bar_m * scale), num(bx + bar_m * scale / 2), num(by - 4), num(bar_m, 3));
  const double nx = f.left + f.width - 20, ny = f.top + 10;
  out += fmt::format(
      R"(<g class="north"><path d="M{},{} l-6,16 l6,-4 l6,4 z" fill="#222"/>)"
      R"(<text x="{}" y="{}" font-size="11" text-anchor="middle">N</text></g>)",
      num(nx), num(ny + 2), num(nx), num(ny + 30));
}

void legend(std::string& out, double x, double y,
            const std::vector<std::pair<std::string, std::string>>& items) {
  out += R"(<g class="legend" font-size="11">)";
  for (const auto& [label, style] : items) {
    out += fmt::format(R"(<line x1="{}" y1="{}" x2="{}" y2="{}" {}/>)", num(x), num(y - 4),
                       num(x + 18), num(y - 4), style);
    out += fmt::format(R"(<text x="{}" y="{}" fill="#333">{}</text>)", num(x + 22), num(y),
                       xml_escape(label));
    x += 30 + 6.5 * double(label.size());
  }
  out += "</g>";
}

}  // namespace footnav::report
