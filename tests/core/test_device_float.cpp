// The device's float multiply-add (math/device_float.hpp) against the IEEE operations: the
// same portable code the Cortex-M3 build runs, here on the host.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include "footnav/core/math/device_float.hpp"

using footnav::core::device_float::bits_of;
using footnav::core::device_float::soft_add;
using footnav::core::device_float::soft_fma;
using footnav::core::device_float::soft_mul;

namespace {

// Distance in units in the last place, on the float's ordered integer line.
int64_t ulp_distance(float x, float y) {
  auto key = [](float v) {
    const uint32_t b = bits_of(v);
    return (b & 0x80000000u) ? -int64_t(b & 0x7FFFFFFFu) : int64_t(b);
  };
  const int64_t d = key(x) - key(y);
  return d < 0 ? -d : d;
}

// a * b + c rounded once: the product of two floats is exact in double, so only the sum and
// the conversion to float round (double rounding aside, which moves a tie by at most 1 ulp).
float fused(float a, float b, float c) { return float(double(a) * double(b) + double(c)); }

float random_float(std::mt19937& rng, int min_exp, int max_exp) {
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::uniform_int_distribution<int> ex(min_exp, max_exp);
  const double sign = (rng() & 1u) ? -1.0 : 1.0;
  return float(sign * std::ldexp(mant(rng), ex(rng)));
}

bool normal_result(double x) {
  const double ax = std::fabs(x);
  return ax >= double(std::numeric_limits<float>::min()) && ax <= double(std::numeric_limits<float>::max());
}

}  // namespace

TEST(DeviceFloat, ProductIsTheIeeeProduct) {
  // With c = 0 only the product rounds, with its low bits as a sticky bit: IEEE's result.
  std::mt19937 rng(11);
  for (int n = 0; n < 200000; ++n) {
    const float a = random_float(rng, -40, 40), b = random_float(rng, -40, 40);
    if (!normal_result(double(a) * double(b))) continue;
    ASSERT_EQ(bits_of(soft_mul(a, b)), bits_of(a * b)) << a << " * " << b;
    ASSERT_EQ(bits_of(soft_fma(a, b, 0.0f)), bits_of(a * b)) << a << " * " << b;
  }
}

TEST(DeviceFloat, SumIsTheIeeeSum) {
  // With b = 1 the product is a, exact: the aligned sum rounds once, as IEEE's, also where
  // the two nearly cancel.
  std::mt19937 rng(12);
  for (int n = 0; n < 200000; ++n) {
    const float a = random_float(rng, -30, 30);
    const float c = (n % 4 == 0) ? -std::nextafter(a, float(rng() & 1u ? 1e30 : -1e30)) * (n % 8 == 0 ? 1.0f : 1.5f)
                                 : random_float(rng, -30, 30);
    const float r = a + c;
    if (r != 0.0f && !normal_result(double(a) + double(c))) continue;
    ASSERT_EQ(bits_of(soft_add(a, c)), bits_of(r)) << a << " + " << c;
    ASSERT_EQ(bits_of(soft_fma(a, 1.0f, c)), bits_of(r)) << a << " + " << c;
  }
}

TEST(DeviceFloat, MultiplyAddWithinOneUlpOfTheFusedResult) {
  // Against a * b + c rounded once. The product is kept to 29 bits (bits beyond as a sticky
  // bit), so where the sum cancels most of it the error grows relative to the result, but stays
  // within 2^-27 of |a b| + |c| (the IEEE multiply then add: 2^-24 of |a b|).
  std::mt19937 rng(13);
  int64_t worst_ulp = 0, worst_ulp_ieee = 0;
  double worst_cancel = 0, worst_cancel_ieee = 0;  // error / ((|a b| + |c|) 2^-24)
  int exact = 0, total = 0;
  for (int n = 0; n < 400000; ++n) {
    const float a = random_float(rng, -20, 20), b = random_float(rng, -20, 20);
    const bool cancel = n % 3 == 0;
    const float c = cancel ? -float(double(a) * double(b)) * (1.0f + random_float(rng, -30, -2))
                           : random_float(rng, -40, 40);
    const double exact_sum = double(a) * double(b) + double(c);
    if (!normal_result(exact_sum)) continue;
    const float r = soft_fma(a, b, c), f = fused(a, b, c);
    const double size = std::fabs(double(a) * double(b)) + std::fabs(double(c));
    const double err = std::fabs(double(r) - exact_sum);
    ASSERT_LE(err, std::ldexp(size, -27) + std::ldexp(std::fabs(exact_sum), -24)) << a << " " << b << " " << c;
    if (cancel || (a * b < 0) != (c < 0)) {  // opposite signs: the sum may cancel
      worst_cancel = std::max(worst_cancel, err / std::ldexp(size, -24));
      worst_cancel_ieee = std::max(worst_cancel_ieee, std::fabs(double(a * b + c) - exact_sum) / std::ldexp(size, -24));
      continue;
    }
    const int64_t d = ulp_distance(r, f);  // same signs: no cancellation, within 1 ulp
    ASSERT_LE(d, 1) << a << " " << b << " " << c;
    worst_ulp = std::max(worst_ulp, d);
    worst_ulp_ieee = std::max(worst_ulp_ieee, ulp_distance(a * b + c, f));
    exact += d == 0;
    ++total;
  }
  std::printf("soft_fma vs the fused result, same signs: %d of %d equal, max %lld ulp (IEEE multiply then add: max %lld ulp); "
              "opposite signs max error %.3f of (|ab| + |c|) 2^-24 (IEEE: %.3f)\n",
              exact, total, static_cast<long long>(worst_ulp), static_cast<long long>(worst_ulp_ieee), worst_cancel,
              worst_cancel_ieee);
}

TEST(DeviceFloat, EdgeValues) {
  const float inf = std::numeric_limits<float>::infinity();
  const float big = std::numeric_limits<float>::max();
  const float tiny = std::numeric_limits<float>::min();
  // Overflow is an infinity, so the filter's finiteness checks still see it.
  EXPECT_EQ(soft_fma(big, 2.0f, 0.0f), inf);
  EXPECT_EQ(soft_fma(-big, 2.0f, 0.0f), -inf);
  EXPECT_EQ(soft_fma(big, 1.0f, big), inf);
  EXPECT_EQ(soft_fma(big, 1.0f, 0.0f), big);
  // Infinite and NaN inputs follow IEEE.
  EXPECT_EQ(soft_fma(inf, 2.0f, 1.0f), inf);
  EXPECT_EQ(soft_fma(1.0f, 2.0f, -inf), -inf);
  EXPECT_TRUE(std::isnan(soft_fma(inf, 0.0f, 1.0f)));
  EXPECT_TRUE(std::isnan(soft_fma(std::nanf(""), 1.0f, 1.0f)));
  EXPECT_TRUE(std::isnan(soft_fma(1.0f, 1.0f, std::nanf(""))));
  // Zeros and exact cancellation.
  EXPECT_EQ(soft_fma(0.0f, 3.0f, 2.5f), 2.5f);
  EXPECT_EQ(soft_fma(3.0f, 0.0f, -2.5f), -2.5f);
  EXPECT_EQ(soft_fma(0.0f, 3.0f, 0.0f), 0.0f);
  EXPECT_EQ(soft_fma(2.0f, 3.0f, -6.0f), 0.0f);
  EXPECT_EQ(soft_fma(1.5f, 2.0f, 0.0f), 3.0f);
  EXPECT_EQ(soft_fma(-1.5f, 2.0f, 1.0f), -2.0f);
  // Below the normal range: flushed to zero (denormal inputs count as zero).
  EXPECT_EQ(soft_fma(tiny, 0.5f, 0.0f), 0.0f);
  EXPECT_EQ(soft_fma(tiny * 0.25f, 4.0f, 1.0f), 1.0f);
  EXPECT_EQ(soft_fma(tiny, 1.0f, -std::nextafter(tiny, 1.0f)), 0.0f);
  // Ties round to even.
  EXPECT_EQ(soft_fma(1.0f, 1.0f, std::ldexp(1.0f, -24)), 1.0f);
  EXPECT_EQ(soft_fma(1.0f, 1.0f, std::ldexp(3.0f, -24)), 1.0f + std::ldexp(1.0f, -22));
  EXPECT_EQ(soft_fma(std::nextafter(1.0f, 2.0f), 1.0f, std::ldexp(1.0f, -24)), 1.0f + std::ldexp(1.0f, -22));
}
