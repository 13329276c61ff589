#include "footnav/report/gait_section.hpp"

#include <fmt/core.h>

#include <cmath>
#include <string_view>
#include <vector>

#include "footnav/pipeline/gait_summary.hpp"
#include "footnav/report/gait_plots.hpp"
#include "footnav/report/stride_display.hpp"
#include "footnav/report/svg.hpp"

namespace footnav::report {

namespace {

// The parameters plotted against time: those a gait report leads with.
constexpr std::string_view kOverTime[] = {"stride_length_m", "stride_time_s", "cadence_steps_per_min",
                                          "gait_speed_mps",  "stance_share",  "max_lift_m"};

std::string shown(std::string_view name, double si) {
  const StrideDisplay d = stride_display(name);
  return std::isfinite(si) ? num(si * d.scale, d.digits) : std::string("-");
}

std::string header(std::string_view name) {
  const StrideDisplay d = stride_display(name);
  return "<th>" + xml_escape(d.label) + (d.unit.empty() ? "" : " (" + xml_escape(d.unit) + ")") + "</th>";
}

/// The names of a stride's table columns: its number, bout and initial contact, then every
/// parameter, in visit_stride's order.
std::vector<std::string_view> table_columns() {
  std::vector<std::string_view> names;
  core::visit_stride(core::GaitStride{}, core::StrideParameters{}, [&](std::string_view n, double) {
    if (n == "stride" || n == "bout" || n == "t_ic_s" || pipeline::is_stride_parameter(std::string(n)))
      names.push_back(n);
  });
  return names;
}

const pipeline::ParameterStats* stats_of(const pipeline::BoutSummary& b, std::string_view name) {
  for (const pipeline::ParameterStats& p : b.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

/// "1.32 +- 0.05 m" of the walk, or "" when it has no value.
std::string mean_sd(const pipeline::BoutSummary& walk, std::string_view name) {
  const pipeline::ParameterStats* p = stats_of(walk, name);
  if (p == nullptr || p->n == 0) return "";
  const StrideDisplay d = stride_display(name);
  return fmt::format("{} {} &plusmn; {} {}", xml_escape(d.label), num(p->mean * d.scale, d.digits),
                     num(p->sd * d.scale, d.digits), xml_escape(d.unit));
}

void summary_table(std::string& out, const std::vector<pipeline::BoutSummary>& bouts, double t0,
                   const std::string& prefix) {
  out += "<div class=\"scroll\"><table id=\"" + prefix + "gait-summary\"><thead><tr><th>bout</th><th>strides</th>"
         "<th>from (s)</th><th>to (s)</th><th>parameter</th><th>n</th><th>mean</th><th>SD</th>"
         "<th>CV (%)</th></tr></thead><tbody>";
  for (const pipeline::BoutSummary& b : bouts) {
    const std::string bout = b.bout == 0 ? std::string("walk") : std::to_string(b.bout);
    for (const pipeline::ParameterStats& p : b.parameters) {
      const StrideDisplay d = stride_display(p.name);
      const bool has = p.n > 0;
      out += fmt::format(
          "<tr data-bout=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}{}</td><td>{}</td>"
          "<td>{}</td><td>{}</td><td>{}</td></tr>",
          b.bout, bout, b.strides, num(b.t_start_s - t0, 2), num(b.t_end_s - t0, 2), xml_escape(d.label),
          d.unit.empty() ? "" : " (" + xml_escape(d.unit) + ")", p.n, has ? num(p.mean * d.scale, d.digits) : "-",
          has ? num(p.sd * d.scale, d.digits) : "-", has && std::isfinite(p.cv) ? num(100 * p.cv, 1) : "-");
    }
  }
  out += "</tbody></table></div>\n";
}

void stride_table(std::string& out, const std::vector<core::MeasuredStride>& strides, double t0,
                  const std::string& prefix) {
  const std::vector<std::string_view> columns = table_columns();
  out += "<div class=\"scroll\"><table id=\"" + prefix + "strides\"><thead><tr>";
  for (std::string_view c : columns) out += header(c);
  out += "</tr></thead><tbody>";
  for (const core::MeasuredStride& s : strides) {
    out += "<tr>";
    core::visit_stride(s.events, s.parameters, [&](std::string_view n, double v) {
      for (std::string_view c : columns)
        if (c == n) {
          // Event times since the first sample, as on every time axis of the page.
          out += "<td>" + (n == "t_ic_s" ? shown(n, v - t0) : shown(n, v)) + "</td>";
          break;
        }
    });
    out += "</tr>";
  }
  out += "</tbody></table></div>\n";
}

}  // namespace

std::string gait_section_html(const pipeline::TrackResult& r, const std::string& prefix, const std::string& title) {
  const std::vector<core::MeasuredStride>& strides = r.strides;
  std::string out = fmt::format("\n<section id=\"{}gait-section\" data-strides=\"{}\">\n<h2>{}</h2>\n",
                                xml_escape(prefix), strides.size(), xml_escape(title));
  if (strides.empty()) {
    out += "<p class=\"meta\">no strides found (a stride is a swing between two stances)</p></section>\n";
    return out;
  }
  const double t0 = r.poses.empty() ? 0 : r.poses.front().t_s;
  const std::vector<pipeline::BoutSummary> bouts = pipeline::summarize_gait(strides);
  const pipeline::BoutSummary& walk = bouts.back();
  out += fmt::format("<p class=\"meta\">{} strides in {} walking bouts", walk.strides, bouts.size() - 1);
  for (std::string_view name : {"stride_length_m", "cadence_steps_per_min", "gait_speed_mps"})
    if (std::string ms = mean_sd(walk, name); !ms.empty()) out += "; " + ms;
  out += " (mean &plusmn; SD over the walk)</p>\n";

  out += "<h3>Parameters over the walk</h3>\n<div class=\"gait-grid\">";
  for (std::string_view name : kOverTime)
    out += stride_parameter_svg(strides, name, t0, 440, 200, prefix + "gait-" + std::string(name));
  out += "</div>\n<h3>Stance and swing</h3>\n";
  out += stance_swing_svg(strides, 900, 240, prefix + "stance-swing");
  out += "\n<h3>Distributions</h3>\n<div class=\"gait-grid\">";
  out += stride_histogram_svg(strides, "stride_length_m", 440, 220, prefix + "hist-stride-length");
  out += stride_histogram_svg(strides, "stride_time_s", 440, 220, prefix + "hist-stride-time");
  out += "</div>\n<h3>Mean, SD and CV per bout and over the walk</h3>\n";
  summary_table(out, bouts, t0, prefix);
  out += "<h3>Strides</h3>\n<p class=\"meta\">times since the first sample; the first stride of a bout has "
         "no stride or stance time (no initial contact before it)</p>\n";
  stride_table(out, strides, t0, prefix);
  return out + "</section>\n";
}

}  // namespace footnav::report
