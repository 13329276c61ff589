// GaitEventDetector on simulated walks, whose truth knows when the foot left and reached the
// ground: the simulator's movement is heel-off, swing, heel strike (sim/gait.hpp), so the toe
// leaves at the end of heel-off and the heel lands at the start of the heel strike roll. Its
// pitch peaks toe-up a fifth of the heel-strike roll before the contact (src/sim/walk_motion.cpp),
// so the end of the swing rotation comes that much early there. The simulated foot has no
// push-off impulse (smooth profiles, no ground reaction): the terminal contact's timing is
// measured on the real recordings (tests/eval); here it must lie in the push-off.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/gait/gait_event_detector.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/simulate.hpp"

using namespace footnav::core;

namespace {

struct Emitted {
  GaitStride stride;
  double t_emitted_s;
};

std::vector<Emitted> run(const std::vector<ImuSample>& samples) {
  EskfTracker tracker;
  GaitEventDetector detector;
  std::vector<Emitted> out;
  for (const ImuSample& s : samples) {
    const TrackerOutput o = tracker.push(s);
    if (detector.update(s, o.pose)) out.push_back({detector.stride(), s.t_s});
  }
  return out;
}

void check_walk(const char* scenario, double rate_hz, double rate_zero_tolerance_s) {
  SCOPED_TRACE(std::string(scenario) + " at " + std::to_string(rate_hz) + " Hz");
  const auto sim = footnav::sim::simulate(scenario, 11, rate_hz);
  ASSERT_TRUE(sim.ok()) << sim.error;
  const auto plan = footnav::sim::scenario_plan(scenario);
  ASSERT_TRUE(plan.has_value());
  const std::vector<Emitted> got = run(sim.simulation.samples);
  const auto& truth = sim.simulation.strides;
  ASSERT_EQ(got.size(), truth.size());
  for (size_t k = 0; k < truth.size(); ++k) {
    const double move_s = truth[k].t_end_s - truth[k].t_start_s;
    const double tc_s = truth[k].t_start_s + plan->gait.heel_off_fraction * move_s;
    const double ic_s = truth[k].t_end_s - plan->gait.heel_strike_fraction * move_s;
    const GaitStride& s = got[k].stride;
    EXPECT_EQ(s.index, k + 1);
    const double rate_zero_s = ic_s - 0.2 * plan->gait.heel_strike_fraction * move_s;
    EXPECT_NEAR(s.t_ic_s, rate_zero_s, rate_zero_tolerance_s) << "stride " << k + 1;
    EXPECT_NEAR(s.t_ic_s, ic_s, 0.021 + rate_zero_tolerance_s) << "stride " << k + 1;
    // Push-off: after the heel rose, before mid-swing.
    const double mid_swing_s = 0.5 * (tc_s + ic_s);
    EXPECT_GT(s.t_tc_s, truth[k].t_start_s) << "stride " << k + 1;
    EXPECT_LT(s.t_tc_s, mid_swing_s) << "stride " << k + 1;
    EXPECT_LT(s.t_ms_s, s.t_tc_s);
    EXPECT_LT(s.t_tc_s, s.t_ic_s);
    // Mid-stance: a truly still sample, of the stance before this stride's movement.
    ASSERT_LT(s.ms_sample, sim.simulation.truth.size());
    EXPECT_TRUE(sim.simulation.truth[s.ms_sample].stance) << "stride " << k + 1;
    EXPECT_LT(s.t_ms_s, truth[k].t_start_s);
    if (k > 0) EXPECT_GT(s.t_ms_s, truth[k - 1].t_end_s);
    // Sample indices agree with the times.
    EXPECT_DOUBLE_EQ(sim.simulation.samples[s.tc_sample].t_s, s.t_tc_s);
    EXPECT_GE(sim.simulation.samples[s.ic_sample].t_s, s.t_ic_s);
    EXPECT_LT(sim.simulation.samples[s.ic_sample].t_s, s.t_ic_s + 1.5 / rate_hz);
    // Causal: final within a few tenths of a second of its last event.
    EXPECT_LT(got[k].t_emitted_s - s.t_ic_s, 0.5);
  }
}

}  // namespace

TEST(GaitEventDetector, SimulatedStraightWalkAtOneAndTwoHundredHertz) {
  check_walk("straight", 100, 0.005);
  check_walk("straight", 200, 0.005);
}

// In a turning step the yaw blends into the pitch (src/sim/walk_motion.cpp): the crossing moves.
TEST(GaitEventDetector, SimulatedRectangleWithTurns) { check_walk("rectangle", 100, 0.020); }

TEST(GaitEventDetector, SpreadSearchGivesTheEventsOfTheSearchAtTheFinalSample) {
  // The searches spread over the stance's wait must give, bit for bit, what the whole search
  // at the final sample gives, at two rates and with turns.
  for (const char* scenario : {"straight", "rectangle"})
    for (double rate_hz : {100.0, 200.0}) {
      SCOPED_TRACE(std::string(scenario) + " at " + std::to_string(rate_hz) + " Hz");
      const auto sim = footnav::sim::simulate(scenario, 11, rate_hz);
      ASSERT_TRUE(sim.ok()) << sim.error;
      EskfTracker tracker;
      GaitEventSettings whole_settings;
      whole_settings.spread_search = false;
      GaitEventDetector spread, whole(whole_settings);
      int strides = 0;
      for (const ImuSample& s : sim.simulation.samples) {
        const Pose pose = tracker.push(s).pose;
        const bool a = spread.update(s, pose), b = whole.update(s, pose);
        ASSERT_EQ(a, b) << "at t = " << s.t_s;
        if (!a) continue;
        ++strides;
        const GaitStride &x = spread.stride(), &y = whole.stride();
        EXPECT_EQ(x.t_tc_s, y.t_tc_s);
        EXPECT_EQ(x.t_ic_s, y.t_ic_s);
        EXPECT_EQ(x.tc_sample, y.tc_sample);
        EXPECT_EQ(x.ic_sample, y.ic_sample);
        EXPECT_EQ(x.ms_sample, y.ms_sample);
        EXPECT_EQ(x.final_sample, y.final_sample);
        EXPECT_EQ(x.pitch_tc_rad, y.pitch_tc_rad);
        EXPECT_EQ(x.pitch_ic_rad, y.pitch_ic_rad);
        EXPECT_EQ(x.lateral_excursion_m, y.lateral_excursion_m);
        EXPECT_EQ(x.max_lift_m, y.max_lift_m);
      }
      EXPECT_GE(strides, 10);
    }
}

TEST(GaitEventDetector, StandingStillGivesNoStride) {
  GaitEventDetector d;
  ImuSample s;
  s.accel_b = {0, 0, 9.81};
  for (int i = 0; i < 1000; ++i) {
    s.t_s = i * 0.01;
    EXPECT_FALSE(d.update(s, Pose{}));
  }
  EXPECT_EQ(d.strides(), 0u);
}

TEST(GaitEventDetector, NonFiniteSamplesAreSkippedButCounted) {
  const auto sim = footnav::sim::simulate("straight", 5, 100);
  ASSERT_TRUE(sim.ok());
  std::vector<ImuSample> samples = sim.simulation.samples;
  const std::vector<Emitted> clean = run(samples);
  // A NaN in a stance sample: the same strides, with the same sample indices.
  samples[10].gyro_b.x = std::numeric_limits<real>::quiet_NaN();
  const std::vector<Emitted> dirty = run(samples);
  ASSERT_EQ(dirty.size(), clean.size());
  for (size_t k = 0; k < clean.size(); ++k) {
    EXPECT_EQ(dirty[k].stride.ic_sample, clean[k].stride.ic_sample);
    EXPECT_EQ(dirty[k].stride.tc_sample, clean[k].stride.tc_sample);
  }
}

TEST(GaitEventDetector, ResetForgetsTheStrides) {
  const auto sim = footnav::sim::simulate("straight", 5, 100);
  ASSERT_TRUE(sim.ok());
  GaitEventDetector d;
  EskfTracker tracker;
  for (const ImuSample& s : sim.simulation.samples) d.update(s, tracker.push(s).pose);
  EXPECT_GT(d.strides(), 0u);
  d.reset();
  EXPECT_EQ(d.strides(), 0u);
}

namespace {

// One flagged swing at 100 Hz about the sensor's y axis, the foot still and flat before and
// after: `rate(u)` the sagittal rate u s after the flag's swing starts, `bump_s` the push's
// peak of specific force, the flag's stance from `stance_s` on.
// `turn_radps` a rate about the vertical (the sensor's z) over the flagged swing.
template <class Rate>
std::vector<GaitStride> one_swing(Rate rate, double bump_s, double stance_s, double turn_radps = 0) {
  GaitEventDetector d;
  std::vector<GaitStride> out;
  const double t0 = 1.0;
  for (int i = 0; i < 250; ++i) {
    ImuSample s;
    s.t_s = i * 0.01;
    const double u = s.t_s - t0;
    const bool moving = u >= 0 && u < stance_s;
    s.gyro_b = {0, real(moving ? rate(u) : 0.0), real(moving ? turn_radps : 0.0)};
    s.accel_b = {0, 0, real(9.81 + (std::fabs(u - bump_s) < 0.005 ? 6.0 : 0.0))};
    Pose p;
    p.stance = !moving;
    if (d.update(s, p)) out.push_back(d.stride());
  }
  return out;
}

double hump(double u, double from, double to, double peak) {
  return u >= from && u < to ? peak * std::sin(3.14159265358979 * (u - from) / (to - from)) : 0.0;
}

}  // namespace

// Gait initiation: from standing the heel rises little (0.15 rad) before the toe leaves, the
// toe-up pitch at heel strike (0.69 rad) and the slap after it (0.38 rad) are larger. The sign
// comes from the order, heel up first: push at 0.09 s, heel strike at the crossing, 0.48 s.
TEST(GaitEventDetector, StepFromStandingLiftsTheHeelLittle) {
  const auto rate = [](double u) {
    return hump(u, 0, 0.12, -2) + hump(u, 0.12, 0.48, 3) + hump(u, 0.48, 0.63, -4);
  };
  const std::vector<GaitStride> got = one_swing(rate, 0.09, 0.7);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NEAR(got[0].t_tc_s, 1.09, 1e-9);
  EXPECT_NEAR(got[0].t_ic_s, 1.48, 0.005);
  EXPECT_LT(got[0].pitch_tc_rad, 0);  // heel up
  EXPECT_GT(got[0].pitch_ic_rad, 0);  // toe up
}

// Gait termination: the heel rises 0.57 rad, the foot comes forward and lands flat, never toe
// up: one extreme only, the heel-up one.
TEST(GaitEventDetector, StepIntoStandingLandsFlat) {
  const auto rate = [](double u) {
    return hump(u, 0, 0.15, -6) + hump(u, 0.15, 0.45, 2.5) + hump(u, 0.45, 0.55, -0.5);
  };
  const std::vector<GaitStride> got = one_swing(rate, 0.12, 0.7);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NEAR(got[0].t_tc_s, 1.12, 1e-9);
  EXPECT_NEAR(got[0].t_ic_s, 1.45, 0.005);
  EXPECT_LT(got[0].pitch_tc_rad, 0);
}

namespace {

// A flagged movement at 100 Hz, the foot flat, turning about the vertical (the sensor's z)
// only: `turn_rad` over 0.4 s from t = 1 s, the flag's stance again at 1.5 s.
std::vector<GaitStride> turn_on_the_spot(double turn_rad) {
  GaitEventDetector d;
  std::vector<GaitStride> out;
  for (int i = 0; i < 250; ++i) {
    ImuSample s;
    s.t_s = i * 0.01;
    const double u = s.t_s - 1.0;
    const bool moving = u >= 0 && u < 0.5;
    s.gyro_b = {0, 0, real(u >= 0 && u < 0.4 ? turn_rad / 0.4 : 0.0)};
    s.accel_b = {0, 0, real(9.81)};
    Pose p;
    p.stance = !moving;
    if (d.update(s, p)) out.push_back(d.stride());
  }
  return out;
}

}  // namespace

// A turn's pivot: the foot turns a quarter round without a swing. A row that is no stride, at
// the stance flag's times; a foot that shifts by a few degrees gives no row.
TEST(GaitEventDetector, PivotWithoutSwingIsMarkedNotCounted) {
  const std::vector<GaitStride> pivot = turn_on_the_spot(1.57);
  ASSERT_EQ(pivot.size(), 1u);
  EXPECT_TRUE(pivot[0].turn_pivot);
  EXPECT_NEAR(pivot[0].t_tc_s, 1.0, 1e-9);
  EXPECT_NEAR(pivot[0].t_ic_s, 1.5, 1e-9);
  EXPECT_TRUE(std::isnan(pivot[0].pitch_tc_rad));
  EXPECT_TRUE(std::isnan(pivot[0].pitch_ic_rad));
  EXPECT_TRUE(turn_on_the_spot(0.1).empty());
  // A swing is no pivot, and one under min_swing_rate_radps (a shuffle) gives no row.
  const auto swing = [](double u) { return hump(u, 0, 0.15, -6) + hump(u, 0.15, 0.45, 2.5); };
  const std::vector<GaitStride> step = one_swing(swing, 0.12, 0.7);
  ASSERT_EQ(step.size(), 1u);
  EXPECT_FALSE(step[0].turn_pivot);
  const auto shuffle = [](double u) { return hump(u, 0, 0.15, -0.5) + hump(u, 0.15, 0.45, 0.6); };
  EXPECT_TRUE(one_swing(shuffle, 0.12, 0.7).empty());
}

// A spin turn's step: the foot pivots on its ball, turning 2.1 rad about the vertical while its
// heel rises 0.38 rad and comes half down (a swing by its rate, 1.5 rad/s forward), so the
// heel is still up at the rate's crossing. A turn pivot, not a stride. The same turn with a
// step that lands toe up is a stride (a step turn), and the same heel-up landing without the
// turn too (a step onto the forefoot: stairs down).
TEST(GaitEventDetector, SpinOnTheBallOfTheFootIsAPivot) {
  const auto spin = [](double u) {
    return hump(u, 0, 0.15, -4) + hump(u, 0.15, 0.35, 1.5) + hump(u, 0.35, 0.45, -0.3);
  };
  const std::vector<GaitStride> pivot = one_swing(spin, 0.12, 0.7, 3.0);
  ASSERT_EQ(pivot.size(), 1u);
  EXPECT_TRUE(pivot[0].turn_pivot);
  EXPECT_NEAR(pivot[0].t_tc_s, 1.0, 1e-9);  // the stance flag's times
  EXPECT_NEAR(pivot[0].t_ic_s, 1.7, 1e-9);
  EXPECT_TRUE(std::isnan(pivot[0].pitch_ic_rad));

  const std::vector<GaitStride> forefoot = one_swing(spin, 0.12, 0.7);
  ASSERT_EQ(forefoot.size(), 1u);
  EXPECT_FALSE(forefoot[0].turn_pivot);
  EXPECT_NEAR(forefoot[0].t_ic_s, 1.35, 0.005);
  EXPECT_LT(forefoot[0].pitch_ic_rad, -0.1);  // heel up at the contact

  const auto step = [](double u) {
    return hump(u, 0, 0.12, -2) + hump(u, 0.12, 0.48, 3) + hump(u, 0.48, 0.63, -4);
  };
  const std::vector<GaitStride> turning_step = one_swing(step, 0.09, 0.7, 3.0);
  ASSERT_EQ(turning_step.size(), 1u);
  EXPECT_FALSE(turning_step[0].turn_pivot);
  EXPECT_NEAR(turning_step[0].t_ic_s, 1.48, 0.005);
  EXPECT_GT(turning_step[0].pitch_ic_rad, 0);
}
