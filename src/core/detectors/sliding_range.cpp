// The sliding floor and peak of sliding_range.hpp.
#include "footnav/core/detectors/sliding_range.hpp"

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

}  // namespace footnav::core
