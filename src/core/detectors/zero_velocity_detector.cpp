// Zero-velocity detectors of Skog et al. (IEEE TBME 2010) and Zheng & Peng (2016) Eq. (9-11),
// with the adaptive threshold, hysteresis and duration rules of footnav (docs/eskf.md).
#include "footnav/core/detectors/zero_velocity_detector.hpp"

#include <cmath>

#include "footnav/core/math/conventions.hpp"

namespace footnav::core {

const char* to_string(ZeroVelocityStatistic s) {
  switch (s) {
    case ZeroVelocityStatistic::kShoe: return "shoe";
    case ZeroVelocityStatistic::kAre: return "are";
    case ZeroVelocityStatistic::kMag: return "mag";
    case ZeroVelocityStatistic::kMv: return "mv";
    case ZeroVelocityStatistic::kPaper: return "paper";
    case ZeroVelocityStatistic::kLearned: return "learned";
  }
  return "?";
}

ZeroVelocityDetector::ZeroVelocityDetector(const ZeroVelocityDetectorSettings& settings)
    : settings_(settings) {
  // The settings' logarithms, once (the threshold adapts in ln T).
  ln_threshold_ = std::log(settings_.threshold);
  ln_threshold_min_ = std::log(settings_.threshold_min);
  ln_threshold_max_ = std::log(settings_.threshold_max);
  ln_peak_ratio_ = std::log(settings_.peak_ratio);
  shoe_weight_a_ = real(1) / (6 * settings_.accel_noise_mps2 * settings_.accel_noise_mps2);
  shoe_weight_w_ = real(1) / (6 * settings_.gyro_noise_rad_s * settings_.gyro_noise_rad_s);
  reset();
}

real ZeroVelocityDetector::ExpCache::operator()(real x) {
  if (x != x_) {
    x_ = x;
    value_ = std::exp(x);
  }
  return value_;
}

void ZeroVelocityDetector::reset() {
  diag_ = ZeroVelocityDiagnostics{};
  head_ = count_ = 0;
  stance_ = true;
  seen_swing_ = false;
  ln_peak_ = ln_floor_ = ln_threshold_;
  range_.reset();
  shoe_range_.reset();
  for (real& f : features_) f = 0;
  candidate_s_ = swing_s_ = 0;
  swing_peak_rate_sq_ = 0;
  for (real& r : recent_swing_s_) r = 0;
  for (real& r : recent_stride_s_) r = 0;
  stance_s_ = last_stance_s_ = 0;
  rhythm_swing_s_ = 0;
  rhythm_stance_ = false;
  rhythm_band_s_ = 0;
  shoe_ref_ = shoe_sum_d_ = Vec3{};
  shoe_sum_dd_ = shoe_sum_ww_ = 0;
  shoe_n_ = shoe_since_resum_ = 0;
  shoe_inv_n_ = 0;
}

real ZeroVelocityDetector::statistic(const ZeroVelocityDetectorSettings& s, const Vec3* a,
                                     const Vec3* w, int n) {
  return statistic(s.statistic, s, a, w, n);
}

real ZeroVelocityDetector::statistic(ZeroVelocityStatistic kind, const ZeroVelocityDetectorSettings& s,
                                     const Vec3* a, const Vec3* w, int n) {
  if (n <= 0) return 0;
  const real inv_va = real(1) / (s.accel_noise_mps2 * s.accel_noise_mps2);
  const real inv_vw = real(1) / (s.gyro_noise_rad_s * s.gyro_noise_rad_s);
  const real g = kStandardGravity_mps2;
  Vec3 mean;
  for (int k = 0; k < n; ++k) mean += a[k];
  mean = mean / real(n);
  real sum = 0;
  switch (kind) {
    case ZeroVelocityStatistic::kLearned:
    case ZeroVelocityStatistic::kShoe: {  // Skog Eq. (8): GLRT with unknown gravity direction
      const Vec3 up = mean.normalized() * g;
      for (int k = 0; k < n; ++k)
        sum += (a[k] - up).squared_norm() * inv_va + w[k].squared_norm() * inv_vw;
      return sum / real(6 * n);
    }
    case ZeroVelocityStatistic::kAre:  // Skog Eq. (11): angular rate energy
      for (int k = 0; k < n; ++k) sum += w[k].squared_norm() * inv_vw;
      return sum / real(3 * n);
    case ZeroVelocityStatistic::kMag:  // Skog Eq. (10): acceleration magnitude
      for (int k = 0; k < n; ++k) {
        const real d = a[k].norm() - g;
        sum += d * d * inv_va;
      }
      return sum / real(n);
    case ZeroVelocityStatistic::kMv:  // Skog Eq. (9): acceleration moving variance
      for (int k = 0; k < n; ++k) sum += (a[k] - mean).squared_norm() * inv_va;
      return sum / real(3 * n);
    case ZeroVelocityStatistic::kPaper: {  // Zheng & Peng Eq. (9-11): C1 || C2 anywhere in the window
      real worst = 0;
      for (int k = 0; k < n; ++k) {
        const real d = a[k].norm() - g;
        const real c1 = d * d / s.paper_accel_threshold_mps2_sq;
        const real c2 = w[k].squared_norm() / s.paper_gyro_threshold_rad_s_sq;
        worst = c1 > worst ? c1 : worst;
        worst = c2 > worst ? c2 : worst;
      }
      return worst;
    }
  }
  return 0;
}

void ZeroVelocityDetector::shoe_resum(int n) {
  shoe_ref_ = accel_[(head_ - 1 + kCapacity) % kCapacity];  // the newest sample
  shoe_sum_d_ = Vec3{};
  shoe_sum_dd_ = shoe_sum_ww_ = 0;
  for (int k = 0; k < n; ++k) {  // oldest first
    const int idx = (head_ - n + k + kCapacity) % kCapacity;
    const Vec3 d = accel_[idx] - shoe_ref_;
    shoe_sum_d_ += d;
    shoe_sum_dd_ += d.squared_norm();
    shoe_sum_ww_ += gyro_[idx].squared_norm();
  }
  shoe_n_ = n;
  shoe_inv_n_ = real(1) / real(n);
  shoe_since_resum_ = 0;
}

real ZeroVelocityDetector::shoe_incremental(int n) {
  // The window moved by the sample that entered (the newest) and the shoe_n_ + 1 - n oldest
  // that left (n grows by one at most: the window is the newest samples that span window_s).
  // In full when the sums are old, none are held yet, or a sample that left is overwritten.
  if (shoe_n_ == 0 || shoe_n_ >= kCapacity || ++shoe_since_resum_ >= kCapacity) {
    shoe_resum(n);
  } else {
    const int newest = (head_ - 1 + kCapacity) % kCapacity;
    const Vec3 d = accel_[newest] - shoe_ref_;
    shoe_sum_d_ += d;
    shoe_sum_dd_ += d.squared_norm();
    shoe_sum_ww_ += gyro_[newest].squared_norm();
    for (int k = 0; k < shoe_n_ + 1 - n; ++k) {
      const int idx = (head_ - 1 - shoe_n_ + k + 2 * kCapacity) % kCapacity;
      const Vec3 e = accel_[idx] - shoe_ref_;
      shoe_sum_d_ -= e;
      shoe_sum_dd_ -= e.squared_norm();
      shoe_sum_ww_ -= gyro_[idx].squared_norm();
    }
    if (n != shoe_n_) shoe_inv_n_ = real(1) / real(n);
    shoe_n_ = n;
  }
  // Skog Eq. (8) from the sums: with up = g m / |m| (m the window's mean) the residual splits
  // into the spread about the mean and the mean's distance from the sphere of radius g,
  //   sum |a_k - up|^2 = sum |a_k - m|^2 + n (|m| - g)^2,
  // the spread from the sums about c: sum |d_k|^2 - |sum d_k|^2 / n (d_k = a_k - c).
  const real inv_n = shoe_inv_n_;
  const Vec3 mean = shoe_ref_ + shoe_sum_d_ * inv_n;
  const real mean_norm = mean.norm();
  const real off = mean_norm - kStandardGravity_mps2;
  real spread = shoe_sum_dd_ - shoe_sum_d_.squared_norm() * inv_n;
  spread = spread > 0 ? spread : real(0);  // a sum of squares, whatever the rounding
  // A zero mean gives up = 0 (Vec3::normalized), as the window's statistic has it.
  const real sum_a = spread + (mean_norm > 0 ? real(n) * off * off : real(0));
  const real sum_w = shoe_sum_ww_ > 0 ? shoe_sum_ww_ : real(0);
  return (sum_a * shoe_weight_a_ + sum_w * shoe_weight_w_) * inv_n;
}

real ZeroVelocityDetector::window_statistic(int n, const Vec3& accel_b, const Vec3& gyro_b, real dt_s) {
  Vec3 a[kCapacity], w[kCapacity];
  for (int k = 0; k < n; ++k) {  // oldest first
    const int idx = (head_ - n + k + kCapacity) % kCapacity;
    a[k] = accel_[idx];
    w[k] = gyro_[idx];
  }
  return settings_.statistic == ZeroVelocityStatistic::kLearned ? learned_statistic(a, w, n, accel_b, gyro_b, dt_s)
                                                                : statistic(settings_, a, w, n);
}

namespace {

/// ln T for the learned features: T below 0.01 (a tenth of the noise floor's) reads as 0.01.
real ln_feature(real t) { return std::log(t > real(0.01) ? t : real(0.01)); }

}  // namespace

real ZeroVelocityDetector::learned_statistic(const Vec3* a, const Vec3* w, int n, const Vec3& accel_b,
                                             const Vec3& gyro_b, real dt_s) {
  const ZeroVelocityDetectorSettings& s = settings_;
  real* x = features_;
  x[kLnAre] = ln_feature(statistic(ZeroVelocityStatistic::kAre, s, a, w, n));
  x[kLnMv] = ln_feature(statistic(ZeroVelocityStatistic::kMv, s, a, w, n));
  x[kLnMag] = ln_feature(statistic(ZeroVelocityStatistic::kMag, s, a, w, n));
  x[kLnShoe] = ln_feature(statistic(ZeroVelocityStatistic::kShoe, s, a, w, n));
  shoe_range_.update(x[kLnShoe], dt_s, s.memory_s);
  x[kAboveFloor] = x[kLnShoe] - shoe_range_.floor();
  x[kGaitRange] = shoe_range_.peak() - shoe_range_.floor();
  const real dev = accel_b.norm() - kStandardGravity_mps2;
  x[kLnRateNow] = ln_feature(gyro_b.squared_norm() / (s.gyro_noise_rad_s * s.gyro_noise_rad_s));
  x[kLnAccelDevNow] = ln_feature(dev * dev / (s.accel_noise_mps2 * s.accel_noise_mps2));
  // T = exp(-z), bounded so that exp stays finite in float.
  real z = stance_logit(s.model, features_);
  z = z > real(60) ? real(60) : (z < real(-60) ? real(-60) : z);
  return std::exp(-z);
}

namespace {

/// The median of the last three values (two at the start: the older one counts twice), when
/// another lies within a fifth of it: a steady rhythm, which one swing that held a missed stance
/// does not move. 0 without one.
real steady_median(const real* last3) {
  real a = last3[0], b = last3[1], c = last3[2];
  if (b <= 0) return 0;
  if (a <= 0) a = b;
  if (a > b) { const real t = a; a = b; b = t; }
  if (b > c) { const real t = b; b = c; c = t; }
  if (a > b) { const real t = a; a = b; b = t; }
  const real tol = real(0.2) * b;
  return (b - a <= tol || c - b <= tol) ? b : real(0);
}

void push_last3(real* last3, real value) {
  last3[0] = last3[1];
  last3[1] = last3[2];
  last3[2] = value;
}

}  // namespace

bool ZeroVelocityDetector::update(const Vec3& accel_b, const Vec3& gyro_b, real dt_s) {
  const ZeroVelocityDetectorSettings& s = settings_;
  accel_[head_] = accel_b;
  gyro_[head_] = gyro_b;
  dt_[head_] = dt_s;
  head_ = (head_ + 1) % kCapacity;
  if (count_ < kCapacity) ++count_;

  // The newest samples that span window_s (each sample's own dt: rate independent).
  int n = 0;
  real span = 0;
  while (n < count_) {
    const int idx = (head_ - 1 - n + kCapacity) % kCapacity;
    if (n > 0 && span >= s.window_s) break;
    span += dt_[idx];
    ++n;
  }
  const real T = s.statistic == ZeroVelocityStatistic::kShoe ? shoe_incremental(n)
                                                             : window_statistic(n, accel_b, gyro_b, dt_s);
  const real ln_t = std::log(T > real(1e-12) ? T : real(1e-12));

  // Threshold: fixed, or adapted to the gait's stance floor and swing peak (ln T).
  real ln_thr = ln_threshold_;
  if (s.adaptive) {
    range_.update(ln_t, dt_s, s.memory_s);  // sliding extrema of ln T over memory_s
    ln_floor_ = range_.floor();
    ln_peak_ = range_.peak();
    if (seen_swing_) {
      const real by_floor = ln_floor_ + s.adaptive_fraction * (ln_peak_ - ln_floor_);
      const real by_peak = ln_peak_ - ln_peak_ratio_;
      ln_thr = by_floor > by_peak ? by_floor : by_peak;
    }
    const real lo = ln_threshold_min_, hi = ln_threshold_max_;
    ln_thr = ln_thr < lo ? lo : (ln_thr > hi ? hi : ln_thr);
  }
  // The exponentials change only when the floor or the peak does: cached.
  real thr = exp_threshold_(ln_thr);
  // The gait's rhythm (Wahlstrom, Skog et al. 2019: a stance grows likelier with the time since
  // the last): where a steady rhythm expects it, a stance may read up to rhythm_gain x thr. Such
  // a stance that the threshold takes too is an ordinary one from there on.
  if (rhythm_stance_ && T < thr) rhythm_stance_ = false;
  bool rhythm = rhythm_stance_;
  if (!stance_ && s.rhythm_gain > 1) {
    const real e = rhythm_swing_s_;
    const bool due = e > 0 && swing_s_ >= s.rhythm_from * e && swing_s_ <= s.rhythm_to * e;
    rhythm_band_s_ = due && T < thr * s.rhythm_gain ? rhythm_band_s_ + dt_s : real(0);
    // Only a plateau that has lasted, not a swing's turning point.
    rhythm = rhythm_band_s_ >= s.rhythm_min_s;
  }
  if (rhythm) thr *= s.rhythm_gain;
  const bool raw = T < (stance_ ? thr * s.hysteresis_ratio : thr);

  diag_.statistic = T;
  diag_.threshold = thr;
  diag_.floor = exp_floor_(ln_floor_);
  diag_.peak = exp_peak_(ln_peak_);
  diag_.raw_stance = raw;
  diag_.swing_ended = false;
  diag_.short_swing = false;
  diag_.in_place_swing = false;

  if (!stance_ || !raw) {  // the swing's samples, the first one included (squared: no sqrt per sample)
    const real rate_sq = gyro_b.squared_norm();
    if (stance_) swing_peak_rate_sq_ = 0;
    swing_peak_rate_sq_ = rate_sq > swing_peak_rate_sq_ ? rate_sq : swing_peak_rate_sq_;
  }
  if (stance_) {
    stance_s_ += dt_s;
    if (!raw) {  // motion: the swing starts at once (no ZUPT on a moving foot)
      stance_ = false;
      rhythm_stance_ = false;
      last_stance_s_ = stance_s_;
      seen_swing_ = true;
      swing_s_ = dt_s;
      candidate_s_ = 0;
    }
  } else {
    swing_s_ += dt_s;
    candidate_s_ = raw ? candidate_s_ + dt_s : real(0);
    if (raw && candidate_s_ >= s.min_stance_s) {
      stance_ = true;
      diag_.swing_ended = true;
      diag_.last_swing_s = swing_s_ - candidate_s_;
      diag_.short_swing = diag_.last_swing_s < s.min_swing_s;
      diag_.swing_peak_rate_rad_s = std::sqrt(swing_peak_rate_sq_);
      diag_.in_place_swing = diag_.swing_peak_rate_rad_s < s.min_swing_peak_rate_rad_s;
      stance_s_ = candidate_s_;
      candidate_s_ = 0;
      rhythm_stance_ = rhythm;
      if (!diag_.short_swing && !diag_.in_place_swing) {
        push_last3(recent_swing_s_, diag_.last_swing_s);
        // A stride of a gait: a standing before the swing is no part of its cadence.
        if (last_stance_s_ <= diag_.last_swing_s) {
          recent_stride_s_[0] = recent_stride_s_[1];
          recent_stride_s_[1] = last_stance_s_ + diag_.last_swing_s;
        }
        // A run's cadence: the longer of the last two strides (the one, at a gait's start).
        const real a = recent_stride_s_[0], b = recent_stride_s_[1];
        const real stride = a > b ? a : b;
        rhythm_swing_s_ = stride > 0 && stride < s.rhythm_max_stride_s ? steady_median(recent_swing_s_) : real(0);
      }
    }
  }
  return stance_;
}

}  // namespace footnav::core
