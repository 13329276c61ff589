// Zero-velocity (stance) detection over a sliding window of the raw body-frame samples.
//
// Test statistics (Skog, Handel, Nilsson, Rantakokko, "Zero-velocity detection: an algorithm
// evaluation", IEEE TBME 57(11), 2010, Eq. 8-11), each normalised so that it reads about 1 on
// a sensor that is perfectly still and shows only its noise figures sigma_a, sigma_w:
//   SHOE (GLRT) T = 1/(6N) sum_k ( |a_k - g a_mean/|a_mean||^2 / sigma_a^2 + |w_k|^2 / sigma_w^2 )
//   ARE         T = 1/(3N) sum_k |w_k|^2 / sigma_w^2
//   MAG         T = 1/N    sum_k (|a_k| - g)^2 / sigma_a^2
//   MV          T = 1/(3N) sum_k |a_k - a_mean|^2 / sigma_a^2
//   Learned     T = exp(-z), z the log-odds of stance of a model trained on motion-capture stance
//               labels (stance_model.hpp), read against threshold 1 without adaptation
//   Paper       T = max_k max((|a_k| - g)^2 / T_a, |w_k|^2 / T_w): Zheng & Peng Eq. (9-11) on the
//               window, with gravity removed by magnitude (no attitude is needed), so stance is
//               T < 1 with the paper's own thresholds.
// Dividing by the degrees of freedom (6N, 3N, N) makes a threshold mean the same thing for any
// window length; the window itself is a duration (window_s), so it spans the same time at
// 100 Hz and 400 Hz; dividing by the noise variances makes a threshold a multiple of the
// sensor's noise floor, so it carries across sensors.
//
// What the fixed-threshold detectors of the literature lack (and why they need per-trial
// tuning for running and crawling): the stance statistic of a real foot is dominated by the
// gait's own micro-motion, which grows with speed. Here the threshold adapts to the gait:
//   ln thr = max( floor + adaptive_fraction * (peak - floor),  peak - ln(peak_ratio) )
// where `peak` and `floor` are the largest and smallest T of the last memory_s (a sliding
// window kept as block extrema, so fixed memory), and thr is clamped to
// [threshold_min, threshold_max]: the first rule follows the stance floor, the second keeps the
// threshold within a fixed ratio of the swings when the floor is still that of a long standing.
// Hysteresis: a stance ends only when T exceeds thr * hysteresis_ratio. Durations: the raw
// decision must hold min_stance_s before a stance begins; a swing shorter than min_swing_s is
// reported as such (Diagnostics::short_swing) so that trackers do not count it as a step, and a
// swing whose angular rate stays below min_swing_peak_rate_rad_s as in place (the foot moved
// where it stands: trackers hold it there).
// The gait's rhythm (rhythm_gain > 1; 1 turns it off): from rhythm_from to rhythm_to times the
// expected swing (the median of the last three, when the rhythm is steady), a plateau of T under
// rhythm_gain x thr for rhythm_min_s is a stance too, in a run's cadence (strides shorter than
// rhythm_max_stride_s): a run's short stance on a rolling foot, which SHOE reads above the
// threshold (docs/eskf.md, "The gait's rhythm").
#pragma once

#include <cstdint>

#include "footnav/core/detectors/sliding_range.hpp"
#include "footnav/core/detectors/stance_model.hpp"
#include "footnav/core/detectors/stance_model_params.hpp"
#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

enum class ZeroVelocityStatistic : uint8_t { kShoe, kAre, kMag, kMv, kPaper, kLearned };

/// Name as used on the command line ("shoe", "are", "mag", "mv", "paper", "learned").
const char* to_string(ZeroVelocityStatistic s);

struct ZeroVelocityDetectorSettings {
  ZeroVelocityStatistic statistic = ZeroVelocityStatistic::kShoe;
  real window_s = real(0.04);            ///< s: window length (pyshoe: 5 samples at 200 Hz)
  real accel_noise_mps2 = real(0.1);     ///< m/s^2: sigma_a, the noise figure normalising T
  real gyro_noise_rad_s = real(0.02);    ///< rad/s: sigma_w
  real paper_accel_threshold_mps2_sq = real(14.33);  ///< (m/s^2)^2, paper Eq. (9), see gait_detector.hpp
  real paper_gyro_threshold_rad_s_sq = real(2.492);  ///< (rad/s)^2, paper Eq. (10)
  real threshold = real(60);             ///< T units: fixed threshold (and the adaptive start)
  bool adaptive = true;                  ///< follow the gait's own energy (see above)
  real adaptive_fraction = real(0.25);   ///< of the ln-distance from the stance floor to the swing peak
  real peak_ratio = real(160);           ///< thr >= peak / peak_ratio
  real memory_s = real(2.5);             ///< s: window of the floor and peak (> one gait cycle)
  real threshold_min = real(8);          ///< T units: never below (the noise floor's tail)
  real threshold_max = real(3000);       ///< T units: never above (a slow swing stays a swing)
  real hysteresis_ratio = real(2.0);     ///< stance ends above thr * ratio
  real min_stance_s = real(0.01);        ///< s the raw decision must hold before a stance begins
  real min_swing_s = real(0.3);          ///< s: shorter swings are flagged short (no step)
  real min_swing_peak_rate_rad_s = real(2.0);  ///< rad/s: a swing never this fast is in place (0: none; docs/eskf.md)
  real rhythm_gain = real(4);            ///< threshold x this where the gait's rhythm expects the next stance (1: off)
  real rhythm_from = real(0.8);          ///< ... from this fraction of the recent swings' duration
  real rhythm_to = real(1.3);            ///< ... to this one
  real rhythm_min_s = real(0.03);        ///< s under that threshold before such a stance begins (a stance's plateau, not a swing's turning point)
  real rhythm_max_stride_s = real(0.86); ///< s: only in a run's cadence, strides shorter than this (over 140 steps/min)
  StanceModel model = kStanceModelParams;  ///< the learned statistic's weights
};

struct ZeroVelocityDiagnostics {
  real statistic = 0;        ///< T, normalised (see above)
  real threshold = 0;        ///< T units: the threshold in force at this sample
  real floor = 0;            ///< T units: adaptive stance floor
  real peak = 0;             ///< T units: adaptive swing peak
  bool raw_stance = false;   ///< T below the (hysteresis) threshold, before the duration rule
  bool swing_ended = false;  ///< this sample ended a swing
  bool short_swing = false;  ///< ... and that swing was shorter than min_swing_s
  bool in_place_swing = false;  ///< ... and its angular rate stayed below min_swing_peak_rate_rad_s
  real last_swing_s = 0;     ///< s: duration of the last finished swing
  real swing_peak_rate_rad_s = 0;  ///< rad/s: largest |gyro| of the last finished swing
};

class ZeroVelocityDetector {
 public:
  static constexpr int kCapacity = 64;  ///< samples: window_s at 400 Hz needs 0.16 s at most

  explicit ZeroVelocityDetector(const ZeroVelocityDetectorSettings& settings = {});

  void reset();
  /// One sample (body frame, SI units) and its interval. Returns true in stance.
  bool update(const Vec3& accel_b, const Vec3& gyro_b, real dt_s);

  bool stance() const { return stance_; }
  const ZeroVelocityDiagnostics& diagnostics() const { return diag_; }
  const ZeroVelocityDetectorSettings& settings() const { return settings_; }

  /// The learned statistic's features at the last update (with that statistic): for training.
  const real* features() const { return features_; }

  /// The normalised statistic over `n` samples (oldest first): exported for tests and tools.
  /// kLearned, which needs the detector's state, gives its main input, SHOE.
  static real statistic(const ZeroVelocityDetectorSettings& s, const Vec3* accel_b,
                        const Vec3* gyro_b, int n);
  static real statistic(ZeroVelocityStatistic kind, const ZeroVelocityDetectorSettings& s,
                        const Vec3* accel_b, const Vec3* gyro_b, int n);

 private:
  ZeroVelocityDetectorSettings settings_;
  ZeroVelocityDiagnostics diag_;
  Vec3 accel_[kCapacity], gyro_[kCapacity];
  real dt_[kCapacity] = {};
  int head_ = 0, count_ = 0;
  bool stance_ = true;
  bool seen_swing_ = false;
  SlidingRange range_;         ///< ln T of the statistic in use (the adaptive threshold)
  SlidingRange shoe_range_;    ///< ln T_shoe (the learned statistic's context)
  real features_[kStanceFeatures] = {};
  real ln_peak_ = 0, ln_floor_ = 0;
  real candidate_s_ = 0;  ///< s the raw decision has said stance during a swing
  real swing_s_ = 0;      ///< s of the current swing
  real swing_peak_rate_sq_ = 0;  ///< (rad/s)^2: largest |gyro|^2 of the current swing
  real recent_swing_s_[3] = {};   ///< s: the last three steps' swings (0: none yet)
  real recent_stride_s_[2] = {};  ///< s: the last two strides of a gait (a stance no longer than the swing after it, and that swing)
  real stance_s_ = 0, last_stance_s_ = 0;  ///< s: of the current stance, of the last one
  real rhythm_swing_s_ = 0;       ///< s: the swing the rhythm expects next (0: no steady run's rhythm), set as each swing ends
  bool rhythm_stance_ = false;    ///< the stance began in the rhythm's window
  real rhythm_band_s_ = 0;        ///< s the swing's T has stayed under the rhythm's threshold
  real ln_threshold_ = 0, ln_threshold_min_ = 0, ln_threshold_max_ = 0, ln_peak_ratio_ = 0;
  /// exp(x), recomputed only when x changes.
  class ExpCache {
   public:
    real operator()(real x);

   private:
    real x_ = 0, value_ = 1;
  };
  ExpCache exp_threshold_, exp_floor_, exp_peak_;

  real learned_statistic(const Vec3* a, const Vec3* w, int n, const Vec3& accel_b,
                         const Vec3& gyro_b, real dt_s);
  /// The other statistics over copies of the newest n samples (oldest first). Not inlined, so
  /// that the copies' 1.5 kB are on the stack of these statistics only, not of SHOE's update.
  [[gnu::noinline]] real window_statistic(int n, const Vec3& accel_b, const Vec3& gyro_b, real dt_s);

  /// SHOE over the newest n samples from running sums (the default statistic without copies
  /// of the window): the sample that entered added, those that left subtracted, the sums
  /// taken again in full every kCapacity samples so that rounding does not accumulate.
  real shoe_incremental(int n);
  void shoe_resum(int n);
  /// Running sums over the window: sum (a_k - shoe_ref_), sum |a_k - shoe_ref_|^2 (about a
  /// sample of the window, so that the squares do not hold gravity's 96 (m/s^2)^2 each) and
  /// sum |w_k|^2; shoe_n_ samples (0: none yet).
  Vec3 shoe_ref_, shoe_sum_d_;
  real shoe_sum_dd_ = 0, shoe_sum_ww_ = 0;
  real shoe_inv_n_ = 0;  ///< 1 / shoe_n_
  int shoe_n_ = 0, shoe_since_resum_ = 0;
  real shoe_weight_a_ = 0, shoe_weight_w_ = 0;  ///< 1 / (6 sigma^2) of the settings, once
};

}  // namespace footnav::core
