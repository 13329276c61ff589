// Both feet: the geometry and timing of the two walks, their shared frame, their own sensors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "footnav/sim/simulate_pair.hpp"

namespace footnav::sim {
namespace {

PairSimulation ideal_pair(std::string_view scenario, const PairSimulationOptions& o = {},
                          const ScenarioOptions& so = {}) {
  PairSimulationResult r = simulate_pair(scenario, 1, 100, SensorModelSettings::ideal(), so, o);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.pair;
}

PairSimulation ideal_pair(const WalkPlan& plan, const PairSimulationOptions& o = {}) {
  PairSimulationResult r = simulate_pair(plan, 1, 100, SensorModelSettings::ideal(), o);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.pair;
}

// Walks between stands: the left foot makes one extra stride in each.
size_t walking_runs(const WalkPlan& plan) {
  size_t runs = 0;
  bool walking = false;
  for (const Segment& s : plan.segments) {
    if (s.kind != SegmentKind::stand && !walking) ++runs;
    walking = s.kind != SegmentKind::stand;
  }
  return runs;
}

core::Vec3 horizontal(core::Vec3 v) {
  v.z = 0;
  return v;
}

const char* const kPaper[] = {"paper-1", "paper-2", "paper-3", "paper-4", "paper-5"};

TEST(SimulatePair, BothStartAtRestSideBySideInTheRightSensorsFrame) {
  for (double heading_deg : {0.0, 90.0, -30.0}) {
    ScenarioOptions so;
    so.initial_heading_rad = heading_deg * core::kDegToRad;
    const PairSimulation p = ideal_pair("paper-2", {}, so);
    const TruthSample &l = p.left.truth.front(), &r = p.right.truth.front();
    EXPECT_TRUE(l.stance && r.stance);
    EXPECT_LT(r.p_w.norm(), 1e-12);
    EXPECT_LT(l.v_w.norm() + r.v_w.norm(), 1e-12);
    // stride_width to the left of the right sensor: +90 deg from the heading.
    const double left_dir = so.initial_heading_rad + core::kPi / 2;
    EXPECT_NEAR(l.p_w.x - r.p_w.x, 0.2 * std::cos(left_dir), 1e-12) << heading_deg;
    EXPECT_NEAR(l.p_w.y - r.p_w.y, 0.2 * std::sin(left_dir), 1e-12) << heading_deg;
    EXPECT_NEAR(l.p_w.z, r.p_w.z, 1e-12);
    // ... and they end side by side again.
    EXPECT_NEAR((p.left.truth.back().p_w - p.right.truth.back().p_w).norm(), 0.2, 1e-9);
  }
}

TEST(SimulatePair, SameNominalTimesAndTheLeftHasOneStrideMorePerWalk) {
  std::vector<std::pair<std::string, WalkPlan>> plans;
  for (const char* n : kPaper) plans.emplace_back(n, *scenario_plan(n));
  plans.emplace_back("laps", rectangle_laps_plan(200));
  for (const auto& [name, plan] : plans) {
    const PairSimulation p = ideal_pair(plan);
    ASSERT_EQ(p.left.truth.size(), p.right.truth.size()) << name;
    for (size_t k = 0; k < p.left.truth.size(); k += 97)
      ASSERT_EQ(p.left.truth[k].t_s, p.right.truth[k].t_s) << name;
    const size_t runs = walking_runs(plan);
    EXPECT_EQ(p.right.strides.size(), plan.stride_count()) << name;
    EXPECT_EQ(p.left.strides.size(), plan.stride_count() + runs) << name;
    EXPECT_EQ(p.left.truth.back().stride, p.left.strides.size()) << name;
    if (name == "laps") EXPECT_GT(runs, 3u);
  }
}

TEST(SimulatePair, TheFeetAlternateWithADoubleSupportBetweenEveryTwoStrides) {
  for (const char* n : {"paper-2", "paper-4", "rectangle"}) {
    const PairSimulation p = ideal_pair(n);
    size_t both_still = 0;
    for (size_t k = 0; k < p.left.truth.size(); ++k) {
      ASSERT_TRUE(p.left.truth[k].stance || p.right.truth[k].stance) << n << " t " << k;
      both_still += p.left.truth[k].stance && p.right.truth[k].stance;
    }
    EXPECT_GT(both_still, 0u);
    struct Move {
      double t0, t1;
      bool left;
    };
    std::vector<Move> moves;
    for (const TruthStride& s : p.left.strides) moves.push_back({s.t_start_s, s.t_end_s, true});
    for (const TruthStride& s : p.right.strides) moves.push_back({s.t_start_s, s.t_end_s, false});
    std::sort(moves.begin(), moves.end(), [](const Move& a, const Move& b) { return a.t0 < b.t0; });
    for (size_t i = 1; i < moves.size(); ++i) {
      EXPECT_GT(moves[i].t0 - moves[i - 1].t1, 0.1) << n << " stride " << i;  // double support
      EXPECT_FALSE(!moves[i].left && !moves[i - 1].left) << n << " stride " << i;  // alternate
    }
    // The left leads by half a period.
    const double half_period = 0.5 * scenario_plan(n)->gait.period_s;
    for (size_t j = 0; j < p.right.strides.size(); ++j)
      EXPECT_NEAR(p.right.strides[j].t_start_s - p.left.strides[j].t_start_s, half_period, 1e-9);
    EXPECT_NEAR(p.left.strides.back().t_start_s - p.right.strides.back().t_start_s, half_period,
                1e-9);
  }
}

TEST(SimulatePair, TheLeftsFirstAndLastStridesAreHalfStrides) {
  const PairSimulation p = ideal_pair("paper-3");
  const auto length = [](const TruthStride& s) { return horizontal(s.p_end_w - s.p_start_w).norm(); };
  EXPECT_NEAR(length(p.left.strides.front()), 0.5 * length(p.right.strides.front()), 1e-9);
  EXPECT_NEAR(length(p.left.strides.back()), 0.5 * length(p.right.strides.back()), 1e-9);
  // In the middle of a straight the left steps as far as the right.
  EXPECT_NEAR(length(p.left.strides[10]), length(p.right.strides[10]), 1e-9);
  EXPECT_GT(length(p.left.strides[10]), 1.0);
}

TEST(SimulatePair, TrueSeparationStaysWithinALegsReachOnPaper2) {
  const PairSimulation p = ideal_pair("paper-2");
  const std::vector<double> d = truth_separation(p);
  ASSERT_EQ(d.size(), p.left.truth.size());
  const double max = *std::max_element(d.begin(), d.end());
  const double min = *std::min_element(d.begin(), d.end());
  EXPECT_LT(max, 1.0);
  EXPECT_GT(max, 0.55);  // a foot passes half a stride (about 0.6 m) ahead of the other
  EXPECT_GT(min, 0.1);   // and never into it
  // Width 0: the feet walk one line and pass through the same point... in turn.
  PairSimulationOptions narrow;
  narrow.stride_width_m = 0.4;
  const std::vector<double> d4 = truth_separation(ideal_pair("paper-2", narrow));
  EXPECT_NEAR(d4.front(), 0.4, 1e-12);
  EXPECT_GT(*std::min_element(d4.begin(), d4.end()), min);
}

TEST(SimulatePair, StairsShareTheClimbAndReturnToTheStartFloor) {
  const PairSimulation p = ideal_pair("paper-4");
  const WalkPlan plan = *scenario_plan("paper-4");
  double up_left = 0, up_right = 0, max_step = 0;
  int left_up_strides = 0;
  for (const TruthStride& s : p.left.strides) {
    up_left += std::max(0.0, s.height_change_m);
    max_step = std::max(max_step, std::abs(s.height_change_m));
    left_up_strides += s.height_class > 0;
  }
  for (const TruthStride& s : p.right.strides) up_right += std::max(0.0, s.height_change_m);
  EXPECT_NEAR(up_left, 4.0, 1e-9);  // one floor, by both feet
  EXPECT_NEAR(up_right, 4.0, 1e-9);
  EXPECT_LE(max_step, 2 * plan.stairs.riser_m + 1e-9);
  // 12 two-riser strides of the right; the left's first and last on each flight take one riser.
  EXPECT_EQ(left_up_strides, 14);
  EXPECT_NEAR(p.left.truth.back().p_w.z, 0, 1e-9);
  EXPECT_NEAR(p.right.truth.back().p_w.z, 0, 1e-9);
}

TEST(SimulatePair, ZeroWidthRightFootWalksTheSingleFootsPath) {
  PairSimulationOptions o;
  o.stride_width_m = 0;
  const PairSimulation p = ideal_pair("paper-1", o);
  const SimulationResult single = simulate("paper-1", 1, 100, SensorModelSettings::ideal());
  ASSERT_TRUE(single.ok());
  ASSERT_EQ(single.simulation.truth.size(), p.right.truth.size());
  for (size_t k = 0; k < p.right.truth.size(); ++k)
    ASSERT_LT((single.simulation.truth[k].p_w - p.right.truth[k].p_w).norm(), 1e-12) << k;
}

TEST(SimulatePair, EachFootHasItsOwnSensorAndTheSeedRepeats) {
  const PairSimulationResult a = simulate_pair("paper-1", 3, 100);
  const PairSimulationResult b = simulate_pair("paper-1", 3, 100);
  const PairSimulationResult c = simulate_pair("paper-1", 4, 100);
  ASSERT_TRUE(a.ok() && b.ok() && c.ok()) << a.error;
  const PairSimulation &pa = a.pair, &pb = b.pair;
  EXPECT_EQ(pa.left.seed, 3u);
  EXPECT_EQ(pa.right.seed, right_foot_seed(3));
  EXPECT_NE(right_foot_seed(3), 3u);
  const SensorErrors &el = pa.left.errors, &er = pa.right.errors;
  EXPECT_GT((el.gyro_bias_rad_s - er.gyro_bias_rad_s).norm(), 0);
  EXPECT_GT((el.hard_iron_uT - er.hard_iron_uT).norm(), 1);
  EXPECT_NE(el.accel_matrix.m[0][0], er.accel_matrix.m[0][0]);
  EXPECT_NE(el.soft_iron.m[1][1], er.soft_iron.m[1][1]);
  // The left draws as a single foot of the same seed would.
  const SimulationResult single = simulate("paper-1", 3, 100);
  EXPECT_EQ(single.simulation.errors.gyro_bias_rad_s.x, el.gyro_bias_rad_s.x);
  // Same seed, same samples; another seed, other samples.
  ASSERT_EQ(pa.right.samples.size(), pb.right.samples.size());
  for (size_t k = 0; k < pa.right.samples.size(); ++k) {
    ASSERT_EQ(pa.left.samples[k].accel_b.x, pb.left.samples[k].accel_b.x) << k;
    ASSERT_EQ(pa.right.samples[k].gyro_b.z, pb.right.samples[k].gyro_b.z) << k;
  }
  size_t other_seed = 0, other_foot = 0;
  for (size_t k = 0; k < pa.right.samples.size(); ++k) {
    other_seed += pa.right.samples[k].accel_b.z != c.pair.right.samples[k].accel_b.z;
    // The noise differs between the feet even while both stand still the same way.
    other_foot += pa.left.samples[k].accel_b.z != pa.right.samples[k].accel_b.z;
  }
  EXPECT_GT(other_seed, pa.right.samples.size() / 2);
  EXPECT_GT(other_foot, pa.right.samples.size() / 2);
}

TEST(SimulatePair, ClockOffsetAndDriftOnlyOnTheRightStamps) {
  PairSimulationOptions o;
  o.right_clock_offset_s = 0.75;
  o.right_clock_drift = 2e-4;
  const PairSimulation p = ideal_pair("paper-1", o);
  const PairSimulation q = ideal_pair("paper-1");
  ASSERT_EQ(p.right.samples.size(), q.right.samples.size());
  double last_gap = 0;
  for (size_t k = 0; k < p.right.samples.size(); ++k) {
    const double t = p.right.truth[k].t_s;
    ASSERT_EQ(t, q.right.truth[k].t_s);
    ASSERT_EQ(p.left.samples[k].t_s, t) << k;
    ASSERT_NEAR(p.right.samples[k].t_s, t + 0.75 + 2e-4 * t, 1e-12) << k;
    ASSERT_EQ(p.right.samples[k].gyro_b.y, q.right.samples[k].gyro_b.y) << k;
    last_gap = p.right.samples[k].t_s - p.left.samples[k].t_s;
  }
  EXPECT_GT(last_gap, 0.75 + 2e-4 * 15);  // the drift grows over a 20 s walk
}

TEST(SimulatePair, EachFootSeesTheFieldAtItsOwnSensor) {
  // A small iron part 0.2 m left of the path (before the shift to the right sensor's frame):
  // the left sensor passes within its reach, the right stays 0.3 m away.
  WalkPlan plan;
  plan.stand(3).straight(6).stand(3);
  plan.mag_disturbances.push_back({core::Vec3{3.0, 0.2, 0.05}, 0.1, 0.25, core::Vec3{10, 10, 10}});
  SensorModelSettings sensor = SensorModelSettings::ideal();
  sensor.mag.disturbances = true;
  const PairSimulationResult r = simulate_pair(plan, 1, 100, sensor);
  ASSERT_TRUE(r.ok()) << r.error;
  const PairSimulation& p = r.pair;
  const double earth = EarthField{}.field_w().norm();
  double left_dev = 0, right_dev = 0;
  for (size_t k = 0; k < p.left.samples.size(); ++k) {
    left_dev = std::max(left_dev, std::abs(p.left.samples[k].mag_b.norm() - earth));
    right_dev = std::max(right_dev, std::abs(p.right.samples[k].mag_b.norm() - earth));
  }
  EXPECT_GT(left_dev, 1);
  EXPECT_LT(right_dev, 1e-9);
}

TEST(SimulatePair, RejectsWhatTwoFeetCannotWalk) {
  PairSimulationOptions wide;
  wide.stride_width_m = 1.5;
  EXPECT_NE(simulate_pair("paper-1", 1, 100, {}, {}, wide).error.find("stride_width"),
            std::string::npos);
  PairSimulationOptions drift;
  drift.right_clock_drift = 0.5;
  EXPECT_FALSE(simulate_pair("paper-1", 1, 100, {}, {}, drift).ok());
  EXPECT_NE(simulate_pair("mag-calibration", 1).error.find("paper-1"), std::string::npos);
  WalkPlan running = *scenario_plan("paper-1");
  running.gait.stance_fraction = 0.4;  // a flight phase: both feet would move at once
  EXPECT_NE(simulate_pair(running, 1).error.find("stance_fraction"), std::string::npos);
  EXPECT_TRUE(simulate(running, 1).ok());  // one foot can
  WalkPlan hurried;
  hurried.stand(3).straight(3).stand(0.1).straight(3).stand(3);
  EXPECT_NE(simulate_pair(hurried, 1).error.find("segment 3"), std::string::npos);
  EXPECT_FALSE(simulate_pair("paper-1", 1, 20).ok());  // the rate is checked as for one foot
}

}  // namespace
}  // namespace footnav::sim
