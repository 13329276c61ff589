#include "footnav/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace footnav::sim {
namespace {

TEST(Rng, SameSeedAndStreamGiveTheSameSequence) {
  Rng a(42, 3), b(42, 3);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.normal(), b.normal());
}

TEST(Rng, SeedsAndStreamsGiveDifferentSequences) {
  Rng a(42, 3), b(43, 3), c(42, 4);
  int same_seed = 0, same_stream = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    same_seed += x == b.uniform();
    same_stream += x == c.uniform();
  }
  EXPECT_EQ(same_seed, 0);
  EXPECT_EQ(same_stream, 0);
}

TEST(Rng, UniformStaysInItsInterval) {
  Rng r(1);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(Rng, BoxMullerHasUnitMomentsAndGaussianTails) {
  Rng r(7);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond2 += std::abs(x) > 2;
  }
  EXPECT_NEAR(sum / n, 0, 0.01);
  EXPECT_NEAR(sum2 / n, 1, 0.01);
  EXPECT_NEAR(sum4 / n, 3, 0.06);                   // kurtosis of a normal
  EXPECT_NEAR(double(beyond2) / n, 0.0455, 0.002);  // P(|x| > 2)
}

}  // namespace
}  // namespace footnav::sim
