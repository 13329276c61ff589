// Where the foot stood: the stance positions that every step-level metric compares.
//
// Stance k (k = 0, 1, ..., steps) is the foot's position during the k-th stance:
//   stance 0  = the first pose (the origin, before the first stride),
//   stance k  = step k's p_end_w (the corrected position once the foot is still after stride k).
// From poses alone the same positions are the first pose whose `step` counter reaches k, since
// the counter increments at the first stance sample after the swing (StepEvent::t_end_s).
#pragma once

#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::eval {

std::vector<core::Vec3> stance_positions(const std::vector<core::Pose>& poses,
                                         const std::vector<core::StepEvent>& steps);
std::vector<core::Vec3> stance_positions(const std::vector<core::Pose>& poses);

/// Horizontal path length, m: the sum over steps of |p_end_w - p_start_w| in x-y.
double path_length_2d(const std::vector<core::StepEvent>& steps);
/// The same from stance positions: the sum of the x-y distances between consecutive stances.
double path_length_2d(const std::vector<core::Vec3>& stances);

}  // namespace footnav::eval
