// Properties of the alignments: exact recovery of a known rigid motion, invariance to noise-free
// reordering, and the pyshoe heading rule on a hand-made case.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "footnav/core/math/conventions.hpp"
#include "footnav/eval/alignment.hpp"

namespace footnav::eval {
namespace {

using core::Vec3;

std::vector<Vec3> random_walk(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> d(0.0, 0.5);
  std::vector<Vec3> p(n);
  for (std::size_t k = 1; k < n; ++k) p[k] = p[k - 1] + Vec3{d(rng) + 0.3, d(rng), 0.1 * d(rng)};
  return p;
}

TEST(FitYawTranslation, RecoversAKnownMotion) {
  for (double yaw : {0.0, 0.3, -2.0, 3.1}) {
    const std::vector<Vec3> src = random_walk(50, 7);
    YawTranslation truth{yaw, {1.5, -2.0, 0.25}};
    std::vector<Vec3> dst;
    for (const Vec3& p : src) dst.push_back(truth.apply(p));
    const YawTranslation fit = fit_yaw_translation(src, dst);
    EXPECT_NEAR(core::wrap_angle(fit.yaw_rad - yaw), 0.0, 1e-9);
    for (std::size_t k = 0; k < src.size(); ++k) {
      const Vec3 e = fit.apply(src[k]) - dst[k];
      EXPECT_LT(e.norm(), 1e-9);
    }
  }
}

TEST(FitYawTranslation, IgnoresNonFinitePairsAndHandlesEmpty) {
  std::vector<Vec3> src = random_walk(20, 3);
  std::vector<Vec3> dst = src;
  dst[5] = {NAN, 0, 0};
  const YawTranslation fit = fit_yaw_translation(src, dst);
  EXPECT_NEAR(fit.yaw_rad, 0.0, 1e-12);
  EXPECT_LT(fit.translation.norm(), 1e-12);
  const YawTranslation none = fit_yaw_translation({}, {});
  EXPECT_EQ(none.yaw_rad, 0.0);
}

TEST(PyshoeHeadingAlignment, UsesTheSampleBeforeTheFirstBeyondTheDistance) {
  // pyshoe's index: the first j whose next sample is 0.8 m out (here sample 2 at 0.9 m), so
  // sample j = 1. The estimate walks east, the truth's sample 1 is north: +90 deg.
  const std::vector<Vec3> est{{0, 0, 0}, {0.5, 0, 0}, {0.9, 0, 0}, {2, 0, 0}};
  const std::vector<Vec3> gt{{0, 0, 0}, {0, 0.5, 0}, {0.6, 0.6, 0}, {1.5, 1.5, 0}};
  const std::vector<Vec3> out = pyshoe_heading_alignment(est, gt, 0.8);
  ASSERT_EQ(out.size(), est.size());
  EXPECT_NEAR(out[3].x, 0.0, 1e-12);
  EXPECT_NEAR(out[3].y, 2.0, 1e-12);
}

TEST(PyshoeHeadingAlignment, AnEstimateThatNeverGetsFarAlignsOnSample300) {
  // A foot moving where it stands: never 0.8 m out. pyshoe aligns on sample 300 then.
  std::vector<Vec3> est(400), gt(400);
  for (size_t k = 0; k < est.size(); ++k) {
    const double r = 0.001 * double(k);
    est[k] = {r, 0, 0};             // east
    gt[k] = {0, k == 300 ? r : 0, 0};  // the truth's sample 300 is north
  }
  const std::vector<Vec3> out = pyshoe_heading_alignment(est, gt, 0.8);
  EXPECT_NEAR(out[399].x, 0.0, 1e-12);
  EXPECT_NEAR(out[399].y, 0.399, 1e-12);
  // A shorter walk falls back to its last sample.
  const std::vector<Vec3> e2{{0, 0, 0}, {0.1, 0.2, 0}}, g2{{0, 0, 0}, {-0.1, 0.2, 0}};
  const std::vector<Vec3> o2 = pyshoe_heading_alignment(e2, g2, 0.8);
  EXPECT_NEAR(o2[1].x, -0.1, 1e-12);
  EXPECT_NEAR(o2[1].y, 0.2, 1e-12);
}

}  // namespace
}  // namespace footnav::eval
