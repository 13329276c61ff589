// footnav gait: a recording in, every stride's events and parameters out, with the mean, SD and
// CV of each over every walking bout and the whole walk (docs/gait.md).
#include <fmt/core.h>

#include <cmath>
#include <memory>

#include "commands.hpp"
#include "footnav/io/read_recording.hpp"
#include "footnav/io/strides_csv.hpp"
#include "footnav/pipeline/gait_summary.hpp"
#include "footnav/pipeline/settings_fields.hpp"
#include "footnav/pipeline/track.hpp"
#include "json_output.hpp"
#include "reader_options.hpp"

namespace footnav::app {

namespace {

struct GaitArgs {
  std::string input;
  std::string json_path;
  std::string csv_path;
  std::string mag_cal_path;
  std::string method;
  bool smooth = false;
  bool no_mag = false;
  bool quiet = false;
  std::vector<std::string> sets;
  io::ReadOptions read;
};

/// The lines printed for the walk: the parameters a gait report leads with.
void print_walk(const pipeline::BoutSummary& walk, size_t bouts) {
  fmt::print("strides {}  bouts {}", walk.strides, bouts);
  if (walk.turn_pivots > 0) fmt::print("  turn pivots {} (no strides)", walk.turn_pivots);
  fmt::print("\n");
  struct Shown {
    const char* name;
    const char* label;
    double scale;
    const char* unit;
  };
  const Shown shown[] = {{"stride_length_m", "stride length", 1, "m"},
                         {"stride_time_s", "stride time", 1, "s"},
                         {"stance_share", "stance", 100, "% of the stride"},
                         {"cadence_steps_per_min", "cadence", 1, "steps/min"},
                         {"gait_speed_mps", "gait speed", 1, "m/s"},
                         {"max_lift_m", "max lift", 100, "cm"},
                         {"lateral_excursion_m", "lateral excursion", 100, "cm"},
                         {"pitch_tc_rad", "pitch at toe off", 180 / M_PI, "deg"},
                         {"pitch_ic_rad", "pitch at heel strike", 180 / M_PI, "deg"}};
  for (const Shown& s : shown)
    for (const pipeline::ParameterStats& p : walk.parameters)
      if (p.name == s.name && p.n > 0)
        fmt::print("  {:<21} {:8.3f} +- {:.3f} {}  (CV {:.1f} %, n {})\n", s.label, p.mean * s.scale, p.sd * s.scale,
                   s.unit, 100 * p.cv, p.n);
}

int run_gait(const GaitArgs& a) {
  pipeline::TrackOptions options;
  if (!tracking_options(a.method, a.no_mag, a.mag_cal_path, &options)) return 1;
  if (!apply_settings(a.sets, &options)) return 2;
  options.smooth = a.smooth;
  options.gait = true;
  io::Result<io::Recording> rec = io::read_recording(a.input, a.read);
  if (!rec) {
    print_error(rec.error().to_string());
    return 1;
  }
  pipeline::take_stated_gyro_range(rec.value().gyro_range_rad_s, &options);
  const pipeline::TrackResult tracked = pipeline::track(rec.value().samples, options);
  if (!tracked.error.empty()) {
    print_error(tracked.error);
    return 1;
  }
  if (!a.csv_path.empty()) {
    if (io::Status st = io::write_strides_csv(a.csv_path, tracked.strides); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.json_path.empty()) {
    nlohmann::json doc = pipeline::gait_json(tracked.strides);
    doc["input"] = {{"path", a.input}, {"format", rec.value().format}};
    doc["method"] = a.method;
    doc["smooth"] = tracked.summary.smooth;
    doc["steps"] = tracked.steps.size();
    if (io::Status st = write_json_file(a.json_path, doc); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  for (const std::string& w : rec.value().stats.warnings) print_error("warning: " + w);
  if (!a.quiet) {
    fmt::print("{}: {:.1f} s, format {}, method {}, {} steps\n", a.input, tracked.summary.duration_s,
               rec.value().format, a.method, tracked.steps.size());
    const std::vector<pipeline::BoutSummary> bouts = pipeline::summarize_gait(tracked.strides);
    if (bouts.empty())
      fmt::print("strides 0\n");
    else
      print_walk(bouts.back(), bouts.size() - 1);
  }
  return 0;
}

}  // namespace

void add_gait(CLI::App& app, int* status) {
  auto args = std::make_shared<GaitArgs>();
  CLI::App* cmd = app.add_subcommand("gait", "Gait analysis: every stride's events and parameters, per bout and walk");
  cmd->add_option("recording", args->input, "Recording file")->required();
  cmd->add_option("--json", args->json_path, "JSON: the strides, and mean/SD/CV per bout and for the walk");
  cmd->add_option("--csv", args->csv_path, "Strides CSV: one row per stride (docs/gait.md)");
  cmd->add_option("--mag-cal", args->mag_cal_path, "Magnetometer calibration JSON (footnav calibrate-mag)");
  add_method_option(cmd, &args->method);
  add_settings_option(cmd, &args->sets);
  cmd->add_flag("--smooth", args->smooth, "Rauch-Tung-Striebel smoothing of an ESKF method (offline)");
  cmd->add_flag("--no-mag", args->no_mag, "Ignore the magnetometer: heading from the gyro alone");
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  add_reader_options(cmd, &args->read);
  cmd->callback([args, status] { *status = run_gait(*args); });
}

}  // namespace footnav::app
