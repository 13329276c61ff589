// Angles for plotting: a heading wraps at +-180 deg, which draws as a vertical jump across
// the whole plot each time the walker faces west. Unwrapped, a turn is a continuous line.
#pragma once

#include <vector>

namespace footnav::report {

/// The angles (degrees) with multiples of 360 added so that no step between consecutive finite
/// values exceeds 180; a run of non-finite values is skipped (and kept non-finite), the next
/// finite value continuing from the last one before it.
std::vector<double> unwrap_degrees(const std::vector<double>& deg);

/// `deg` shifted by the multiple of 360 that brings its first finite value, where `reference`
/// is finite too, within 180 of the reference: two unwrapped series of the same heading then
/// start on the same branch.
std::vector<double> on_branch_of(const std::vector<double>& deg, const std::vector<double>& reference);

}  // namespace footnav::report
