// Named walks. paper-1 .. paper-5 follow the experiments of Zheng & Peng 2016, Sec. 6
// (time s / distance m / steps): 1 short out and back 20/9/11; 2 rectangle 11.2 x 10.8 m
// 58/44/39; 3 long out and back 88/66/60; 4 two floors and a rectangle lap, back the same way
// 154/110/110; 5 up two floors, a long corridor, down the other stairs and back 202/145/157.
// Step counts are exact, times and distances approximate, and each returns to its start.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footnav/sim/walk_plan.hpp"

namespace footnav::sim {

struct ScenarioOptions {
  double stand_still_duration_s = 60;  ///< s, length of "stand-still"
  double initial_heading_rad = 0;      ///< rad, yaw of the first footprint from east
};

/// The walking scenarios and "stand-still" have a WalkPlan; "mag-calibration" (the sensor
/// turned through many orientations in place, paper Eq. 1, 2) is a motion of its own.
std::vector<std::string> scenario_names();
bool scenario_exists(std::string_view name);

/// The plan of a walking scenario; nullopt for an unknown name or "mag-calibration".
std::optional<WalkPlan> scenario_plan(std::string_view name, const ScenarioOptions& options = {});

/// "long-walk": 30 min of laps of an 18 x 9 m corridor loop, past two iron disturbances (a
/// corner radiator, a steel door): where a gyro-only heading drifts and the compass must hold.
WalkPlan long_walk_plan();

/// A long walk for benchmarks and soak runs: laps of an 8 x 5 m rectangle (24 strides of
/// 1.35 s and a 2 s stand per lap, about 34 s) after a 3 s stand, as many as fill duration_s.
WalkPlan rectangle_laps_plan(double duration_s);

}  // namespace footnav::sim
