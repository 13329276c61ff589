#include <gtest/gtest.h>

#include "footnav/core/paper/height_compensator.hpp"

using namespace footnav::core;

TEST(HeightCompensator, UpstairsEq13) {
  HeightCompensator h;
  EXPECT_EQ(h.classify(0.0, 1.3, -0.2), 1);   // V_zmax > T3
  EXPECT_EQ(h.classify(-0.9, 0.8, -0.9), 1);  // E_vz < T1 and V_zmax > T2
  EXPECT_EQ(h.classify(0.0, 0.8, -0.9), 0);   // a brisk level step
  EXPECT_DOUBLE_EQ(h.vertical_gain(1, 1.0), 1.15);
}

TEST(HeightCompensator, DownstairsAndLevelEq13) {
  HeightCompensator h;
  EXPECT_EQ(h.classify(-0.9, 0.2, -1.0), -1);  // the printed rule: E_vz < T1 and V_zmax < T4
  EXPECT_EQ(h.classify(-0.05, 0.4, -1.5), -1); // the descent rule: V_zmin < -T3
  EXPECT_EQ(h.classify(-0.05, 0.5, -1.0), 0);
  EXPECT_DOUBLE_EQ(h.vertical_gain(-1, 1.0), 0.58);
  EXPECT_DOUBLE_EQ(h.vertical_gain(0, 1.0), 1.0);
}

TEST(HeightCompensator, PrintedRuleAloneNeverSeesASoundDescent) {
  HeightCompensatorSettings s;
  s.descent_rule = false;
  HeightCompensator h(s);
  EXPECT_EQ(h.classify(-0.05, 0.2, -1.5), 0);
  EXPECT_EQ(h.classify(-0.9, 0.2, -1.5), -1);
}
