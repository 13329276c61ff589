// True strides of one foot from each kind of truth that gives them, as StrideLength (times on
// the clock of the trajectory or events given, lengths horizontal):
//   - a motion-capture trajectory of the foot alone: from mid-stance to the next mid-stance,
//     the stances found where the captured foot stands still;
//   - a heel marker with annotated initial contacts: from one initial contact to the next;
//   - measured footprints: from one footprint to the next, no times (matched by stride number).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "footnav/eval/gait_event_metrics.hpp"
#include "footnav/eval/metrics.hpp"
#include "footnav/eval/stride_length.hpp"
#include "footnav/eval/trajectory.hpp"

namespace footnav::eval {

/// When the captured foot counts as standing still.
struct MocapStanceSettings {
  double window_s = 0.02;     ///< s, span of the central difference that gives the speed
  double max_speed_mps = 0.2; ///< m/s, 3D speed below which the foot is still
  double max_gap_s = 0.1;     ///< s, still runs closer than this are one stance (shorter than any swing)
  double min_still_s = 0.05;  ///< s, shorter stances are dropped (a slow instant of a swing)
  /// A position repeated exactly on more samples after it than this is no foot standing (a
  /// marker always shows some noise) but the capture holding its last value over a gap: that
  /// run counts as missing. 1 lets through the pairs of a capture upsampled to twice its rate.
  int max_repeats = 1;
};

/// The stances of a captured foot: [first, last] still time of each, in time order.
std::vector<std::pair<double, double>> mocap_stances(const Trajectory& foot,
                                                     const MocapStanceSettings& settings = {});

/// Strides between consecutive mid-stances of mocap_stances(): [mid-stance k, mid-stance k + 1]
/// and the horizontal distance between the foot's positions at the two instants.
std::vector<StrideLength> strides_between_stances(const Trajectory& foot,
                                                  const MocapStanceSettings& settings = {});

/// [ic_k, ic_{k+1}] for the annotated initial contacts that belong to touching strides (one's
/// end the next's start, as gaitmap's stride rows of a continuous walk are): a gap in the
/// annotation (an unlabelled turn, the end of one walk) gives no stride.
std::vector<std::pair<double, double>> consecutive_initial_contacts(const GaitEventTimes& events);

/// Strides between the given contact pairs: the horizontal distance of `heel` (interpolated)
/// between the two times; NaN length where the capture has no finite position.
std::vector<StrideLength> strides_between_contacts(const Trajectory& heel,
                                                   const std::vector<std::pair<double, double>>& contacts_s);

/// The strides between measured footprints whose stride numbers are consecutive (k - 1 and k):
/// `numbers[j]` = k is the stride `strides[j]` is, and the strides have no times.
struct FootprintStrides {
  std::vector<StrideLength> strides;
  std::vector<uint32_t> numbers;
};
FootprintStrides footprint_strides(const Footprints& gcp);

}  // namespace footnav::eval
