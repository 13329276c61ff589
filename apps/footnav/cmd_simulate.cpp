// footnav simulate: a named walk through the simulator, written as a recording plus its truth.
#include <fmt/core.h>

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "footnav/io/atomic_file.hpp"
#include "footnav/io/footnav_csv.hpp"
#include "footnav/io/raw_counts_csv.hpp"
#include "footnav/io/truth_csv.hpp"
#include "footnav/sim/simulate.hpp"
#include "reader_options.hpp"

namespace footnav::app {
namespace {

struct SimulateArgs {
  std::string scenario;
  uint64_t seed = 1;
  double rate_hz = sim::kPaperRate_hz;
  bool ideal = false;
  double duration_s = 60;
  double heading_deg = 0;
  std::string recording_path;
  std::string format = "footnav-csv";  ///< or raw-counts-csv
  std::string truth_path;
  std::string strides_path;
  bool quiet = false;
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
  const sim::SensorModelSettings sensor =
      a.ideal ? sim::SensorModelSettings::ideal() : sim::SensorModelSettings{};
  const sim::SimulationResult r = sim::simulate(a.scenario, a.seed, a.rate_hz, sensor, options);
  if (!r.ok()) {
    print_error(r.error);
    return 2;
  }
  const sim::Simulation& s = r.simulation;
  if (a.format == "raw-counts-csv") {
    // The counts at the chips' configured ranges: what the board would have sent.
    io::RawCountsConfig config;
    const bool ok = core::mpu6050::accel_range_from_g(sensor.accel.full_scale_g, &config.accel) &&
                    core::mpu6050::gyro_range_from_dps(sensor.gyro.full_scale_dps, &config.gyro) &&
                    core::hmc5883l::gain_from_lsb_per_gauss(sensor.mag.gain_lsb_per_gauss, &config.mag_gain);
    if (!ok) {
      print_error("the sensor model's ranges are not the chips' settings, expected MPU-6050 and HMC5883L ranges");
      return 2;
    }
    if (auto st = io::write_raw_counts_csv(a.recording_path, s.samples, config, s.rate_hz); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  } else if (auto st = io::write_recording_csv(a.recording_path, s.samples, s.rate_hz); !st.ok()) {
    print_error(st.error().to_string());
    return 1;
  }
  if (!a.truth_path.empty()) {
    std::vector<io::TruthRow> rows;
    rows.reserve(s.truth.size());
    for (const sim::TruthSample& t : s.truth)
      rows.push_back({t.t_s, t.p_w, t.v_w, t.q_b_to_w, t.stance, t.stride});
    if (auto st = io::write_truth_csv(a.truth_path, rows); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.strides_path.empty()) {
    if (auto st = write_strides_csv(a.strides_path, s.strides); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  if (!a.quiet) {
    // With the recording on standard output the report goes to standard error.
    std::FILE* out = a.recording_path == "-" ? stderr : stdout;
    const double duration = s.truth.empty() ? 0 : s.truth.back().t_s;
    fmt::print(out, "{}: {} samples at {:.2f} Hz, {:.1f} s, {} strides, seed {}{}\n", s.scenario,
               s.samples.size(), s.rate_hz, duration, s.strides.size(), s.seed,
               a.ideal ? ", ideal sensors" : "");
    const auto& d = s.diagnostics;
    if (d.accel_saturated + d.gyro_saturated + d.mag_overflow > 0)
      fmt::print(out, "saturated: {} accelerometer, {} gyroscope samples; {} magnetometer overflows\n",
                 d.accel_saturated, d.gyro_saturated, d.mag_overflow);
  }
  return 0;
}

}  // namespace

void add_simulate(CLI::App& app, int* status) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Simulate a walk: MPU-6050 + HMC5883L recording and its truth");
  cmd->add_option("--scenario", args->scenario,
                  "Walk: paper-1..paper-5, stand-still, straight, rectangle, stairs-up, "
                  "stairs-down, out-and-back, long-walk (30 min), mag-calibration")
      ->required();
  cmd->add_option("--seed", args->seed, "Seed of the sensor errors")->capture_default_str();
  cmd->add_option("--rate", args->rate_hz, "Sample rate, Hz (100 to 1000; 166.67 = 6 ms)")
      ->capture_default_str();
  cmd->add_flag("--ideal", args->ideal, "Error-free sensors: the true specific force, rate, field");
  cmd->add_option("--duration", args->duration_s, "Length of stand-still, s")
      ->capture_default_str();
  cmd->add_option("--heading", args->heading_deg,
                  "Initial heading, deg from east, counter-clockwise")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->recording_path, "Recording file ('-': standard output)")->required();
  cmd->add_option("--format", args->format,
                  "Recording format: footnav-csv (SI units) or raw-counts-csv (the chips' counts, "
                  "as the board sends them)")
      ->capture_default_str()
      ->check(CLI::IsMember({"footnav-csv", "raw-counts-csv"}));
  cmd->add_option("--truth", args->truth_path,
                  "Truth CSV: t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,qw,qx,qy,qz,stance,stride");
  cmd->add_option("--strides", args->strides_path, "Strides CSV: one row per stride of the foot");
  cmd->add_flag("-q,--quiet", args->quiet, "Print nothing on success");
  cmd->callback([args, status] { *status = run_simulate(*args); });
}

}  // namespace footnav::app
