// footnav simulate: a named walk through the simulator, written as a recording plus its truth.
#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/footnav_csv.hpp"
#include "footnav/io/raw_counts_csv.hpp"
#include "footnav/io/truth_csv.hpp"
#include "footnav/sim/simulate.hpp"
#include "footnav/sim/simulate_pair.hpp"
#include "reader_options.hpp"

namespace footnav::app {
namespace {

// Where one simulated foot's recording, truth and strides go (empty: not written).
struct FootFiles {
  std::string recording, truth, strides;
};

struct SimulateArgs {
  std::string scenario;
  uint64_t seed = 1;
  double rate_hz = sim::kPaperRate_hz;
  bool ideal = false;
  int gyro_fs_dps = 0;  ///< deg/s, the gyro's full scale (0: the sensor model's, 2000)
  double duration_s = 60;
  double heading_deg = 0;
  std::string recording_path;
  std::string format = "footnav-csv";  ///< or raw-counts-csv
  std::string truth_path;
  std::string strides_path;
  bool quiet = false;
  // Both feet (--pair): each foot's files, and the walker's stance and the right clock.
  bool pair = false;
  FootFiles left, right;
  sim::PairSimulationOptions pair_options;
};

// One row per stride of the instrumented foot: where and when it moved, and its height class.
io::Status write_strides_csv(const std::string& path, const std::vector<sim::TruthStride>& s) {
  auto opened = io::AtomicFileWriter::open(path);
  if (!opened) return opened.error();
  io::AtomicFileWriter& w = opened.value();
  w.write(
      "index,t_start_s,t_end_s,x_start_m,y_start_m,z_start_m,x_end_m,y_end_m,z_end_m,"
      "height_change_m,height_class\n");
  for (const sim::TruthStride& r : s) {
    w.write_uint(r.index);
    for (double v : {r.t_start_s, r.t_end_s, double(r.p_start_w.x), double(r.p_start_w.y),
                     double(r.p_start_w.z), double(r.p_end_w.x), double(r.p_end_w.y),
                     double(r.p_end_w.z), r.height_change_m}) {
      w.put(',');
      w.write_double(v);
    }
    w.put(',');
    w.write_int(r.height_class);
    w.put('\n');
  }
  return w.commit();
}

// rad/s: the gyro's range a footnav-csv states, when --gyro-fs-dps asked for one (0: none).
double stated_gyro_range_rad_s(const SimulateArgs& a) {
  core::mpu6050::GyroRange range;
  if (a.gyro_fs_dps == 0 || !core::mpu6050::gyro_range_from_dps(a.gyro_fs_dps, &range)) return 0;
  return double(core::mpu6050::gyro_full_scale_rad_s(range));
}

// The recording of one simulation, and its truth and strides where asked: 0 or the exit status.
// A footnav-csv states the gyro's range when one was asked for (stated_gyro_range_rad_s > 0).
int write_foot(const sim::Simulation& s, const FootFiles& files, const std::string& format,
               const sim::SensorModelSettings& sensor, double stated_gyro_range_rad_s) {
  if (format == "raw-counts-csv") {
    // The counts at the chips' configured ranges: what the board would have sent.
    io::RawCountsConfig config;
    const bool ok = core::mpu6050::accel_range_from_g(sensor.accel.full_scale_g, &config.accel) &&
                    core::mpu6050::gyro_range_from_dps(sensor.gyro.full_scale_dps, &config.gyro) &&
                    core::hmc5883l::gain_from_lsb_per_gauss(sensor.mag.gain_lsb_per_gauss, &config.mag_gain);
    if (!ok) {
      print_error("the sensor model's ranges are not the chips' settings, expected MPU-6050 and HMC5883L ranges");
      return 2;
    }
    if (auto st = io::write_raw_counts_csv(files.recording, s.samples, config, s.rate_hz); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  } else if (auto st = io::write_recording_csv(files.recording, s.samples, s.rate_hz, stated_gyro_range_rad_s);
             !st.ok()) {
    print_error(st.error().to_string());
    return 1;
  }
  if (!files.truth.empty()) {
    std::vector<io::TruthRow> rows;
    rows.reserve(s.truth.size());
    for (const sim::TruthSample& t : s.truth)
      rows.push_back({t.t_s, t.p_w, t.v_w, t.q_b_to_w, t.stance, t.stride});
    if (auto st = io::write_truth_csv(files.truth, rows); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!files.strides.empty()) {
    if (auto st = write_strides_csv(files.strides, s.strides); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  return 0;
}

void print_saturation(std::FILE* out, const char* who, const sim::SensorDiagnostics& d) {
  if (d.accel_saturated + d.gyro_saturated + d.mag_overflow > 0)
    fmt::print(out, "{}saturated: {} accelerometer, {} gyroscope samples; {} magnetometer overflows\n",
               who, d.accel_saturated, d.gyro_saturated, d.mag_overflow);
}

int run_pair(const SimulateArgs& a, const sim::ScenarioOptions& options,
             const sim::SensorModelSettings& sensor) {
  if (a.left.recording.empty() || a.right.recording.empty()) {
    print_error("--pair writes two recordings, expected --out-left and --out-right");
    return 2;
  }
  if (a.left.recording == "-" || a.right.recording == "-") {
    print_error("--pair writes two recordings, expected file names, not '-'");
    return 2;
  }
  const sim::PairSimulationResult r =
      sim::simulate_pair(a.scenario, a.seed, a.rate_hz, sensor, options, a.pair_options);
  if (!r.ok()) {
    print_error(r.error);
    return 2;
  }
  const sim::PairSimulation& p = r.pair;
  const double range_rad_s = stated_gyro_range_rad_s(a);
  if (int rc = write_foot(p.left, a.left, a.format, sensor, range_rad_s); rc != 0) return rc;
  if (int rc = write_foot(p.right, a.right, a.format, sensor, range_rad_s); rc != 0) return rc;
  if (!a.quiet) {
    const std::vector<double> sep = sim::truth_separation(p);
    const double max_sep = sep.empty() ? 0 : *std::max_element(sep.begin(), sep.end());
    const double duration = p.left.truth.empty() ? 0 : p.left.truth.back().t_s;
    fmt::print("{}, two feet {:.2f} m apart: {} samples each at {:.2f} Hz, {:.1f} s, {} left + {} "
               "right strides, seeds {} (left) and {} (right){}; true separation up to {:.3f} m\n",
               p.left.scenario, a.pair_options.stride_width_m, p.left.samples.size(),
               p.left.rate_hz, duration, p.left.strides.size(), p.right.strides.size(),
               p.left.seed, p.right.seed, a.ideal ? ", ideal sensors" : "", max_sep);
    print_saturation(stdout, "left ", p.left.diagnostics);
    print_saturation(stdout, "right ", p.right.diagnostics);
  }
  return 0;
}

int run_simulate(const SimulateArgs& a) {
  if (!sim::scenario_exists(a.scenario)) {
    std::string names;
    for (const std::string& n : sim::scenario_names()) names += (names.empty() ? "" : ", ") + n;
    print_error("unknown scenario '" + a.scenario + "', expected one of: " + names);
    return 2;
  }
  sim::ScenarioOptions options;
  options.stand_still_duration_s = a.duration_s;
  options.initial_heading_rad = a.heading_deg * core::kDegToRad;
  sim::SensorModelSettings sensor = a.ideal ? sim::SensorModelSettings::ideal() : sim::SensorModelSettings{};
  if (a.gyro_fs_dps != 0) {
    core::mpu6050::GyroRange unused;
    if (!core::mpu6050::gyro_range_from_dps(a.gyro_fs_dps, &unused)) {
      print_error("--gyro-fs-dps must be 250, 500, 1000 or 2000 (deg/s)");
      return 2;
    }
    sensor.gyro.full_scale_dps = a.gyro_fs_dps;  // readings beyond it clip
  }
  if (a.pair) return run_pair(a, options, sensor);
  if (a.recording_path.empty()) {
    print_error("expected -o/--output (or --pair with --out-left and --out-right)");
    return 2;
  }
  const sim::SimulationResult r = sim::simulate(a.scenario, a.seed, a.rate_hz, sensor, options);
  if (!r.ok()) {
    print_error(r.error);
    return 2;
  }
  const sim::Simulation& s = r.simulation;
  const double range_rad_s = stated_gyro_range_rad_s(a);
  if (int rc = write_foot(s, {a.recording_path, a.truth_path, a.strides_path}, a.format, sensor, range_rad_s);
      rc != 0)
    return rc;
  if (!a.quiet) {
    // With the recording on standard output the report goes to standard error.
    std::FILE* out = a.recording_path == "-" ? stderr : stdout;
    const double duration = s.truth.empty() ? 0 : s.truth.back().t_s;
    fmt::print(out, "{}: {} samples at {:.2f} Hz, {:.1f} s, {} strides, seed {}{}\n", s.scenario,
               s.samples.size(), s.rate_hz, duration, s.strides.size(), s.seed,
               a.ideal ? ", ideal sensors" : "");
    print_saturation(out, "", s.diagnostics);
  }
  return 0;
}

}  // namespace

void add_simulate(CLI::App& app, int* status) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Simulate a walk: MPU-6050 + HMC5883L recording and its truth, of one foot or (--pair) "
      "of both");
  cmd->add_option("--scenario", args->scenario,
                  "Walk: paper-1..paper-5, stand-still, straight, rectangle, stairs-up, "
                  "stairs-down, out-and-back, long-walk (30 min), mag-calibration")
      ->required();
  cmd->add_option("--seed", args->seed, "Seed of the sensor errors (with --pair: the left foot's)")
      ->capture_default_str();
  cmd->add_option("--rate", args->rate_hz, "Sample rate, Hz (100 to 1000; 166.67 = 6 ms)")
      ->capture_default_str();
  cmd->add_flag("--ideal", args->ideal, "Error-free sensors: the true specific force, rate, field");
  cmd->add_option("--gyro-fs-dps", args->gyro_fs_dps,
                  "The gyro's full scale, deg/s (250, 500, 1000, 2000; default 2000): faster rates clip, "
                  "and the recording states it");
  cmd->add_option("--duration", args->duration_s, "Length of stand-still, s")
      ->capture_default_str();
  cmd->add_option("--heading", args->heading_deg,
                  "Initial heading, deg from east, counter-clockwise")
      ->capture_default_str();
  CLI::Option* output =
      cmd->add_option("-o,--output", args->recording_path, "Recording file ('-': standard output)");
  cmd->add_option("--format", args->format,
                  "Recording format: footnav-csv (SI units) or raw-counts-csv (the chips' counts, "
                  "as the board sends them)")
      ->capture_default_str()
      ->check(CLI::IsMember({"footnav-csv", "raw-counts-csv"}));
  CLI::Option* truth = cmd->add_option(
      "--truth", args->truth_path,
      "Truth CSV: t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,stance,stride");
  CLI::Option* strides =
      cmd->add_option("--strides", args->strides_path, "Strides CSV: one row per stride of the foot");
  // Both feet: the plan's footprints are the walker's path, each foot has its own sensor.
  CLI::Option* pair = cmd->add_flag(
      "--pair", args->pair,
      "Both feet, each with its own sensor (seeds: --seed for the left, derived for the right); "
      "the truths share one frame, origin at the right sensor at t = 0. Writes --out-left and "
      "--out-right instead of -o");
  output->excludes(pair);
  truth->excludes(pair);
  strides->excludes(pair);
  struct PairFile {
    const char* name;
    std::string* path;
    const char* help;
  };
  const PairFile pair_files[] = {
      {"--out-left", &args->left.recording, "With --pair: the left foot's recording file"},
      {"--out-right", &args->right.recording, "With --pair: the right foot's recording file"},
      {"--truth-left", &args->left.truth, "With --pair: the left foot's truth CSV"},
      {"--truth-right", &args->right.truth, "With --pair: the right foot's truth CSV"},
      {"--strides-left", &args->left.strides, "With --pair: the left foot's strides CSV"},
      {"--strides-right", &args->right.strides, "With --pair: the right foot's strides CSV"}};
  for (const PairFile& f : pair_files) cmd->add_option(f.name, *f.path, f.help)->needs(pair);
  cmd->add_option("--stride-width", args->pair_options.stride_width_m,
                  "With --pair: lateral distance between the feet's footprint lines, m")
      ->capture_default_str()
      ->needs(pair);
  cmd->add_option("--right-clock-offset", args->pair_options.right_clock_offset_s,
                  "With --pair: added to every right-foot time stamp, s")
      ->capture_default_str()
      ->needs(pair);
  cmd->add_option("--right-clock-drift", args->pair_options.right_clock_drift,
                  "With --pair: right stamps = t + offset + drift x t, s/s")
      ->capture_default_str()
      ->needs(pair);
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, status] { *status = run_simulate(*args); });
}

}  // namespace footnav::app
