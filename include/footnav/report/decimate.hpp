// Fewer points to draw, never fewer to compute: the tracker and the metrics always see every
// sample; only what goes into an SVG or the 3D view is thinned, so that an hour of walking
// stays a few MB of HTML.
//
// - decimate_polyline: Ramer-Douglas-Peucker (Ramer 1972, Douglas & Peucker 1973), iterative,
//   keeping the first and last point; the tolerance is in the units of the points (px or m).
// - min_max_buckets: for time series, the smallest and largest value in each of `buckets`
//   equal time bins, in time order, so that peaks survive (what a screen column would show).
#pragma once

#include <cstddef>
#include <vector>

#include "footnav/report/svg.hpp"

namespace footnav::report {

/// Indices of the points kept, increasing. Non-finite points are dropped.
std::vector<size_t> decimate_polyline(const std::vector<Point2>& points, double tolerance);

/// The same in 3D (distance to the chord in 3D), for the 3D view.
struct Point3 {
  double x = 0, y = 0, z = 0;
};
std::vector<size_t> decimate_polyline(const std::vector<Point3>& points, double tolerance);

/// Indices (increasing) of the min and max of `values` in each time bin of [t.front, t.back].
/// Series shorter than 2 * buckets are returned whole. Non-finite values are skipped.
std::vector<size_t> min_max_buckets(const std::vector<double>& t, const std::vector<double>& values,
                                    size_t buckets);

}  // namespace footnav::report
