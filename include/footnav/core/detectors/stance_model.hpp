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

#include "footnav/core/math/real.hpp"

namespace footnav::core {

/// The features, in this order (x[kLnAre] ... x[kLnAccelDevNow]).
enum StanceFeature : int {
  kLnAre, kLnMv, kLnMag, kLnShoe, kAboveFloor, kGaitRange, kLnRateNow, kLnAccelDevNow,
  kStanceFeatures
};

struct StanceModel {
  real weights[kStanceFeatures] = {};
  real bias = 0;
};

/// Log-odds of stance.
real stance_logit(const StanceModel& model, const real x[kStanceFeatures]);

}  // namespace footnav::core
