#include <gtest/gtest.h>

#include "footnav/eval/stance.hpp"

namespace footnav::eval {
namespace {

using core::Vec3;

// Three steps of 1 m east; the step counter increments at the first stance sample after each.
void make_walk(std::vector<core::Pose>* poses, std::vector<core::StepEvent>* steps) {
  uint32_t step = 0;
  double x = 0;
  for (int k = 0; k < 30; ++k) {
    core::Pose p;
    p.t_s = 0.01 * k;
    const int phase = k % 10;
    p.stance = phase < 5;
    if (phase == 0 && k > 0) {
      ++step;
      x = step;
      core::StepEvent s;
      s.index = step;
      s.p_start_w = {x - 1, 0, 0};
      s.p_end_w = {x, 0, 0};
      steps->push_back(s);
    }
    p.step = step;
    p.p_w = p.stance ? Vec3{x, 0, 0} : Vec3{x + 0.1 * (phase - 4), 0, 0};
    poses->push_back(p);
  }
}

TEST(StancePositions, StepsAndPoseCountersAgree) {
  std::vector<core::Pose> poses;
  std::vector<core::StepEvent> steps;
  make_walk(&poses, &steps);
  const auto a = stance_positions(poses, steps);
  const auto b = stance_positions(poses);
  ASSERT_EQ(a.size(), steps.size() + 1);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_DOUBLE_EQ(a[k].x, double(k));
    EXPECT_DOUBLE_EQ(b[k].x, a[k].x);
  }
  EXPECT_DOUBLE_EQ(path_length_2d(steps), 2.0);
  EXPECT_DOUBLE_EQ(path_length_2d(a), 2.0);
}

TEST(StancePositions, EmptyInputs) {
  EXPECT_TRUE(stance_positions({}).empty());
  EXPECT_EQ(stance_positions({}, {}).size(), 1u);
  EXPECT_EQ(path_length_2d(std::vector<core::StepEvent>{}), 0.0);
}

}  // namespace
}  // namespace footnav::eval
