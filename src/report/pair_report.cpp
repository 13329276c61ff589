#include "footnav/report/pair_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "footnav/report/gait_section.hpp"
#include "footnav/report/html_report.hpp"
#include "footnav/report/pair_plots.hpp"
#include "footnav/report/svg.hpp"

namespace footnav::report {

namespace {


/// A row of the pair's table: its name, the value shown and, for the page's readers, the
/// figure under its summary JSON key with full precision.
std::string figure_row(const std::string& key, const std::string& name, const std::string& shown, double value) {
  return fmt::format("<tr data-key=\"{}\" data-value=\"{}\"><td>{}</td><td>{}</td></tr>", xml_escape(key),
                     std::isfinite(value) ? fmt::format("{}", value) : std::string(), xml_escape(name),
                     xml_escape(shown));
}

std::string shown(double v, int digits) { return std::isfinite(v) ? num(v, digits) : std::string("-"); }

const char* foot_name(core::Foot f) { return f == core::Foot::kLeft ? "left" : "right"; }

// The page's self-check: what it holds, written into <pre id="selfcheck"> on load.
constexpr const char* kPairScript = R"(
(function () {
  function n(sel) { return document.querySelectorAll(sel).length; }
  var table = document.getElementById("pair-summary");
  var check = {
    summary_steps: Number(table.getAttribute("data-steps")),
    left_landings: n("#pair-topview .landing.left"),
    right_landings: n("#pair-topview .landing.right"),
    tracks: n("#pair-topview .left-path") + n("#pair-topview .right-path") + n("#pair-topview .body-path"),
    separation_points: n("#separation .separation-path"),
    step_reach_lines: n("#separation .step-reach"),
    step_rows: n("#pair-steps tbody tr"),
    figure_rows: n("#pair-summary tbody tr"),
    svg_plots: n("svg.plot"),
    left_gait_rows: n("#left-strides tbody tr"),
    right_gait_rows: n("#right-strides tbody tr")
  };
  check.ok = check.left_landings + check.right_landings === check.step_rows && check.tracks === 3;
  document.getElementById("selfcheck").textContent = JSON.stringify(check);
})();
)";

}  // namespace

StepColumnStats step_column_stats(const std::vector<pipeline::PairStep>& steps, double pipeline::PairStep::*field,
                                  const core::Foot* foot) {
  double sum = 0, sq = 0;
  StepColumnStats out;
  for (const pipeline::PairStep& s : steps) {
    if (foot != nullptr && s.foot != *foot) continue;
    const double v = s.*field;
    if (!std::isfinite(v)) continue;
    sum += v;
    sq += v * v;
    ++out.n;
  }
  if (out.n == 0) return out;
  out.mean = sum / out.n;
  out.sd = out.n > 1 ? std::sqrt(std::max(0.0, (sq - out.n * out.mean * out.mean) / (out.n - 1))) : 0.0;
  return out;
}

PairFigures pair_figures(const pipeline::PairResult& r) {
  PairFigures f;
  f.clock_estimated = r.clock_estimated;
  f.clock_offset_s = r.clock.offset_s;
  f.clock_offset_std_s = r.clock.offset_std_s;
  f.clock_drift = r.clock.drift;
  f.clock_drift_std = r.clock.drift_std;
  f.clock_windows = r.clock.windows;
  f.frame_ready = r.frame_ready;
  f.frame_ready_t_s = r.frame_ready_t_s;
  f.yaw_right_to_left_deg = r.yaw_right_to_left_rad * 180 / 3.14159265358979323846;
  f.step_reach_m = r.separation.step_reach_m;
  f.constraint_updates = r.separation.updates;
  f.constraint_rejected = r.separation.rejected;
  f.max_normalised_separation = r.separation.max_after;
  for (double s : r.separation_m) f.max_separation_m = std::max(f.max_separation_m, s);
  f.steps = r.steps.size();
  for (const pipeline::PairStep& s : r.steps) {
    if (!s.straight) continue;
    ++f.straight_steps;
    f.crossed_steps += s.stride_width_m < 0;
  }
  const core::Foot feet[2] = {core::Foot::kLeft, core::Foot::kRight};
  for (int k = 0; k < 3; ++k) {
    const core::Foot* foot = k < 2 ? &feet[k] : nullptr;
    f.step_length_m[k] = step_column_stats(r.steps, &pipeline::PairStep::step_length_m, foot);
    f.stride_width_m[k] = step_column_stats(r.steps, &pipeline::PairStep::stride_width_m, foot);
    f.double_support_s[k] = step_column_stats(r.steps, &pipeline::PairStep::double_support_s, foot);
  }
  return f;
}

std::string pair_html_report(const PairReportData& d) {
  static const pipeline::PairResult kEmpty;
  const pipeline::PairResult& r = d.result ? *d.result : kEmpty;
  const PairFigures f = pair_figures(r);
  std::string out;
  out.reserve(1 << 20);
  out += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
  out += "<title>" + xml_escape(d.title) + "</title><style>" + std::string(report_style()) + "</style></head><body>\n";
  out += "<h1>" + xml_escape(d.title) + "</h1>";
  out += fmt::format(
      "<p class=\"meta\">left {} (format {}) &middot; right {} (format {}) &middot; method {} &middot; footnav "
      "0.1.0</p>\n",
      xml_escape(d.left_path), xml_escape(d.left_format), xml_escape(d.right_path), xml_escape(d.right_format),
      xml_escape(d.method));
  for (const std::string& w : d.warnings) out += "<p class=\"warn\">" + xml_escape(w) + "</p>";

  // The pair's figures, keyed as the summary JSON's "pair".
  out += "<h2>Both feet</h2>";
  out += fmt::format("<table id=\"pair-summary\" data-steps=\"{}\"><tbody>", f.steps);
  if (f.clock_estimated) {
    out += figure_row("clock.offset_s", "right clock offset (from the gait)", shown(1e3 * f.clock_offset_s, 1) + " ms",
                      f.clock_offset_s);
    out += figure_row("clock.offset_std_s", "right clock offset, 1 sigma", shown(1e3 * f.clock_offset_std_s, 1) + " ms",
                      f.clock_offset_std_s);
    out += figure_row("clock.drift", "right clock drift", shown(1e6 * f.clock_drift, 0) + " ppm", f.clock_drift);
    out += figure_row("clock.windows", "clock windows", std::to_string(f.clock_windows), f.clock_windows);
  } else {
    out += figure_row("clock.offset_s", "right clock offset (given: one clock)", shown(1e3 * f.clock_offset_s, 1) + " ms",
                      f.clock_offset_s);
  }
  if (f.frame_ready) {
    out += figure_row("yaw_right_to_left_deg", "frame's turn, right to left", shown(f.yaw_right_to_left_deg, 1) + " deg",
                      f.yaw_right_to_left_deg);
    out += figure_row("frame_ready_t_s", "frame found at", shown(f.frame_ready_t_s, 2) + " s", f.frame_ready_t_s);
  } else {
    out += figure_row("frame_ready", "frame", "not found (too few steps): the feet tracked apart", 0);
  }
  out += figure_row("step_reach_m", "step reach", shown(f.step_reach_m, 3) + " m", f.step_reach_m);
  out += figure_row("constraint_updates", "constraint updates", std::to_string(f.constraint_updates),
                    f.constraint_updates);
  out += figure_row("constraint_rejected", "constraint updates rejected", std::to_string(f.constraint_rejected),
                    f.constraint_rejected);
  out += figure_row("max_normalised_separation", "max separation / reach after the constraint",
                    shown(f.max_normalised_separation, 3), f.max_normalised_separation);
  out += figure_row("max_separation_m", "max separation", shown(f.max_separation_m, 3) + " m", f.max_separation_m);
  out += figure_row("steps", "steps", std::to_string(f.steps), double(f.steps));
  out += figure_row("straight_steps", "straight steps", std::to_string(f.straight_steps), f.straight_steps);
  out += figure_row("crossed_steps", "crossed steps (straight, stride width < 0)", std::to_string(f.crossed_steps),
                    f.crossed_steps);
  out += "</tbody></table>\n";

  out += "<h2>Top view</h2>\n";
  out += pair_top_view_svg(r, 900, 620);
  out += "\n<h2>Separation</h2>\n<p class=\"meta\">the distance of the feet at each left sample; the constraint "
         "keeps it within the step reach</p>\n";
  out += separation_svg(r, 900, 260);

  // The steps between the feet.
  out += "\n<h2>Steps between the feet</h2>\n<p class=\"meta\">step length along the walking direction from the "
         "standing foot; stride width across it (&gt; 0: each foot on its side, &lt; 0: crossed); double "
         "support until the other foot's toe off</p>\n";
  out += "<table id=\"pair-step-stats\"><thead><tr><th>figure</th><th>foot</th><th>n</th><th>mean</th><th>SD</th>"
         "</tr></thead><tbody>";
  struct Column {
    const char* key;
    const char* label;
    const StepColumnStats* stats;
  };
  const Column columns[] = {{"step_length_m", "step length (m)", f.step_length_m},
                            {"stride_width_m", "stride width (m)", f.stride_width_m},
                            {"double_support_s", "double support (s)", f.double_support_s}};
  const char* feet[3] = {"left", "right", "both"};
  for (const Column& c : columns)
    for (int k = 0; k < 3; ++k)
      out += fmt::format(
          "<tr data-key=\"{}\" data-foot=\"{}\" data-n=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
          c.key, feet[k], c.stats[k].n, c.label, feet[k], c.stats[k].n, shown(c.stats[k].mean, 3),
          shown(c.stats[k].sd, 3));
  out += "</tbody></table>\n";
  const double t0 = r.left.poses.empty() ? 0 : r.left.poses.front().t_s;
  out += "<h3>Each step</h3>\n<div class=\"scroll\"><table id=\"pair-steps\"><thead><tr><th>foot</th><th>stride</th>"
         "<th>initial contact (s)</th><th>straight</th><th>step length (m)</th><th>stride width (m)</th>"
         "<th>double support (s)</th></tr></thead><tbody>";
  for (const pipeline::PairStep& s : r.steps)
    out += fmt::format("<tr data-foot=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                       foot_name(s.foot), foot_name(s.foot), s.stride, num(s.t_ic_s - t0, 2), s.straight ? "yes" : "no",
                       shown(s.step_length_m, 3), shown(s.stride_width_m, 3), shown(s.double_support_s, 3));
  out += "</tbody></table></div>\n";

  // Each foot on its own.
  for (const pipeline::TrackResult* foot : {&r.left, &r.right}) {
    const std::string name = foot == &r.left ? "left" : "right";
    out += "\n<h2>" + std::string(foot == &r.left ? "Left" : "Right") + " foot</h2>\n";
    out += summary_table_html(foot->summary, false, name + "-summary");
    out += gait_section_html(*foot, name + "-", std::string(foot == &r.left ? "Left" : "Right") + " foot's gait");
  }
  out += "<pre id=\"selfcheck\">page script did not run</pre>\n<script>\n";
  out += kPairScript;
  out += "\n</script>\n</body></html>\n";
  return out;
}

}  // namespace footnav::report
