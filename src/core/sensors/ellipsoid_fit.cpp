#include "footnav/core/sensors/ellipsoid_fit.hpp"

#include <cmath>

#include "footnav/core/math/linear_solve.hpp"

namespace footnav::core {

namespace {

/// Eigen-decomposition of a symmetric 3x3 matrix by Jacobi rotations: a = V diag(d) V^T.
void symmetric_eigen(const double a_in[3][3], double d[3], double v[3][3]) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a[i][j] = a_in[i][j];
      v[i][j] = i == j ? 1 : 0;
    }
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    if (off < 1e-30) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (std::fabs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a <- J^T a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (int i = 0; i < 3; ++i) d[i] = a[i][i];
}

}  // namespace

void EllipsoidFit::reset() { *this = EllipsoidFit{}; }

void EllipsoidFit::update(const Vec3& m) {
  if (!m.is_finite()) return;
  if (n_ == 0) {
    const double norm = std::sqrt(double(m.squared_norm()));
    if (!(norm > 0)) return;
    scale_ = 1 / norm;
  }
  const double x = m.x * scale_, y = m.y * scale_, z = m.z * scale_;
  const double row[9] = {x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, 2 * x, 2 * y, 2 * z};
  for (int i = 0; i < 9; ++i) {
    atb_[i] += row[i];
    for (int j = i; j < 9; ++j) ata_[i][j] += row[i] * row[j];
  }
  ++n_;
}

EllipsoidFitResult EllipsoidFit::solve() const {
  EllipsoidFitResult out;
  if (n_ < 9) return out;
  double a[9][9], b[9], p[9];
  for (int i = 0; i < 9; ++i) {
    b[i] = atb_[i];
    for (int j = 0; j < 9; ++j) a[i][j] = j >= i ? ata_[i][j] : ata_[j][i];
  }
  if (!solve_linear<9>(a, b, p)) return out;
  const double A[3][3] = {{p[0], p[3], p[4]}, {p[3], p[1], p[5]}, {p[4], p[5], p[2]}};
  double Am[3][3], v[3] = {p[6], p[7], p[8]}, c[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Am[i][j] = A[i][j];
  double neg_v[3] = {-v[0], -v[1], -v[2]};
  if (!solve_linear<3>(Am, neg_v, c)) return out;
  double k = 1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) k += c[i] * A[i][j] * c[j];
  if (!(k > 0)) return out;
  double Q[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[i][j] = A[i][j] / k;
  double d[3], V[3][3];
  symmetric_eigen(Q, d, V);
  if (!(d[0] > 0 && d[1] > 0 && d[2] > 0)) return out;  // not an ellipsoid
  // Back to microtesla: Q was fitted on m * scale, so the radius scales by 1 / scale.
  const double r = std::pow(d[0] * d[1] * d[2], -1.0 / 6);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double w = 0;
      for (int e = 0; e < 3; ++e) w += V[i][e] * std::sqrt(d[e]) * V[j][e];
      out.correction.m[i][j] = real(r * w);  // dimensionless: scale cancels in r * Q^(1/2)
    }
  out.centre_uT = Vec3{real(c[0] / scale_), real(c[1] / scale_), real(c[2] / scale_)};
  out.radius_uT = real(r / scale_);
  out.ok = true;
  return out;
}

}  // namespace footnav::core
