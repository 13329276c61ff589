#include "footnav/report/gait_plots.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "footnav/report/decimate.hpp"
#include "footnav/report/stride_display.hpp"
#include "footnav/report/svg.hpp"

namespace footnav::report {

namespace {

std::string axis_title(const StrideDisplay& d) {
  return d.unit.empty() ? std::string(d.label) : fmt::format("{} ({})", d.label, d.unit);
}

/// [lo, hi] of the finite values, padded by 8 % (at least `min_pad`); false when none.
bool padded_range(const std::vector<double>& v, double min_pad, double* lo, double* hi) {
  *lo = INFINITY, *hi = -INFINITY;
  for (double x : v)
    if (std::isfinite(x)) *lo = std::min(*lo, x), *hi = std::max(*hi, x);
  if (!std::isfinite(*lo)) return false;
  const double pad = std::max(min_pad, (*hi - *lo) * 0.08);
  *lo -= pad, *hi += pad;
  return true;
}

std::string empty_plot(std::string out, const char* what) {
  return out + fmt::format(R"(<text x="10" y="20" font-size="12">{}</text></svg>)", what);
}

}  // namespace

std::vector<double> stride_values(const std::vector<core::MeasuredStride>& strides, std::string_view name) {
  std::vector<double> out(strides.size(), NAN);
  for (size_t i = 0; i < strides.size(); ++i)
    core::visit_stride(strides[i].events, strides[i].parameters, [&](std::string_view n, double v) {
      if (n == name) out[i] = v;
    });
  return out;
}

std::string stride_parameter_svg(const std::vector<core::MeasuredStride>& strides, std::string_view name,
                                 double t0, double w, double h, const std::string& id) {
  const StrideDisplay d = stride_display(name);
  std::string out = svg_open(w, h, id, "plot stride-parameter");
  std::vector<double> t, v;
  t.reserve(strides.size() + 16);
  v.reserve(strides.size() + 16);
  const std::vector<double> raw = stride_values(strides, name);
  for (size_t i = 0; i < strides.size(); ++i) {
    // A gap between bouts: no line across the pause.
    if (i > 0 && strides[i].parameters.bout != strides[i - 1].parameters.bout) {
      t.push_back(strides[i].events.t_ic_s - t0);
      v.push_back(NAN);
    }
    t.push_back(strides[i].events.t_ic_s - t0);
    v.push_back(raw[i] * d.scale);
  }
  double lo, hi;
  if (!padded_range(v, std::pow(10.0, -d.digits), &lo, &hi)) return empty_plot(out, "no strides with this figure");
  PlotFrame f;
  f.left = 56, f.top = 22, f.width = w - 70, f.height = h - 66;
  f.x_lo = std::min(0.0, t.front()), f.x_hi = std::max(f.x_lo + 1e-3, t.back());
  f.y_lo = lo, f.y_hi = hi;
  draw_axes(out, f, "time (s), at initial contact", axis_title(d));
  append_series(out, f, t, v, R"(class="stride-line" fill="none" stroke="#1f5fbf" stroke-width="1")");
  // Dots as zero-length round-capped segments: one path however many strides.
  std::string dots;
  for (size_t i : min_max_buckets(t, v, size_t(std::max(1.0, f.width))))
    if (std::isfinite(v[i])) dots += fmt::format("M{},{}h0", num(f.px(t[i])), num(f.py(v[i])));
  if (!dots.empty())
    out += R"(<path class="stride-points" d=")" + dots +
           R"(" stroke="#1f5fbf" stroke-width="4" stroke-linecap="round"/>)";
  out += fmt::format(R"(<text class="plot-title" x="56" y="14" font-size="12" fill="#333">{}</text>)",
                     xml_escape(axis_title(d)));
  return out + "</svg>";
}

std::string stance_swing_svg(const std::vector<core::MeasuredStride>& strides, double w, double h,
                             const std::string& id) {
  std::string out = svg_open(w, h, id, "plot stance-swing");
  if (strides.empty()) return empty_plot(out, "no strides");
  double top = 0;
  for (const core::MeasuredStride& s : strides) {
    const double stance = s.parameters.stance_time_s, swing = s.parameters.swing_time_s;
    top = std::max(top, (std::isfinite(stance) ? stance : 0) + (std::isfinite(swing) ? swing : 0));
  }
  PlotFrame f;
  f.left = 56, f.top = 22, f.width = w - 70, f.height = h - 66;
  f.x_lo = 0.5, f.x_hi = double(strides.size()) + 0.5;
  f.y_lo = 0, f.y_hi = std::max(0.1, top * 1.08);
  draw_axes(out, f, "stride", "time (s)");
  // Bars fill 80 % of their slot, at least a hairline when thousands share the width.
  const double slot = f.width / double(strides.size());
  const double bar = std::max(0.3, 0.8 * slot);
  std::string stance_bars, swing_bars;
  for (size_t i = 0; i < strides.size(); ++i) {
    const double x = f.px(double(i + 1)) - bar / 2;
    const double stance = strides[i].parameters.stance_time_s, swing = strides[i].parameters.swing_time_s;
    const double base = std::isfinite(stance) ? stance : 0;
    if (std::isfinite(stance))
      stance_bars += fmt::format(R"(<rect class="stance-bar" x="{}" y="{}" width="{}" height="{}"/>)", num(x, 2),
                                 num(f.py(stance)), num(bar, 2), num(f.py(0) - f.py(stance)));
    if (std::isfinite(swing))
      swing_bars += fmt::format(R"(<rect class="swing-bar" x="{}" y="{}" width="{}" height="{}"/>)", num(x, 2),
                                num(f.py(base + swing)), num(bar, 2), num(f.py(base) - f.py(base + swing)));
  }
  out += R"(<g fill="#2a2" fill-opacity="0.75">)" + stance_bars + "</g>";
  out += R"(<g fill="#1f5fbf" fill-opacity="0.75">)" + swing_bars + "</g>";
  legend(out, f.left, 14,
         {{"stance", R"(stroke="#2a2" stroke-width="8")"}, {"swing", R"(stroke="#1f5fbf" stroke-width="8")"}});
  return out + "</svg>";
}

std::string stride_histogram_svg(const std::vector<core::MeasuredStride>& strides, std::string_view name,
                                 double w, double h, const std::string& id) {
  const StrideDisplay d = stride_display(name);
  std::string out = svg_open(w, h, id, "plot stride-histogram");
  std::vector<double> v;
  for (double x : stride_values(strides, name))
    if (std::isfinite(x)) v.push_back(x * d.scale);
  if (v.empty()) return empty_plot(out, "no strides with this figure");
  const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  // About sqrt(n) bins (5 to 30), of a round width (1, 2, 5 x 10^k) so that edges read well.
  const int want = std::clamp(int(std::lround(std::sqrt(double(v.size())))), 5, 30);
  const double span = *mx - *mn;
  double width = span > 0 ? nice_length(span / want) : std::max(std::abs(*mn) * 0.05, std::pow(10.0, -d.digits));
  if (span > 0 && span / width > 30) width *= 2;  // nice_length rounds down: at most 30 bins
  const double first = std::floor(*mn / width) * width;
  const size_t bins = size_t(std::floor((*mx - first) / width)) + 1;
  std::vector<size_t> counts(bins, 0);
  for (double x : v) ++counts[std::min(bins - 1, size_t(std::floor((x - first) / width)))];
  PlotFrame f;
  f.left = 56, f.top = 22, f.width = w - 70, f.height = h - 66;
  f.x_lo = first, f.x_hi = first + double(bins) * width;
  f.y_lo = 0, f.y_hi = double(*std::max_element(counts.begin(), counts.end())) * 1.1;
  draw_axes(out, f, axis_title(d), "strides");
  out += R"(<g class="bins" fill="#1f5fbf" fill-opacity="0.7" stroke="#fff" stroke-width="0.5">)";
  for (size_t b = 0; b < bins; ++b) {
    const double x0 = f.px(first + double(b) * width), x1 = f.px(first + double(b + 1) * width);
    out += fmt::format(R"(<rect class="bin" data-count="{}" x="{}" y="{}" width="{}" height="{}"><title>{} to {} {}: {}</title></rect>)",
                       counts[b], num(x0, 2), num(f.py(double(counts[b]))), num(x1 - x0, 2),
                       num(f.py(0) - f.py(double(counts[b]))), num(first + double(b) * width, 4),
                       num(first + double(b + 1) * width, 4), xml_escape(d.unit), counts[b]);
  }
  out += "</g>";
  out += fmt::format(R"(<text class="plot-title" x="56" y="14" font-size="12" fill="#333">{}: {} strides</text>)",
                     xml_escape(axis_title(d)), v.size());
  return out + "</svg>";
}

}  // namespace footnav::report
