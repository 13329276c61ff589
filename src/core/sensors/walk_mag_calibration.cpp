// The heading's magnetometer calibration from a walk's stances (walk_mag_calibration.hpp).
#include "footnav/core/sensors/walk_mag_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/math/linear_solve.hpp"

namespace footnav::core {

void WalkMagCalibrator::reset() {
  scale_ = 0;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) ata_[i][j] = 0;
    atb_[i] = 0;
  }
  btb_ = 0;
  n_ = outliers_ = 0;
  for (uint32_t& s : sector_stances_) s = 0;
  sum_x_ = sum_y_ = sum_cos_ = sum_sin_ = 0;
  stance_n_ = 0;
  solution_ = WalkMagSolution{};
  solution_.quality.residual = real(NAN);
}

void WalkMagCalibrator::add(const Vec3& h_lev, real cos_yaw, real sin_yaw) {
  if (!h_lev.is_finite() || !std::isfinite(cos_yaw) || !std::isfinite(sin_yaw)) return;
  sum_x_ += h_lev.x;
  sum_y_ += h_lev.y;
  sum_cos_ += cos_yaw;
  sum_sin_ += sin_yaw;
  ++stance_n_;
}

const WalkMagSolution& WalkMagCalibrator::end_stance() {
  const uint32_t m = stance_n_;
  const Vec3 mean = stance_mean();
  const real yaw = std::atan2(sum_sin_, sum_cos_);
  sum_x_ = sum_y_ = sum_cos_ = sum_sin_ = 0;
  stance_n_ = 0;
  if (m == 0) return solution_;
  if (scale_ == 0) {
    const real norm = std::sqrt(mean.x * mean.x + mean.y * mean.y);
    if (!(norm > 0)) return solution_;
    scale_ = real(1) / norm;
  }
  if (solution_.solved && n_ >= settings_.gate_after_stances && solution_.quality.sectors >= settings_.min_sectors) {
    const Vec3 c = solution_.calibration.apply(mean);
    const real off = std::fabs(std::sqrt(c.x * c.x + c.y * c.y) / solution_.calibration.radius - 1);
    if (!(off <= settings_.outlier_gate)) {
      ++outliers_;
      solution_.quality.outliers = outliers_;
      return solution_;
    }
  }
  const real x = mean.x * scale_, y = mean.y * scale_;
  const real row[5] = {x * x - y * y, x * y, x, y, 1};
  const real rhs = -y * y;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) ata_[i][j] += row[i] * row[j];
    atb_[i] += row[i] * rhs;
  }
  btb_ += rhs * rhs;
  int sector = int(std::floor((wrap_angle(yaw) + kPi) / (2 * kPi) * 8));
  sector = sector < 0 ? 0 : (sector > 7 ? 7 : sector);
  ++sector_stances_[sector];
  ++n_;
  solution_ = solve();
  return solution_;
}

WalkMagSolution WalkMagCalibrator::solve() const {
  WalkMagSolution out;
  WalkMagQuality& q = out.quality;
  q.stances = n_;
  q.outliers = outliers_;
  for (uint32_t s : sector_stances_) q.sectors += s >= settings_.min_sector_stances ? 1 : 0;
  q.residual = real(NAN);
  if (n_ < 8) return out;
  real a[5][5], b[5], x[5];
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) a[i][j] = ata_[i][j];
    b[i] = atb_[i];
  }
  // The prior towards a circle: rows w (a - 1/2) = 0 and w b = 0. It grows with the fit, so
  // that what the headings walked leave undetermined (b, after a rectangle) stays pinned.
  const real w2 = std::max(settings_.circle_prior_stances, settings_.circle_prior_fraction * real(n_));
  a[0][0] += w2;
  b[0] += w2 * real(0.5);
  a[1][1] += w2;
  if (!solve_linear<5>(a, b, x)) return out;
  const real A = x[0], B = x[1], C = 1 - x[0], D = x[2], E = x[3], F = x[4];
  const real det2 = 4 * A * C - B * B;
  if (!(det2 > 0)) return out;  // not an ellipse
  // Centre: grad = 0, [2A B; B 2C] p0 = -(D, E); the conic there is F0 < 0 for an ellipse.
  const real x0 = (-2 * C * D + B * E) / det2, y0 = (B * D - 2 * A * E) / det2;
  const real f0 = A * x0 * x0 + B * x0 * y0 + C * y0 * y0 + D * x0 + E * y0 + F;
  if (!(f0 < 0)) return out;
  // (p - p0)^T N (p - p0) = 1 with N = M / -F0, M = [A B/2; B/2 C].
  const real n00 = A / -f0, n01 = B / (2 * -f0), n11 = C / -f0;
  const real det_n = n00 * n11 - n01 * n01;
  if (!(det_n > 0) || !(n00 > 0)) return out;
  // N^(1/2) in closed form for a 2 x 2 SPD matrix: (N + sqrt(det) I) / sqrt(trace + 2 sqrt(det)).
  const real sd = std::sqrt(det_n);
  const real t = std::sqrt(n00 + n11 + 2 * sd);
  const real r = real(1) / std::sqrt(sd);  // geometric-mean radius of the ellipse, det^(-1/4)
  LevelledMagCalibration& cal = out.calibration;
  cal.centre_x = real(x0 / scale_);
  cal.centre_y = real(y0 / scale_);
  cal.w[0][0] = real(r * (n00 + sd) / t);
  cal.w[0][1] = cal.w[1][0] = real(r * n01 / t);
  cal.w[1][1] = real(r * (n11 + sd) / t);
  cal.radius = real(r / scale_);
  // Residual of the conic rows from the normal equations: r'r = b'b - 2 x'A'b + x'A'A x.
  real xatb = 0, xatax = 0;
  for (int i = 0; i < 5; ++i) {
    xatb += x[i] * atb_[i];
    for (int j = 0; j < 5; ++j) xatax += x[i] * ata_[i][j] * x[j];
  }
  const real rss = btb_ - 2 * xatb + xatax;
  out.solved = true;
  // A point a relative distance d off the ellipse has F = -F0 (2 d): d, relative.
  q.residual = std::sqrt((rss > 0 ? rss : 0) / real(n_)) / (2 * -f0);
  q.ok = n_ >= settings_.min_stances && q.sectors >= settings_.min_sectors && q.residual <= settings_.max_residual;
  return out;
}

}  // namespace footnav::core
