// footnav track: a recording in, the 3D trajectory, the steps and a summary out.
#include <fmt/core.h>

#include <memory>
#include <optional>

#include "commands.hpp"
#include "footnav/io/trajectory_csv.hpp"
#include "footnav/pipeline/settings_fields.hpp"
#include "footnav/pipeline/step_stride_join.hpp"
#include "footnav/pipeline/stream_track.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/report/map_collector.hpp"
#include "footnav/io/read_ahead.hpp"
#include "footnav/io/write_behind.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/utc_time.hpp"
#include "footnav/report/pair_plots.hpp"
#include "footnav/report/plots.hpp"
#include "json_output.hpp"
#include "pair_outputs.hpp"
#include "reader_options.hpp"

namespace footnav::app {

namespace {

struct TrackArgs {
  std::string input;
  std::string trajectory_path;
  std::string steps_path;
  std::string summary_path;
  std::string plot_path;
  std::string mag_cal_path;
  std::string geojson_path;
  std::string gpx_path;
  std::string origin_text;      ///< LAT,LON[,NORTH_DEG]
  std::string start_time_text;  ///< UTC of the recording's t = 0 s
  std::string method;
  bool smooth = false;
  bool no_mag = false;
  bool quiet = false;
  bool list_methods = false;
  bool list_settings = false;
  std::vector<std::string> sets;  ///< --set NAME=VALUE
  io::ReadOptions read;
  PairArgs pair;  ///< two feet of one walker
};

/// Writes what the tracker emits straight into the output files as it comes (the trajectory's
/// rows formatted on a thread of their own); keeps the whole result only when asked (the plot
/// needs it).
class OutputSink : public pipeline::TrackSink {
 public:
  std::optional<io::TrajectoryWriteBehind> trajectory;
  std::optional<io::StepsCsvWriter> steps;
  pipeline::TrackResult* keep = nullptr;
  std::optional<report::MapCollector> map;
  /// Each step's row waits for its stride's columns.
  pipeline::StepStrideJoin join{[this](const core::StepEvent& s, const core::MeasuredStride* stride) {
    if (steps) steps->add(s, stride);
  }};

  void pose(uint64_t index, const core::Pose& p) override {
    if (trajectory) trajectory->add(p);
    if (keep != nullptr) keep->poses.push_back(p);
    if (map) map->pose(p);
    join.pose(index);
  }
  void step(const core::StepEvent& s) override {
    join.step(s);
    if (keep != nullptr) keep->steps.push_back(s);
    if (map) map->step(s);
  }
  void stride(const core::MeasuredStride& s) override {
    join.stride(s);
    if (keep != nullptr) keep->strides.push_back(s);
  }
};

int run_track(const TrackArgs& a) {
  // The map options first: a bad one must not cost a whole tracking run.
  io::MapOrigin origin;
  double start_utc_s = 0;
  const bool maps = !a.geojson_path.empty() || !a.gpx_path.empty();
  if (maps && a.origin_text.empty()) {
    print_error("--geojson and --gpx need --origin LAT,LON[,NORTH_DEG]: where the walk started, in degrees");
    return 2;
  }
  if (!a.origin_text.empty()) {
    std::string error;
    if (!io::parse_map_origin(a.origin_text, &origin, &error)) {
      print_error(error);
      return 2;
    }
  }
  if (!a.start_time_text.empty() && !io::parse_utc_time(a.start_time_text, &start_utc_s)) {
    print_error("--start-time '" + a.start_time_text + "': expected a UTC time YYYY-MM-DDTHH:MM:SS[.fff]Z");
    return 2;
  }
  pipeline::TrackOptions options;
  if (!tracking_options(a.method, a.no_mag, a.mag_cal_path, &options)) return 1;
  if (!apply_settings(a.sets, &options)) return 2;
  options.smooth = a.smooth;

  // The recording is streamed through the tracker into the outputs: memory does not grow with
  // its length (docs/performance.md). Each output is written to a temporary file and renamed
  // into place at the end, so a failure anywhere leaves the old files as they were.
  OutputSink sink;
  pipeline::TrackResult kept;  // for --plot only
  if (!a.plot_path.empty()) sink.keep = &kept;
  if (!a.trajectory_path.empty()) {
    auto w = io::TrajectoryCsvWriter::open(a.trajectory_path);
    if (!w) {
      print_error(w.error().to_string());
      return 1;
    }
    sink.trajectory.emplace(std::move(w.value()));
  }
  if (!a.steps_path.empty()) {
    auto w = io::StepsCsvWriter::open(a.steps_path, /*with_strides=*/true);
    if (!w) {
      print_error(w.error().to_string());
      return 1;
    }
    sink.steps.emplace(std::move(w.value()));
    options.gait = true;
  }
  if (maps) sink.map.emplace();
  if (const pipeline::StreamTracker check(options, &sink); !check.error().empty()) {
    print_error(check.error());
    return 1;
  }
  // Parsed on a second thread while this one tracks and writes. The tracker is made when the
  // reader has read what the file states ahead of its samples (the gyro's range).
  std::optional<pipeline::StreamTracker> tracker;
  auto start = [&](const io::Recording& header) {
    pipeline::TrackOptions stated = options;
    pipeline::take_stated_gyro_range(header.gyro_range_rad_s, &stated);
    tracker.emplace(stated, &sink);
  };
  auto rec = io::stream_recording_read_ahead(
      a.input, a.read,
      [&](const core::ImuSample* s, size_t n) {
        if (!tracker) start(io::Recording{});  // a reader that gave no start
        for (size_t i = 0; i < n; ++i) tracker->push(s[i]);
      },
      start);
  if (!rec.ok()) {
    print_error(rec.error().to_string());
    return 1;
  }
  if (!tracker) start(rec.value());
  tracker->finish();
  sink.join.finish();
  const pipeline::Summary& summary_figures = tracker->summary();
  const uint64_t smoother_bytes = tracker->smoother_bytes();
  nlohmann::json summary = summary_json(summary_figures, &rec.value().stats);
  if (smoother_bytes > 0) summary["smoother_bytes"] = smoother_bytes;

  // Outputs: each all or nothing.
  if (sink.trajectory) {
    if (auto st = sink.trajectory->commit(); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (sink.steps) {
    if (auto st = sink.steps->commit(); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.summary_path.empty()) {
    nlohmann::json doc = summary;
    doc["input"]["path"] = a.input;
    doc["input"]["format"] = rec.value().format;
    if (auto st = write_json_file(a.summary_path, doc); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (maps) {
    if (io::Status st = report::write_maps(sink.map->finish(a.input, start_utc_s), origin, a.geojson_path, a.gpx_path);
        !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.plot_path.empty()) {
    kept.summary = summary_figures;
    auto w = io::AtomicFileWriter::open(a.plot_path);
    if (!w) {
      print_error(w.error().to_string());
      return 1;
    }
    w.value().write(report::track_plot_document(kept, a.input));
    if (auto st = w.value().commit(); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  for (const std::string& w : rec.value().stats.warnings) print_error("warning: " + w);
  if (!a.quiet) {
    const auto& s = summary_figures;
    fmt::print("{}: {} samples, {:.1f} s, format {}, method {}\n", a.input, s.samples, s.duration_s,
               rec.value().format, a.method);
    fmt::print("steps {}  distance {:.2f} m  final position [{:.3f}, {:.3f}, {:.3f}] m\n", s.steps,
               s.distance_2d_m, s.final_position_m[0], s.final_position_m[1], s.final_position_m[2]);
    fmt::print("return error 2D {:.3f} m  3D {:.3f} m", s.return_error_2d_m, s.return_error_3d_m);
    if (s.distance_2d_m > 0) fmt::print("  ({:.2f} % of the distance)", 100 * s.return_error_2d_m / s.distance_2d_m);
    fmt::print("\n");
    if (smoother_bytes > 0)
      fmt::print("smoother: held {:.1f} MB for the whole walk\n", double(smoother_bytes) / 1e6);
    std::string faults;
    core::visit_faults(s.faults, [&faults](const char* name, uint32_t n) {
      if (n > 0) faults += fmt::format("{}{} {}", faults.empty() ? "" : ", ", n, name);
    });
    if (!faults.empty()) fmt::print("faults: {}\n", faults);
  }
  return 0;
}

/// Both feet: each recording read whole, tracked together, written all or nothing.
int run_track_pair(const TrackArgs& a) {
  pipeline::PairOptions options;
  if (!tracking_options(a.method, a.no_mag, a.mag_cal_path, &options.track)) return 1;
  if (!apply_settings(a.sets, &options.track)) return 2;
  options.track.smooth = a.smooth;
  TrackedPair tracked;
  if (int status = track_pair_files(a.pair, a.read, options, &tracked); status != 0) return status;
  const pipeline::PairResult& r = tracked.result;
  if (!a.trajectory_path.empty()) {
    if (auto st = write_pair_trajectory_csv(a.trajectory_path, r); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.steps_path.empty()) {
    if (auto st = write_pair_steps_csv(a.steps_path, r); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  const nlohmann::json summary = pair_summary_json(r);
  if (!a.summary_path.empty()) {
    nlohmann::json doc = summary;
    doc["input"]["left"] = a.pair.left_path;
    doc["input"]["right"] = a.pair.right_path;
    if (auto st = write_json_file(a.summary_path, doc); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.plot_path.empty()) {
    auto w = io::AtomicFileWriter::open(a.plot_path);
    if (!w) {
      print_error(w.error().to_string());
      return 1;
    }
    w.value().write(report::pair_plot_document(r, a.pair.left_path + " + " + a.pair.right_path));
    if (auto st = w.value().commit(); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.quiet) {
    for (const auto* foot : {&r.left, &r.right}) {
      const pipeline::Summary& s = foot->summary;
      fmt::print("{}: {} samples, {:.1f} s, steps {}, distance {:.2f} m, final [{:.3f}, {:.3f}, {:.3f}] m\n",
                 foot == &r.left ? "left" : "right", s.samples, s.duration_s, s.steps, s.distance_2d_m,
                 s.final_position_m[0], s.final_position_m[1], s.final_position_m[2]);
    }
    const nlohmann::json& p = summary["pair"];
    if (r.clock_estimated)
      fmt::print("pair: right clock {:+.3f} s +- {:.3f} s, drift {:+.0f} ppm (from the gait)\n", r.clock.offset_s,
                 r.clock.offset_std_s, r.clock.drift * 1e6);
    if (!r.frame_ready) fmt::print("pair: the feet's common frame was not found (too few steps): tracked apart\n");
    fmt::print("pair: step reach {:.2f} m, {} constraint updates, max separation {:.2f} m\n",
               r.separation.step_reach_m, r.separation.updates, p["max_separation_m"].get<double>());
    auto mean = [&p](const char* k) { return p[k].contains("mean") ? p[k]["mean"].get<double>() : NAN; };
    fmt::print("steps {}: step length {:.3f} m, stride width {:.3f} m, double support {:.3f} s (means)\n",
               r.steps.size(), mean("step_length_m"), mean("stride_width_m"), mean("double_support_s"));
  }
  return 0;
}

}  // namespace

void add_track(CLI::App& app, int* status) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* cmd = app.add_subcommand("track", "Track a recording: trajectory, steps and summary");
  CLI::Option* recording = cmd->add_option("recording", args->input, "Recording file");
  add_pair_options(cmd, &args->pair, recording,
                   "Two feet: the left foot's recording (with --right; -o, --steps and --summary then hold both "
                   "feet, the body and the steps between the feet, --plot draws both feet and their separation)");
  cmd->add_option("-o,--output", args->trajectory_path,
                  "Trajectory CSV: t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,roll_rad,pitch_rad,yaw_rad,stance,step");
  cmd->add_option("--steps", args->steps_path, "Steps CSV: one row per detected step");
  cmd->add_option("--summary", args->summary_path, "Summary JSON");
  cmd->add_option("--plot", args->plot_path,
                  "SVG plot: top view with the steps, and the height profile with the floors (two feet: both "
                  "feet's and the body's tracks with each foot's landings, and the feet's separation against "
                  "the step reach)");
  cmd->add_option("--geojson", args->geojson_path,
                  "GeoJSON map (RFC 7946): the track as a LineString and a Point per step; needs --origin");
  cmd->add_option("--gpx", args->gpx_path, "GPX 1.1 map: a track and a waypoint per step; needs --origin");
  cmd->add_option("--origin", args->origin_text,
                  "LAT,LON[,NORTH_DEG]: WGS84 degrees of the start, and the bearing of the track's +y axis "
                  "(deg clockwise from north, default 0: x east, y north)");
  cmd->add_option("--start-time", args->start_time_text,
                  "UTC of the recording's t = 0 s for the map times, YYYY-MM-DDTHH:MM:SSZ (default 1970-01-01T00:00:00Z)");
  cmd->add_option("--mag-cal", args->mag_cal_path, "Magnetometer calibration JSON (footnav calibrate-mag)");
  add_method_option(cmd, &args->method);
  cmd->add_flag("--list-methods", args->list_methods, "Print every method (name<TAB>description), the default first")
      ->excludes(recording);
  add_settings_option(cmd, &args->sets);
  cmd->add_flag("--list-settings", args->list_settings, "Print every setting of --method (NAME=DEFAULT)")
      ->excludes(recording);
  cmd->add_flag("--smooth", args->smooth, "Rauch-Tung-Striebel smoothing of an ESKF method (offline)");
  cmd->add_flag("--no-mag", args->no_mag, "Ignore the magnetometer: heading from the gyro alone");
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  add_reader_options(cmd, &args->read);
  cmd->callback([args, status] {
    if (args->list_methods) {
      for (const pipeline::MethodInfo& m : pipeline::methods()) fmt::print("{}\t{}\n", m.name, m.description);
      *status = 0;
      return;
    }
    if (args->list_settings) {
      pipeline::TrackOptions o;
      o.method = args->method;
      for (const auto& [name, value] : pipeline::settings_text(o)) fmt::print("{}={}\n", name, value);
      *status = 0;
      return;
    }
    if (!args->pair.left_path.empty()) {
      *status = run_track_pair(*args);
      return;
    }
    if (args->input.empty()) {
      print_error("track: a recording file is required (or --list-methods, --list-settings)");
      *status = 2;
      return;
    }
    *status = run_track(*args);
  });
}

}  // namespace footnav::app
