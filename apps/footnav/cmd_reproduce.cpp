// footnav reproduce: the paper's five experiments (Sec. 6) simulated with the datasheet error
// model, tracked, and printed as the paper's Table 1 (steps) and Table 2 (return errors) with
// the paper's own figures beside ours.
//
// Per seed: the magnetometer is first calibrated (Eq. 1, 2) from a simulated calibration
// motion of the same sensor (same seed, so the same hard and soft iron), as the paper does
// before walking; then the walk is tracked twice, with and without height compensation.
#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <thread>

#include "commands.hpp"
#include "footnav/core/sensors/mag_calibration.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/sim/simulate.hpp"
#include "json_output.hpp"
#include "reader_options.hpp"

namespace footnav::app {

namespace {

struct PaperRow {
  const char* id;
  int c1, c2, c, steps;
  double x, y, d2, z_nocomp, d3_nocomp, z, d3;
};
// Zheng & Peng 2016, Table 1 and Table 2.
constexpr PaperRow kPaper[5] = {
    {"paper-1", 13, 11, 11, 11, 0.07, 0.29, 0.29, 0.57, 0.64, 0.00, 0.29},
    {"paper-2", 39, 39, 39, 39, 0.16, 0.50, 0.53, 0.33, 0.62, 0.00, 0.53},
    {"paper-3", 60, 60, 60, 60, 0.03, 0.44, 0.44, 3.82, 3.84, 0.23, 0.49},
    {"paper-4", 112, 111, 111, 110, 0.28, 0.21, 0.35, 1.48, 1.52, 0.96, 1.02},
    {"paper-5", 160, 158, 157, 157, 0.18, 0.34, 0.39, 2.00, 2.04, 0.16, 0.42},
};

constexpr const char* kFigures[] = {"steps_c1", "steps_c2", "steps_c", "steps_true",
                                    "err_x_m", "err_y_m", "err_2d_m", "err_z_nocomp_m",
                                    "err_3d_nocomp_m", "err_z_m", "err_3d_m"};

struct ReproduceArgs {
  int seeds = 5;
  uint64_t first_seed = 1;
  double rate_hz = sim::kPaperRate_hz;
  std::string json_path;
  int jobs = 0;
  std::string mag_model = "ellipsoid";
};

/// The return-to-start error: where the last step ended, against the start (the truth
/// returns there).
core::Vec3 return_error(const pipeline::TrackResult& r) {
  return r.steps.empty() ? core::Vec3{} : r.steps.back().p_end_w - r.poses.front().p_w;
}

/// One experiment, one seed: the figures of both tables, or an error.
struct Run {
  nlohmann::json figures;
  std::string error;
};

Run run_one(const std::string& id, uint64_t seed, double rate_hz, core::MagCalibrationModel model) {
  Run run;
  const sim::SimulationResult cal_sim = sim::simulate("mag-calibration", seed, rate_hz);
  const sim::SimulationResult walk = sim::simulate(id, seed, rate_hz);
  if (!cal_sim.ok() || !walk.ok()) {
    run.error = cal_sim.ok() ? walk.error : cal_sim.error;
    return run;
  }
  core::MagCalibrator calibrator;
  for (const core::ImuSample& s : cal_sim.simulation.samples)
    if (s.has_mag) calibrator.update(s.mag_b);
  pipeline::TrackOptions options;
  options.method = "paper";  // the paper's experiments, by the paper's method
  if (calibrator.ready()) options.mag_calibration = calibrator.calibration(model);

  const pipeline::TrackResult comp = pipeline::track(walk.simulation.samples, options);
  pipeline::TrackOptions no_comp = options;
  no_comp.paper.height.enabled = false;
  const pipeline::TrackResult plain = pipeline::track(walk.simulation.samples, no_comp);

  const auto& truth = walk.simulation.truth;
  const core::Vec3 truth_return = truth.back().p_w - truth.front().p_w;
  const core::Vec3 e = return_error(comp) - truth_return;
  const core::Vec3 e0 = return_error(plain) - truth_return;
  nlohmann::json& f = run.figures;
  f["steps_c1"] = comp.summary.c1_segments;
  f["steps_c2"] = comp.summary.c2_segments;
  f["steps_c"] = comp.summary.steps;
  f["steps_true"] = walk.simulation.strides.size();
  f["err_x_m"] = std::fabs(e.x);
  f["err_y_m"] = std::fabs(e.y);
  f["err_2d_m"] = std::hypot(e.x, e.y);
  f["err_z_nocomp_m"] = std::fabs(e0.z);
  f["err_3d_nocomp_m"] = std::sqrt(e0.squared_norm());
  f["err_z_m"] = std::fabs(e.z);
  f["err_3d_m"] = std::sqrt(e.squared_norm());
  f["distance_2d_m"] = comp.summary.distance_2d_m;
  f["seed"] = seed;
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int run_reproduce(const ReproduceArgs& a) {
  if (a.seeds < 1) {
    print_error("--seeds must be at least 1");
    return 2;
  }
  // Every (experiment, seed) is independent: spread them over threads, gather in order.
  const int total = 5 * a.seeds;
  std::vector<Run> runs(static_cast<size_t>(total));
  const int jobs = std::max(1, a.jobs > 0 ? a.jobs : int(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  std::atomic<int> next{0};
  for (int j = 0; j < std::min(jobs, total); ++j)
    pool.emplace_back([&] {
      for (int i; (i = next++) < total;)
        runs[size_t(i)] = run_one(kPaper[i / a.seeds].id, a.first_seed + uint64_t(i % a.seeds), a.rate_hz,
                                  a.mag_model == "minmax" ? core::MagCalibrationModel::kMinMax
                                                          : core::MagCalibrationModel::kEllipsoid);
    });
  for (auto& t : pool) t.join();

  nlohmann::json doc;
  doc["seeds"] = a.seeds;
  doc["rate_hz"] = a.rate_hz;
  doc["mag_model"] = a.mag_model;
  doc["experiments"] = nlohmann::json::array();
  bool failed = false;
  for (int x = 0; x < 5; ++x) {
    nlohmann::json exp;
    exp["id"] = kPaper[x].id;
    std::vector<nlohmann::json> per_seed;
    for (int s = 0; s < a.seeds; ++s) {
      const Run& r = runs[size_t(x * a.seeds + s)];
      if (!r.error.empty()) {
        print_error(fmt::format("{} seed {}: {}", kPaper[x].id, a.first_seed + s, r.error));
        failed = true;
        continue;
      }
      per_seed.push_back(r.figures);
    }
    for (const char* name : kFigures) {
      std::vector<double> v;
      for (const auto& f : per_seed) v.push_back(f[name].get<double>());
      exp[name] = median(v);
    }
    const PaperRow& p = kPaper[x];
    exp["paper"] = {{"steps_c1", p.c1}, {"steps_c2", p.c2}, {"steps_c", p.c}, {"steps_true", p.steps},
                    {"err_x_m", p.x}, {"err_y_m", p.y}, {"err_2d_m", p.d2},
                    {"err_z_nocomp_m", p.z_nocomp}, {"err_3d_nocomp_m", p.d3_nocomp},
                    {"err_z_m", p.z}, {"err_3d_m", p.d3}};
    exp["runs"] = per_seed;
    doc["experiments"].push_back(exp);
  }

  fmt::print("Simulated with the MPU-6050 / HMC5883L error model at {:.2f} Hz, magnetometer calibration: {}\n\n",
             a.rate_hz, a.mag_model);
  fmt::print("Table 1: steps detected (median of {} seeds; paper in brackets)\n", a.seeds);
  fmt::print("{:<9} {:>11} {:>11} {:>11} {:>11}\n", "", "C1", "C2", "C", "true");
  for (const auto& e : doc["experiments"]) {
    const auto& p = e["paper"];
    auto cell = [&](const char* k) {
      return fmt::format("{:g} ({})", e[k].get<double>(), p[k].get<int>());
    };
    fmt::print("{:<9} {:>11} {:>11} {:>11} {:>11}\n", e["id"].get<std::string>(), cell("steps_c1"),
               cell("steps_c2"), cell("steps_c"), cell("steps_true"));
  }
  fmt::print("\nTable 2: return-to-start errors, m (median of {} seeds; paper in brackets)\n", a.seeds);
  fmt::print("{:<9} {:>13} {:>13} {:>13} {:>13} {:>13} {:>13} {:>13}\n", "", "X", "Y", "2D",
             "Z no comp", "3D no comp", "Z", "3D");
  for (const auto& e : doc["experiments"]) {
    const auto& p = e["paper"];
    auto cell = [&](const char* k) {
      return fmt::format("{:.2f} ({:.2f})", e[k].get<double>(), p[k].get<double>());
    };
    fmt::print("{:<9} {:>13} {:>13} {:>13} {:>13} {:>13} {:>13} {:>13}\n", e["id"].get<std::string>(),
               cell("err_x_m"), cell("err_y_m"), cell("err_2d_m"), cell("err_z_nocomp_m"),
               cell("err_3d_nocomp_m"), cell("err_z_m"), cell("err_3d_m"));
  }
  if (!a.json_path.empty()) {
    if (auto st = write_json_file(a.json_path, doc); !st.ok()) {
      print_error(st.error().to_string());
      return 1;
    }
  }
  return failed ? 1 : 0;
}

}  // namespace

void add_reproduce(CLI::App& app, int* status) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "Simulate the paper's five experiments and print its Tables 1 and 2 beside ours");
  cmd->add_option("--seeds", args->seeds, "Seeds per experiment")->capture_default_str();
  cmd->add_option("--first-seed", args->first_seed, "First seed")->capture_default_str();
  cmd->add_option("--rate", args->rate_hz, "Sample rate, Hz (the paper: 6 ms)")->capture_default_str();
  cmd->add_option("--json", args->json_path, "Write the figures as JSON");
  cmd->add_option("-j,--jobs", args->jobs, "Threads (default: all cores)");
  cmd->add_option("--mag-model", args->mag_model,
                  "Magnetometer calibration before each walk: minmax (paper Eq. 1, 2) or ellipsoid")
      ->check(CLI::IsMember({"minmax", "ellipsoid"}))
      ->capture_default_str();
  cmd->callback([args, status] { *status = run_reproduce(*args); });
}

}  // namespace footnav::app
