// Heuristic drift elimination (Borenstein, Ojeda & Kwanmuang 2009): indoors most straight walking
// runs along a building's few dominant directions, 90 deg apart. A step whose direction lies
// within a few degrees of one of them, after a step in the same direction, is taken to run
// exactly along it; the small difference is the gyro's heading drift, and is fed back as a
// heading measurement. The directions are the first straight step's and its multiples of 90 deg.
// No magnetometer needed; wrong where the building is not rectilinear, so it is an option.
#pragma once

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct DominantDirectionsSettings {
  real capture_rad = real(0.15);     ///< a step within this of a dominant direction is along it
  real straight_rad = real(0.1);     ///< ... when the step before went within this of the same way
  real min_step_m = real(0.3);       ///< m: shorter steps (turning on the spot) say nothing
  real heading_std_rad = real(0.05); ///< rad: the measurement's sigma
};

class DominantDirections {
 public:
  explicit DominantDirections(const DominantDirectionsSettings& settings = {}) : settings_(settings) { reset(); }

  void reset();
  /// One step's horizontal displacement (world frame). Returns true with the heading residual
  /// (the nearest dominant direction minus the step's) when the step runs along one.
  bool step(const Vec3& displacement_w, real* residual_rad);
  const DominantDirectionsSettings& settings() const { return settings_; }

 private:
  DominantDirectionsSettings settings_;
  bool have_reference_ = false;
  real reference_rad_ = 0;
  bool have_previous_ = false;
  real previous_rad_ = 0;
};

}  // namespace footnav::core
