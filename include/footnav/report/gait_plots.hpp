// The plots of the report's gait section, from the strides of pipeline::track with
// TrackOptions::gait: a stride parameter against time, the stance and swing of each stride, and
// a parameter's histogram. Each function returns one <svg> element (class "plot"); values are
// SI in the data and shown in the units of stride_display.hpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "footnav/core/gait/gait_analyzer.hpp"

namespace footnav::report {

/// The value named `name` (core::visit_stride's names) of every stride, in order; NaN where the
/// stride has none.
std::vector<double> stride_values(const std::vector<core::MeasuredStride>& strides, std::string_view name);

/// One parameter against time (s since `t0_s`, at each stride's initial contact): a line through
/// the strides of each bout and a dot per stride (class "stride-points"; min and max per pixel
/// column when there are more strides than columns).
std::string stride_parameter_svg(const std::vector<core::MeasuredStride>& strides, std::string_view name,
                                 double t0_s, double width_px, double height_px, const std::string& id);

/// Per stride one bar of its stride time against the stride number: stance below (class
/// "stance-bar"), swing above ("swing-bar"). The first stride of a bout has no stance time
/// (no initial contact before it): only its swing is drawn.
std::string stance_swing_svg(const std::vector<core::MeasuredStride>& strides, double width_px,
                             double height_px, const std::string& id);

/// Histogram of one parameter over the strides that have it: bins of a round width, each a
/// <rect class="bin" data-count="k">.
std::string stride_histogram_svg(const std::vector<core::MeasuredStride>& strides, std::string_view name,
                                 double width_px, double height_px, const std::string& id);

}  // namespace footnav::report
