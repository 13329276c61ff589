// A motion of the sensor as an exact function of time (private to src/sim). The walk and the
// in-place tumble of the magnetometer calibration both provide it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footnav/sim/truth.hpp"
#include "footnav/sim/walk_plan.hpp"
#include "jet.hpp"

namespace footnav::sim::detail {

struct MotionState {
  JVec3 p_w;          ///< m, sensor point, with its first and second time derivatives
  JQuat q_b_to_w;     ///< sensor attitude, with its derivatives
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

/// The walk of a plan, or an error message in *error (then nullptr).
std::unique_ptr<Motion> make_walk(const WalkPlan& plan, std::string* error);

/// Standing, then turning through many orientations in place, then standing.
std::unique_ptr<Motion> make_tumble(double stand_s, double turn_s);

/// Minimum-jerk step from 0 (t <= a) to 1 (t >= b): 10u^3 - 15u^4 + 6u^5, C2 at both ends.
Jet smooth_step(const Jet& t, double a, double b);

}  // namespace footnav::sim::detail
