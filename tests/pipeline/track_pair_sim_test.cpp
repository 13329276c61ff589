// Two feet on the simulator: the fused feet against each foot alone, on walks whose truth and
// true separation are known. The figures print, and bound what the fusion must keep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "footnav/pipeline/track_pair.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/simulate_pair.hpp"

namespace footnav::pipeline {
namespace {

/// A track's world into the truth's: the tracker's world is its sensor's start (x along the
/// sensor's heading); the pair's world is the left's.
struct ToTruth {
  double c = 1, s = 0;
  core::Vec3 t;
  explicit ToTruth(const sim::TruthSample& start) {
    const double yaw = double(start.q_b_to_w.yaw());
    c = std::cos(yaw);
    s = std::sin(yaw);
    t = start.p_w;
  }
  core::Vec3 operator()(const core::Vec3& p) const {
    return {core::real(c * p.x - s * p.y) + t.x, core::real(s * p.x + c * p.y) + t.y, p.z + t.z};
  }
};

double error_2d(const core::Vec3& a, const core::Vec3& b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

struct FinalErrors {
  double alone = 0;  ///< m: mean of the two feet's final 2D errors, each foot tracked alone
  double fused = 0;  ///< m: the same, fused
  double max_true_separation_m = 0;
  double max_normalised = 0;  ///< the constraint's g left after its updates
};

FinalErrors final_errors(const sim::PairSimulation& pair, const PairOptions& options) {
  FinalErrors e;
  const ToTruth left_to_truth(pair.left.truth.front());
  // Each foot alone, in its own world.
  for (const sim::Simulation* s : {&pair.left, &pair.right}) {
    const TrackResult r = track(s->samples, options.track);
    const ToTruth to_truth(s->truth.front());
    e.alone += error_2d(to_truth(r.poses.back().p_w), s->truth.back().p_w) / 2;
  }
  const PairResult fused = track_pair(pair.left.samples, pair.right.samples, options);
  EXPECT_TRUE(fused.error.empty()) << fused.error;
  EXPECT_TRUE(fused.frame_ready);
  // Both in the pair's world, the left's: one transform for both feet.
  e.fused = (error_2d(left_to_truth(fused.left.poses.back().p_w), pair.left.truth.back().p_w) +
             error_2d(left_to_truth(fused.right.poses.back().p_w), pair.right.truth.back().p_w)) / 2;
  for (const double d : sim::truth_separation(pair)) e.max_true_separation_m = std::max(e.max_true_separation_m, d);
  e.max_normalised = double(fused.separation.max_after);
  return e;
}

TEST(TrackPairSim, TenMinuteWalkFusedFeetEndCloserThanEachAlone) {
  const sim::WalkPlan plan = sim::rectangle_laps_plan(600);
  double alone = 0, fused = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const sim::PairSimulationResult sim = sim::simulate_pair(plan, seed);
    ASSERT_TRUE(sim.ok()) << sim.error;
    const FinalErrors e = final_errors(sim.pair, PairOptions{});
    std::printf("seed %llu: final 2D error alone %.3f m, fused %.3f m (%.0f %%); true separation up to %.2f m, g after %.3f\n",
                (unsigned long long)seed, e.alone, e.fused, 100 * e.fused / e.alone, e.max_true_separation_m,
                e.max_normalised);
    // The feet never farther apart than the reach plus the constraint's own sigma.
    const core::SeparationSettings reach;
    EXPECT_LE(e.max_normalised, 1 + double(reach.distance_std_m / reach.lateral_reach_m));
    alone += e.alone / 5;
    fused += e.fused / 5;
  }
  std::printf("5 seeds: alone %.3f m, fused %.3f m (%.0f %%)\n", alone, fused, 100 * fused / alone);
  // Measured: 70 % on the default (docs/two_feet.md); the two feet's common heading error stays.
  EXPECT_LT(fused, 0.9 * alone);
}

}  // namespace
}  // namespace footnav::pipeline

namespace footnav::pipeline {
namespace {

// A second device's clock: the right stamps late and running fast. Aligned from the gait, the
// fused feet come out as on one clock.
TEST(TrackPairSim, TheRightClocksOffsetAndDriftAreFoundFromTheGait) {
  sim::PairSimulationOptions late;
  late.right_clock_offset_s = 0.737;
  late.right_clock_drift = 200e-6;
  const sim::WalkPlan plan = sim::rectangle_laps_plan(300);
  const sim::PairSimulationResult common = sim::simulate_pair(plan, 3);
  const sim::PairSimulationResult shifted = sim::simulate_pair(plan, 3, sim::kPaperRate_hz, {}, late);
  ASSERT_TRUE(common.ok() && shifted.ok());
  const PairResult one_clock = track_pair(common.pair.left.samples, common.pair.right.samples, PairOptions{});
  PairOptions gait_clock;
  gait_clock.estimate_clock = true;
  const PairResult aligned = track_pair(shifted.pair.left.samples, shifted.pair.right.samples, gait_clock);
  ASSERT_TRUE(aligned.error.empty()) << aligned.error;
  ASSERT_TRUE(aligned.clock_estimated);
  // t_left = t_right + offset + drift (t_right - reference): the stamps' own error undone.
  const double t = 150;
  const double stamped = t + late.right_clock_offset_s + late.right_clock_drift * t;
  const double error_s = aligned.clock.to_left(stamped) - t;
  std::printf("right clock: offset %+.4f s +- %.4f s, drift %+.1f ppm +- %.1f ppm; at 150 s %+.1f ms off\n",
              aligned.clock.offset_s, aligned.clock.offset_std_s, aligned.clock.drift * 1e6, aligned.clock.drift_std * 1e6,
              error_s * 1e3);
  EXPECT_LT(std::abs(error_s), 0.01);
  EXPECT_LT(std::abs(error_s), 3 * aligned.clock.offset_std_s + 0.002);
  // The same steps, and the feet end where they end on one clock.
  EXPECT_EQ(aligned.steps.size(), one_clock.steps.size());
  EXPECT_LT(error_2d(aligned.right.poses.back().p_w, one_clock.right.poses.back().p_w), 0.1);
  EXPECT_LT(error_2d(aligned.left.poses.back().p_w, one_clock.left.poses.back().p_w), 0.1);
}

}  // namespace
}  // namespace footnav::pipeline
