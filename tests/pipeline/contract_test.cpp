// One contract, one answer: for every registered method, the batch call, the stream (what
// `footnav track` and `footnav stream` run) and the firmware's loop built for the host (push,
// then finish at the end of the input) give the same steps, on a simulated walk and a real one.
// The float build of that loop on the Cortex-M3 is held to the host's in tests/firmware.
// Python's batch and streaming calls are held to the same in python/tests/test_stream.py.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "footnav/io/read_recording.hpp"
#include "footnav/pipeline/methods.hpp"
#include "footnav/pipeline/stream_track.hpp"
#include "footnav/pipeline/track.hpp"
#include "footnav/sim/simulate.hpp"
#include "test_paths.hpp"
#include "walk_loop.hpp"

namespace footnav::pipeline {
namespace {

class StepSink : public TrackSink {
 public:
  std::vector<core::StepEvent> steps;
  uint64_t poses = 0;
  void pose(uint64_t, const core::Pose&) override { ++poses; }
  void step(const core::StepEvent& s) override { steps.push_back(s); }
};

/// The firmware's own loop (firmware/walk_loop.hpp), built for the host: the core tracker alone.
std::vector<core::StepEvent> core_loop(const MethodInfo& m, const std::vector<core::ImuSample>& samples) {
  const auto tracker = m.make(TrackOptions{});
  std::vector<core::StepEvent> steps;
  fw::walk_loop(*tracker, uint32_t(samples.size()), [&](uint32_t i) { return tracker->push(samples[i]); },
                [&steps](const core::StepEvent& e) { steps.push_back(e); });
  return steps;
}

void expect_same_steps(const std::vector<core::StepEvent>& a, const std::vector<core::StepEvent>& b,
                       const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].index, b[k].index) << what << " step " << k;
    EXPECT_EQ(a[k].first_sample, b[k].first_sample) << what << " step " << k;
    EXPECT_EQ(a[k].p_end_sample, b[k].p_end_sample) << what << " step " << k;
    EXPECT_EQ(a[k].t_end_s, b[k].t_end_s) << what << " step " << k;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(a[k].p_end_w[i], b[k].p_end_w[i], 1e-9) << what << " step " << k << " axis " << i;
      EXPECT_NEAR(a[k].p_start_w[i], b[k].p_start_w[i], 1e-9) << what << " step " << k << " axis " << i;
    }
  }
}

void check_every_method(const std::vector<core::ImuSample>& samples, const std::string& name) {
  ASSERT_FALSE(samples.empty()) << name;
  for (const MethodInfo& m : methods()) {
    const std::string what = name + " / " + std::string(m.name);
    TrackOptions options;
    options.method = std::string(m.name);
    const TrackResult batch = track(samples, options);
    ASSERT_TRUE(batch.error.empty()) << what << ": " << batch.error;
    EXPECT_GE(batch.steps.size(), 3u) << what;  // something to compare, even for the weakest detector
    EXPECT_EQ(batch.poses.size(), samples.size()) << what;

    StepSink sink;
    StreamTracker stream(options, &sink);
    for (const core::ImuSample& s : samples) stream.push(s);
    stream.finish();
    EXPECT_EQ(sink.poses, samples.size()) << what;
    expect_same_steps(batch.steps, sink.steps, what + " (batch vs stream)");
    // Consecutive steps meet: each starts where the foot stood after the previous one.
    for (size_t k = 1; k < batch.steps.size(); ++k) {
      if (batch.steps[k].first_sample != batch.steps[k - 1].p_end_sample + 1) continue;  // a swing between
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(batch.steps[k].p_start_w[i], batch.steps[k - 1].p_end_w[i], 1e-9) << what << " step " << k;
    }
    if (m.offline) continue;  // smoothing needs the whole walk: no core loop gives it
    expect_same_steps(batch.steps, core_loop(m, samples), what + " (batch vs core loop)");
    // The step's end is the foot's position at its sample, final.
    for (const core::StepEvent& e : batch.steps) {
      ASSERT_LT(e.p_end_sample, batch.poses.size()) << what;
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(batch.poses[e.p_end_sample].p_w[i], e.p_end_w[i], 1e-9) << what;
    }
  }
}

TEST(TrackerContract, EveryMethodGivesTheSameStepsEverywhereOnASimulatedWalk) {
  const sim::SimulationResult r = sim::simulate("paper-1", 3);
  ASSERT_TRUE(r) << r.error;
  check_every_method(r.simulation.samples, "paper-1");
}

TEST(TrackerContract, EveryMethodGivesTheSameStepsEverywhereOnARealWalk) {
  const std::string dir = footnav::test::data_dir();
  if (dir.empty()) GTEST_SKIP() << "shared recordings not found (FOOTNAV_DATA): skipped";
  const std::string path = dir + "/xio-gait-tracking/short_walk.csv";
  auto rec = io::read_recording(path, io::ReadOptions{});
  ASSERT_TRUE(rec.ok()) << rec.error().to_string();
  check_every_method(rec.value().samples, "xio short walk");
}

}  // namespace
}  // namespace footnav::pipeline
