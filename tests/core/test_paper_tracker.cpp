#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/paper/paper_tracker.hpp"

using namespace footnav::core;

namespace {
// Small deterministic noise for the tests (no dependence on <random>'s distributions).
struct Noise {
  uint64_t s = 0x9E3779B97F4A7C15ull;
  double uniform() {
    s ^= s << 13; s ^= s >> 7; s ^= s << 17;
    return double(s >> 11) / double(1ull << 53);
  }
  double normal() {
    double u1 = uniform(), u2 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
};

ImuSample still_sample(double t, Noise& n, const Quat& q) {
  ImuSample s;
  s.t_s = t;
  const Vec3 f = q.rotate_inverse(Vec3{} - kGravity_w);
  // MPU-6050-like white noise at 100 Hz: 400 ug/sqrt(Hz), 0.005 deg/s/sqrt(Hz).
  const double sa = 400e-6 * 9.80665 * std::sqrt(50.0), sg = 0.005 * kDegToRad * std::sqrt(50.0);
  s.accel_b = f + Vec3{sa * n.normal(), sa * n.normal(), sa * n.normal()};
  s.gyro_b = Vec3{0.001 + sg * n.normal(), -0.0005 + sg * n.normal(), 0.0004 + sg * n.normal()};
  s.mag_b = q.rotate_inverse(Vec3{0, 35, -35});
  s.has_mag = true;
  return s;
}
}  // namespace

TEST(PaperTracker, StandStillHourDoesNotMove) {
  PaperTracker tr;
  Noise n;
  const Quat q = Quat::from_euler({0.2, -0.1, 0.7});  // any mounting
  TrackerOutput out;
  const int rate = 100;
  for (int i = 0; i < 3600 * rate; ++i) out = tr.push(still_sample(i / double(rate), n, q));
  EXPECT_EQ(tr.steps(), 0u);
  EXPECT_EQ(out.pose.p_w.norm(), 0.0);
  EXPECT_TRUE(out.pose.stance);
  // The attitude stays on the truth: roll and pitch from gravity, yaw from the compass.
  const Euler e = out.pose.q_b_to_w.to_euler();
  EXPECT_NEAR(e.roll, 0.2, 0.01);
  EXPECT_NEAR(e.pitch, -0.1, 0.01);
  EXPECT_NEAR(wrap_angle(e.yaw - 0.7), 0, 2 * kDegToRad);
  EXPECT_EQ(tr.diagnostics().timed_fusions, 29u);  // every 2 minutes after initialisation
}

TEST(PaperTracker, InitialisesAttitudeFromTheFirstStance) {
  PaperTracker tr;
  Noise n;
  const Quat q = Quat::from_euler({2.5, 0.4, -1.9});  // upside-down-ish mounting
  for (int i = 0; i < 200; ++i) tr.push(still_sample(i * 0.01, n, q));
  ASSERT_TRUE(tr.diagnostics().common.initialised);
  const Euler e = tr.push(still_sample(2.0, n, q)).pose.q_b_to_w.to_euler();
  EXPECT_NEAR(wrap_angle(e.roll - 2.5), 0, 0.01);
  EXPECT_NEAR(e.pitch, 0.4, 0.01);
  EXPECT_NEAR(wrap_angle(e.yaw + 1.9), 0, 0.02);
}

TEST(PaperTracker, OneSwingIsOneStepEndingAtRest) {
  PaperTracker tr;
  Noise n;
  const Quat level;
  double t = 0;
  const double dt = 0.005;
  for (int i = 0; i < 400; ++i, t += dt) tr.push(still_sample(t, n, level));
  // 0.5 s swing: forward acceleration a sine (0.4 m), with the foot rotating about y.
  const int T = 100;
  TrackerOutput out;
  for (int k = 0; k < T; ++k, t += dt) {
    ImuSample s = still_sample(t, n, level);
    const double ph = 2 * M_PI * k / T;
    s.accel_b.x += 0.4 * 2 * M_PI / (0.5 * 0.5) * std::sin(ph);
    // A roll to and fro about the direction of travel: C2 holds through the swing and the
    // net rotation is zero, so the forward acceleration stays forward.
    s.gyro_b.x += k < T / 2 ? 3.0 : -3.0;
    out = tr.push(s);
  }
  for (int i = 0; i < 200; ++i, t += dt) {
    out = tr.push(still_sample(t, n, level));
    if (out.step_ended) break;
  }
  ASSERT_EQ(tr.steps(), 1u);
  EXPECT_TRUE(out.step_ended);
  EXPECT_EQ(out.pose.v_w.norm(), 0.0);
  EXPECT_NEAR(out.step.p_end_w.x, 0.4, 0.05);
  EXPECT_EQ(out.step.height_class, 0);
  EXPECT_NEAR(out.step.p_end_w.z, 0.0, 1e-9);  // level step: height change forced to zero
}

TEST(PaperTracker, NonFiniteAndRepeatedSamplesAreCountedNotIntegrated) {
  PaperTracker tr;
  Noise n;
  for (int i = 0; i < 300; ++i) tr.push(still_sample(i * 0.01, n, Quat{}));
  ImuSample bad = still_sample(3.0, n, Quat{});
  bad.accel_b.x = NAN;
  TrackerOutput out = tr.push(bad);
  EXPECT_TRUE(out.pose.p_w.is_finite());
  ImuSample rep = still_sample(3.0, n, Quat{});
  out = tr.push(rep);
  ImuSample mag = still_sample(3.01, n, Quat{});
  mag.mag_b.y = NAN;
  out = tr.push(mag);
  EXPECT_EQ(tr.faults().nonfinite_samples, 1u);
  EXPECT_EQ(tr.faults().repeated_timestamps, 1u);
  EXPECT_EQ(tr.faults().nonfinite_mag, 1u);
  EXPECT_TRUE(out.pose.q_b_to_w.is_finite());
  ImuSample back = still_sample(2.0, n, Quat{});
  tr.push(back);
  EXPECT_EQ(tr.faults().backward_timestamps, 1u);
  ImuSample gap = still_sample(10.0, n, Quat{});
  tr.push(gap);
  EXPECT_EQ(tr.faults().gaps, 1u);
}

TEST(PaperTracker, WithoutMagnetometerHeadingComesFromTheGyro) {
  PaperTrackerSettings s;
  s.use_magnetometer = false;
  PaperTracker tr(s);
  Noise n;
  TrackerOutput out;
  for (int i = 0; i < 500; ++i) out = tr.push(still_sample(i * 0.01, n, Quat::from_euler({0, 0, 1.0})));
  EXPECT_NEAR(out.pose.q_b_to_w.to_euler().yaw, 0.0, 0.01);  // yaw starts at 0 without a compass
}

namespace {
struct SwingResult {
  bool swing_ended = false, step_ended = false;
  Vec3 p_w;  ///< m: the foot after the swing
};

/// Paper chain with the adaptive stance: 2 s standing, then a forward push and back lasting
/// `duration_s` that moves the foot `net_m` along x while it turns about x at +-`rate_rad_s`,
/// then standing until the swing ends.
SwingResult adaptive_swing(double duration_s, double net_m, double rate_rad_s, PaperTracker* tr) {
  Noise n;
  const Quat level;
  double t = 0;
  const double dt = 0.005;
  for (int i = 0; i < 400; ++i, t += dt) tr->push(still_sample(t, n, level));
  const int T = int(duration_s / dt + 0.5);
  for (int k = 0; k < T; ++k, t += dt) {
    ImuSample s = still_sample(t, n, level);
    s.accel_b.x += net_m * 2 * M_PI / (duration_s * duration_s) * std::sin(2 * M_PI * k / T);
    s.gyro_b.x += k < T / 2 ? rate_rad_s : -rate_rad_s;
    tr->push(s);
  }
  SwingResult r;
  for (int i = 0; i < 200; ++i, t += dt) {
    const TrackerOutput out = tr->push(still_sample(t, n, level));
    r.swing_ended = r.swing_ended || out.swing_ended;
    r.step_ended = r.step_ended || out.step_ended;
    r.p_w = out.pose.p_w;
    if (out.swing_ended) break;
  }
  return r;
}

PaperTrackerSettings adaptive_settings() {
  PaperTrackerSettings st;
  st.adaptive_stance = true;
  return st;
}

/// The swing ended, and it was the tracker's first swing that is no step.
void expect_swing_but_no_step(const SwingResult& r, const PaperTracker& tr) {
  EXPECT_TRUE(r.swing_ended);
  EXPECT_FALSE(r.step_ended);
  EXPECT_EQ(tr.steps(), 0u);
  EXPECT_EQ(tr.diagnostics().common.short_swings + tr.diagnostics().common.in_place_swings, 1u);
}
}  // namespace

TEST(PaperTracker, AdaptiveStanceShortSwingMovesTheFootButIsNoStep) {
  PaperTracker tr(adaptive_settings());
  // A 0.1 s twitch (shorter than min_swing_s = 0.3 s) turning at a stepping rate, 2 cm net.
  const SwingResult r = adaptive_swing(0.1, 0.02, 3.0, &tr);
  expect_swing_but_no_step(r, tr);
  EXPECT_GT(r.p_w.x, 0.005);  // the twitch's displacement is kept
}

TEST(PaperTracker, AdaptiveStanceSwingInPlaceHoldsTheFoot) {
  PaperTracker tr(adaptive_settings());
  // 0.8 s of motion (a step's duration) integrating to 10 cm, but the foot never turns faster
  // than 1 rad/s (a stepping foot reaches 2.4 rad/s and more): a foot moving where it stands.
  const SwingResult r = adaptive_swing(0.8, 0.10, 1.0, &tr);
  expect_swing_but_no_step(r, tr);
  EXPECT_LT(r.p_w.norm(), 1e-6);
  // The same motion at a stepping rate is a step of about 10 cm.
  PaperTracker stepping(adaptive_settings());
  const SwingResult s = adaptive_swing(0.8, 0.10, 3.0, &stepping);
  EXPECT_TRUE(s.step_ended);
  EXPECT_GT(s.p_w.x, 0.05);
}
