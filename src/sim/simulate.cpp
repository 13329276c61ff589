#include "footnav/sim/simulate.hpp"

#include <cmath>
#include <memory>

#include "motion.hpp"

namespace footnav::sim {
namespace {

using core::real;
using core::Vec3;

constexpr double kTumbleStand_s = 3;  // s, still before and after the calibration motion
constexpr double kTumbleTurn_s = 40;  // s, turning

std::string list_names() {
  std::string s;
  for (const std::string& n : scenario_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

SimulationResult detail::simulate_motion(const Motion& motion, std::string name, uint64_t seed,
                                         double rate_hz, const SensorModelSettings& sensor) {
  SimulationResult r;
  if (!(rate_hz >= kMinRate_hz && rate_hz <= kMaxRate_hz)) {
    r.error = "sample rate " + std::to_string(rate_hz) + " Hz: expected 100 to 1000 Hz";
    return r;
  }
  if (std::string e = validate(sensor); !e.empty()) {
    r.error = "sensor model: " + e;
    return r;
  }
  Simulation& sim = r.simulation;
  sim.scenario = std::move(name);
  sim.rate_hz = rate_hz;
  sim.seed = seed;
  sim.strides = motion.strides();

  std::vector<MagDisturbance> local;
  if (sensor.mag.disturbances) {
    local = motion.disturbances();
    local.insert(local.end(), sensor.mag.extra_disturbances.begin(),
                 sensor.mag.extra_disturbances.end());
  }
  SensorModel model(sensor, seed, rate_hz);
  const size_t n = size_t(std::floor(motion.duration_s() * rate_hz + 1e-9)) + 1;
  sim.samples.reserve(n);
  sim.truth.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const double t = double(k) / rate_hz;  // true instants are exact: no accumulated rounding
    const detail::MotionState m = motion.at(t);
    const detail::JQuat& qj = m.q_b_to_w;
    const core::Quat q{real(qj.w.v), real(qj.x.v), real(qj.y.v), real(qj.z.v)};
    const core::Quat q_dot{real(qj.w.d), real(qj.x.d), real(qj.y.d), real(qj.z.d)};
    const Vec3 p{real(m.p_w.x.v), real(m.p_w.y.v), real(m.p_w.z.v)};
    const Vec3 v{real(m.p_w.x.d), real(m.p_w.y.d), real(m.p_w.z.d)};
    const Vec3 a{real(m.p_w.x.dd), real(m.p_w.y.dd), real(m.p_w.z.dd)};
    // dq/dt = q (0, w_b) / 2  =>  w_b = 2 vec(conj(q) dq/dt).
    const core::Quat w = q.conjugate() * q_dot;
    const Vec3 w_b{2 * w.x, 2 * w.y, 2 * w.z};
    const Vec3 f_b = q.rotate_inverse(a - core::kGravity_w);
    const Vec3 m_b = q.rotate_inverse(magnetic_field_w(sensor.earth, local, p));
    sim.samples.push_back(model.measure(t, f_b, w_b, m_b));
    TruthSample ts;
    ts.t_s = t;
    ts.p_w = p;
    ts.v_w = v;
    ts.q_b_to_w = q;
    ts.stance = m.stance;
    ts.stride = m.strides_done;
    sim.truth.push_back(ts);
  }
  sim.errors = model.errors();
  sim.diagnostics = model.diagnostics();
  return r;
}

SimulationResult simulate(const WalkPlan& plan, uint64_t seed, double rate_hz,
                          const SensorModelSettings& sensor) {
  std::string error;
  const std::unique_ptr<detail::Motion> motion = detail::make_walk(plan, &error);
  if (!motion) {
    SimulationResult r;
    r.error = error;
    return r;
  }
  return detail::simulate_motion(*motion, "plan", seed, rate_hz, sensor);
}

SimulationResult simulate(std::string_view scenario, uint64_t seed, double rate_hz,
                          const SensorModelSettings& sensor, const ScenarioOptions& options) {
  if (scenario == "mag-calibration") {
    const auto motion = detail::make_tumble(kTumbleStand_s, kTumbleTurn_s);
    return detail::simulate_motion(*motion, std::string(scenario), seed, rate_hz, sensor);
  }
  const std::optional<WalkPlan> plan = scenario_plan(scenario, options);
  if (!plan) {
    SimulationResult r;
    r.error = "unknown scenario '" + std::string(scenario) + "', expected one of: " + list_names();
    return r;
  }
  SimulationResult r = simulate(*plan, seed, rate_hz, sensor);
  if (r.ok()) r.simulation.scenario = std::string(scenario);
  return r;
}

}  // namespace footnav::sim
