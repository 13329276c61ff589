// The walk simulator: truth pose -> exact specific force, angular rate and field in the body
// frame -> sensor error model -> samples. f_b = R^T (a_w - g_w), w_b = 2 vec(conj(q) dq/dt),
// m_b = R^T m_w, with a_w and dq/dt the exact time derivatives of the pose (no Earth rotation).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/core/tracker/sample.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/sensor_model.hpp"
#include "footnav/sim/truth.hpp"
#include "footnav/sim/walk_plan.hpp"

namespace footnav::sim {

inline constexpr double kPaperRate_hz = 1000.0 / 6.0;  ///< Hz, the paper's 6 ms fusion period
inline constexpr double kMinRate_hz = 100;             ///< Hz, lowest rate accepted
inline constexpr double kMaxRate_hz = 1000;            ///< Hz, highest (the MPU-6050 gyro's 1 kHz)

struct Simulation {
  std::vector<core::ImuSample> samples;  ///< body frame, SI, has_mag = true
  std::vector<TruthSample> truth;        ///< one per sample
  std::vector<TruthStride> strides;      ///< strides of the instrumented foot
  std::string scenario;                  ///< name, or "plan" for a WalkPlan
  double rate_hz = 0;                    ///< Hz, nominal
  uint64_t seed = 0;
  SensorErrors errors;            ///< what the seed drew
  SensorDiagnostics diagnostics;  ///< saturations and overflows
};

/// A simulation or what was wrong with the request.
struct SimulationResult {
  Simulation simulation;
  std::string error;  ///< empty on success
  bool ok() const { return error.empty(); }
  explicit operator bool() const { return ok(); }
};

SimulationResult simulate(std::string_view scenario, uint64_t seed, double rate_hz = kPaperRate_hz,
                          const SensorModelSettings& sensor = {},
                          const ScenarioOptions& options = {});
SimulationResult simulate(const WalkPlan& plan, uint64_t seed, double rate_hz = kPaperRate_hz,
                          const SensorModelSettings& sensor = {});

}  // namespace footnav::sim
