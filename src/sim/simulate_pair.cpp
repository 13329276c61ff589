#include "footnav/sim/simulate_pair.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "motion.hpp"

namespace footnav::sim {
namespace {

std::string check_options(const PairSimulationOptions& o) {
  if (!(o.stride_width_m >= 0 && o.stride_width_m < 1))
    return "stride_width_m must be in [0, 1) m";
  if (!std::isfinite(o.right_clock_offset_s)) return "right_clock_offset_s must be finite";
  if (!(std::abs(o.right_clock_drift) < 0.01)) return "right_clock_drift must be in (-0.01, 0.01)";
  return {};
}

}  // namespace

PairSimulationResult simulate_pair(const WalkPlan& plan, uint64_t seed, double rate_hz,
                                   const SensorModelSettings& sensor,
                                   const PairSimulationOptions& pair) {
  PairSimulationResult r;
  if (std::string e = check_options(pair); !e.empty()) {
    r.error = "two feet: " + e;
    return r;
  }
  std::string error;
  const auto left =
      detail::make_walk(plan, &error, {detail::WalkFoot::left, pair.stride_width_m});
  const auto right =
      left ? detail::make_walk(plan, &error, {detail::WalkFoot::right, pair.stride_width_m})
           : nullptr;
  if (!left || !right) {
    r.error = error;
    return r;
  }
  SimulationResult a = detail::simulate_motion(*left, "plan", seed, rate_hz, sensor);
  if (!a.ok()) {
    r.error = a.error;
    return r;
  }
  SimulationResult b =
      detail::simulate_motion(*right, "plan", right_foot_seed(seed), rate_hz, sensor);
  if (!b.ok()) {
    r.error = b.error;
    return r;
  }
  Simulation& rs = b.simulation;
  for (size_t k = 0; k < rs.samples.size(); ++k)  // a second device's clock; truth keeps t
    rs.samples[k].t_s += pair.right_clock_offset_s + pair.right_clock_drift * rs.truth[k].t_s;
  r.pair.left = std::move(a.simulation);
  r.pair.right = std::move(rs);
  return r;
}

PairSimulationResult simulate_pair(std::string_view scenario, uint64_t seed, double rate_hz,
                                   const SensorModelSettings& sensor,
                                   const ScenarioOptions& options,
                                   const PairSimulationOptions& pair) {
  const std::optional<WalkPlan> plan = scenario_plan(scenario, options);
  if (!plan) {
    PairSimulationResult r;
    std::string names;
    for (const std::string& n : scenario_names())
      if (n != "mag-calibration") names += (names.empty() ? "" : ", ") + n;
    r.error = "no walk of two feet for scenario '" + std::string(scenario) +
              "', expected one of: " + names;
    return r;
  }
  PairSimulationResult r = simulate_pair(*plan, seed, rate_hz, sensor, pair);
  if (r.ok()) r.pair.left.scenario = r.pair.right.scenario = std::string(scenario);
  return r;
}

std::vector<double> truth_separation(const PairSimulation& pair) {
  const size_t n = std::min(pair.left.truth.size(), pair.right.truth.size());
  std::vector<double> d(n);
  for (size_t k = 0; k < n; ++k) d[k] = (pair.left.truth[k].p_w - pair.right.truth[k].p_w).norm();
  return d;
}

}  // namespace footnav::sim
