// libFuzzer target of the core: arbitrary bytes become a sample stream (tracker_bytes.hpp)
// with NaN, Inf, huge readings and broken time mixed in. Checked after every sample: the
// pose, velocity and attitude stay finite, the attitude stays a unit quaternion and the
// interval used is within [0, max_dt_s]. Checked at the end: two seconds of a foot at rest
// bring the tracker back to stance with zero velocity (it recovers instead of staying broken).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "footnav/core/conventions.hpp"
#include "footnav/core/paper_tracker.hpp"
#include "tracker_bytes.hpp"

namespace {

using footnav::core::PaperTracker;
using footnav::core::TrackerOutput;

[[noreturn]] void violated(const char* what, uint64_t sample) {
  std::fprintf(stderr, "footnav fuzz (tracker): %s at sample %llu\n", what,
               static_cast<unsigned long long>(sample));
  std::abort();
}

void check(const PaperTracker& tracker, const TrackerOutput& out) {
  const uint64_t n = tracker.samples();
  const auto& p = out.pose;
  if (!p.p_w.is_finite() || !p.v_w.is_finite()) violated("non-finite position or velocity", n);
  const auto& q = p.q_b_to_w;
  const double qn = double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z;
  if (!(std::fabs(qn - 1) < 1e-3)) violated("attitude is not a unit quaternion", n);
  if (!std::isfinite(p.t_s)) violated("non-finite pose time", n);
  if (!(out.dt_s >= 0 && out.dt_s <= tracker.settings().gate.max_dt_s)) violated("dt out of range", n);
  if (out.step_ended && (!out.step.p_end_w.is_finite() || !out.step.velocity_error_w.is_finite()))
    violated("non-finite step", n);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  footnav::core::PaperTrackerSettings settings;
  settings.use_magnetometer = (data[0] & 1) != 0;
  settings.height.enabled = (data[0] & 2) != 0;
  PaperTracker tracker(settings);
  const auto samples = footnav::fuzz::decode_tracker_bytes(data + 1, size - 1);
  for (const auto& s : samples) {
    const TrackerOutput out = tracker.push(s);
    check(tracker, out);
  }
  // Recovery: the input's own clock may be anywhere; continue it with a foot at rest.
  footnav::core::ImuSample rest;
  rest.accel_b = {0, 0, footnav::core::kStandardGravity_mps2};
  double t = samples.empty() ? 0 : samples.back().t_s;
  if (!std::isfinite(t) || std::fabs(t) > 1e12) t = 0;
  TrackerOutput out;
  for (int i = 0; i < 300; ++i) {
    t += 0.01;
    rest.t_s = t;
    out = tracker.push(rest);
    check(tracker, out);
  }
  if (!out.pose.stance) violated("not back in stance after 3 s at rest", tracker.samples());
  if (out.pose.v_w.norm() != 0) violated("moving after 3 s at rest", tracker.samples());
  return 0;
}
