// A timed sequence of positions, the common shape of estimates and truths in evaluation.
#pragma once

#include <cstddef>
#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::eval {

struct Trajectory {
  std::vector<double> t_s;        ///< s, increasing (repeats allowed)
  std::vector<core::Vec3> p_w;    ///< m, ENU, one per time

  std::size_t size() const { return t_s.size(); }
  bool empty() const { return t_s.empty(); }
};

/// The positions of a pose stream, with their times.
Trajectory from_poses(const std::vector<core::Pose>& poses);

/// Linear interpolation of `truth` at `times`. Times outside [t_front, t_back] (and any time
/// when the bracketing truth positions are not finite) give NaN, so that metrics skip them
/// instead of comparing against an extrapolated truth.
std::vector<core::Vec3> interpolate_at(const Trajectory& truth, const std::vector<double>& times);

/// The same positions with the first one subtracted (origin at the first sample).
std::vector<core::Vec3> relative_to_first(const std::vector<core::Vec3>& p);

}  // namespace footnav::eval
