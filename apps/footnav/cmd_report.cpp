// footnav report: one self-contained HTML page about a tracked recording (plots, 3D view,
// per-step table, summary, and with --truth, or a manifest's recording and its truth, the
// truth overlaid and the error metrics).
#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/html_report.hpp"
#include "footnav/report/manifest_truth.hpp"
#include "footnav/report/progress_bar.hpp"
#include "footnav/report/truth.hpp"
#include "footnav/report/pair_report.hpp"
#include "json_output.hpp"
#include "pair_outputs.hpp"
#include "reader_options.hpp"

namespace footnav::app {

namespace {

struct ReportArgs {
  std::string input;
  std::string output;
  std::string truth;
  std::string title;
  std::string mag_cal_path;
  std::string method;
  std::string manifest;  ///< with `id`: the recording and its truth from a manifest
  std::string id;
  bool no_mag = false;
  bool quiet = false;
  io::ReadOptions read;
  PairArgs pair;  ///< two feet of one walker
};

/// The manifest's entry named `id`, or null after printing why.
std::optional<eval::RecordingEntry> manifest_entry(const std::string& path, const std::string& id) {
  eval::Result<eval::Manifest> m = eval::read_manifest(path);
  if (!m) {
    print_error(m.error);
    return std::nullopt;
  }
  for (const eval::RecordingEntry& e : m.value.recordings)
    if (e.id == id) return e;
  print_error(path + ": no recording with id `" + id + "`, expected one of the manifest's ids");
  return std::nullopt;
}

/// The page written all or nothing; returns the exit status.
int write_page(const std::string& path, const std::string& html) {
  auto w = io::AtomicFileWriter::open(path);
  if (!w) {
    print_error(w.error().to_string());
    return 1;
  }
  w.value().write(html);
  if (io::Status st = w.value().commit(); !st) {
    print_error(st.error().to_string());
    return 1;
  }
  return 0;
}

/// Both feet on one page.
int run_report_pair(const ReportArgs& a) {
  if (!a.truth.empty() || !a.manifest.empty()) {
    print_error("report: --truth and --manifest are for one foot, not with --left and --right");
    return 1;
  }
  pipeline::PairOptions options;
  if (!tracking_options(a.method, a.no_mag, a.mag_cal_path, &options.track)) return 1;
  TrackedPair tracked;
  if (int status = track_pair_files(a.pair, a.read, options, &tracked); status != 0) return status;
  const pipeline::PairResult& r = tracked.result;
  report::PairReportData data;
  data.title = a.title.empty() ? std::filesystem::path(a.pair.left_path).filename().string() + " + " +
                                     std::filesystem::path(a.pair.right_path).filename().string()
                               : a.title;
  data.left_path = a.pair.left_path;
  data.right_path = a.pair.right_path;
  data.left_format = tracked.left.format;
  data.right_format = tracked.right.format;
  data.method = a.method;
  data.result = &r;
  data.gait = options.track.paper.gait;
  for (const io::Recording* rec : {&tracked.left, &tracked.right})
    for (const std::string& w : rec->stats.warnings)
      if (data.warnings.size() < 20) data.warnings.push_back((rec == &tracked.left ? "left: " : "right: ") + w);
  const std::string html = report::pair_html_report(data);
  if (int status = write_page(a.output, html); status != 0) return status;
  if (!a.quiet)
    fmt::print("{} + {}: {} steps between the feet, {} constraint updates; report {} ({:.0f} kB)\n",
               a.pair.left_path, a.pair.right_path, r.steps.size(), r.separation.updates, a.output,
               double(html.size()) / 1024);
  return 0;
}

int run_report(ReportArgs a) {
  if (!a.pair.left_path.empty()) return run_report_pair(a);
  if (a.manifest.empty() == a.input.empty()) {
    print_error(a.input.empty() ? "report: give a recording, or --manifest with --id"
                                : "report: a recording or --manifest, not both");
    return 1;
  }
  if (a.manifest.empty() != a.id.empty()) {
    print_error("report: --manifest and --id go together");
    return 1;
  }
  if (!a.manifest.empty() && !a.truth.empty()) {
    print_error("report: --truth or the manifest's truth, not both");
    return 1;
  }
  std::optional<eval::RecordingEntry> entry;
  if (!a.manifest.empty()) {
    entry = manifest_entry(a.manifest, a.id);
    if (!entry) return 1;
    a.input = entry->path.string();
    a.read.format = entry->format;
    a.read.sensor = entry->sensor;
    if (a.title.empty()) a.title = entry->id;
  }
  auto rec = io::read_recording(a.input, a.read);
  if (!rec.ok()) {
    print_error(rec.error().to_string());
    return 1;
  }
  pipeline::TrackOptions options;
  if (!tracking_options(a.method, a.no_mag, a.mag_cal_path, &options)) return 1;
  options.record_diagnostics = true;
  options.gait = true;  // the gait section's strides
  pipeline::take_stated_gyro_range(rec.value().gyro_range_rad_s, &options);
  std::optional<report::Truth> truth;
  if (!a.truth.empty()) {
    auto t = report::read_truth(a.truth);
    if (!t) {
      print_error(t.error);
      return 1;
    }
    truth = std::move(t.value);
  }
  const size_t n = rec.value().samples.size();
  // Only long recordings (over ~5 min at 200 Hz) take long enough to deserve a bar.
  auto bar = std::make_unique<report::ProgressBar>(stderr, "tracking", n,
                                                   n > 60000 && report::ProgressBar::is_terminal(stderr));
  options.progress = [&bar](uint64_t done, uint64_t) { bar->update(done); };
  const pipeline::TrackResult result = pipeline::track(rec.value().samples, options);
  bar->finish();
  if (!result.error.empty()) {
    print_error(result.error);
    return 1;
  }

  report::ReportData data;
  data.title = a.title.empty() ? std::filesystem::path(a.input).filename().string() : a.title;
  data.recording_path = a.input;
  data.format = rec.value().format;
  data.method = a.method;
  data.result = &result;
  data.gait = options.paper.gait;
  data.warnings = rec.value().stats.warnings;
  if (data.warnings.size() > 20) data.warnings.resize(20);
  eval::Trajectory drawn;
  if (truth) {
    drawn = report::truth_for_drawing(*truth, result.poses);
    data.truth = &drawn;
    data.truth_label = a.truth;
    data.metrics = report::truth_metrics(*truth, result);
  }
  report::DrawnTruth manifest_truth;
  if (entry) {
    // The same metrics as footnav eval, and the truths drawn over the estimate.
    const eval::RecordingResult res = eval::result_of_tracked(*entry, rec.value().samples, result);
    if (!res.ok()) {
      print_error(res.error);
      return 1;
    }
    data.metrics = res.metrics;
    auto drawn_truth = report::manifest_truth_for_drawing(*entry, result);
    if (!drawn_truth) {
      print_error(drawn_truth.error);
      return 1;
    }
    manifest_truth = std::move(drawn_truth.value);
    data.truth_label = a.manifest + ", " + entry->id;
    report::draw_truth_on_report(manifest_truth, &data);
  }
  const std::string html = report::html_report(data);
  if (int status = write_page(a.output, html); status != 0) return status;
  if (!a.quiet)
    fmt::print("{}: {} steps, {:.2f} m; report {} ({:.0f} kB)\n", a.input, result.summary.steps,
               result.summary.distance_2d_m, a.output, double(html.size()) / 1024);
  return 0;
}

}  // namespace

void add_report(CLI::App& app, int* status) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "One self-contained HTML report of a recording: plots, 3D view, steps, summary (or of two "
                "feet with --left and --right)");
  CLI::Option* recording = cmd->add_option("recording", args->input, "Recording file (or --manifest with --id)");
  add_pair_options(cmd, &args->pair, recording,
                   "Two feet: the left foot's recording (with --right): a report of both feet, the body and the "
                   "steps between the feet, and each foot's own summary and gait");
  cmd->add_option("-o,--output", args->output, "HTML file to write")->required();
  cmd->add_option("--truth", args->truth,
                  "Truth to overlay and compare: simulator truth CSV or pyshoe .mat")
      ->check(CLI::ExistingFile);
  cmd->add_option("--manifest", args->manifest,
                  "Manifest whose recording --id to report, with its truth drawn and its metrics")
      ->check(CLI::ExistingFile);
  cmd->add_option("--id", args->id, "The manifest recording's id");
  cmd->add_option("--title", args->title, "Page title (default: the recording's file name)");
  cmd->add_option("--mag-cal", args->mag_cal_path, "Magnetometer calibration JSON (footnav calibrate-mag)");
  add_method_option(cmd, &args->method);
  cmd->add_flag("--no-mag", args->no_mag, "Ignore the magnetometer: heading from the gyro alone");
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  add_reader_options(cmd, &args->read);
  cmd->callback([args, status] { *status = run_report(*args); });
}

}  // namespace footnav::app
