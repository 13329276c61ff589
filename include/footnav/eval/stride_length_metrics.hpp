// Stride lengths against true ones: which detected stride is which true stride, and the mean
// absolute error of the matched lengths. A horizontal length does not depend on the heading, so
// no alignment of the two frames is needed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "footnav/eval/metrics.hpp"
#include "footnav/eval/stride_length.hpp"

namespace footnav::eval {

/// A detected stride (index into the detected list) paired with a true one (index into the truth).
struct StrideMatch {
  std::size_t detected = 0;
  std::size_t truth = 0;
};

/// Matching by time: each true stride goes to the detected stride whose interval overlaps it the
/// most, one to one. Pairs are taken greedily from the largest overlap down (ties: the earlier
/// true stride, then the earlier detected one), so a true stride that only grazes a detected
/// stride does not take it from the true stride that contains it. Intervals that do not overlap
/// (overlap <= 0) or are not finite never match. Returned in the order of the true strides.
std::vector<StrideMatch> match_strides_by_overlap(const std::vector<StrideLength>& detected,
                                                  const std::vector<StrideLength>& truth);

/// Matching by stride number, for truths without times (measured footprints): true stride
/// `true_numbers[j]` = k is the k-th stride of the walk (1-based) and goes to detected stride
/// k - 1 (0-based, in time order). The numbering only holds when no stride was missed or added,
/// so nothing matches unless detected_count == strides_true.
std::vector<StrideMatch> match_strides_by_number(std::size_t detected_count,
                                                 const std::vector<uint32_t>& true_numbers,
                                                 uint32_t strides_true);

struct StrideLengthMetrics {
  double mae_m = std::numeric_limits<double>::quiet_NaN();    ///< m, mean |detected - true| over the matches
  double mae_pct = std::numeric_limits<double>::quiet_NaN();  ///< 100 * mae_m / the matched true strides' mean length
  uint32_t matched = 0;  ///< matches with both lengths finite
};

/// The errors of `matches`; a match whose detected or true length is not finite is left out.
/// NaN (and matched 0) when none is left; mae_pct is NaN when the mean true length is 0.
StrideLengthMetrics stride_length_metrics(const std::vector<StrideLength>& detected,
                                          const std::vector<StrideLength>& truth,
                                          const std::vector<StrideMatch>& matches);

/// stride_length_mae_m, stride_length_mae_pct, stride_length_matched.
MetricList to_metric_list(const StrideLengthMetrics& m);

}  // namespace footnav::eval
