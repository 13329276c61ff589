#include "footnav/eval/stride_length_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::eval {

std::vector<StrideMatch> match_strides_by_overlap(const std::vector<StrideLength>& detected,
                                                  const std::vector<StrideLength>& truth) {
  struct Candidate {
    double overlap_s;
    StrideMatch match;
  };
  // std::min and std::max would drop a NaN argument: an untimed stride must be left out first.
  auto timed = [](const StrideLength& s) { return std::isfinite(s.t_start_s) && std::isfinite(s.t_end_s); };
  std::vector<Candidate> candidates;
  for (std::size_t j = 0; j < truth.size(); ++j) {
    if (!timed(truth[j])) continue;
    for (std::size_t i = 0; i < detected.size(); ++i) {
      if (!timed(detected[i])) continue;
      const double overlap_s = std::min(truth[j].t_end_s, detected[i].t_end_s) -
                               std::max(truth[j].t_start_s, detected[i].t_start_s);
      if (overlap_s > 0) candidates.push_back({overlap_s, {i, j}});
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.overlap_s > b.overlap_s;  // stable: equal overlaps stay in (truth, detected) order
  });
  std::vector<bool> detected_used(detected.size(), false), truth_used(truth.size(), false);
  std::vector<StrideMatch> out;
  for (const Candidate& c : candidates) {
    if (detected_used[c.match.detected] || truth_used[c.match.truth]) continue;
    detected_used[c.match.detected] = truth_used[c.match.truth] = true;
    out.push_back(c.match);
  }
  std::sort(out.begin(), out.end(), [](const StrideMatch& a, const StrideMatch& b) { return a.truth < b.truth; });
  return out;
}

std::vector<StrideMatch> match_strides_by_number(std::size_t detected_count,
                                                 const std::vector<uint32_t>& true_numbers,
                                                 uint32_t strides_true) {
  std::vector<StrideMatch> out;
  if (detected_count != strides_true) return out;
  for (std::size_t j = 0; j < true_numbers.size(); ++j) {
    const uint32_t k = true_numbers[j];
    if (k >= 1 && k <= detected_count) out.push_back({std::size_t(k - 1), j});
  }
  return out;
}

StrideLengthMetrics stride_length_metrics(const std::vector<StrideLength>& detected,
                                          const std::vector<StrideLength>& truth,
                                          const std::vector<StrideMatch>& matches) {
  StrideLengthMetrics m;
  double sum_abs_m = 0, sum_true_m = 0;
  for (const StrideMatch& k : matches) {
    if (k.detected >= detected.size() || k.truth >= truth.size()) continue;
    const double d = detected[k.detected].length_m, t = truth[k.truth].length_m;
    if (!std::isfinite(d) || !std::isfinite(t)) continue;
    sum_abs_m += std::abs(d - t);
    sum_true_m += t;
    ++m.matched;
  }
  if (m.matched == 0) return m;
  m.mae_m = sum_abs_m / double(m.matched);
  const double mean_true_m = sum_true_m / double(m.matched);
  if (mean_true_m > 0) m.mae_pct = 100.0 * m.mae_m / mean_true_m;
  return m;
}

MetricList to_metric_list(const StrideLengthMetrics& m) {
  return {{"stride_length_mae_m", m.mae_m},
          {"stride_length_mae_pct", m.mae_pct},
          {"stride_length_matched", double(m.matched)}};
}

}  // namespace footnav::eval
