#include "footnav/report/unwrap.hpp"

#include <cmath>

namespace footnav::report {

std::vector<double> unwrap_degrees(const std::vector<double>& deg) {
  std::vector<double> out(deg.size(), NAN);
  double last = NAN, offset = 0;
  for (size_t i = 0; i < deg.size(); ++i) {
    if (!std::isfinite(deg[i])) continue;
    if (std::isfinite(last)) offset -= 360 * std::round((deg[i] + offset - last) / 360);
    out[i] = deg[i] + offset;
    last = out[i];
  }
  return out;
}

std::vector<double> on_branch_of(const std::vector<double>& deg, const std::vector<double>& reference) {
  for (size_t i = 0; i < deg.size() && i < reference.size(); ++i) {
    if (!std::isfinite(deg[i]) || !std::isfinite(reference[i])) continue;
    const double shift = -360 * std::round((deg[i] - reference[i]) / 360);
    std::vector<double> out = deg;
    for (double& v : out) v += shift;
    return out;
  }
  return deg;
}

}  // namespace footnav::report
