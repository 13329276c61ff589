// Least-squares ellipsoid fit of magnetometer readings: the full soft-iron correction that
// paper Eq. (2) aims at ("the normalised points should lie on a sphere") but, being per axis,
// cannot reach when the ellipsoid is tilted (off-diagonal soft iron, or a vertical field
// leaking into the horizontal axes). Beyond the paper; Eq. (1, 2) stay the default model of
// the paper's method.
//
// Each reading m = (x, y, z) adds a row of the quadric
//   a x^2 + b y^2 + c z^2 + 2d xy + 2e xz + 2f yz + 2g x + 2h y + 2i z = 1
// to 9x9 normal equations accumulated online (constant memory). Solving gives A (the
// quadratic form) and v; the centre is c = -A^-1 v, and (m - c)^T Q (m - c) = 1 with
// Q = A / (1 + c^T A c). The correction is W = r Q^(1/2), r = det(Q)^(-1/6) the geometric
// mean radius, so calibrated readings keep microtesla.
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

struct EllipsoidFitResult {
  bool ok = false;     ///< false: too few or degenerate readings (not an ellipsoid)
  Vec3 centre_uT;      ///< hard-iron centre c
  Mat3 correction;     ///< W: calibrated = W * (m - c)
  real radius_uT = 0;  ///< r
};

class EllipsoidFit {
 public:
  void reset();
  void update(const Vec3& mag_uT);
  uint32_t samples() const { return n_; }
  EllipsoidFitResult solve() const;

 private:
  double scale_ = 0;  ///< 1 / |first reading|: keeps the normal equations well conditioned
  double ata_[9][9] = {};
  double atb_[9] = {};
  uint32_t n_ = 0;
};

}  // namespace footnav::core
