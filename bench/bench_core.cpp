// Per-sample cost of the core: each tracker's push(), each stance detector, the smoother.
// items_per_second is samples per second on one core.
#include <benchmark/benchmark.h>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/detectors/gait_detector.hpp"
#include "footnav/core/paper/paper_tracker.hpp"
#include "footnav/core/detectors/zero_velocity_detector.hpp"
#include "footnav/pipeline/rts_smoother.hpp"
#include "footnav/pipeline/track.hpp"
#include "long_walk.hpp"

namespace {

using namespace footnav;

// Whole walks per iteration so that every branch (start-up, swing, stance, step end) is timed
// in its natural proportion; a fresh tracker each time since time cannot go back.
template <class Tracker>
void run_tracker(benchmark::State& state) {
  const auto& walk = bench::short_walk();
  for (auto _ : state) {
    Tracker tracker;
    for (const core::ImuSample& s : walk) benchmark::DoNotOptimize(tracker.push(s));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(walk.size()));
}

void BM_PaperTrackerPush(benchmark::State& state) { run_tracker<core::PaperTracker>(state); }
void BM_EskfTrackerPush(benchmark::State& state) { run_tracker<core::EskfTracker>(state); }

// The forward pass with the smoother's recording, then the backward pass, per sample.
void BM_EskfSmootherForward(benchmark::State& state) {
  const auto& walk = bench::short_walk();
  for (auto _ : state) {
    core::EskfTracker tracker;
    pipeline::RtsSmoother smoother;
    for (const core::ImuSample& s : walk)
      if (tracker.push(s).advanced) smoother.push(tracker.filter());
    benchmark::DoNotOptimize(smoother.size());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(walk.size()));
}

void BM_EskfSmootherBackward(benchmark::State& state) {
  const auto& walk = bench::short_walk();
  core::EskfTracker tracker;
  pipeline::RtsSmoother recorded;
  for (const core::ImuSample& s : walk)
    if (tracker.push(s).advanced) recorded.push(tracker.filter());
  for (auto _ : state) benchmark::DoNotOptimize(recorded.smooth());  // reads its records only
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(recorded.size()));
}

// pipeline::track() on the walk in memory: the tracker plus gathering the final poses.
void BM_PipelineTrack(benchmark::State& state, const char* method) {
  const auto& walk = bench::short_walk();
  pipeline::TrackOptions options;
  options.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::track(walk, options));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(walk.size()));
}

// The paper's gait detector (Eq. 9-11) alone; accel_b stands in for accel_w (same cost).
void BM_GaitDetector(benchmark::State& state) {
  const auto& walk = bench::short_walk();
  for (auto _ : state) {
    core::GaitDetector detector;
    double last_t = walk.front().t_s;
    for (const core::ImuSample& s : walk) {
      benchmark::DoNotOptimize(detector.update(s.accel_b, s.gyro_b, core::real(s.t_s - last_t)));
      last_t = s.t_s;
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(walk.size()));
}

void BM_ZeroVelocityDetector(benchmark::State& state, core::ZeroVelocityStatistic statistic) {
  const auto& walk = bench::short_walk();
  core::ZeroVelocityDetectorSettings settings;
  settings.statistic = statistic;
  for (auto _ : state) {
    core::ZeroVelocityDetector detector(settings);
    double last_t = walk.front().t_s;
    for (const core::ImuSample& s : walk) {
      benchmark::DoNotOptimize(detector.update(s.accel_b, s.gyro_b, core::real(s.t_s - last_t)));
      last_t = s.t_s;
    }
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(walk.size()));
}

using S = core::ZeroVelocityStatistic;
BENCHMARK(BM_PaperTrackerPush)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EskfTrackerPush)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EskfSmootherForward)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EskfSmootherBackward)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PipelineTrack, paper, "paper")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PipelineTrack, eskf, "eskf")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PipelineTrack, eskf_smooth, "eskf-smooth")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaitDetector)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ZeroVelocityDetector, shoe, S::kShoe)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ZeroVelocityDetector, are, S::kAre)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ZeroVelocityDetector, mag, S::kMag)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ZeroVelocityDetector, mv, S::kMv)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ZeroVelocityDetector, paper, S::kPaper)->Unit(benchmark::kMillisecond);

}  // namespace
