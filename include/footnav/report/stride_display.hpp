// How the report shows a stride figure: its label, the unit on the page and the factor from the
// SI value (m, s, rad, fraction) to it. The data stay SI; only the page shows cm, deg and %.
#pragma once

#include <string_view>

namespace footnav::report {

struct StrideDisplay {
  std::string_view name;   ///< as core::visit_stride names it
  std::string_view label;  ///< e.g. "max lift"
  std::string_view unit;   ///< e.g. "cm"
  double scale = 1;        ///< shown value = SI value * scale
  int digits = 2;          ///< decimals shown
};

/// The display of a visit_stride name; an unknown name is shown as it is, in SI.
StrideDisplay stride_display(std::string_view name);

}  // namespace footnav::report
