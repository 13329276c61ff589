#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "footnav/sim/simulate.hpp"

namespace footnav::sim {
namespace {

Simulation ideal(std::string_view scenario, double rate_hz = 100) {
  SimulationResult r = simulate(scenario, 1, rate_hz, SensorModelSettings::ideal());
  EXPECT_TRUE(r.ok()) << r.error;
  return r.simulation;
}

double horizontal_path_m(const Simulation& sim) {
  double d = 0;
  for (size_t k = 1; k < sim.truth.size(); ++k) {
    core::Vec3 step = sim.truth[k].p_w - sim.truth[k - 1].p_w;
    step.z = 0;
    d += step.norm();
  }
  return d;
}

struct PaperWalk {
  const char* name;
  double time_s, distance_m;
  size_t steps;
};

// Zheng & Peng 2016, Sec. 6 and Table 1 ("true" steps).
constexpr PaperWalk kPaper[] = {{"paper-1", 20, 9, 11},
                                {"paper-2", 58, 44, 39},
                                {"paper-3", 88, 66, 60},
                                {"paper-4", 154, 110, 110},
                                {"paper-5", 202, 145, 157}};

TEST(Scenarios, PaperWalksMatchTheTable) {
  for (const PaperWalk& w : kPaper) {
    const Simulation sim = ideal(w.name);
    EXPECT_EQ(sim.strides.size(), w.steps) << w.name;
    EXPECT_EQ(sim.truth.back().stride, w.steps) << w.name;
    EXPECT_NEAR(sim.truth.back().t_s, w.time_s, 0.05 * w.time_s) << w.name;
    // Approximate: the footprints follow the described geometry, not a measured path.
    EXPECT_NEAR(horizontal_path_m(sim), w.distance_m, 0.2 * w.distance_m) << w.name;
    // Standing at both ends, 2 s at least.
    EXPECT_GE(sim.strides.front().t_start_s, 2.0) << w.name;
    EXPECT_GE(sim.truth.back().t_s - sim.strides.back().t_end_s, 2.0) << w.name;
  }
}

TEST(Scenarios, PaperWalksReturnToTheirStart) {
  for (const PaperWalk& w : kPaper) {
    const Simulation sim = ideal(w.name);
    EXPECT_LT(sim.truth.front().p_w.norm(), 1e-12) << w.name;
    EXPECT_LT((sim.truth.back().p_w - sim.truth.front().p_w).norm(), 1e-9) << w.name;
    // ... and went somewhere in between.
    double far = 0;
    for (const TruthSample& t : sim.truth) far = std::max(far, double(t.p_w.norm()));
    EXPECT_GT(far, 4) << w.name;
  }
}

TEST(Scenarios, StairsChangeHeightByRisers) {
  const StairSettings stairs;  // defaults: 0.16 m risers
  const Simulation up = ideal("stairs-up"), down = ideal("stairs-down");
  // Six strides on the flight, two risers each.
  EXPECT_NEAR(up.truth.back().p_w.z, 12 * stairs.riser_m, 1e-9);
  EXPECT_NEAR(down.truth.back().p_w.z, -12 * stairs.riser_m, 1e-9);
  int ups = 0, downs = 0;
  for (const TruthStride& s : up.strides) {
    ups += s.height_class == 1;
    if (s.height_class == 1) EXPECT_NEAR(s.height_change_m, 2 * stairs.riser_m, 1e-9);
    if (s.height_class == 0) EXPECT_NEAR(s.height_change_m, 0, 1e-9);
  }
  for (const TruthStride& s : down.strides) downs += s.height_class == -1;
  EXPECT_EQ(ups, 6);
  EXPECT_EQ(downs, 6);
}

TEST(Scenarios, PaperFourClimbsOneFloorAndPaperFiveTwo) {
  for (auto [name, floors] : {std::pair{"paper-4", 1}, std::pair{"paper-5", 2}}) {
    const Simulation sim = ideal(name);
    double top = 0;
    int ups = 0, downs = 0;
    for (const TruthStride& s : sim.strides) {
      top = std::max(top, double(s.p_end_w.z));
      ups += s.height_class == 1;
      downs += s.height_class == -1;
    }
    EXPECT_NEAR(top, 4.0 * floors, 1e-9) << name;  // 4 m floors
    EXPECT_EQ(ups, 12 * floors) << name;
    EXPECT_EQ(downs, 12 * floors) << name;
  }
}

TEST(Scenarios, StandStillLastsAsAskedAndDoesNotMove) {
  ScenarioOptions o;
  o.stand_still_duration_s = 12;
  const SimulationResult r = simulate("stand-still", 3, 200, SensorModelSettings::ideal(), o);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.simulation.truth.back().t_s, 12, 1e-9);
  EXPECT_TRUE(r.simulation.strides.empty());
  for (const TruthSample& t : r.simulation.truth) ASSERT_TRUE(t.stance);
}

TEST(Scenarios, MagCalibrationSweepsEveryAxisAcrossTheField) {
  SensorModelSettings s = SensorModelSettings::ideal();
  const SimulationResult r = simulate("mag-calibration", 1, 100, s);
  ASSERT_TRUE(r.ok()) << r.error;
  const Simulation& sim = r.simulation;
  EXPECT_TRUE(sim.strides.empty());
  EXPECT_TRUE(sim.truth.front().stance);
  EXPECT_TRUE(sim.truth.back().stance);
  for (int axis = 0; axis < 3; ++axis) {
    double lo = 1e9, hi = -1e9;
    for (const core::ImuSample& m : sim.samples) {
      lo = std::min(lo, double(m.mag_b[axis]));
      hi = std::max(hi, double(m.mag_b[axis]));
    }
    // Eq. (1) needs each axis near +-B: within 10% of the 50 uT field on both sides.
    EXPECT_GT(hi, 0.9 * s.earth.total_uT) << "axis " << axis;
    EXPECT_LT(lo, -0.9 * s.earth.total_uT) << "axis " << axis;
  }
  for (const TruthSample& t : sim.truth) ASSERT_LT(t.p_w.norm(), 1e-12);  // in place
}

TEST(Scenarios, NamesAreKnownAndUnknownNamesAreErrors) {
  const std::vector<std::string> names = scenario_names();
  EXPECT_GE(names.size(), 12u);
  for (const std::string& n : names) EXPECT_TRUE(scenario_exists(n)) << n;
  EXPECT_FALSE(scenario_exists("paper-6"));
  const SimulationResult r = simulate("paper-6", 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("paper-6"), std::string::npos);
  EXPECT_NE(r.error.find("mag-calibration"), std::string::npos);  // lists the valid names
}

TEST(Scenarios, BadRequestsAreErrorsNotCrashes) {
  EXPECT_FALSE(simulate("straight", 1, 50).ok());    // below 100 Hz
  EXPECT_FALSE(simulate("straight", 1, 5000).ok());  // above 1000 Hz
  WalkPlan no_stand;
  no_stand.straight(3);
  EXPECT_FALSE(simulate(no_stand, 1).ok());
  WalkPlan unbalanced;
  unbalanced.return_to_start = true;
  unbalanced.stand(3).straight(2).stairs_flight(2, 1).stand(3);
  const SimulationResult r = simulate(unbalanced, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error.find("above its start"), std::string::npos) << r.error;
  SensorModelSettings bad;
  bad.accel.full_scale_g = 3;
  EXPECT_FALSE(simulate("straight", 1, 100, bad).ok());
}

}  // namespace
}  // namespace footnav::sim
