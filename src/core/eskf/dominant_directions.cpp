// Heuristic drift elimination along a building's dominant directions (dominant_directions.hpp).
#include "footnav/core/eskf/dominant_directions.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

void DominantDirections::reset() {
  have_reference_ = have_previous_ = false;
  reference_rad_ = previous_rad_ = 0;
}

bool DominantDirections::step(const Vec3& d, real* residual_rad) {
  const real length = std::sqrt(d.x * d.x + d.y * d.y);
  if (!(length >= settings_.min_step_m)) {
    have_previous_ = false;
    return false;
  }
  const real heading = std::atan2(d.y, d.x);
  const bool straight = have_previous_ && std::fabs(wrap_angle(heading - previous_rad_)) <= settings_.straight_rad;
  previous_rad_ = heading;
  have_previous_ = true;
  if (!straight) return false;
  if (!have_reference_) {
    reference_rad_ = heading;  // the first straight stretch sets the building's axes
    have_reference_ = true;
    return false;
  }
  // The nearest of reference + k * 90 deg.
  const real quarter = kPi / 2;
  const real off = wrap_angle(heading - reference_rad_);
  const real nearest = std::round(off / quarter) * quarter;
  const real residual = nearest - off;
  if (!(std::fabs(residual) <= settings_.capture_rad)) return false;
  *residual_rad = residual;
  return true;
}

}  // namespace footnav::core
