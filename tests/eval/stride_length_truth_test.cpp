// True strides from each kind of truth, on synthetic captures whose strides are known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "footnav/eval/stride_length_truth.hpp"

namespace footnav::eval {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// A captured foot at 100 Hz: `strides` swings of `length_m` along a diagonal, each 0.5 s
/// (smooth start and stop, 0.1 m lift), between stances of 0.6 s. Like a real marker it is
/// never exactly still: a micrometre of noise on the height.
Trajectory captured_walk(int strides, double length_m) {
  constexpr double rate_hz = 100, stance_s = 0.6, swing_s = 0.5;
  const double cycle_s = stance_s + swing_s;
  Trajectory t;
  const double end_s = strides * cycle_s + stance_s;
  for (int i = 0; i / rate_hz <= end_s + 1e-9; ++i) {
    const double s = i / rate_hz;
    const int k = std::min(int(s / cycle_s), strides);
    const double in_cycle = s - k * cycle_s;
    double along = k * length_m, lift = 0;
    if (k < strides && in_cycle > stance_s) {
      const double u = (in_cycle - stance_s) / swing_s;
      along += length_m * (1 - std::cos(kPi * u)) / 2;
      lift = 0.1 * std::sin(kPi * u);
    }
    t.t_s.push_back(10.0 + s);
    const double noise_m = 1e-6 * std::sin(12.9898 * i);
    t.p_w.push_back({along * 0.6, along * 0.8, 0.05 + lift + noise_m});
  }
  return t;
}

TEST(MocapStances, OneStanceBeforeAndAfterEachSwing) {
  const Trajectory foot = captured_walk(4, 1.4);
  const auto stances = mocap_stances(foot);
  ASSERT_EQ(stances.size(), 5u);
  for (std::size_t k = 1; k + 1 < stances.size(); ++k) {
    // Stance k is [10 + 1.1 k, 10 + 1.1 k + 0.6], give or take the slow ends of the swings.
    EXPECT_NEAR(stances[k].first, 10.0 + 1.1 * double(k), 0.05) << k;
    EXPECT_NEAR(stances[k].second, 10.0 + 1.1 * double(k) + 0.6, 0.05) << k;
  }
}

TEST(MocapStances, StrideLengthsBetweenMidStances) {
  const Trajectory foot = captured_walk(4, 1.4);
  const std::vector<StrideLength> s = strides_between_stances(foot);
  ASSERT_EQ(s.size(), 4u);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_NEAR(s[k].length_m, 1.4, 1e-9) << k;  // horizontal: the lift does not count
    // Each stride holds its whole swing.
    const double swing_from_s = 10.0 + 1.1 * double(k) + 0.6;
    EXPECT_LT(s[k].t_start_s, swing_from_s);
    EXPECT_GT(s[k].t_end_s, swing_from_s + 0.5);
  }
}

TEST(MocapStances, ShortGapInAStanceAndAPauseInASwing) {
  Trajectory foot = captured_walk(2, 1.2);
  // A 50 ms capture gap in the middle stance: still one stance.
  for (std::size_t i = 0; i < foot.size(); ++i)
    if (foot.t_s[i] > 11.3 && foot.t_s[i] < 11.35) foot.p_w[i] = {kNan, kNan, kNan};
  EXPECT_EQ(mocap_stances(foot).size(), 3u);
  // The foot held for 30 ms mid-swing: too short to be a stance.
  Trajectory paused;
  for (std::size_t i = 0; i < foot.size(); ++i) {
    const double t = foot.t_s[i];
    paused.t_s.push_back(t);
    paused.p_w.push_back(foot.p_w[i]);
    if (std::abs(t - 10.85) < 1e-9) {
      for (int j = 1; j <= 3; ++j) {
        paused.t_s.push_back(t + 0.01 * j);
        paused.p_w.push_back(foot.p_w[i]);
      }
    }
  }
  for (std::size_t i = 0; i < paused.size(); ++i) paused.t_s[i] = 10.0 + 0.01 * double(i);
  EXPECT_EQ(mocap_stances(paused).size(), 3u);
}

TEST(MocapStances, AHeldCaptureIsAGapNotAStance) {
  // Mid-swing of the second stride the capture holds one position for 0.15 s, then jumps on to
  // the foot: a held run, not a still foot (a marker always shows some noise).
  Trajectory foot = captured_walk(4, 1.4);
  ASSERT_EQ(mocap_stances(foot).size(), 5u);
  std::size_t held_from = 0;
  for (std::size_t i = 0; i < foot.size(); ++i) {
    const double t = foot.t_s[i];
    if (t < 12.05 - 1e-9 || t > 12.20 + 1e-9) continue;
    if (held_from == 0) held_from = i;
    foot.p_w[i] = foot.p_w[held_from];
  }
  EXPECT_EQ(mocap_stances(foot).size(), 5u);  // held, it would be a sixth stance
  // The swing with the gap may hide a stance: its stride is left out, the others kept.
  const std::vector<StrideLength> s = strides_between_stances(foot);
  ASSERT_EQ(s.size(), 3u);
  for (const StrideLength& k : s) {
    EXPECT_NEAR(k.length_m, 1.4, 1e-9);
    EXPECT_FALSE(k.t_start_s < 12.1 && k.t_end_s > 12.1) << k.t_start_s;
  }
  // A capture upsampled to twice its rate repeats each position once: no gap.
  Trajectory upsampled;
  const Trajectory walk = captured_walk(4, 1.4);
  for (std::size_t i = 0; i < walk.size(); ++i) {
    for (int j = 0; j < 2; ++j) {
      upsampled.t_s.push_back(walk.t_s[i] + 0.005 * j);
      upsampled.p_w.push_back(walk.p_w[i]);
    }
  }
  EXPECT_EQ(mocap_stances(upsampled).size(), 5u);
  EXPECT_EQ(strides_between_stances(upsampled).size(), 4u);
}

TEST(InitialContacts, OnlyTouchingStridesPair) {
  GaitEventTimes e;
  e.ic_s = {1.5, 2.6, 3.7, 9.0, 10.1};
  e.scope_s = {{1.0, 2.1}, {2.1, 3.2}, {3.2, 4.3}, {8.5, 9.6}, {9.6, 10.7}};  // a gap after the third
  const auto pairs = consecutive_initial_contacts(e);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_DOUBLE_EQ(pairs[0].first, 1.5);
  EXPECT_DOUBLE_EQ(pairs[1].second, 3.7);
  EXPECT_DOUBLE_EQ(pairs[2].first, 9.0);
  EXPECT_DOUBLE_EQ(pairs[2].second, 10.1);
}

TEST(InitialContacts, HeelDisplacementBetweenContacts) {
  Trajectory heel;
  for (int i = 0; i <= 400; ++i) {
    heel.t_s.push_back(i * 0.01);
    heel.p_w.push_back({0.0, 1.3 * i * 0.01, 0.02 * std::sin(i * 0.1)});  // 1.3 m/s along y
  }
  const auto s = strides_between_contacts(heel, {{0.5, 1.5}, {1.5, 2.55}, {3.9, 4.5}});
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[0].length_m, 1.3, 1e-9);
  EXPECT_NEAR(s[1].length_m, 1.365, 1e-9);
  EXPECT_DOUBLE_EQ(s[1].t_start_s, 1.5);
  EXPECT_DOUBLE_EQ(s[1].t_end_s, 2.55);
  EXPECT_TRUE(std::isnan(s[2].length_m));  // beyond the capture
}

TEST(FootprintStrides, OnlyConsecutiveNumbers) {
  Footprints gcp;
  gcp.stride_numbers = {0, 1, 2, 4, 5};
  gcp.x_m = {0, 1.2, 2.5, 5.0, 5.0};
  gcp.y_m = {0, 0, 0, 0, 1.4};
  gcp.negate_y = true;  // a mirror changes no length
  const FootprintStrides s = footprint_strides(gcp);
  ASSERT_EQ(s.numbers.size(), 3u);
  EXPECT_EQ(s.numbers[0], 1u);
  EXPECT_EQ(s.numbers[1], 2u);
  EXPECT_EQ(s.numbers[2], 5u);
  EXPECT_NEAR(s.strides[0].length_m, 1.2, 1e-12);
  EXPECT_NEAR(s.strides[1].length_m, 1.3, 1e-12);
  EXPECT_NEAR(s.strides[2].length_m, 1.4, 1e-12);
  EXPECT_TRUE(std::isnan(s.strides[0].t_start_s));
}

}  // namespace
}  // namespace footnav::eval
