#include "footnav/report/decimate.hpp"

#include <cmath>
#include <utility>

namespace footnav::report {

namespace {

double dist_to_segment(const Point3& p, const Point3& a, const Point3& b) {
  const double abx = b.x - a.x, aby = b.y - a.y, abz = b.z - a.z;
  const double apx = p.x - a.x, apy = p.y - a.y, apz = p.z - a.z;
  const double len2 = abx * abx + aby * aby + abz * abz;
  double u = len2 > 0 ? (apx * abx + apy * aby + apz * abz) / len2 : 0;
  u = u < 0 ? 0 : (u > 1 ? 1 : u);
  const double dx = apx - u * abx, dy = apy - u * aby, dz = apz - u * abz;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

bool finite(const Point3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::vector<size_t> decimate_polyline(const std::vector<Point3>& points, double tolerance) {
  // First pass: finite points at least tolerance / 2 from the last one kept (a foot at rest
  // repeats the same point for seconds), then RDP on what is left.
  std::vector<size_t> idx;
  idx.reserve(points.size());
  size_t last_finite = points.size();
  for (size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i])) continue;
    last_finite = i;
    if (!idx.empty()) {
      const Point3& a = points[idx.back()];
      const double dx = points[i].x - a.x, dy = points[i].y - a.y, dz = points[i].z - a.z;
      if (std::sqrt(dx * dx + dy * dy + dz * dz) < tolerance / 2) continue;
    }
    idx.push_back(i);
  }
  if (last_finite < points.size() && !idx.empty() && idx.back() != last_finite)
    idx.push_back(last_finite);
  if (idx.size() <= 2) return idx;
  std::vector<char> keep(idx.size(), 0);
  keep.front() = keep.back() = 1;
  // An explicit stack: recursion depth could reach the point count on a spiral.
  std::vector<std::pair<size_t, size_t>> stack{{0, idx.size() - 1}};
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    if (hi <= lo + 1) continue;
    double worst = -1;
    size_t worst_k = lo;
    for (size_t k = lo + 1; k < hi; ++k) {
      const double d = dist_to_segment(points[idx[k]], points[idx[lo]], points[idx[hi]]);
      if (d > worst) {
        worst = d;
        worst_k = k;
      }
    }
    if (worst > tolerance) {
      keep[worst_k] = 1;
      stack.push_back({lo, worst_k});
      stack.push_back({worst_k, hi});
    }
  }
  std::vector<size_t> out;
  for (size_t k = 0; k < idx.size(); ++k)
    if (keep[k]) out.push_back(idx[k]);
  return out;
}

std::vector<size_t> decimate_polyline(const std::vector<Point2>& points, double tolerance) {
  std::vector<Point3> p3;
  p3.reserve(points.size());
  for (const Point2& p : points) p3.push_back({p.x, p.y, 0});
  return decimate_polyline(p3, tolerance);
}

std::vector<size_t> min_max_buckets(const std::vector<double>& t, const std::vector<double>& values,
                                    size_t buckets) {
  std::vector<size_t> out;
  const size_t n = std::min(t.size(), values.size());
  if (n == 0) return out;
  if (buckets == 0 || n <= 2 * buckets) {
    for (size_t i = 0; i < n; ++i)
      if (std::isfinite(values[i])) out.push_back(i);
    return out;
  }
  const double t0 = t.front(), span = t[n - 1] - t0;
  size_t i = 0;
  for (size_t b = 0; b < buckets && i < n; ++b) {
    const double t_end = b + 1 == buckets ? INFINITY : t0 + span * double(b + 1) / double(buckets);
    size_t lo = n, hi = n;
    for (; i < n && t[i] < t_end; ++i) {
      if (!std::isfinite(values[i])) continue;
      if (lo == n || values[i] < values[lo]) lo = i;
      if (hi == n || values[i] > values[hi]) hi = i;
    }
    if (lo == n) continue;
    if (lo == hi) {
      out.push_back(lo);
    } else {
      out.push_back(std::min(lo, hi));
      out.push_back(std::max(lo, hi));
    }
  }
  return out;
}

}  // namespace footnav::report
