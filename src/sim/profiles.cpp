#include "motion.hpp"

namespace footnav::sim::detail {

Jet smooth_step(const Jet& t, double a, double b) {
  if (t.v <= a) return Jet{0};
  if (t.v >= b) return Jet{1};
  const Jet u = (t - Jet{a}) * Jet{1.0 / (b - a)};
  const Jet u2 = u * u;
  return u2 * u2 * (Jet{35} + u * (Jet{-84} + u * (Jet{70} + u * Jet{-20})));
}

}  // namespace footnav::sim::detail
