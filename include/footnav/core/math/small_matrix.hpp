// Fixed-size dense matrices for the error-state filter: plain arrays, no heap, no library,
// so that the 15-state algebra runs unchanged on a microcontroller (real = float).
// Only what the filter needs: products, transpose, symmetrisation, a 3x3 inverse and the
// Cholesky test used by the covariance checks.
#pragma once

#include <cmath>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

template <int R, int C>
struct Matrix {
  real a[R][C] = {};

  static constexpr int rows = R;
  static constexpr int cols = C;

  static constexpr Matrix zero() { return Matrix{}; }
  static constexpr Matrix identity() {
    static_assert(R == C, "identity of a square matrix");
    Matrix m;
    for (int i = 0; i < R; ++i) m.a[i][i] = 1;
    return m;
  }

  constexpr real operator()(int i, int j) const { return a[i][j]; }
  constexpr real& operator()(int i, int j) { return a[i][j]; }

  /// The 3x3 block whose top-left element is (i0, j0).
  constexpr Mat3 block3(int i0, int j0) const {
    Mat3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m.m[i][j] = a[i0 + i][j0 + j];
    return m;
  }
  constexpr void set_block3(int i0, int j0, const Mat3& m) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i0 + i][j0 + j] = m.m[i][j];
  }

  constexpr Matrix<C, R> transposed() const {
    Matrix<C, R> t;
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) t.a[j][i] = a[i][j];
    return t;
  }

  /// (A + A^T) / 2: keeps a covariance exactly symmetric against rounding.
  constexpr void symmetrize() {
    static_assert(R == C, "symmetrize a square matrix");
    for (int i = 0; i < R; ++i)
      for (int j = i + 1; j < C; ++j) {
        const real s = (a[i][j] + a[j][i]) / 2;
        a[i][j] = a[j][i] = s;
      }
  }

  bool is_finite() const {
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j)
        if (!std::isfinite(a[i][j])) return false;
    return true;
  }
};

template <int R, int K, int C>
constexpr Matrix<R, C> operator*(const Matrix<R, K>& x, const Matrix<K, C>& y) {
  Matrix<R, C> out;
  for (int i = 0; i < R; ++i)
    for (int k = 0; k < K; ++k) {
      const real xi = x.a[i][k];
      if (xi == real(0)) continue;
      for (int j = 0; j < C; ++j) out.a[i][j] += xi * y.a[k][j];
    }
  return out;
}

template <int R, int C>
constexpr Matrix<R, C> operator+(const Matrix<R, C>& x, const Matrix<R, C>& y) {
  Matrix<R, C> out;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.a[i][j] = x.a[i][j] + y.a[i][j];
  return out;
}

template <int R, int C>
constexpr Matrix<R, C> operator-(const Matrix<R, C>& x, const Matrix<R, C>& y) {
  Matrix<R, C> out;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) out.a[i][j] = x.a[i][j] - y.a[i][j];
  return out;
}

/// Inverse of a 3x3 matrix by cofactors; false (and `out` untouched) when singular.
inline bool invert3(const Mat3& m, Mat3* out) {
  const auto& a = m.m;
  const real c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const real c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const real c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const real det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (!(std::fabs(det) > real(0)) || !std::isfinite(det)) return false;
  const real k = real(1) / det;
  Mat3 r;
  r.m[0][0] = c00 * k;
  r.m[1][0] = c01 * k;
  r.m[2][0] = c02 * k;
  r.m[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * k;
  r.m[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * k;
  r.m[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * k;
  r.m[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * k;
  r.m[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * k;
  r.m[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * k;
  *out = r;
  return true;
}

/// True when the symmetric matrix is positive definite (its Cholesky factor exists).
template <int N>
bool is_positive_definite(const Matrix<N, N>& m) {
  real l[N][N] = {};
  for (int j = 0; j < N; ++j) {
    real d = m.a[j][j];
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > real(0))) return false;
    l[j][j] = std::sqrt(d);
    for (int i = j + 1; i < N; ++i) {
      real s = m.a[i][j];
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s / l[j][j];
    }
  }
  return true;
}

}  // namespace footnav::core
