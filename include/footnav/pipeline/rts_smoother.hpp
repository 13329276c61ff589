// Whole-walk Rauch-Tung-Striebel smoother over the error-state Kalman filter (offline).
//
// Rauch, Tung, Striebel (AIAA J. 1965); for the error-state form, Sola (2017) Sec. 7 and
// Colomar, Nilsson, Handel (IPIN 2012, OpenShoe's smoothed ZUPT navigation). The forward pass
// records, per integrated sample k, the posterior nominal state x_k, P_k+, the prior P_k- and
// the transition F_k that led to it, and the correction d_k its updates injected. Backward:
//   e_N = 0;  e_k = P_k+ F_{k+1}^T (P_{k+1}-)^-1 (e_{k+1} + d_{k+1});  x_k^s = x_k (+) e_k
// (the filter's error means are zero about its own nominal states, so the smoothed error is
// the gain times the smoothed error of the next sample expressed about that sample's prior).
// Memory: about 1.3 kB per sample. P_k+ is kept as its upper triangle, and P_{k+1}- is not kept
// where it is F_{k+1} P_k+ F_{k+1}^T + Q (predict()'s own functions recompute it in the backward
// pass); a prior the filter changed otherwise (a re-levelling, a variance added between samples)
// is kept whole. The records sit in chunks, so that a growing walk never copies what it
// recorded, on huge pages where the system offers them (a 4 kB page per sample costs more in
// page faults than the filter itself); allocates, so it lives here and not in the core.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "footnav/core/eskf/eskf.hpp"

namespace footnav::pipeline {

using SmoothedState = core::EskfState;

class RtsSmoother {
 public:
  /// Records the filter's state after a sample it integrated (predict + its updates).
  void push(const core::Eskf& filter);
  std::size_t size() const { return size_; }
  /// Bytes the records hold.
  std::size_t bytes() const {
    return chunks_.size() * kChunk * sizeof(Record) + priors_.capacity() * sizeof(core::EskfMatrix);
  }
  /// The smoothed states, one per push(), in order. Samples whose covariance is not
  /// positive definite keep the filtered state (counted in failures()).
  std::vector<SmoothedState> smooth();
  std::size_t failures() const { return failures_; }

 private:
  static constexpr int kTriangle = core::kEskfStates * (core::kEskfStates + 1) / 2;
  struct Record {
    core::EskfState x;  ///< posterior nominal state
    core::real p_post[kTriangle];  ///< P_k+, upper triangle row by row
    core::EskfTransition transition;
    core::EskfVector correction;
    int64_t prior = -1;  ///< index into priors_ of P_k- when it is not F P_{k-1}+ F^T + Q, else -1
  };
  struct FreeChunk {
    void operator()(Record* p) const;
  };
  static constexpr std::size_t kChunk = 8192;  ///< records per allocation (about 11 MB)
  Record& at(std::size_t i) { return chunks_[i / kChunk].get()[i % kChunk]; }
  std::vector<std::unique_ptr<Record, FreeChunk>> chunks_;
  std::vector<core::EskfMatrix> priors_;  ///< the priors kept whole
  core::EskfMatrix last_post_;            ///< P+ of the last push, whole
  core::EskfSettings settings_;           ///< the filter's, for Q
  std::size_t size_ = 0;
  std::size_t failures_ = 0;
};

}  // namespace footnav::pipeline
