// The floors of a walk, for the height plots: where the foot stood at about the same height
// for several strides in a row (a landing, a corridor) is a level visit; visits within
// `merge_m` of each other are one floor. Stairs never form a level: consecutive stances on a
// staircase differ by a stride's rise (2 x ~0.17 m), so they leave the tolerance within a
// few strides.
#pragma once

#include <cstdint>
#include <vector>

#include "footnav/core/math/vec3.hpp"

namespace footnav::report {

struct FloorSettings {
  double tolerance_m = 0.25;  ///< m, a stance within this of the visit's first stance belongs to it
  uint32_t min_stances = 4;   ///< stances in a row that make a level visit
  double merge_m = 1.2;       ///< m, visits closer in height are the same floor
  double min_change_m = 1.0;  ///< m, a walk whose stances span less has one floor and no profile
};

struct FloorVisit {
  double t_start_s = 0, t_end_s = 0;  ///< s, first and last stance time of the visit
};

struct Floor {
  double height_m = 0;               ///< m, mean stance z over its visits
  std::vector<FloorVisit> visits;    ///< in time order
};

/// Floors from stance heights and times (one per stance, time order), lowest first.
std::vector<Floor> detect_floors(const std::vector<double>& stance_t_s,
                                 const std::vector<double>& stance_z_m,
                                 const FloorSettings& settings = {});

/// True when the stance heights span at least settings.min_change_m.
bool changes_height(const std::vector<double>& stance_z_m, const FloorSettings& settings = {});

}  // namespace footnav::report
