// StreamTracker: every pose comes out once, in order, as soon as it is final: at once for the
// ESKF, at the end of its step for the paper's method (whose correction rewrites the swing), and
// only at the end of the walk when smoothing.
#include "footnav/pipeline/stream_track.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/simulate.hpp"

namespace footnav::pipeline {
namespace {

const std::vector<core::ImuSample>& walk() {
  static const std::vector<core::ImuSample> w = [] {
    sim::SimulationResult r = sim::simulate(sim::rectangle_laps_plan(90), 3, 200);
    return r ? r.simulation.samples : std::vector<core::ImuSample>{};
  }();
  return w;
}

/// Records, for each pose, how many samples had been pushed when it came out.
class LatencySink : public TrackSink {
 public:
  const uint64_t* pushed = nullptr;
  std::vector<uint64_t> index, pushed_at;
  std::vector<core::StepEvent> steps;
  void pose(uint64_t i, const core::Pose&) override {
    index.push_back(i);
    pushed_at.push_back(*pushed);
  }
  void step(const core::StepEvent& s) override { steps.push_back(s); }
};

struct TrackedWalk {
  LatencySink sink;
  uint64_t max_swing = 0;
};

void run(const std::string& method, TrackedWalk* out) {
  TrackOptions options;
  options.method = method;
  uint64_t pushed = 0;
  out->sink.pushed = &pushed;
  StreamTracker tracker(options, &out->sink);
  ASSERT_TRUE(tracker.error().empty());
  for (const core::ImuSample& s : walk()) {
    ++pushed;
    tracker.push(s);
  }
  tracker.finish();
  for (const core::StepEvent& s : out->sink.steps) out->max_swing = std::max<uint64_t>(out->max_swing, s.samples);
}

TEST(StreamTracker, PosesComeOutOnceInOrderAsSoonAsFinal) {
  ASSERT_GT(walk().size(), 10000u);
  for (const char* method : {"paper", "paper-adaptive", "eskf"}) {
    SCOPED_TRACE(method);
    TrackedWalk r;
    run(method, &r);
    const LatencySink& k = r.sink;
    ASSERT_EQ(k.index.size(), walk().size());
    ASSERT_GT(k.steps.size(), 50u);
    uint64_t worst = 0;
    for (size_t i = 0; i < k.index.size(); ++i) {
      ASSERT_EQ(k.index[i], i);
      ASSERT_GE(k.pushed_at[i], i + 1);  // never before its sample
      if (k.pushed_at[i] < walk().size()) worst = std::max(worst, k.pushed_at[i] - (i + 1));
    }
    if (std::string(method) == "eskf") {
      EXPECT_EQ(worst, 0u);  // causal: each pose is final at once
    } else {
      // The paper's correction makes a swing final when the foot is still again: no pose
      // waits longer than the longest swing.
      EXPECT_GT(worst, 0u);
      EXPECT_LE(worst, r.max_swing);
    }
    for (size_t j = 1; j < k.steps.size(); ++j) EXPECT_EQ(k.steps[j].index, k.steps[j - 1].index + 1);
  }
}

TEST(StreamTracker, SmoothingHoldsTheWalkAndSaysHowMuch) {
  TrackOptions options;
  options.method = "eskf";
  options.smooth = true;
  uint64_t pushed = 0;
  LatencySink sink;
  sink.pushed = &pushed;
  StreamTracker tracker(options, &sink);
  const size_t half = walk().size() / 2;
  for (size_t i = 0; i < half; ++i, ++pushed) tracker.push(walk()[i]);
  const uint64_t bytes_half = tracker.smoother_bytes();
  for (size_t i = half; i < walk().size(); ++i, ++pushed) tracker.push(walk()[i]);
  const uint64_t bytes_all = tracker.smoother_bytes();
  EXPECT_TRUE(sink.index.empty());  // nothing is final before the backward pass
  EXPECT_GT(bytes_half, 3000 * uint64_t(half) / 2);  // two 15 x 15 covariances per sample
  EXPECT_GT(bytes_all, bytes_half);
  tracker.finish();
  EXPECT_EQ(sink.index.size(), walk().size());
  EXPECT_EQ(tracker.summary().samples, walk().size());
}

TEST(StreamTracker, UnknownMethodIsAnError) {
  TrackOptions options;
  options.method = "kalman";
  LatencySink sink;
  uint64_t pushed = 0;
  sink.pushed = &pushed;
  StreamTracker tracker(options, &sink);
  EXPECT_NE(tracker.error().find("unknown method"), std::string::npos);
  tracker.push(walk().front());
  tracker.finish();
  EXPECT_TRUE(sink.index.empty());
}

// The range an input states reaches the ESKF unless a setting chose one: a value, or 0 (off).
TEST(TakeStatedGyroRange, TheInputsRangeUnlessTheSettingChoseOne) {
  TrackOptions unset;
  EXPECT_LT(unset.eskf.gate.gyro_full_scale_rad_s, 0);  // the default: from the input
  take_stated_gyro_range(4.37, &unset);
  EXPECT_FLOAT_EQ(unset.eskf.gate.gyro_full_scale_rad_s, 4.37f);
  TrackOptions none;
  take_stated_gyro_range(0, &none);  // the input states none: still off
  EXPECT_EQ(core::clipped_axes({100, 100, 100}, none.eskf.gate.gyro_full_scale_rad_s, none.eskf.gyro_clip), 0u);
  TrackOptions off;
  off.eskf.gate.gyro_full_scale_rad_s = 0;  // --set gyro_range_rad_s=0
  take_stated_gyro_range(4.37, &off);
  EXPECT_EQ(off.eskf.gate.gyro_full_scale_rad_s, 0);
  TrackOptions chosen;
  chosen.eskf.gate.gyro_full_scale_rad_s = 8.73f;
  take_stated_gyro_range(4.37, &chosen);
  EXPECT_FLOAT_EQ(chosen.eskf.gate.gyro_full_scale_rad_s, 8.73f);
}

}  // namespace
}  // namespace footnav::pipeline
