// Gait analysis as a stream: the tracker's final poses and the samples in, each stride's events
// and parameters out once the stride is final. A pause of more than bout_pause_s standing (the
// stance between two strides) ends a walking bout: the next stride starts a new one.
#pragma once

#include <cstdint>

#include "footnav/core/gait/gait_event_detector.hpp"
#include "footnav/core/gait/stride_parameters.hpp"

namespace footnav::core {

/// A final stride: its events and what they measure.
struct MeasuredStride {
  GaitStride events;
  StrideParameters parameters;
};

struct GaitSettings {
  GaitEventSettings events;
  real bout_pause_s = real(2.0);  ///< s, a longer stance between strides starts a new bout
};

class GaitAnalyzer {
 public:
  explicit GaitAnalyzer(const GaitSettings& settings = {}) : settings_(settings), detector_(settings.events) {}

  void reset() { *this = GaitAnalyzer(settings_); }
  /// One sample and the tracker's final pose for it; true when a stride became final here.
  bool update(const ImuSample& sample, const Pose& pose);

  const MeasuredStride& stride() const { return stride_; }
  uint32_t strides() const { return detector_.strides(); }
  uint32_t bouts() const { return bout_; }
  const GaitSettings& settings() const { return settings_; }

 private:
  GaitSettings settings_;
  GaitEventDetector detector_;
  GaitStride previous_;
  bool has_previous_ = false;
  uint32_t bout_ = 0;
  MeasuredStride stride_;
};

}  // namespace footnav::core
