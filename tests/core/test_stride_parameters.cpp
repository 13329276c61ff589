// Stride parameters: the arithmetic on hand-made strides, and the whole analysis (ESKF poses and
// GaitAnalyzer) on simulated walks whose truth knows every stride's length, height and turn.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/math/conventions.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/simulate.hpp"

using namespace footnav::core;

namespace {

GaitStride stride_at(double t_tc_s, double t_ic_s, Vec3 p_start_w, Vec3 p_end_w) {
  GaitStride s;
  s.t_tc_s = t_tc_s;
  s.t_ic_s = t_ic_s;
  s.p_start_w = p_start_w;
  s.p_end_w = p_end_w;
  return s;
}

using Analysed = MeasuredStride;

std::vector<Analysed> analyse(const std::vector<ImuSample>& samples) {
  EskfTracker tracker;
  GaitAnalyzer gait;
  std::vector<Analysed> out;
  for (const ImuSample& s : samples)
    if (gait.update(s, tracker.push(s).pose)) out.push_back(gait.stride());
  return out;
}

}  // namespace

TEST(StrideParameters, TimesSharesCadenceAndSpeedFromTwoStrides) {
  const GaitStride before = stride_at(0.4, 1.0, {0, 0, 0}, {1.2, 0, 0});
  GaitStride s = stride_at(1.65, 2.1, {1.2, 0, 0}, {2.4, 0.5, 0.16});
  s.heading_start_rad = real(3.0);
  s.heading_end_rad = real(-3.0);  // across +-pi: a small left turn
  const StrideParameters p = stride_parameters(s, &before, 3);
  EXPECT_EQ(p.bout, 3u);
  EXPECT_NEAR(p.stride_time_s, 1.1, 1e-6);
  EXPECT_NEAR(p.stance_time_s, 0.65, 1e-6);
  EXPECT_NEAR(p.swing_time_s, 0.45, 1e-6);
  EXPECT_NEAR(p.stance_share + p.swing_share, 1.0, 1e-6);
  EXPECT_NEAR(p.cadence_steps_per_min, 120 / 1.1, 1e-4);
  EXPECT_NEAR(p.stride_length_m, 1.3, 1e-6);
  EXPECT_NEAR(p.gait_speed_mps, 1.3 / 1.1, 1e-6);
  EXPECT_NEAR(p.height_change_m, 0.16, 1e-6);
  EXPECT_NEAR(p.turning_angle_rad, 2 * kPi - 6.0, 1e-5);
}

TEST(StrideParameters, TheFirstStrideOfABoutHasNoStrideTime) {
  const StrideParameters p = stride_parameters(stride_at(0.4, 1.0, {0, 0, 0}, {1.2, 0, 0}), nullptr, 1);
  EXPECT_TRUE(std::isnan(p.stride_time_s));
  EXPECT_TRUE(std::isnan(p.stance_time_s));
  EXPECT_TRUE(std::isnan(p.cadence_steps_per_min));
  EXPECT_TRUE(std::isnan(p.gait_speed_mps));
  EXPECT_NEAR(p.swing_time_s, 0.6, 1e-6);
  EXPECT_NEAR(p.stride_length_m, 1.2, 1e-6);
}

TEST(GaitAnalyzer, SimulatedStraightWalkGivesEachStridesLengthLiftAndPitch) {
  const auto sim = footnav::sim::simulate("straight", 3, 200);
  ASSERT_TRUE(sim.ok()) << sim.error;
  const std::vector<Analysed> got = analyse(sim.simulation.samples);
  const auto& truth = sim.simulation.strides;
  ASSERT_EQ(got.size(), truth.size());
  for (size_t k = 0; k < got.size(); ++k) {
    SCOPED_TRACE("stride " + std::to_string(k + 1));
    const StrideParameters& p = got[k].parameters;
    const Vec3 d = truth[k].p_end_w - truth[k].p_start_w;
    EXPECT_NEAR(p.stride_length_m, std::sqrt(d.x * d.x + d.y * d.y), 0.03);
    EXPECT_NEAR(p.height_change_m, 0.0, 0.03);
    EXPECT_EQ(p.bout, 1u);
    EXPECT_EQ(std::isnan(p.stride_time_s), k == 0);
    if (k > 0) EXPECT_NEAR(p.stride_time_s, truth[k].t_end_s - truth[k - 1].t_end_s, 0.03);
    // The sensor's true highest point of the swing above its start.
    double top = -1e9;
    for (const auto& t : sim.simulation.truth)
      if (t.t_s >= truth[k].t_start_s && t.t_s <= truth[k].t_end_s) top = std::max(top, t.p_w.z - truth[k].p_start_w.z);
    EXPECT_NEAR(p.max_lift_m, top, 0.03);
    EXPECT_LT(p.lateral_excursion_m, 0.05);  // a straight walk
    EXPECT_LT(p.pitch_tc_rad, -0.2);          // heel up at toe off
    EXPECT_GT(p.pitch_ic_rad, 0.05);          // toe up at heel strike
    EXPECT_NEAR(p.turning_angle_rad, 0.0, 0.05);
  }
}

TEST(GaitAnalyzer, SimulatedRectangleTurnsOnceRoundAndStairsClimb) {
  const auto rect = footnav::sim::simulate("rectangle", 3, 100);
  ASSERT_TRUE(rect.ok()) << rect.error;
  double turned = 0;
  for (const Analysed& a : analyse(rect.simulation.samples)) turned += a.parameters.turning_angle_rad;
  EXPECT_NEAR(turned, 2 * kPi, 0.15);  // four left corners

  const auto up = footnav::sim::simulate("stairs-up", 3, 100);
  ASSERT_TRUE(up.ok()) << up.error;
  const std::vector<Analysed> got = analyse(up.simulation.samples);
  const auto& truth = up.simulation.strides;
  ASSERT_EQ(got.size(), truth.size());
  for (size_t k = 0; k < got.size(); ++k)
    EXPECT_NEAR(got[k].parameters.height_change_m, truth[k].height_change_m, 0.03) << "stride " << k + 1;
}

TEST(GaitAnalyzer, APauseStartsANewBout) {
  // Two walks with 5 s standing between: the second walk's first stride opens bout 2.
  const auto sim = footnav::sim::simulate("straight", 4, 100);
  ASSERT_TRUE(sim.ok());
  std::vector<ImuSample> samples = sim.simulation.samples;
  const double period = samples[1].t_s - samples[0].t_s;
  const size_t n = samples.size();
  double t = samples.back().t_s;
  for (int i = 0; i < 500; ++i) {  // stand
    ImuSample s = samples.back();
    s.t_s = (t += period);
    samples.push_back(s);
  }
  const double shift = t + period - samples.front().t_s;
  for (size_t i = 0; i < n; ++i) {
    ImuSample s = samples[i];
    s.t_s += shift;
    samples.push_back(s);
  }
  const std::vector<Analysed> got = analyse(samples);
  ASSERT_EQ(got.size(), 2 * sim.simulation.strides.size());
  const size_t half = got.size() / 2;
  EXPECT_EQ(got[half - 1].parameters.bout, 1u);
  EXPECT_EQ(got[half].parameters.bout, 2u);
  EXPECT_TRUE(std::isnan(got[half].parameters.stride_time_s));
  EXPECT_FALSE(std::isnan(got[half + 1].parameters.stride_time_s));
}
