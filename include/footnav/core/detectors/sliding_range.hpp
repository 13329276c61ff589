// Sliding floor and peak of a value over a time span (the adaptive threshold's stance floor and
// swing peak, the learned statistic's gait range), kept as the extrema of kBlocks blocks of
// memory_s / kBlocks each: fixed memory whatever the rate.
#pragma once

#include "footnav/core/math/real.hpp"

namespace footnav::core {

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

}  // namespace footnav::core
