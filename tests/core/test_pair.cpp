// Two feet's common frame and the reach between them (core/pair), on steps laid out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "footnav/core/pair/pair_frame.hpp"
#include "footnav/core/pair/separation_constraint.hpp"

namespace footnav::core {
namespace {

constexpr real kDeg = real(M_PI / 180);

/// `n` steps of `len` m along `heading` from `start`, fed to the frame and the constraint.
Vec3 walk(PairFrame* frame, SeparationConstraint* c, Foot foot, Vec3 start, real heading, real len, int n) {
  const Vec3 step{len * std::cos(heading), len * std::sin(heading), 0};
  for (int i = 0; i < n; ++i) {
    frame->add_step(foot, start, start + step);
    if (c != nullptr) c->add_step(foot, start, start + step, heading);
    start += step;
  }
  return start;
}

TEST(PairFrame, TurnFromTheStepsAndShiftToTheRight) {
  PairFrame frame;
  // The left world's x is 10 deg left of the walk, the right's 7 deg right of it.
  walk(&frame, nullptr, Foot::kLeft, {}, -10 * kDeg, real(1.2), 3);
  EXPECT_FALSE(frame.ready());
  walk(&frame, nullptr, Foot::kRight, {}, 7 * kDeg, real(1.2), 4);
  EXPECT_FALSE(frame.ready());
  walk(&frame, nullptr, Foot::kLeft, Vec3{real(3.6), 0, 0}, -10 * kDeg, real(1.2), 1);
  ASSERT_TRUE(frame.ready());
  EXPECT_NEAR(frame.yaw_right_to_left_rad(), -17 * kDeg, 1e-5);
  // The right sensor started 0.2 m to the right of the walk, as the left world sees it.
  const Vec3 t = frame.t_right_to_left_m();
  EXPECT_NEAR(t.x, 0.2 * std::sin(-10 * kDeg), 1e-6);
  EXPECT_NEAR(t.y, -0.2 * std::cos(-10 * kDeg), 1e-6);
  // A right-world step along its x comes out along the walk in the left world.
  const Vec3 d = frame.rotate(Vec3{std::cos(7 * kDeg), std::sin(7 * kDeg), 0});
  EXPECT_NEAR(std::atan2(d.y, d.x), -10 * kDeg, 1e-5);
  const Vec3 back = frame.rotate_inverse(d);
  EXPECT_NEAR(back.x, std::cos(7 * kDeg), 1e-6);
  // Steps straight ahead: the turn is known to about the least it can be.
  EXPECT_NEAR(frame.yaw_std_rad(), PairFrameSettings{}.min_yaw_std_rad, 1e-4);
}

TEST(PairFrame, AShuffleInPlaceIsNoWalk) {
  PairFrame frame;
  walk(&frame, nullptr, Foot::kLeft, {}, 0, real(0.2), 8);
  walk(&frame, nullptr, Foot::kRight, {}, 0, real(0.2), 8);
  EXPECT_FALSE(frame.ready());
}

TEST(SeparationConstraint, ReachLearnedFromTheStridesAndTheSameAllRoundWhileTurning) {
  PairFrame frame;
  SeparationConstraint c;
  EXPECT_EQ(c.diagnostics().step_reach_m, 0);
  walk(&frame, &c, Foot::kLeft, {}, 0, real(1.2), 4);
  walk(&frame, &c, Foot::kRight, {}, 0, real(1.4), 4);
  ASSERT_TRUE(frame.ready());
  const SeparationSettings s;
  // 1.25 x half the longest stride of the last eight.
  EXPECT_NEAR(c.diagnostics().step_reach_m, s.step_reach_per_half_stride * real(0.7), 1e-5);
  // No filter has said where the feet point: the reach is a sphere (horizontally).
  const real reach = c.diagnostics().step_reach_m;
  EXPECT_NEAR(c.normalised(Vec3{reach, 0, 0}), 1, 1e-5);
  EXPECT_NEAR(c.normalised(Vec3{0, reach, 0}), 1, 1e-5);
  EXPECT_NEAR(c.normalised(Vec3{0, 0, s.vertical_reach_m}), 1, 1e-5);
  EXPECT_LT(c.normalised(Vec3{real(0.3), real(0.2), 0}), 1);
}

TEST(SeparationConstraint, StatedLegLengthFixesTheReach) {
  SeparationSettings s;
  s.leg_length_m = real(0.9);
  PairFrame frame;
  SeparationConstraint c(s);
  EXPECT_NEAR(c.diagnostics().step_reach_m, s.step_reach_per_leg_length * real(0.9), 1e-6);
  walk(&frame, &c, Foot::kLeft, {}, 0, real(1.6), 4);
  walk(&frame, &c, Foot::kRight, {}, 0, real(1.6), 4);
  EXPECT_NEAR(c.diagnostics().step_reach_m, s.step_reach_per_leg_length * real(0.9), 1e-6);
}

}  // namespace
}  // namespace footnav::core
