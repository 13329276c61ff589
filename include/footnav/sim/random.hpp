// Deterministic random numbers: std::mt19937_64 (its output sequence is fixed by the C++
// standard) with our own uniform and Box-Muller normal draws, because the standard library's
// distributions differ between implementations.
#pragma once

#include <cstdint>
#include <random>

namespace footnav::sim {

class Rng {
 public:
  /// stream separates the draws of different error sources, so that switching one source
  /// off leaves the draws of the others unchanged.
  explicit Rng(uint64_t seed, uint64_t stream = 0);

  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double normal();
  /// +1 or -1 with equal chance.
  double sign() { return uniform() < 0.5 ? -1.0 : 1.0; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace footnav::sim
