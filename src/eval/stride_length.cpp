#include "footnav/eval/stride_length.hpp"

#include <cmath>

namespace footnav::eval {

std::vector<StrideLength> stride_lengths(const std::vector<core::StepEvent>& steps) {
  std::vector<StrideLength> out;
  out.reserve(steps.size());
  for (const core::StepEvent& s : steps) {
    out.push_back({s.t_start_s, s.t_end_s,
                   std::hypot(double(s.p_end_w.x - s.p_start_w.x), double(s.p_end_w.y - s.p_start_w.y))});
  }
  return out;
}

}  // namespace footnav::eval
