// Stride-length matching and errors on synthetic strides whose answers are known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "footnav/eval/stride_length_metrics.hpp"

namespace footnav::eval {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

StrideLength stride(double from_s, double to_s, double length_m = 1.0) { return {from_s, to_s, length_m}; }

TEST(StrideLengthOfSteps, HorizontalDisplacementOfEachStep) {
  core::StepEvent a;
  a.t_start_s = 1.0;
  a.t_end_s = 1.5;
  a.p_start_w = {1, 1, 0};
  a.p_end_w = {4, 5, 0.3};  // the climb does not count
  const std::vector<StrideLength> s = stride_lengths({a});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].t_start_s, 1.0);
  EXPECT_DOUBLE_EQ(s[0].t_end_s, 1.5);
  EXPECT_NEAR(s[0].length_m, 5.0, 1e-12);
}

TEST(StrideMatchByOverlap, EachTrueStrideToItsSwing) {
  // True strides mid-stance to mid-stance, detected swings inside them, one extra swing at the end.
  const std::vector<StrideLength> truth = {stride(0.0, 1.0), stride(1.0, 2.0), stride(2.0, 3.0)};
  const std::vector<StrideLength> detected = {stride(0.3, 0.8), stride(1.3, 1.8), stride(2.3, 2.8),
                                              stride(3.3, 3.8)};
  const auto m = match_strides_by_overlap(detected, truth);
  ASSERT_EQ(m.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(m[k].truth, k);
    EXPECT_EQ(m[k].detected, k);
  }
}

TEST(StrideMatchByOverlap, OneToOneLargestOverlapFirst) {
  // One detected stride overlaps both true strides, B more: B takes it and A stays unmatched,
  // although A comes first in time.
  const std::vector<StrideLength> truth = {stride(0.0, 1.0), stride(0.5, 2.0)};
  const std::vector<StrideLength> detected = {stride(0.4, 1.4)};
  const auto m = match_strides_by_overlap(detected, truth);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].truth, 1u);
  EXPECT_EQ(m[0].detected, 0u);
}

TEST(StrideMatchByOverlap, GrazingStrideDoesNotStealTheMatch) {
  const std::vector<StrideLength> truth = {stride(0.0, 1.0), stride(0.9, 2.0)};
  const std::vector<StrideLength> detected = {stride(0.2, 0.95), stride(1.0, 1.9)};
  const auto m = match_strides_by_overlap(detected, truth);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].detected, 0u);
  EXPECT_EQ(m[1].detected, 1u);
}

TEST(StrideMatchByOverlap, TouchingOrUntimedStridesNeverMatch) {
  const std::vector<StrideLength> truth = {stride(0.0, 1.0), stride(kNan, kNan)};
  const std::vector<StrideLength> detected = {stride(1.0, 2.0), stride(kNan, 0.5)};
  EXPECT_TRUE(match_strides_by_overlap(detected, truth).empty());
  EXPECT_TRUE(match_strides_by_overlap({}, truth).empty());
}

TEST(StrideMatchByNumber, TrueStrideKIsTheKthDetected) {
  const auto m = match_strides_by_number(5, {1, 2, 5, 0, 6}, 5);
  ASSERT_EQ(m.size(), 3u);  // 0 and 6 name no stride of five
  EXPECT_EQ(m[0].detected, 0u);
  EXPECT_EQ(m[0].truth, 0u);
  EXPECT_EQ(m[1].detected, 1u);
  EXPECT_EQ(m[2].detected, 4u);
  EXPECT_EQ(m[2].truth, 2u);
}

TEST(StrideMatchByNumber, NothingWhenTheCountIsWrong) {
  EXPECT_TRUE(match_strides_by_number(4, {1, 2, 3}, 5).empty());
  EXPECT_TRUE(match_strides_by_number(6, {1, 2, 3}, 5).empty());
}

TEST(StrideLengthMetrics, MeanAbsoluteErrorAndPercent) {
  const std::vector<StrideLength> truth = {stride(0, 1, 1.0), stride(1, 2, 1.4), stride(2, 3, 1.2)};
  const std::vector<StrideLength> detected = {stride(0, 1, 1.1), stride(1, 2, 1.2), stride(2, 3, 1.2)};
  const StrideLengthMetrics m = stride_length_metrics(detected, truth, {{0, 0}, {1, 1}, {2, 2}});
  EXPECT_EQ(m.matched, 3u);
  EXPECT_NEAR(m.mae_m, (0.1 + 0.2 + 0.0) / 3, 1e-12);
  EXPECT_NEAR(m.mae_pct, 100 * 0.1 / 1.2, 1e-9);  // the mean true length is 1.2 m
}

TEST(StrideLengthMetrics, OnlyTheMatchesCount) {
  // The unmatched true stride (2.0 m) changes neither the error nor the mean true length.
  const std::vector<StrideLength> truth = {stride(0, 1, 1.0), stride(1, 2, 2.0)};
  const std::vector<StrideLength> detected = {stride(0, 1, 0.9)};
  const StrideLengthMetrics m = stride_length_metrics(detected, truth, {{0, 0}});
  EXPECT_EQ(m.matched, 1u);
  EXPECT_NEAR(m.mae_m, 0.1, 1e-12);
  EXPECT_NEAR(m.mae_pct, 10.0, 1e-9);
}

TEST(StrideLengthMetrics, NonFiniteLengthsAndNoMatchesGiveNan) {
  const std::vector<StrideLength> truth = {stride(0, 1, kNan), stride(1, 2, 1.0)};
  const std::vector<StrideLength> detected = {stride(0, 1, 1.0), stride(1, 2, 1.3)};
  const StrideLengthMetrics one = stride_length_metrics(detected, truth, {{0, 0}, {1, 1}});
  EXPECT_EQ(one.matched, 1u);
  EXPECT_NEAR(one.mae_m, 0.3, 1e-12);
  const StrideLengthMetrics none = stride_length_metrics(detected, truth, {});
  EXPECT_EQ(none.matched, 0u);
  EXPECT_TRUE(std::isnan(none.mae_m));
  EXPECT_TRUE(std::isnan(none.mae_pct));
}

TEST(StrideLengthMetrics, NamesInReportOrder) {
  const MetricList l = to_metric_list(StrideLengthMetrics{0.05, 4.0, 12});
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].first, "stride_length_mae_m");
  EXPECT_EQ(l[1].first, "stride_length_mae_pct");
  EXPECT_EQ(l[2].first, "stride_length_matched");
  EXPECT_EQ(l[2].second, 12.0);
}

}  // namespace
}  // namespace footnav::eval
