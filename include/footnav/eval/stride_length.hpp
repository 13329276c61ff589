// One stride of one foot as the stride-length metric sees it: an interval and a horizontal
// length. Any source of strides (the tracker's steps, a gait event detector, a truth) is turned
// into this shape, so that the matching and the errors do not depend on where strides come from.
#pragma once

#include <limits>
#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::eval {

struct StrideLength {
  double t_start_s = std::numeric_limits<double>::quiet_NaN();  ///< s, recording's clock; NaN: untimed
  double t_end_s = std::numeric_limits<double>::quiet_NaN();    ///< s, recording's clock; NaN: untimed
  double length_m = std::numeric_limits<double>::quiet_NaN();   ///< m, horizontal displacement of the foot
};

/// The tracker's steps as strides: [t_start_s, t_end_s] (the swing) and |p_end_w - p_start_w|
/// in x-y, in step order.
std::vector<StrideLength> stride_lengths(const std::vector<core::StepEvent>& steps);

}  // namespace footnav::eval
