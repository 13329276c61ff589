#include "footnav/report/floors.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::report {

bool changes_height(const std::vector<double>& z, const FloorSettings& settings) {
  if (z.empty()) return false;
  const auto [lo, hi] = std::minmax_element(z.begin(), z.end());
  return *hi - *lo >= settings.min_change_m;
}

std::vector<Floor> detect_floors(const std::vector<double>& t, const std::vector<double>& z,
                                 const FloorSettings& s) {
  struct Visit {
    double t0, t1, sum;
    uint32_t n;
  };
  std::vector<Visit> visits;
  const size_t n = std::min(t.size(), z.size());
  size_t i = 0;
  while (i < n) {
    size_t j = i + 1;
    while (j < n && std::abs(z[j] - z[i]) <= s.tolerance_m) ++j;
    if (j - i >= s.min_stances) {
      double sum = 0;
      for (size_t k = i; k < j; ++k) sum += z[k];
      visits.push_back({t[i], t[j - 1], sum, uint32_t(j - i)});
      i = j;
    } else {
      ++i;
    }
  }
  // Group visits by height: sort by mean, split where the gap exceeds merge_m.
  std::vector<size_t> order(visits.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto mean = [&](size_t k) { return visits[k].sum / visits[k].n; };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return mean(a) < mean(b); });
  std::vector<Floor> floors;
  double sum = 0;
  uint32_t count = 0;
  double last = -INFINITY;
  for (size_t k : order) {
    if (floors.empty() || mean(k) - last > s.merge_m) {
      if (!floors.empty()) floors.back().height_m = sum / count;
      floors.emplace_back();
      sum = 0;
      count = 0;
    }
    floors.back().visits.push_back({visits[k].t0, visits[k].t1});
    sum += visits[k].sum;
    count += visits[k].n;
    last = mean(k);
  }
  if (!floors.empty()) floors.back().height_m = sum / count;
  for (Floor& f : floors)
    std::sort(f.visits.begin(), f.visits.end(),
              [](const FloorVisit& a, const FloorVisit& b) { return a.t_start_s < b.t_start_s; });
  return floors;
}

}  // namespace footnav::report
