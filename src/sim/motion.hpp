// A motion of the sensor as an exact function of time (private to src/sim). The walk and the
// in-place tumble of the magnetometer calibration both provide it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footnav/sim/simulate.hpp"
#include "footnav/sim/truth.hpp"
#include "footnav/sim/walk_plan.hpp"
#include "jet.hpp"

namespace footnav::sim::detail {

struct MotionState {
  JVec3 p_w;       ///< m, sensor point, with its first and second time derivatives
  JQuat q_b_to_w;  ///< sensor attitude, with its derivatives
  bool stance = true;
  uint32_t strides_done = 0;
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual double duration_s() const = 0;
  virtual MotionState at(double t_s) const = 0;
  virtual std::vector<TruthStride> strides() const { return {}; }
  virtual std::vector<MagDisturbance> disturbances() const { return {}; }
};

/// Whose footprints make_walk lays out. single: the plan's footprints are the instrumented
/// foot's. left, right: the plan's footprints are the walker's path (midline) and the foot is
/// one of two, stride_width_m apart, in a world whose origin is the right sensor at t = 0.
enum class WalkFoot { single, left, right };
struct WalkFeet {
  WalkFoot foot = WalkFoot::single;
  double stride_width_m = 0;  ///< m, between the two feet's footprint lines (left, right only)
};

/// The walk of a plan, or an error message in *error (then nullptr).
std::unique_ptr<Motion> make_walk(const WalkPlan& plan, std::string* error,
                                  const WalkFeet& feet = {});

/// The samples and truth of a motion through the sensor model (simulate.cpp).
SimulationResult simulate_motion(const Motion& motion, std::string name, uint64_t seed,
                                 double rate_hz, const SensorModelSettings& sensor);

/// Standing, then turning through many orientations in place, then standing.
std::unique_ptr<Motion> make_tumble(double stand_s, double turn_s);

/// Smooth step from 0 (t <= a) to 1 (t >= b): 35u^4 - 84u^5 + 70u^6 - 20u^7, whose first three
/// derivatives vanish at both ends. C3 rather than the minimum-jerk quintic (C2) so that the
/// jerk has no jumps either: trapezoidal strapdown integration of the samples then converges
/// as dt^4 instead of picking up dt^2 x (jerk jump) at every join.
Jet smooth_step(const Jet& t, double a, double b);

}  // namespace footnav::sim::detail
