// pair_steps on strides made by hand: two feet walking straight along x, 0.2 m apart, and a
// turn pivot row of the right foot (the tracker saw it drift 0.35 m sideways) between its strides.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "footnav/pipeline/track_pair.hpp"

namespace footnav::pipeline {
namespace {

core::MeasuredStride stride(uint32_t index, double t_ic_s, core::Vec3 from, core::Vec3 to, bool pivot = false) {
  core::MeasuredStride s;
  s.events.index = index;
  s.events.t_tc_s = t_ic_s - 0.4;
  s.events.t_ic_s = t_ic_s;
  s.events.p_start_w = from;
  s.events.p_end_w = to;
  s.events.turn_pivot = pivot;
  return s;
}

/// Each stride's `k` stance at x = x0 + 1.2 k, lateral `y`, its initial contacts at t0 + k s.
TrackResult foot(double x0, double y, double t0) {
  TrackResult r;
  for (uint32_t k = 1; k <= 3; ++k)
    r.strides.push_back(stride(k, t0 + k, {core::real(x0 + 1.2 * (k - 1)), core::real(y), 0},
                               {core::real(x0 + 1.2 * k), core::real(y), 0}));
  // The foot where its last stride landed (the swing's path does not matter here).
  for (int i = 0; i <= 100; ++i) {
    core::Pose p;
    p.t_s = 0.05 * i;
    p.p_w = r.strides.front().events.p_start_w;
    for (const core::MeasuredStride& s : r.strides)
      if (s.events.t_ic_s <= p.t_s) p.p_w = s.events.p_end_w;
    r.poses.push_back(p);
  }
  return r;
}

TEST(PairSteps, ATurnPivotIsNoStepNorANeighbour) {
  const TrackResult left = foot(0, 0.1, 0);     // contacts at 1, 2, 3 s
  TrackResult right = foot(0.6, -0.1, 0.5);     // contacts at 1.5, 2.5, 3.5 s
  // The pivot after the right's second stride: toe off 2.6 s, heel strike 2.8 s, across.
  right.strides.insert(right.strides.begin() + 2, stride(3, 2.8, {3.0, -0.1, 0}, {3.0, 0.25, 0}, true));
  right.strides[3].events.index = 4;
  const std::vector<PairStep> steps = pair_steps(left, right);
  ASSERT_EQ(steps.size(), 6u);  // three a foot, none for the pivot
  int straight = 0;
  for (const PairStep& s : steps) {
    EXPECT_NE(s.t_ic_s, 2.8);
    if (!s.straight) continue;
    ++straight;
    EXPECT_NEAR(s.stride_width_m, 0.2, 1e-6) << s.t_ic_s;
    EXPECT_NEAR(s.step_length_m, 0.6, 1e-6) << s.t_ic_s;
    // To the other foot's next toe off (the left has none after the right's last contact).
    if (s.t_ic_s < 3.4) EXPECT_NEAR(s.double_support_s, 0.1, 1e-6) << s.t_ic_s;
  }
  // All but each foot's first: the left's at 3 s sees the right's stride before the pivot as
  // the other foot's last, the right's at 3.5 s its own stride before the pivot.
  EXPECT_EQ(straight, 4);
  EXPECT_TRUE(steps.back().straight);
  EXPECT_EQ(steps.back().stride, 4u);
}

}  // namespace
}  // namespace footnav::pipeline
