// A learned stance classifier: logistic regression on features of the detector's window.
//
// Every feature is the logarithm of a physical quantity over a noise figure (the statistics of
// zero_velocity_detector.hpp, each about 1 on a still sensor), or a difference of two such
// logarithms, so a model trained on one sensor and rate reads the same on another:
//   ln T_are, ln T_mv, ln T_mag, ln T_shoe   the window's statistics
//   ln T_shoe - floor, peak - floor          where the window sits in the gait's own range: the
//                                            smallest and largest ln T_shoe of the last memory_s
//   ln w^2, ln (|a| - g)^2                   the newest sample alone (normalised the same way)
// The model gives z = bias + sum_i weight_i x_i, the log-odds of stance; the detector reads
// T = exp(-z) against a threshold of 1 (stance at p > 0.5) with its hysteresis and duration
// rules. The weights come from tools/train_stance (docs/stance_model.md), trained on the
// motion-capture stance labels of pyshoe's Vicon trials.
#pragma once

#include "footnav/core/math/vec3.hpp"

namespace footnav::core {

inline constexpr int kStanceFeatures = 8;

struct StanceModel {
  real weights[kStanceFeatures] = {};
  real bias = 0;
};

/// Sliding floor and peak of a value over a time span, kept as the extrema of kBlocks blocks:
/// fixed memory whatever the rate.
class SlidingRange {
 public:
  static constexpr int kBlocks = 25;

  void reset();
  void update(real x, real dt_s, real memory_s);
  real floor() const { return floor_; }
  real peak() const { return peak_; }

 private:
  real min_[kBlocks] = {}, max_[kBlocks] = {};
  int head_ = 0, blocks_ = 0;
  real elapsed_s_ = 0;
  real floor_ = 0, peak_ = 0;
};

struct StanceFeatureInputs {
  real ln_are = 0, ln_mv = 0, ln_mag = 0, ln_shoe = 0;  ///< window statistics (ln T)
  real ln_floor = 0, ln_peak = 0;                       ///< sliding range of ln_shoe
  real ln_rate_now = 0, ln_accel_dev_now = 0;           ///< the newest sample
};

/// The feature vector of the header's list, in that order.
void stance_features(const StanceFeatureInputs& in, real x[kStanceFeatures]);

/// Log-odds of stance.
real stance_logit(const StanceModel& model, const real x[kStanceFeatures]);

}  // namespace footnav::core
