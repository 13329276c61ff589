// The one contract of every tracker in the core: what push() returns for each sample, the
// faults every tracker counts the same way, and the diagnostics they all share.
//
// A pose is final at once (ESKF) or provisional during a swing (the paper's chain, whose
// Eq. (12) correction needs the whole swing): a provisional swing is made final by the
// SwingCorrection emitted when the foot is still again. A StepEvent is emitted once, final:
// p_start_w is the foot's position at the last stance sample before the swing, p_end_w its
// settled position in the stance that ends the step (taken at sample p_end_sample), for every
// method. So batch, stream, Python and firmware give the same steps by construction.
#pragma once

#include <cstdint>

#include "footnav/core/tracker/sample.hpp"
#include "footnav/core/paper/zupt_smoother.hpp"

namespace footnav::core {

/// Samples or updates a tracker could not use as they came, by cause (docs/errors.md).
struct TrackerFaults {
  uint32_t nonfinite_samples = 0;     ///< NaN/Inf in accel, gyro or time: skipped, pose held
  uint32_t nonfinite_mag = 0;         ///< NaN/Inf in the magnetometer: that sample without it
  uint32_t repeated_timestamps = 0;   ///< dt == 0: not integrated
  uint32_t backward_timestamps = 0;   ///< dt < 0: not integrated; the clock restarts from it
  uint32_t gaps = 0;                  ///< dt > max_dt_s: integrated over the last regular dt
  uint32_t out_of_range_samples = 0;  ///< accel or gyro beyond its limit: skipped, pose held
  uint32_t out_of_range_mag = 0;      ///< magnetometer beyond its limit: that sample without it
  uint32_t saturated_samples = 0;     ///< at the full-scale range: used as they are
  uint32_t attitude_resets = 0;       ///< re-levelled from gravity after the attitude was lost
  uint32_t rejected_updates = 0;      ///< a filter update with a singular innovation: skipped
  uint32_t disturbed_mag = 0;         ///< a stance's field unsteady, not the reference's, or off the heading gate: not used
};

/// Calls visit(name, count) for every counter of TrackerFaults, in order: the one list that
/// every output (summaries, JSON, Python) writes them from.
template <class Visit>
void visit_faults(const TrackerFaults& f, Visit&& visit) {
  visit("nonfinite_samples", f.nonfinite_samples);
  visit("nonfinite_mag", f.nonfinite_mag);
  visit("repeated_timestamps", f.repeated_timestamps);
  visit("backward_timestamps", f.backward_timestamps);
  visit("gaps", f.gaps);
  visit("out_of_range_samples", f.out_of_range_samples);
  visit("out_of_range_mag", f.out_of_range_mag);
  visit("saturated_samples", f.saturated_samples);
  visit("attitude_resets", f.attitude_resets);
  visit("rejected_updates", f.rejected_updates);
  visit("disturbed_mag", f.disturbed_mag);
}

/// Makes a swing's provisional poses final: replay `correction` (StepCorrector) on the poses of
/// samples first_sample .. first_sample + samples - 1, relative to p_start_w.
struct SwingCorrection {
  uint64_t first_sample = 0;  ///< index of the first provisional pose
  uint32_t samples = 0;       ///< provisional poses
  Vec3 p_start_w;             ///< m: where the swing began
  StepCorrection correction;
};

struct TrackerOutput {
  Pose pose;                  ///< the pose of this sample
  bool pose_final = true;     ///< false: provisional until a swing_ended output corrects it
  bool advanced = false;      ///< the estimator integrated this sample (initialised, dt > 0)
  real dt_s = 0;              ///< s: the interval this sample was integrated over
  bool swing_ended = false;   ///< a provisional swing ended: apply `swing` to its poses
  SwingCorrection swing;      ///< valid when swing_ended
  bool step_ended = false;    ///< a step is final at this sample
  StepEvent step;             ///< valid when step_ended
};

/// What every tracker can say about itself.
struct CommonDiagnostics {
  bool initialised = false;
  uint32_t short_swings = 0;     ///< swings too brief or too short to be steps (they still move the foot)
  uint32_t in_place_swings = 0;  ///< swings without a stepping rotation: the foot is held, no step
};

}  // namespace footnav::core
