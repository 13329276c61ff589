// footnav eval: errors of a trajectory against the simulator's truth, or of every recording of a
// manifest against its real truth (docs: the metric names are those of footnav::eval).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "footnav/eval/manifest.hpp"
#include "footnav/eval/results.hpp"
#include "footnav/eval/run_manifest.hpp"
#include "reader_options.hpp"
#include "footnav/eval/sim_truth.hpp"
#include "footnav/eval/stance.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/trajectory_csv.hpp"
#include "footnav/io/truth_csv.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/manifest_report.hpp"
#include "footnav/report/progress_bar.hpp"

namespace footnav::app {

namespace {

struct EvalArgs {
  std::string trajectory;
  std::string truth;
  std::string manifest;
  std::string method;
  bool smooth = false;
  std::vector<std::string> compare;  ///< methods shown side by side
  std::vector<std::string> sets;     ///< --set NAME=VALUE, for every method run
  std::string json;
  std::string html;
  unsigned jobs = 0;
  bool pairs = false;  ///< each recording with a partner tracked with it (two feet)
  std::vector<std::string> only;     ///< --only: ids starting with one of these (empty: all)
};

bool write_atomic(const std::string& path, const std::string& text) {
  auto w = io::AtomicFileWriter::open(path);
  if (!w) {
    fmt::print(stderr, "footnav eval: {}\n", w.error().to_string());
    return false;
  }
  w.value().write(text);
  const io::Status s = w.value().commit();
  if (!s) {
    fmt::print(stderr, "footnav eval: {}\n", s.error().to_string());
    return false;
  }
  return true;
}

int run_against_sim_truth(const EvalArgs& a) {
  auto poses = io::read_trajectory_csv(a.trajectory);
  if (!poses) {
    fmt::print(stderr, "footnav eval: {}\n", poses.error().to_string());
    return 1;
  }
  auto rows = io::read_truth_csv(a.truth);
  if (!rows) {
    fmt::print(stderr, "footnav eval: {}\n", rows.error().to_string());
    return 1;
  }
  if (poses.value().empty() || rows.value().empty()) {
    fmt::print(stderr, "footnav eval: {} has no rows\n",
               poses.value().empty() ? a.trajectory : a.truth);
    return 1;
  }
  eval::Trajectory truth;
  uint32_t strides_true = 0;
  for (const io::TruthRow& r : rows.value()) {
    truth.t_s.push_back(r.t_s);
    truth.p_w.push_back(r.p_w);
    strides_true = std::max(strides_true, r.stride);
  }
  // The trajectory CSV carries the step counter: stance k is where it first reaches k.
  const std::vector<core::Vec3> stances = eval::stance_positions(poses.value());
  const uint32_t steps = stances.empty() ? 0 : uint32_t(stances.size() - 1);
  eval::SimTruthErrors e =
      eval::sim_truth_errors(eval::from_poses(poses.value()), stances, steps, truth, strides_true);
  e.heading_drift_deg = eval::heading_drift_deg(poses.value().front().q_b_to_w, poses.value().back().q_b_to_w,
                                                rows.value().front().q_b_to_w, rows.value().back().q_b_to_w);

  fmt::print("{:<22} {:>10}\n", "metric", "value");
  for (const auto& [name, v] : eval::to_metric_list(e)) {
    const bool count = name == "steps_detected" || name == "strides_true";
    fmt::print("{:<22} {:>10}\n", name, count ? fmt::format("{:.0f}", v) : fmt::format("{:.3f}", v));
  }
  if (!a.json.empty()) {
    eval::ManifestResults r;
    r.method = "trajectory";
    r.recordings.push_back({a.trajectory, eval::to_metric_list(e), ""});
    if (!write_atomic(a.json, eval::to_json_text(r))) return 1;
  }
  return 0;
}

/// The annotations that could not be read, one line each on stderr; true when there were any
/// (their metrics are missing, the others are there: the exit status says so).
bool print_warnings(const eval::ManifestResults& r) {
  bool any = false;
  for (const eval::RecordingResult& rec : r.recordings) {
    for (const std::string& w : rec.warnings) {
      fmt::print(stderr, "footnav eval: {}: {}\n", rec.id, w);
      any = true;
    }
  }
  return any;
}

/// One table, a column per method: a row per (recording, metric) the recordings have.
std::string format_comparison(const std::vector<eval::ManifestResults>& runs) {
  std::string out = fmt::format("{:<27} {:<18}", "recording", "metric");
  for (const auto& r : runs) out += fmt::format(" {:>12}", r.method);
  out += "\n";
  if (runs.empty()) return out;
  const auto skip = [](const std::string& name) {
    return name == "samples" || name == "duration_s" || name == "strides_true" || name == "matched_samples";
  };
  for (std::size_t i = 0; i < runs.front().recordings.size(); ++i) {
    const eval::RecordingResult& first = runs.front().recordings[i];
    for (const auto& kv : first.metrics) {
      const std::string& name = kv.first;
      if (skip(name)) continue;
      out += fmt::format("{:<27} {:<18}", first.id, name);
      for (const auto& r : runs) {
        const auto& ms = r.recordings[i].metrics;
        const auto it = std::find_if(ms.begin(), ms.end(), [&](const auto& m) { return m.first == name; });
        out += it == ms.end() ? fmt::format(" {:>12}", "-") : fmt::format(" {:>12.3f}", it->second);
      }
      out += "\n";
    }
    for (const auto& r : runs)
      if (!r.recordings[i].error.empty())
        out += fmt::format("{:<27} error ({}): {}\n", first.id, r.method, r.recordings[i].error);
  }
  return out;
}

/// The method of a variant "METHOD[:NAME=VALUE...]".
std::string method_of(const std::string& variant) { return variant.substr(0, variant.find(':')); }

/// The tracking options of `variant` (a method, or METHOD:NAME=VALUE:...) with the --set values
/// and then the variant's own, or nullopt (the error printed).
std::optional<pipeline::TrackOptions> options_of(const std::string& variant, const EvalArgs& a) {
  pipeline::TrackOptions o;
  o.method = method_of(variant);
  if (!apply_settings(a.sets, &o)) return std::nullopt;
  if (const std::string e = pipeline::apply_variant(variant, &o); !e.empty()) {
    print_error("--compare " + e);
    return std::nullopt;
  }
  return o;
}

/// Runs the recordings of `manifest`; with `pairs`, each one's partner comes from `whole` (the
/// manifest before --only), so that --only keeps a selected foot's other foot.
eval::ManifestResults run_with(const eval::Manifest& manifest, const eval::Manifest& whole,
                               const pipeline::TrackOptions& options, unsigned jobs, bool pairs,
                               const std::function<void()>& done = {}) {
  pipeline::PairOptions pair;
  pair.track = options;
  return eval::run_manifest_with(manifest, options.method, jobs, [&](const eval::RecordingEntry& e) {
    eval::RecordingResult res = pairs ? eval::evaluate_recording_paired(whole, e, pair)
                                      : eval::evaluate_recording(e, options);
    if (done) done();
    return res;
  });
}

int run_comparison(const EvalArgs& a, const eval::Manifest& manifest, const eval::Manifest& whole) {
  std::vector<eval::ManifestResults> runs;
  bool ok = true;
  for (const std::string& method : a.compare) {
    const auto options = options_of(method, a);
    if (!options) return 2;
    runs.push_back(run_with(manifest, whole, *options, a.jobs, a.pairs));
    runs.back().method = method;  // the variant's whole name heads its column
    ok = ok && runs.back().all_ok();
    ok = !print_warnings(runs.back()) && ok;
  }
  fmt::print("{}", format_comparison(runs));
  if (!a.json.empty()) {
    std::string text = "[\n";
    for (std::size_t k = 0; k < runs.size(); ++k)
      text += eval::to_json_text(runs[k]) + (k + 1 < runs.size() ? ",\n" : "\n");
    text += "]\n";
    if (!write_atomic(a.json, text)) return 1;
  }
  return ok ? 0 : 1;
}

int run_manifest(const EvalArgs& args) {
  auto m = eval::read_manifest(args.manifest);
  if (!m) {
    fmt::print(stderr, "footnav eval: {}\n", m.error);
    return 1;
  }
  // --only selects the recordings to run; `whole` keeps every one, for the partners of --pairs.
  const eval::Manifest& whole = m.value;
  eval::Manifest only{whole.path, {}};
  if (!args.only.empty()) {
    std::copy_if(whole.recordings.begin(), whole.recordings.end(), std::back_inserter(only.recordings),
                 [&](const eval::RecordingEntry& e) {
                   return std::any_of(args.only.begin(), args.only.end(),
                                      [&](const std::string& p) { return e.id.compare(0, p.size(), p) == 0; });
                 });
    if (only.recordings.empty()) {
      print_error("eval --only: no recording of " + args.manifest + " has an id starting with one of those");
      return 2;
    }
  }
  const eval::Manifest& selected = args.only.empty() ? whole : only;
  if (!args.compare.empty()) return run_comparison(args, selected, whole);
  EvalArgs a = args;
  if (a.smooth && a.method == "eskf") a.method = "eskf-smooth";
  report::ProgressBar bar =
      report::ProgressBar::on_stderr("footnav eval", selected.recordings.size());
  eval::ManifestResults r;
  const auto options = options_of(a.method, a);
  if (!options) return 2;
  if (a.html.empty()) {
    r = run_with(selected, whole, *options, a.jobs, a.pairs, [&] { bar.advance(); });
  } else if (!a.sets.empty() || a.pairs) {
    print_error(std::string("eval: ") + (a.pairs ? "--pairs" : "--set") + " does not combine with --html yet");
    return 2;
  } else {
    // Each recording's report goes to OUT_reports/<id>.html, linked from the page.
    const std::filesystem::path html(a.html);
    const std::string folder = html.stem().string() + "_reports";
    report::ManifestReport mr = report::run_manifest_report(
        selected, a.method, a.jobs, html.parent_path() / folder, folder + "/", [&] { bar.advance(); });
    bar.finish();
    for (const std::string& e : mr.errors) fmt::print(stderr, "footnav eval: {}\n", e);
    if (!write_atomic(a.html, report::eval_page_html(mr, "footnav eval: " + a.manifest))) return 1;
    r = std::move(mr.results);
  }
  bar.finish();
  fmt::print("{}", eval::format_table(r));
  const bool warned = print_warnings(r);
  if (!a.json.empty() && !write_atomic(a.json, eval::to_json_text(r))) return 1;
  return r.all_ok() && !warned ? 0 : 1;
}

}  // namespace

void add_eval(CLI::App& app, int* status) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* sub = app.add_subcommand(
      "eval", "Errors of a trajectory against simulator truth, or of a manifest's recordings");
  sub->add_option("trajectory", args->trajectory, "Trajectory CSV written by footnav track")
      ->check(CLI::ExistingFile);
  sub->add_option("--truth", args->truth, "Simulator truth CSV (with TRAJECTORY)")
      ->check(CLI::ExistingFile);
  sub->add_option("--manifest", args->manifest, "Recordings manifest (footnav-manifest/1)")
      ->check(CLI::ExistingFile);
  add_method_option(sub, &args->method);
  sub->add_flag("--smooth", args->smooth, "With --method eskf: the RTS-smoothed ESKF (eskf-smooth)");
  sub->add_option("--compare", args->compare,
                  "Methods to run side by side, one column each (e.g. paper,eskf,eskf-smooth); a "
                  "variant is METHOD:NAME=VALUE[:NAME=VALUE...] (e.g. eskf,eskf:detector_statistic=shoe)")
      ->delimiter(',')
      ->check(CLI::Validator(
          [](std::string& variant) { return pipeline::method_error(method_of(variant)); }, "METHOD"));
  add_settings_option(sub, &args->sets);
  sub->add_option("--json", args->json, "Write the results as JSON to this file");
  sub->add_option("--html", args->html,
                  "With --manifest: an HTML page (table, a top view per recording, links to "
                  "each recording's report, written to <page>_reports/)");
  sub->add_flag("--pairs", args->pairs,
                "With --manifest: every recording with a `partner` (the other foot) tracked with it, its "
                "metrics its foot's in the fused solution");
  sub->add_option("--only", args->only,
                  "With --manifest: only the recordings whose id starts with one of these (e.g. vicon-,openshoe-)")
      ->delimiter(',');
  sub->add_option("--jobs", args->jobs, "Recordings in parallel (0: one per core)")
      ->capture_default_str();
  sub->callback([args, status] {
    const bool sim = !args->trajectory.empty() || !args->truth.empty();
    if (sim == !args->manifest.empty()) {
      fmt::print(stderr, "footnav eval: give either TRAJECTORY --truth TRUTH or --manifest M\n");
      *status = 2;
      return;
    }
    if (sim && (args->trajectory.empty() || args->truth.empty())) {
      fmt::print(stderr, "footnav eval: TRAJECTORY and --truth go together\n");
      *status = 2;
      return;
    }
    *status = sim ? run_against_sim_truth(*args) : run_manifest(*args);
  });
}

}  // namespace footnav::app
