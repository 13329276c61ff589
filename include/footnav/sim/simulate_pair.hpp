// Both feet of one walker, each with its own sensor. The plan's footprints become the walker's
// path (midline): the right foot steps on the path shifted stride_width_m / 2 to the right of
// each footprint's heading; the left foot on the midpoints between consecutive path footprints
// (positions and headings averaged) shifted stride_width_m / 2 to the left. The left foot leads:
// in every walk between two stands its first and last strides are half strides (it starts and
// ends side by side with the right), it makes one stride more than the right, and its stride j
// starts half a period before the right's stride j (the extra last one half a period after the
// right's last). So the feet alternate with a double support between every two strides.
//
// World frame: ENU with its origin at the RIGHT sensor at the first sample (the left sensor
// starts stride_width_m to its left); the plan's magnetic disturbances keep their place
// relative to the path, each foot sees the field at its own sensor. Both simulations have the
// same nominal sample times, so the true separation is known at every sample.
//
// Sensors: the left draws its errors and noise from seed, the right from right_foot_seed(seed),
// every error independent between the feet. The right device's clock may be off: its
// ImuSample::t_s = t + right_clock_offset_s + right_clock_drift * t; truth keeps the true t.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/sim/simulate.hpp"

namespace footnav::sim {

struct PairSimulationOptions {
  double stride_width_m = 0.2;  ///< m, lateral distance between the feet's footprint lines, [0, 1)
  double right_clock_offset_s = 0;  ///< s, added to every right ImuSample::t_s
  double right_clock_drift = 0;     ///< s/s, right stamps = t + offset + drift * t; |drift| < 0.01
};

struct PairSimulation {
  Simulation left, right;  ///< same nominal sample times; right.seed = right_foot_seed(left.seed)
};

/// A pair or what was wrong with the request.
struct PairSimulationResult {
  PairSimulation pair;
  std::string error;  ///< empty on success
  bool ok() const { return error.empty(); }
  explicit operator bool() const { return ok(); }
};

/// The seed the right foot's sensor draws from: seed XOR the 64-bit golden ratio, so that no
/// small seed of a left foot is the right foot's of another.
constexpr uint64_t right_foot_seed(uint64_t seed) { return seed ^ 0x9E3779B97F4A7C15ull; }

PairSimulationResult simulate_pair(const WalkPlan& plan, uint64_t seed,
                                   double rate_hz = kPaperRate_hz,
                                   const SensorModelSettings& sensor = {},
                                   const PairSimulationOptions& pair = {});
/// A walking scenario of scenario_names() (not "mag-calibration").
PairSimulationResult simulate_pair(std::string_view scenario, uint64_t seed,
                                   double rate_hz = kPaperRate_hz,
                                   const SensorModelSettings& sensor = {},
                                   const ScenarioOptions& options = {},
                                   const PairSimulationOptions& pair = {});

/// m, the true distance between the two sensors at every sample.
std::vector<double> truth_separation(const PairSimulation& pair);

}  // namespace footnav::sim
