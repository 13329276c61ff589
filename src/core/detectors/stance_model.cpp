// The learned stance classifier's features and log-odds (stance_model.hpp).
#include "footnav/core/detectors/stance_model.hpp"

namespace footnav::core {

void SlidingRange::reset() {
  head_ = blocks_ = 0;
  elapsed_s_ = 0;
  floor_ = peak_ = 0;
}

void SlidingRange::update(real x, real dt_s, real memory_s) {
  // Block kBlocks-1 (head_) is the one being filled; a new one starts every memory_s / kBlocks.
  if (blocks_ == 0 || elapsed_s_ >= memory_s / kBlocks) {
    head_ = (head_ + 1) % kBlocks;
    if (blocks_ < kBlocks) ++blocks_;
    min_[head_] = max_[head_] = x;
    elapsed_s_ = 0;
  }
  elapsed_s_ += dt_s;
  min_[head_] = x < min_[head_] ? x : min_[head_];
  max_[head_] = x > max_[head_] ? x : max_[head_];
  floor_ = peak_ = x;
  for (int b = 0; b < blocks_; ++b) {
    floor_ = min_[b] < floor_ ? min_[b] : floor_;
    peak_ = max_[b] > peak_ ? max_[b] : peak_;
  }
}

void stance_features(const StanceFeatureInputs& in, real x[kStanceFeatures]) {
  x[0] = in.ln_are;
  x[1] = in.ln_mv;
  x[2] = in.ln_mag;
  x[3] = in.ln_shoe;
  x[4] = in.ln_shoe - in.ln_floor;
  x[5] = in.ln_peak - in.ln_floor;
  x[6] = in.ln_rate_now;
  x[7] = in.ln_accel_dev_now;
}

real stance_logit(const StanceModel& model, const real x[kStanceFeatures]) {
  real z = model.bias;
  for (int i = 0; i < kStanceFeatures; ++i) z += model.weights[i] * x[i];
  return z;
}

}  // namespace footnav::core
