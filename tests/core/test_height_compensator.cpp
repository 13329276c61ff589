#include <gtest/gtest.h>

#include "footnav/core/height_compensator.hpp"

using namespace footnav::core;

TEST(HeightCompensator, UpstairsEq13) {
  HeightCompensator h;
  EXPECT_EQ(h.classify(0.0, 1.3, -0.2), 1);   // V_zmax > T3
  EXPECT_EQ(h.classify(0.0, 0.8, -0.9), 1);   // F < T1 and V_zmax > T2
  EXPECT_DOUBLE_EQ(h.vertical_gain(1, 1.0), 1.15);
}

TEST(HeightCompensator, DownstairsAndLevelEq13) {
  HeightCompensator h;
  EXPECT_EQ(h.classify(0.0, 0.2, -1.1), -1);  // F < T1 and V_zmax < T4
  EXPECT_EQ(h.classify(0.0, 0.5, -0.4), 0);
  EXPECT_EQ(h.classify(0.0, 0.5, -1.0), 0);   // fast drop but a real lift: not a stair
  EXPECT_DOUBLE_EQ(h.vertical_gain(-1, 1.0), 0.58);
  EXPECT_DOUBLE_EQ(h.vertical_gain(0, 1.0), 1.0);
}

TEST(HeightCompensator, LiteralReadingUsesEndVelocityError) {
  HeightCompensatorSettings s;
  s.feature = HeightFeature::kEndVelocityError;
  HeightCompensator h(s);
  EXPECT_EQ(h.classify(-0.05, 0.2, -1.1), 0);  // a sound E_vz never passes T1
  EXPECT_EQ(h.classify(-0.9, 0.2, -1.1), -1);
}
