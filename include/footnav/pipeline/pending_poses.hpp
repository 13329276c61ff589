// Poses wait here until they are final: a tracker's provisional swing poses (the paper chain's)
// until its SwingCorrection comes; every ESKF pose goes straight through. Each pose travels
// with a payload of the caller's (the sample it came from, or nothing). The one place the
// stream tracker and the Python Tracker turn tracker outputs into final poses.
#pragma once

#include <cstdint>
#include <deque>

#include "footnav/core/tracker/tracker_output.hpp"
#include "footnav/pipeline/swing_correction.hpp"

namespace footnav::pipeline {

template <class Payload>
class PendingPoses {
 public:
  /// The tracker's output for the next input sample: its pose waits, and a swing correction it
  /// carries makes the swing's poses final.
  void push(const core::TrackerOutput& out, const Payload& payload) {
    pending_.push_back({out.pose, out.dt_s, out.pose_final, payload});
    if (!out.swing_ended) return;
    apply_swing_correction(out.swing, [this](uint64_t i, core::Pose** pose, core::real* dt_s) {
      if (i < first_ || i >= first_ + pending_.size()) return false;
      Entry& e = pending_[size_t(i - first_)];
      e.final = true;
      *pose = &e.pose;
      *dt_s = e.dt_s;
      return true;
    });
  }

  /// Hands every pose that is final, in order: f(input index, pose, payload).
  template <class F>
  void pop_final(F&& f) {
    while (!pending_.empty() && pending_.front().final) pop(f);
  }

  /// The end of the input: every pose left, a swing that never ended as it is.
  template <class F>
  void pop_all(F&& f) {
    while (!pending_.empty()) pop(f);
  }

  void clear() {
    pending_.clear();
    first_ = 0;
  }

 private:
  struct Entry {
    core::Pose pose;
    core::real dt_s;
    bool final;
    Payload payload;
  };
  template <class F>
  void pop(F& f) {
    f(first_++, pending_.front().pose, pending_.front().payload);
    pending_.pop_front();
  }

  std::deque<Entry> pending_;
  uint64_t first_ = 0;  ///< input index of pending_.front()
};

}  // namespace footnav::pipeline
