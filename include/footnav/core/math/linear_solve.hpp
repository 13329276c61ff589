// Small dense linear systems of the core's least-squares fits (normal equations).
#pragma once

#include <cmath>

namespace footnav::core {

/// Solves the n x n system a x = b in place by Gaussian elimination with partial pivoting;
/// false when a pivot is below 1e-12 (singular or nearly so for normalised equations). T is
/// double for the ellipsoid's badly scaled quadric, the core's real elsewhere.
template <int N, class T>
bool solve_linear(T a[N][N], T b[N], T x[N]) {
  for (int col = 0; col < N; ++col) {
    int piv = col;
    for (int r = col + 1; r < N; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[piv][col])) piv = r;
    if (!(std::fabs(a[piv][col]) > T(1e-12))) return false;
    if (piv != col) {
      for (int k = 0; k < N; ++k) {
        const T t = a[col][k]; a[col][k] = a[piv][k]; a[piv][k] = t;
      }
      const T t = b[col]; b[col] = b[piv]; b[piv] = t;
    }
    for (int r = col + 1; r < N; ++r) {
      const T f = a[r][col] / a[col][col];
      for (int k = col; k < N; ++k) a[r][k] -= f * a[col][k];
      b[r] -= f * b[col];
    }
  }
  for (int r = N - 1; r >= 0; --r) {
    T s = b[r];
    for (int k = r + 1; k < N; ++k) s -= a[r][k] * x[k];
    x[r] = s / a[r][r];
  }
  return true;
}

}  // namespace footnav::core
