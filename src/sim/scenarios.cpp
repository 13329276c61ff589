// The named walks; the geometry of paper-1..5 is laid out in the comments beside each.
#include "footnav/sim/scenarios.hpp"

#include <algorithm>
#include <cmath>

#include <array>

namespace footnav::sim {
namespace {

constexpr double kPi = core::kPi;
constexpr double kStand_s = 2.5;  // s, standing at the start and at the end of every walk

constexpr std::array<const char*, 13> kNames = {
    "paper-1",     "paper-2",      "paper-3",         "paper-4",  "paper-5",   "stand-still", "straight",
    "rectangle",   "stairs-up",    "stairs-down",     "out-and-back", "long-walk", "mag-calibration"};

// A plan whose stride period fits the paper's duration: (time - stands) / steps.
WalkPlan paper_base(double duration_s, uint32_t steps) {
  WalkPlan p;
  p.gait.period_s = (duration_s - 2 * kStand_s) / steps;
  // Faster walking stands still for a smaller part of the cycle (keeps the swing within 8 g).
  if (p.gait.period_s < 1.3) p.gait.stance_fraction = 0.55;
  p.return_to_start = true;
  return p;
}

// Floors of 4 m in two flights of 12 risers (0.1667 m) with a U-turn landing between.
void floor_up_or_down(WalkPlan& p, int direction, double landing_turn_rad) {
  p.stairs_flight(6, direction).turn(landing_turn_rad, 2, 0.35).stairs_flight(6, direction);
}

WalkPlan paper(int n) {
  WalkPlan p;
  switch (n) {
    case 1:  // out 4.5 m, turn round, back: 4 + 3 + 4 = 11 steps, 9 m, 20 s
      p = paper_base(20, 11);
      p.stand(kStand_s).straight(4, 4.5).turn(kPi, 3, 0.25).straight(4, 4.5);
      break;
    case 2:  // rectangle 11.2 x 10.8 m, three left corners, back to the start: 4 x 9 + 3 = 39
      p = paper_base(58, 39);
      p.stand(kStand_s).straight(9, 10.6).turn(kPi / 2, 1, 0.6).straight(9, 10.2);
      p.turn(kPi / 2, 1, 0.6).straight(9, 10.6).turn(kPi / 2, 1, 0.6).straight(9, 10.2);
      break;
    case 3:  // out 33 m, turn round, back: 28 + 3 + 29 = 60 steps, 66 m, 88 s
      p = paper_base(88, 60);
      p.stand(kStand_s).straight(28, 33).turn(kPi, 3, 0.25).straight(29, 33);
      break;
    case 4: {  // 2 m, right, up to floor 2 (4 m), left, 13 m, a lap of 12 x 11 m, back the same
               // way: 30 + 46 + 2 + 30 + 2 = 110 steps, 154 s
      p = paper_base(154, 110);
      p.stairs.riser_m = 4.0 / 24;
      p.stand(kStand_s).straight(2, 2).turn(-kPi / 2, 1, 0.4);
      floor_up_or_down(p, +1, kPi);
      p.turn(kPi / 2, 1, 0.4).straight(12, 13);
      for (int i = 0; i < 4; ++i)
        p.straight(i % 2 == 0 ? 11 : 10, i % 2 == 0 ? 11.4 : 10.4).turn(kPi / 2, 1, 0.6);
      p.turn(kPi, 2, 0.3).straight(12, 13).turn(-kPi / 2, 1, 0.4);
      floor_up_or_down(p, -1, -kPi);
      p.turn(kPi / 2, 1, 0.4).straight(2, 2).turn(kPi, 2, 0.3);
      break;
    }
    case 5: {  // up two floors (8 m) by stairs A, 45 strides along floor 3, down two floors by
               // stairs B, 47 strides back on floor 1: 3 + 30 + 2 + 45 + 30 + 47 = 157, 202 s
      p = paper_base(202, 157);
      p.stairs.riser_m = 4.0 / 24;
      p.stand(kStand_s).straight(3, 3);
      floor_up_or_down(p, +1, kPi);
      p.turn(kPi, 2, 0.35);
      floor_up_or_down(p, +1, kPi);
      p.turn(kPi, 2, 0.3).straight(45, 52);
      floor_up_or_down(p, -1, kPi);
      p.turn(kPi, 2, 0.35);
      floor_up_or_down(p, -1, kPi);
      p.straight(47, 55);
      break;
    }
    default:
      break;
  }
  p.stand(kStand_s);
  return p;
}

}  // namespace

std::vector<std::string> scenario_names() { return {kNames.begin(), kNames.end()}; }

bool scenario_exists(std::string_view name) {
  for (const char* n : kNames)
    if (name == n) return true;
  return false;
}

std::optional<WalkPlan> scenario_plan(std::string_view name, const ScenarioOptions& options) {
  WalkPlan p;
  if (name.size() == 7 && name.substr(0, 6) == "paper-" && name[6] >= '1' && name[6] <= '5') {
    p = paper(name[6] - '0');
  } else if (name == "stand-still") {
    p.stand(options.stand_still_duration_s);
  } else if (name == "straight") {  // 10 level strides, 11 m
    p.stand(3).straight(10).stand(3);
  } else if (name == "rectangle") {  // 8 x 5 m, four left corners, back to the start
    p.return_to_start = true;
    p.stand(3).straight(7, 7.4).turn(kPi / 2, 1, 0.6).straight(4, 4.4).turn(kPi / 2, 1, 0.6);
    p.straight(7, 7.4).turn(kPi / 2, 1, 0.6).straight(4, 4.4).turn(kPi / 2, 1, 0.6).stand(3);
  } else if (name == "stairs-up") {  // 2 level, 6 up (12 risers), 1 level
    p.stand(3).straight(2).stairs_flight(6, +1).straight(1, 0.6).stand(3);
  } else if (name == "stairs-down") {
    p.stand(3).straight(2).stairs_flight(6, -1).straight(1, 0.6).stand(3);
  } else if (name == "out-and-back") {  // 10 m out, turn round, back
    p.return_to_start = true;
    p.stand(3).straight(9, 10).turn(kPi, 3, 0.25).straight(9, 10).stand(3);
  } else if (name == "long-walk") {
    p = long_walk_plan();
  } else {
    return std::nullopt;  // unknown, or mag-calibration (not a walk)
  }
  p.initial_heading_rad = options.initial_heading_rad;
  return p;
}

WalkPlan long_walk_plan() {
  // One lap: 18 m east, 9 m north, 18 m west, 9 m south, left corners, a short stand: about
  // 62 s at the default gait; 29 laps and the stands make 30 min.
  constexpr double kQuarter = kPi / 2;
  WalkPlan plan;
  plan.return_to_start = true;
  plan.stand(3);
  for (int i = 0; i < 29; ++i) {
    plan.straight(13, 18).turn(kQuarter, 1, 0.6).straight(6, 9).turn(kQuarter, 1, 0.6);
    plan.straight(13, 18).turn(kQuarter, 1, 0.6).straight(6, 9).turn(kQuarter, 1, 0.6).stand(2);
  }
  plan.stand(3);
  // A radiator at one corner and a steel door half way along the far side.
  plan.mag_disturbances.push_back({core::Vec3{18.6, 0.6, 0.5}, 0.5, 1.5, core::Vec3{10, -6, 8}});
  plan.mag_disturbances.push_back({core::Vec3{9, 10.2, 1.0}, 0.6, 2.0, core::Vec3{-12, 8, -5}});
  return plan;
}

WalkPlan rectangle_laps_plan(double duration_s) {
  constexpr double kLap_s = 24 * 1.35 + 2;
  constexpr double kQuarter = kPi / 2;
  WalkPlan plan;
  plan.stand(3);
  const int laps = std::max(1, int(std::lround((duration_s - 3) / kLap_s)));
  for (int i = 0; i < laps; ++i) {
    plan.straight(7, 7.4).turn(kQuarter, 1, 0.6).straight(4, 4.4).turn(kQuarter, 1, 0.6);
    plan.straight(7, 7.4).turn(kQuarter, 1, 0.6).straight(4, 4.4).turn(kQuarter, 1, 0.6).stand(2);
  }
  return plan;
}

}  // namespace footnav::sim
