#include "footnav/report/manifest_report.hpp"

#include <fmt/core.h>

#include <cctype>
#include <cmath>
#include <system_error>

#include "footnav/eval/evaluate.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/html_report.hpp"
#include "footnav/report/manifest_truth.hpp"
#include "footnav/report/plots.hpp"

namespace footnav::report {

std::string safe_file_name(const std::string& id) {
  std::string s = id.empty() ? std::string("recording") : id;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  if (s[0] == '.') s[0] = '_';
  return s;
}

ManifestReport run_manifest_report(const eval::Manifest& manifest, const std::string& method,
                                   unsigned jobs, const std::filesystem::path& reports_dir,
                                   const std::string& href_prefix,
                                   const std::function<void()>& on_done) {
  ManifestReport out;
  const size_t n = manifest.recordings.size();
  out.thumbs.resize(n);
  std::vector<std::string> errors(n);
  std::error_code ec;
  std::filesystem::create_directories(reports_dir, ec);
  if (ec) out.errors.push_back(reports_dir.string() + ": cannot create the folder: " + ec.message());

  auto evaluate = [&](const eval::RecordingEntry& entry) {
    const size_t slot = size_t(&entry - manifest.recordings.data());
    eval::RecordingResult res;
    res.id = entry.id;
    io::ReadOptions read;
    read.format = entry.format;
    read.sensor = entry.sensor;
    auto rec = io::read_recording(entry.path.string(), read);
    if (!rec) {
      res.error = rec.error().to_string();
    } else if (rec.value().samples.empty()) {
      res.error = entry.path.string() + ": no samples";
    }
    if (!res.ok()) {
      if (on_done) on_done();
      return res;
    }
    const auto& samples = rec.value().samples;
    pipeline::TrackOptions options;
    options.method = method;
    options.record_diagnostics = true;
    options.gait = true;  // the gait section's strides
    pipeline::take_stated_gyro_range(rec.value().gyro_range_rad_s, &options);
    const pipeline::TrackResult tracked = pipeline::track(samples, options);
    if (!tracked.error.empty()) {
      res.error = tracked.error;
      if (on_done) on_done();
      return res;
    }
    res = eval::result_of_tracked(entry, samples, tracked);  // as footnav eval
    TopViewOptions small;
    small.width_px = 200;
    small.height_px = 150;
    small.axes = false;
    small.step_markers = false;
    small.tolerance_px = 0.8;
    small.id = "thumb-" + safe_file_name(entry.id);
    out.thumbs[slot].svg = top_view_svg(tracked, nullptr, small);

    ReportData data;
    data.title = entry.id;
    data.recording_path = entry.path.filename().string();
    data.format = rec.value().format;
    data.method = method;
    data.result = &tracked;
    data.gait = options.paper.gait;
    data.metrics = res.metrics;
    // The truths over the estimate; a truth that cannot be drawn already failed the metrics.
    DrawnTruth drawn;
    if (auto t = manifest_truth_for_drawing(entry, tracked)) drawn = std::move(t.value);
    draw_truth_on_report(drawn, &data);
    data.warnings = rec.value().stats.warnings;
    if (data.warnings.size() > 20) data.warnings.resize(20);
    const std::string file = safe_file_name(entry.id) + ".html";
    auto w = io::AtomicFileWriter::open((reports_dir / file).string());
    if (!w) {
      errors[slot] = w.error().to_string();
    } else {
      w.value().write(html_report(data));
      if (io::Status st = w.value().commit(); !st)
        errors[slot] = st.error().to_string();
      else
        out.thumbs[slot].report_href = href_prefix + file;
    }
    if (on_done) on_done();
    return res;
  };
  out.results = eval::run_manifest_with(manifest, method, jobs, evaluate);
  for (const std::string& e : errors)
    if (!e.empty()) out.errors.push_back(e);
  return out;
}

std::string eval_page_html(const ManifestReport& report, const std::string& title) {
  const eval::ManifestResults& r = report.results;
  const std::vector<std::string> names = eval::metric_names(r);
  const std::vector<double> medians = eval::metric_medians(r, names);
  auto cell = [](const std::string& name, double v) {
    if (!std::isfinite(v)) return std::string("-");
    const bool count = v == std::floor(v) && name.find("_m") == std::string::npos &&
                       name.find("_pct") == std::string::npos && name != "duration_s";
    return count ? fmt::format("{:.0f}", v) : num(v, 3);
  };
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
                    xml_escape(title) + "</title><style>"
                    "body{font-family:sans-serif;margin:0 auto;max-width:1400px;padding:12px 20px;background:#fafafa;color:#222}"
                    "table{border-collapse:collapse;font-size:12px}td,th{padding:2px 6px;border-bottom:1px solid #eee;text-align:right}"
                    "th{background:#f0f0f0}td:first-child,th:first-child{text-align:left;white-space:nowrap}"
                    ".thumbs{display:flex;flex-wrap:wrap;gap:12px}.thumb{font-size:12px;text-align:center}"
                    ".err{color:#a40}</style></head><body>\n";
  out += "<h1 style=\"font-size:20px\">" + xml_escape(title) + "</h1>";
  out += "<p style=\"font-size:12px;color:#666\">method " + xml_escape(r.method) + " &middot; " +
         std::to_string(r.recordings.size()) + " recordings &middot; footnav 0.1.0</p>\n";
  out += "<table id=\"results\"><thead><tr><th>recording</th>";
  for (const std::string& nm : names) out += "<th>" + xml_escape(nm) + "</th>";
  out += "</tr></thead><tbody>\n";
  for (size_t i = 0; i < r.recordings.size(); ++i) {
    const eval::RecordingResult& rec = r.recordings[i];
    const std::string href = i < report.thumbs.size() ? report.thumbs[i].report_href : "";
    out += "<tr><td>" +
           (href.empty() ? xml_escape(rec.id)
                         : "<a href=\"" + xml_escape(href) + "\">" + xml_escape(rec.id) + "</a>") +
           "</td>";
    if (!rec.ok()) {
      out += fmt::format("<td class=\"err\" colspan=\"{}\">{}</td>", std::max<size_t>(1, names.size()),
                         xml_escape(rec.error));
    } else {
      for (const std::string& nm : names) {
        double v = NAN;
        for (const auto& [k, val] : rec.metrics)
          if (k == nm) v = val;
        out += "<td>" + cell(nm, v) + "</td>";
      }
    }
    out += "</tr>\n";
  }
  out += "<tr><th>median</th>";
  for (size_t k = 0; k < names.size(); ++k) out += "<th>" + cell(names[k], medians[k]) + "</th>";
  out += "</tr></tbody></table>\n<h2 style=\"font-size:16px\">Top views</h2><div class=\"thumbs\">";
  for (size_t i = 0; i < r.recordings.size(); ++i) {
    const RecordingThumb& t = report.thumbs[i];
    out += "<div class=\"thumb\">";
    if (!t.report_href.empty()) out += "<a href=\"" + xml_escape(t.report_href) + "\">";
    out += t.svg.empty() ? std::string("<div style=\"width:200px;height:150px;border:1px solid #ccc\">no track</div>") : t.svg;
    out += "<br>" + xml_escape(r.recordings[i].id);
    if (!t.report_href.empty()) out += "</a>";
    out += "</div>";
  }
  out += "</div>\n";
  for (const std::string& e : report.errors) out += "<p class=\"err\">" + xml_escape(e) + "</p>";
  out += "</body></html>\n";
  return out;
}

}  // namespace footnav::report
