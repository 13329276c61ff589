#include "footnav/eval/stride_length_truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "footnav/eval/gait_event_truth.hpp"

namespace footnav::eval {

namespace {

double horizontal_distance_m(const core::Vec3& a, const core::Vec3& b) {
  return std::hypot(double(b.x - a.x), double(b.y - a.y));
}

double capture_period_s(const Trajectory& foot) { return median_period_s(foot.t_s, [](double t) { return t; }); }

/// The positions with every run held longer than max_repeats (the capture over a gap) missing.
std::vector<core::Vec3> without_held_runs(const Trajectory& foot, std::size_t n, int max_repeats) {
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  std::vector<core::Vec3> p(foot.p_w.begin(), foot.p_w.begin() + std::ptrdiff_t(n));
  std::size_t from = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const core::Vec3 &a = foot.p_w[k < n ? k : from], &b = foot.p_w[from];
    if (k < n && a.x == b.x && a.y == b.y && a.z == b.z) continue;
    if (k - from > std::size_t(max_repeats) + 1)
      for (std::size_t j = from; j < k; ++j) p[j] = {kNan, kNan, kNan};
    from = k;
  }
  return p;
}

/// The samples' positions with held runs missing, and the stretches [first, last] missing time
/// of at least min_still_s: long enough to hide a stance.
struct CapturedPositions {
  std::vector<core::Vec3> p_w;
  std::vector<std::pair<double, double>> gaps_s;
};

CapturedPositions captured_positions(const Trajectory& foot, std::size_t n, const MocapStanceSettings& settings,
                                     double period_s) {
  CapturedPositions c{without_held_runs(foot, n, settings.max_repeats), {}};
  for (std::size_t k = 0; k < n;) {
    if (c.p_w[k].is_finite()) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < n && !c.p_w[end].is_finite()) ++end;
    if (foot.t_s[end - 1] - foot.t_s[k] + period_s >= settings.min_still_s) c.gaps_s.emplace_back(foot.t_s[k], foot.t_s[end - 1]);
    k = end;
  }
  return c;
}

std::vector<std::pair<double, double>> stances_of(const Trajectory& foot, const std::vector<core::Vec3>& p_w,
                                                  const MocapStanceSettings& settings, double period_s) {
  std::vector<std::pair<double, double>> runs;
  const std::size_t n = p_w.size();
  if (n < 3 || !(period_s > 0)) return runs;
  const std::size_t h = std::max<std::size_t>(1, std::size_t(std::lround(settings.window_s / 2 / period_s)));
  for (std::size_t k = h; k + h < n; ++k) {
    const core::Vec3& a = p_w[k - h];
    const core::Vec3& b = p_w[k + h];
    const double span_s = foot.t_s[k + h] - foot.t_s[k - h];
    const bool still = a.is_finite() && b.is_finite() && span_s > 0 &&
                       double((b - a).norm()) / span_s < settings.max_speed_mps;
    if (!still) continue;
    const double t = foot.t_s[k];
    // A still sample within max_gap_s of the current stance extends it (noise, a capture gap).
    if (!runs.empty() && t - runs.back().second <= settings.max_gap_s) runs.back().second = t;
    else runs.emplace_back(t, t);
  }
  runs.erase(std::remove_if(runs.begin(), runs.end(),
                            [&](const auto& r) { return r.second - r.first < settings.min_still_s; }),
             runs.end());
  return runs;
}

}  // namespace

std::vector<std::pair<double, double>> mocap_stances(const Trajectory& foot, const MocapStanceSettings& settings) {
  const std::size_t n = std::min(foot.t_s.size(), foot.p_w.size());
  return stances_of(foot, without_held_runs(foot, n, settings.max_repeats), settings, capture_period_s(foot));
}

std::vector<StrideLength> strides_between_stances(const Trajectory& foot, const MocapStanceSettings& settings) {
  const std::size_t n = std::min(foot.t_s.size(), foot.p_w.size());
  const double period_s = capture_period_s(foot);
  const CapturedPositions captured = captured_positions(foot, n, settings, period_s);
  const std::vector<std::pair<double, double>> stances = stances_of(foot, captured.p_w, settings, period_s);
  std::vector<double> mid_s;
  for (const auto& [from, to] : stances) mid_s.push_back((from + to) / 2);
  const std::vector<core::Vec3> p = interpolate_at(foot, mid_s);
  std::vector<StrideLength> out;
  for (std::size_t k = 1; k < mid_s.size(); ++k) {
    // A gap in the swing may hide a stance: that stride is not known.
    const double swing_from_s = stances[k - 1].second, swing_to_s = stances[k].first;
    const bool hidden = std::any_of(captured.gaps_s.begin(), captured.gaps_s.end(), [&](const auto& g) {
      return g.first < swing_to_s && g.second > swing_from_s;
    });
    if (!hidden) out.push_back({mid_s[k - 1], mid_s[k], horizontal_distance_m(p[k - 1], p[k])});
  }
  return out;
}

std::vector<std::pair<double, double>> consecutive_initial_contacts(const GaitEventTimes& events) {
  std::vector<std::pair<double, double>> out;
  const std::size_t n = std::min(events.ic_s.size(), events.scope_s.size());
  for (std::size_t k = 0; k + 1 < n; ++k) {
    // Both borders are the same annotated sample times the same period: exact when they touch.
    const double gap_s = events.scope_s[k + 1].first - events.scope_s[k].second;
    if (std::abs(gap_s) < 1e-9) out.emplace_back(events.ic_s[k], events.ic_s[k + 1]);
  }
  return out;
}

std::vector<StrideLength> strides_between_contacts(const Trajectory& heel,
                                                   const std::vector<std::pair<double, double>>& contacts_s) {
  std::vector<double> times;
  for (const auto& [from, to] : contacts_s) {
    times.push_back(from);
    times.push_back(to);
  }
  const std::vector<core::Vec3> p = interpolate_at(heel, times);
  std::vector<StrideLength> out;
  for (std::size_t k = 0; k < contacts_s.size(); ++k) {
    out.push_back({contacts_s[k].first, contacts_s[k].second, horizontal_distance_m(p[2 * k], p[2 * k + 1])});
  }
  return out;
}

FootprintStrides footprint_strides(const Footprints& gcp) {
  const std::size_t n = std::min({gcp.stride_numbers.size(), gcp.x_m.size(), gcp.y_m.size()});
  std::map<uint32_t, std::size_t> by_number;  // the first footprint of each stride number
  for (std::size_t i = 0; i < n; ++i) by_number.emplace(gcp.stride_numbers[i], i);
  FootprintStrides out;
  for (const auto& [k, i] : by_number) {
    if (k == 0) continue;
    const auto before = by_number.find(k - 1);
    if (before == by_number.end()) continue;
    const std::size_t j = before->second;
    // The mirror of negate_y changes no distance.
    out.strides.push_back({.length_m = std::hypot(gcp.x_m[i] - gcp.x_m[j], gcp.y_m[i] - gcp.y_m[j])});
    out.numbers.push_back(k);
  }
  return out;
}

}  // namespace footnav::eval
