// Makes a swing's provisional poses final: the one replay of the paper's Eq. (12) correction
// that every host consumer of a tracker (stream, batch, Python) runs.
#pragma once

#include <cstdint>

#include "footnav/core/tracker/tracker_output.hpp"
#include "footnav/core/paper/zupt_smoother.hpp"

namespace footnav::pipeline {

/// pose_at(i, &pose, &dt_s) gives the provisional pose of input sample i and the interval it
/// was integrated over, or returns false when sample i is not held.
template <class PoseAt>
void apply_swing_correction(const core::SwingCorrection& swing, PoseAt&& pose_at) {
  core::StepCorrector corrector;
  corrector.begin(swing.correction);
  const uint64_t end = swing.first_sample + swing.samples;
  for (uint64_t i = swing.first_sample; i < end; ++i) {
    core::Pose* pose = nullptr;
    core::real dt_s = 0;
    if (!pose_at(i, &pose, &dt_s)) continue;
    core::Vec3 rel = pose->p_w - swing.p_start_w;
    corrector.apply(dt_s, rel, pose->v_w);
    pose->p_w = swing.p_start_w + rel;
  }
}

}  // namespace footnav::pipeline
