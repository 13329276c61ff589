// The clock offset (and drift) between two feet's recordings of the same walk, found from the
// gait itself (docs/two_feet.md).
//
// The two feet alternate (one swings while the other stands), so their gyro norms are half a
// stride out of phase and correlating them alone is ambiguous by whole strides. Two stages:
// - coarse: what the feet share is the walk: its envelope (starts, stops, pauses: the gyro
//   norm averaged over a stride) and the body's turns (the rate about the vertical: gyro
//   projected on the low-passed accelerometer direction, averaged over a stride). Both are
//   binned on a common grid and cross-correlated with normalisation over +-search_s; the peak
//   (refined below one bin by a parabola) is good to a fraction of a stride: which foot leads
//   a start or trails a stop biases it by up to about a step.
// - fine: within one stride either side of the coarse lag, the (lightly smoothed) gyro norms
//   correlate best where the left's swings lie on the right's previous swings and on its next
//   ones; the offset is the midpoint of those two peaks (a symmetric gait puts each swing of
//   one foot halfway between two of the other). This in windows along the walk; then
//   offset(t) = a + b t fitted to the windows by weighted least squares.
// Host code: allocates.
#pragma once

#include <string>
#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::pipeline {

struct ClockAlignmentSettings {
  double grid_hz = 100;   ///< Hz, the common grid both feet are binned on
  double search_s = 5;    ///< s, offsets searched within +-search_s
  double window_s = 20;   ///< s, length of one window of the fine stage (on the right clock)
  double window_step_s = 10;  ///< s, between the starts of consecutive windows
  /// s, moving average of the gyro norm (the walking envelope); 0: one stride, as measured
  double activity_smooth_s = 0;
  /// s, moving average of the rate about the vertical (the turns); 0: one stride, as measured
  double turn_smooth_s = 0;
  double vertical_smooth_s = 1;  ///< s, moving average of the accelerometer that gives "up"
  double gait_smooth_s = 0.05;   ///< s, moving average of the gyro norm in the fine stage
  /// rad/s, the envelope and turn signals of both feet must vary by at least this (standard
  /// deviation over the overlap): common starts, stops or turns, not steady walking or rest.
  double min_signal_std = 0.15;
  double min_correlation = 0.5;  ///< the envelopes' normalised correlation peak must reach this
  /// rad/s, a foot "moves" (and a fine window counts) when its gait signal's standard
  /// deviation reaches this.
  double min_gait_std = 0.3;
  /// The gait is periodic when the gait signal's autocorrelation at one stride reaches this.
  double min_stride_correlation = 0.3;
  /// A fine window counts when the gait signals' correlation peaks (one foot's swings on the
  /// other's previous and next ones) reach this.
  double min_swing_correlation = 0.4;
  double max_gap_s = 0.25;  ///< s, bins farther than this from any sample are left out
};

/// t_on_left_clock = t_right + offset_s + drift * (t_right - reference_t_s)
struct ClockAlignment {
  double offset_s = 0;
  double drift = 0;            ///< s/s (1e-4 = 100 ppm)
  double reference_t_s = 0;    ///< s, on the right clock (the weighted centre of the windows)
  double offset_std_s = 0;     ///< s, the offset's uncertainty (1 sigma), from the data
  double drift_std = 0;        ///< s/s, 1 sigma; 0 (with drift 0) when one window only
  int windows = 0;             ///< windows that gave an offset
  std::string error;           ///< empty on success; else why there is no estimate
  double to_left(double t_right) const { return t_right + offset_s + drift * (t_right - reference_t_s); }
};

/// The alignment of the right foot's clock onto the left foot's. Samples in time order.
ClockAlignment estimate_clock_alignment(const std::vector<core::ImuSample>& left,
                                        const std::vector<core::ImuSample>& right,
                                        const ClockAlignmentSettings& settings = {});

}  // namespace footnav::pipeline
