// push() of each tracker must never touch the heap: every allocation is counted by a
// replaced operator new (hence an executable of its own).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/gait/gait_analyzer.hpp"
#include "footnav/core/paper/paper_tracker.hpp"
#include "footnav/core/pair/separation_constraint.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace footnav::core;

TEST(NoAllocation, PaperTrackerPushAllocatesNothing) {
  PaperTracker tracker;
  const long before = g_allocations.load();
  double t = 0;
  for (int i = 0; i < 20000; ++i, t += 0.005) {
    ImuSample s;
    s.t_s = t;
    const bool swing = (i / 100) % 2 == 1;  // alternate stance and swing
    s.accel_b = {swing ? 8.0 * std::sin(i * 0.1) : 0.0, 0.0, kStandardGravity_mps2};
    s.gyro_b = {0.0, swing ? 4.0 : 0.0, 0.0};
    s.mag_b = {0.0, 30.0, -30.0};
    s.has_mag = (i % 7) != 0;
    if (i % 997 == 0) s.accel_b.x = NAN;
    (void)tracker.push(s);
  }
  EXPECT_GT(tracker.steps(), 10u);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, EskfTrackerPushAllocatesNothing) {
  EskfTracker tracker;
  const long before = g_allocations.load();
  double t = 0;
  for (int i = 0; i < 20000; ++i, t += 0.005) {
    ImuSample s;
    s.t_s = (i % 501 == 0) ? t - 0.005 : t;  // some repeated timestamps
    const bool swing = (i / 100) % 2 == 1;
    s.accel_b = {swing ? 8.0 * std::sin(i * 0.1) : 0.0, 0.0, kStandardGravity_mps2};
    s.gyro_b = {0.0, swing ? 4.0 : 0.0, 0.0};
    if (i % 997 == 0) s.accel_b.x = NAN;
    (void)tracker.push(s);
  }
  EXPECT_GT(tracker.steps(), 10u);
  EXPECT_GT(tracker.faults().nonfinite_samples, 0u);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, GaitAnalyzerUpdateAllocatesNothing) {
  GaitAnalyzer analyzer;
  const long before = g_allocations.load();
  uint32_t strides = 0;
  double t = 0;
  for (int i = 0; i < 20000; ++i, t += 0.005) {
    ImuSample s;
    s.t_s = t;
    const bool swing = (i / 100) % 2 == 1;
    const double phase = (i % 100) * 0.01 * 2 * 3.14159265358979;  // one rate cycle per swing
    s.accel_b = {swing ? 8.0 * std::sin(i * 0.1) : 0.0, 0.0, kStandardGravity_mps2};
    s.gyro_b = {0.0, swing ? -4.0 * std::sin(phase) : 0.0, 0.0};
    if (i % 997 == 0) s.accel_b.x = NAN;
    Pose pose;
    pose.t_s = t;
    pose.stance = !swing;
    pose.p_w = {0.01 * i, 0, swing ? 0.05 : 0.0};
    if (analyzer.update(s, pose)) ++strides;
  }
  EXPECT_GT(strides, 10u);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(NoAllocation, TwoFeetConstraintAllocatesNothing) {
  EskfTracker left, right;
  PairFrame frame;
  SeparationConstraint constraint;
  const long before = g_allocations.load();
  double t = 0;
  int applied = 0;
  for (int i = 0; i < 20000; ++i, t += 0.005) {
    ImuSample s;
    s.t_s = t;
    const bool swing = (i / 100) % 2 == 1;
    s.accel_b = {swing ? 8.0 * std::sin(i * 0.1) : 0.0, 0.0, kStandardGravity_mps2};
    s.gyro_b = {0.0, swing ? 4.0 : 0.0, 0.0};
    for (EskfTracker* foot : {&left, &right}) {
      if (foot == &right) s.accel_b.x *= 1.5;  // the right foot strides farther: the reach binds
      const TrackerOutput out = foot->push(s);
      if (!out.step_ended) continue;
      const Foot which = foot == &left ? Foot::kLeft : Foot::kRight;
      // Steps laid along x, so the frame is found whatever the synthetic motion gave.
      const Vec3 a{real(i) * real(0.001), 0, 0}, b{real(i) * real(0.001) + real(1.2), 0, 0};
      frame.add_step(which, a, b);
      constraint.add_step(which, a, b, 0);
    }
    applied += constraint.apply(&left, &right, frame);
  }
  EXPECT_TRUE(frame.ready());
  EXPECT_GT(constraint.diagnostics().updates, 0u) << applied;
  EXPECT_EQ(g_allocations.load() - before, 0);
}
