#include "motion.hpp"

namespace footnav::sim::detail {

Jet smooth_step(const Jet& t, double a, double b) {
  if (t.v <= a) return Jet{0};
  if (t.v >= b) return Jet{1};
  const Jet u = (t - Jet{a}) * Jet{1.0 / (b - a)};
  const Jet u3 = u * u * u;
  return u3 * (Jet{10} + u * (Jet{-15} + u * Jet{6}));
}

}  // namespace footnav::sim::detail
