// The error-state Kalman filter, its zero-velocity detectors and tracker: properties and
// simulated walks (covariance health, ZUPT, rate independence).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/eskf/eskf.hpp"
#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/math/small_matrix.hpp"
#include "footnav/core/detectors/zero_velocity_detector.hpp"
#include "footnav/sim/simulate.hpp"

using namespace footnav::core;

namespace {

double max_asymmetry(const EskfMatrix& P) {
  double worst = 0;
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = 0; j < kEskfStates; ++j) worst = std::max(worst, std::fabs(double(P(i, j) - P(j, i))));
  return worst;
}

/// A synthetic gait: 0.6 s stance, 0.6 s swing with a smooth forward push and pitch rotation.
ImuSample gait_sample(int i, double dt) {
  ImuSample s;
  s.t_s = i * dt;
  const double cycle = 1.2, phase = std::fmod(s.t_s, cycle);
  s.accel_b = {0, 0, kStandardGravity_mps2};
  if (phase > 0.6) {
    const double u = (phase - 0.6) / 0.6;  // 0..1 over the swing
    s.accel_b.x = real(12 * std::sin(2 * kPi * u));
    s.gyro_b.y = real(5 * std::sin(2 * kPi * u));
  }
  s.accel_b.z += real(0.02 * std::sin(i * 1.3));  // a little noise-like ripple
  s.gyro_b.x = real(0.002 * std::cos(i * 0.7));
  return s;
}

}  // namespace

TEST(SmallMatrix, ProductTransposeAndInverse) {
  Matrix<2, 3> a;
  a(0, 0) = 1; a(0, 1) = 2; a(0, 2) = 3; a(1, 0) = 4; a(1, 1) = 5; a(1, 2) = 6;
  const Matrix<2, 2> aat = a * a.transposed();
  EXPECT_DOUBLE_EQ(aat(0, 0), 14);
  EXPECT_DOUBLE_EQ(aat(0, 1), 32);
  EXPECT_DOUBLE_EQ(aat(1, 1), 77);
  Mat3 m = Mat3::identity() * real(2);
  m.m[0][1] = real(0.5);
  m.m[2][0] = real(-1);
  Mat3 inv;
  ASSERT_TRUE(invert3(m, &inv));
  const Mat3 id = m * inv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(id(i, j), i == j ? 1 : 0, 1e-12);
  EXPECT_FALSE(invert3(Mat3{}, &inv));
  EXPECT_TRUE(is_positive_definite(Matrix<3, 3>::identity()));
  Matrix<2, 2> indefinite;
  indefinite(0, 0) = 1; indefinite(1, 1) = -1;
  EXPECT_FALSE(is_positive_definite(indefinite));
}

TEST(Eskf, BlockPropagationEqualsDenseProduct) {
  // F P F^T the block-sparse way must equal the dense product with F built explicitly.
  EskfTransition tr{Quat::from_euler({0.3, -0.2, 1.1}).to_matrix(), Vec3{1.5, -0.4, 9.9}, real(0.005)};
  EskfMatrix P;
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = 0; j < kEskfStates; ++j) P(i, j) = real(0.01 * std::cos(i * 0.37 + j * 0.37)) + (i == j ? 1 : 0);
  P.symmetrize();
  EskfMatrix F = EskfMatrix::identity();
  eskf_apply_transition(tr, &F);  // F * I = F
  const EskfMatrix dense = F * P * F.transposed();
  EskfMatrix fast = P;
  eskf_propagate_covariance(tr, &fast);
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = 0; j < kEskfStates; ++j) EXPECT_NEAR(fast(i, j), dense(i, j), 1e-12);
  EXPECT_NEAR(F(kEskfP, kEskfV), 0.005, 1e-15);
  EXPECT_NEAR(F(kEskfV, kEskfBa), -0.005 * tr.r_b_to_w(0, 0), 1e-15);
}

TEST(Eskf, ZeroVelocityUpdateOnAStationaryFootDrivesVelocityToZero) {
  Eskf f;
  f.reset(Quat::identity(), Vec3{});
  // Give the filter a velocity error: a push that is not there, then a still foot.
  for (int i = 0; i < 50; ++i) f.predict({1.0, 0.5, kStandardGravity_mps2}, Vec3{}, real(0.01));
  const real v0 = f.v_w().norm();
  ASSERT_GT(v0, 0.4);
  for (int i = 0; i < 100; ++i) {
    f.predict({0, 0, kStandardGravity_mps2}, Vec3{}, real(0.01));
    ASSERT_TRUE(f.update_block(kEskfV, -f.v_w(), {1e-4, 1e-4, 1e-4}));
  }
  EXPECT_LT(f.v_w().norm(), 0.005 * v0);  // from 0.5 m/s to a few mm/s in one second
  EXPECT_LT(f.covariance()(kEskfV, kEskfV), 1e-4);
  EXPECT_TRUE(is_positive_definite(f.covariance()));
}

// A foot that pitches up and back down where it stands, from rest to rest, read at 100 Hz by a
// sensor whose gyro samples lag its accelerometer's by 0 or 5 ms. Integrated without updates,
// the foot ends where it began only when gyro_delay_s is the sensor's lag: the specific force
// then turns with the attitude of its own instant (a 5 ms mismatch leaks g x 5 ms x the pitch,
// 1.5 cm over the motion).
TEST(Eskf, TheGyroDelayPairsEachSpecificForceWithTheAttitudeOfItsInstant) {
  const double dt = 0.01, period = 0.6, amplitude = 1.0;  // s, s, rad
  const auto moving = [&](double t) { return t > 0 && t < period; };
  const auto pitch = [&](double t) { return moving(t) ? amplitude * (1 - std::cos(2 * M_PI * t / period)) / 2 : 0.0; };
  const auto rate = [&](double t) { return moving(t) ? amplitude * M_PI / period * std::sin(2 * M_PI * t / period) : 0.0; };
  const auto drift = [&](double lag_s, real setting_s) {
    EskfSettings s;
    s.gyro_delay_s = setting_s;
    Eskf f(s);
    f.reset(Quat::identity(), Vec3{});
    for (int k = 1; k <= int((period + 0.2) / dt); ++k) {
      const double t = k * dt, th = pitch(t);
      // About body y: gravity's reading in the body frame turns the other way.
      const Vec3 accel_b{real(-std::sin(th) * kStandardGravity_mps2), 0,
                         real(std::cos(th) * kStandardGravity_mps2)};
      f.predict(accel_b, Vec3{0, real(rate(t - lag_s)), 0}, real(dt));
    }
    return std::hypot(double(f.p_w().x), double(f.p_w().y));
  };
  const double lag = 0.005;
  const double matched = drift(lag, real(lag)), ignored = drift(lag, 0);
  const double plain = drift(0, 0), needless = drift(0, real(lag));
  std::printf("gyro 5 ms late: %.4f m with the delay, %.4f without; gyro on time: %.4f without, %.4f with\n",
              matched, ignored, plain, needless);
  EXPECT_LT(matched, 0.3 * ignored);
  EXPECT_LT(plain, 0.3 * needless);
  EXPECT_GT(ignored, 0.01);
}

// A general row, then a direct observation of the height, with one injection for both: the
// height's residual at z + held is the one it has after the first update's own injection, so P
// is the same to the bit and the state differs only by how the two corrections are composed.
TEST(Eskf, HeldUpdatesWithOneInjectionEqualTheUpdatesInTurn) {
  Eskf f;
  f.reset(Quat::from_euler({0.1, -0.05, 0.3}), Vec3{0.002, -0.001, 0.003});
  for (int i = 0; i < 40; ++i) f.predict({0.8, -0.3, kStandardGravity_mps2 + real(0.2)}, {0.05, 0.1, -0.2}, real(0.01));
  EskfVector h;  // a heading-rate-like row: two attitude terms and the gyro bias
  h(kEskfTheta, 0) = real(0.02);
  h(kEskfTheta + 1, 0) = real(-0.05);
  for (int j = 0; j < 3; ++j) h(kEskfBg + j, 0) = real(-0.3 - 0.2 * j);
  const real ref_z = real(0.01);
  Eskf turn = f, held = f;
  ASSERT_TRUE(turn.update_scalar(h, real(0.004), real(1e-4)));
  ASSERT_TRUE(turn.update_state(kEskfP + 2, ref_z - turn.p_w().z, real(1e-6)));
  EskfVector dx;
  ASSERT_TRUE(held.update_scalar_held(h, real(0.004), real(1e-4), &dx));
  EXPECT_EQ(held.p_w().z, f.p_w().z);  // nothing injected yet
  const EskfVector dx1 = dx;
  ASSERT_TRUE(held.update_state_held(kEskfP + 2, ref_z - (held.p_w().z + dx(kEskfP + 2, 0)), real(1e-6), &dx));
  held.inject_held(dx);
  for (int i = 0; i < kEskfStates; ++i)
    for (int j = 0; j < kEskfStates; ++j) EXPECT_EQ(held.covariance()(i, j), turn.covariance()(i, j)) << i << "," << j;
  const double tol = sizeof(real) == 4 ? 1e-6 : 1e-12;
  EXPECT_NEAR(held.p_w().z, turn.p_w().z, tol);
  EXPECT_NEAR((held.p_w() - turn.p_w()).norm(), 0, tol);
  EXPECT_NEAR((held.v_w() - turn.v_w()).norm(), 0, tol);
  EXPECT_NEAR((held.gyro_bias_b() - turn.gyro_bias_b()).norm(), 0, tol);
  // Exp(a + b) q against Exp(b) Exp(a) q: they differ by less than |a| |b| (the commutator).
  Vec3 a1, a2;
  for (int k = 0; k < 3; ++k) {
    a1[k] = dx1(kEskfTheta + k, 0);
    a2[k] = dx(kEskfTheta + k, 0) - dx1(kEskfTheta + k, 0);
  }
  const double tol_q = a1.norm() * a2.norm() + tol;
  ASSERT_GT(a1.norm() * a2.norm(), 0);
  EXPECT_NEAR(held.q_b_to_w().w, turn.q_b_to_w().w, tol_q);
  EXPECT_NEAR(held.q_b_to_w().x, turn.q_b_to_w().x, tol_q);
  EXPECT_NEAR(held.q_b_to_w().y, turn.q_b_to_w().y, tol_q);
  EXPECT_NEAR(held.q_b_to_w().z, turn.q_b_to_w().z, tol_q);
  std::printf("attitude corrections %.3g and %.3g rad, the quaternions differ by %.3g\n", a1.norm(), a2.norm(),
              std::fabs(held.q_b_to_w().z - turn.q_b_to_w().z));
  EXPECT_GT(std::fabs(turn.p_w().z - f.p_w().z), 1e-4);  // the updates did move the state
}

TEST(Eskf, CovarianceStaysSymmetricAndPositiveDefiniteOverAnHourOfWalking) {
  EskfTracker tracker;
  const double dt = 0.01;  // 100 Hz: 360 000 samples
  const int n = int(3600 / dt);
  double worst_asym = 0;
  int checks = 0, pd = 0;
  for (int i = 0; i < n; ++i) {
    (void)tracker.push(gait_sample(i, dt));
    if (i % 997 == 0 && tracker.diagnostics().common.initialised) {
      const EskfMatrix& P = tracker.filter().covariance();
      worst_asym = std::max(worst_asym, max_asymmetry(P));
      ++checks;
      pd += is_positive_definite(P) ? 1 : 0;
      ASSERT_TRUE(P.is_finite()) << "sample " << i;
    }
  }
  EXPECT_GT(checks, 300);
  EXPECT_EQ(pd, checks);
  EXPECT_EQ(worst_asym, 0.0);  // symmetrised after every step
  EXPECT_GT(tracker.steps(), 2900u);  // one per 1.2 s cycle
  EXPECT_GT(tracker.diagnostics().zupts, 100000u);
}

TEST(ZeroVelocityDetector, StatisticsReadAboutOneOnNoiseAndGrowWithMotion) {
  ZeroVelocityDetectorSettings s;
  Vec3 a[20], w[20];
  for (int k = 0; k < 20; ++k) {
    const real sign = (k % 2) ? real(1) : real(-1);
    a[k] = {sign * s.accel_noise_mps2, 0, kStandardGravity_mps2};
    w[k] = {0, sign * s.gyro_noise_rad_s, 0};
  }
  for (auto stat : {ZeroVelocityStatistic::kShoe, ZeroVelocityStatistic::kAre, ZeroVelocityStatistic::kMv}) {
    s.statistic = stat;
    const real t = ZeroVelocityDetector::statistic(s, a, w, 20);
    EXPECT_GT(t, 0.2) << to_string(stat);
    EXPECT_LT(t, 1.0) << to_string(stat);  // one axis of three (or six) carries the noise
  }
  for (int k = 0; k < 20; ++k) w[k].y = 3;
  s.statistic = ZeroVelocityStatistic::kShoe;
  EXPECT_GT(ZeroVelocityDetector::statistic(s, a, w, 20), 1000);
  s.statistic = ZeroVelocityStatistic::kPaper;
  EXPECT_GT(ZeroVelocityDetector::statistic(s, a, w, 20), 1);  // 9 (rad/s)^2 > T_w
}

TEST(ZeroVelocityDetector, CountsEveryStepOfTheSimulatedWalkAtEveryRate) {
  for (double rate : {100.0, 200.0, 400.0}) {
    const auto sim = footnav::sim::simulate("straight", 7, rate);
    ASSERT_TRUE(sim.ok()) << sim.error;
    EskfTracker tracker;
    for (const ImuSample& s : sim.simulation.samples) (void)tracker.push(s);
    EXPECT_EQ(tracker.steps(), uint32_t(sim.simulation.strides.size())) << rate << " Hz";
  }
}

/// A run at 200 Hz for the rhythm's tests: standing 1 s, then swings of `swing_s` (pitch rate up
/// to 8 rad/s) between still stances of `stance_s`; the `rolling`-th stance (0-based) is a
/// rolling one instead (1 rad/s about the pitch axis, specific force still g: SHOE about 400,
/// several times the threshold the swings set), starting `rolling_at_s` into its swing's time.
struct RunSignal {
  std::vector<Vec3> accel_b, gyro_b;
};
RunSignal run_signal(int strides, int rolling, double rolling_at_s, double swing_s = 0.5, double stance_s = 0.15) {
  RunSignal r;
  const double dt = 0.005;
  auto add = [&](double seconds, auto&& f) {
    const int n = int(std::lround(seconds / dt));
    for (int k = 0; k < n; ++k) {
      Vec3 a{0, 0, kStandardGravity_mps2}, w;
      f(double(k) / n, &a, &w);
      const real noise = (r.accel_b.size() % 2) ? real(0.01) : real(-0.01);  // a sensor's noise
      a.x += noise;
      w.y += noise * real(0.1);
      r.accel_b.push_back(a);
      r.gyro_b.push_back(w);
    }
  };
  auto still = [](double, Vec3*, Vec3*) {};
  auto swing = [](double u, Vec3* a, Vec3* w) {
    w->y = real(8 * std::sin(kPi * u));
    a->x += real(12 * std::sin(2 * kPi * u));
  };
  auto roll = [](double, Vec3*, Vec3* w) { w->y += real(1.0); };
  add(1.0, still);
  for (int k = 0; k < strides; ++k) {
    if (k != rolling) {
      add(swing_s, swing);
      add(stance_s, still);
    } else {
      add(rolling_at_s, swing);
      add(0.12, roll);
      add(std::max(0.0, swing_s - rolling_at_s), swing);
      if (rolling_at_s < swing_s) add(stance_s, still);
    }
  }
  add(0.5, still);
  return r;
}

int stances_of(const RunSignal& r, real rhythm_gain) {
  ZeroVelocityDetectorSettings s;
  s.rhythm_gain = rhythm_gain;
  ZeroVelocityDetector detector(s);
  int stances = 0;
  bool was = true;
  for (std::size_t i = 0; i < r.accel_b.size(); ++i) {
    const bool now = detector.update(r.accel_b[i], r.gyro_b[i], real(0.005));
    stances += now && !was;
    was = now;
  }
  return stances;
}

// The rhythm's stance (Wahlstrom, Skog et al. 2019: the prior of a stance grows with the time
// since the last one): a rolling stance that SHOE reads several times the threshold is found
// where a run's steady rhythm expects it, and only there.
TEST(ZeroVelocityDetector, TheRhythmFindsARollingStanceWhereItIsDue) {
  // Due: one swing's time after the last stance.
  const RunSignal due = run_signal(8, 5, 0.5);
  EXPECT_EQ(stances_of(due, 1), 7);  // without the rhythm, the rolling stance is part of a swing
  EXPECT_EQ(stances_of(due, 4), 8);
  // The same plateau early in a swing (0.1 s after the stance) is no stance.
  const RunSignal early = run_signal(8, 5, 0.1);
  std::printf("stances: due %d / %d, early %d / %d (without / with the rhythm)\n", stances_of(due, 1),
              stances_of(due, 4), stances_of(early, 1), stances_of(early, 4));
  EXPECT_EQ(stances_of(early, 4), stances_of(early, 1));
  // Before any rhythm (the first stride) the threshold alone decides.
  const RunSignal first = run_signal(8, 0, 0.5);
  EXPECT_EQ(stances_of(first, 4), stances_of(first, 1));
  // A walk's cadence (strides of 1.0 s, 120 steps a minute) is no run: the same rolling
  // stance where it is due stays a swing.
  const RunSignal walk = run_signal(8, 5, 0.7, 0.7, 0.3);
  EXPECT_EQ(stances_of(walk, 1), 7);
  EXPECT_EQ(stances_of(walk, 4), 7);
}

// The detector keeps SHOE as running sums over its window (taken again in full every
// kCapacity samples); the statistic over a copy of the same window, computed afresh, must
// agree at every sample: a walk with the interval jittered by up to 30 % (the window's length
// changes), and a window longer than the samples held (the full sums on every sample).
TEST(ZeroVelocityDetector, RunningShoeSumsEqualTheStatisticOfTheWindow) {
  const auto sim = footnav::sim::simulate("straight", 7, 200.0);
  ASSERT_TRUE(sim.ok()) << sim.error;
  for (real window_s : {real(0.04), real(0.5)}) {
    ZeroVelocityDetectorSettings settings;
    settings.window_s = window_s;
    ZeroVelocityDetector detector(settings);
    constexpr int kCap = ZeroVelocityDetector::kCapacity;
    Vec3 a[kCap], w[kCap];
    real dt[kCap];
    int held = 0, lengths_seen = 0, last_n = -1, checks = 0;
    double worst = 0;
    uint32_t jitter = 12345;
    for (const ImuSample& s : sim.simulation.samples) {
      jitter = jitter * 1103515245u + 12345u;
      const real dt_s = real(0.005) * (real(0.7) + real(0.6) * real((jitter >> 16) & 1023) / real(1023));
      for (int k = kCap - 1; k > 0; --k) a[k] = a[k - 1], w[k] = w[k - 1], dt[k] = dt[k - 1];
      a[0] = s.accel_b, w[0] = s.gyro_b, dt[0] = dt_s;  // newest first
      held = held < kCap ? held + 1 : kCap;
      (void)detector.update(s.accel_b, s.gyro_b, dt_s);
      int n = 0;
      real span = 0;
      while (n < held && !(n > 0 && span >= window_s)) span += dt[n++];
      Vec3 wa[kCap], ww[kCap];
      for (int k = 0; k < n; ++k) wa[k] = a[n - 1 - k], ww[k] = w[n - 1 - k];  // oldest first
      const double expected = ZeroVelocityDetector::statistic(settings, wa, ww, n);
      const double got = detector.diagnostics().statistic;
      // Relative, with 1 (the noise floor's T) as the least scale: the simulation has no noise.
      worst = std::fmax(worst, std::fabs(got - expected) / (std::fabs(expected) + 1));
      lengths_seen += n != last_n;
      last_n = n;
      ++checks;
    }
    std::printf("window %.2f s: %d samples, %d changes of the window's length, worst %.3g\n", double(window_s),
                checks, lengths_seen, worst);
    EXPECT_GT(checks, 1000);
    if (window_s < real(0.1)) EXPECT_GT(lengths_seen, 100);  // the jitter moves the window's length
    EXPECT_LT(worst, sizeof(real) == 4 ? 1e-2 : 1e-9) << window_s;
  }
}

// The covariance propagated once per 30 ms from the summed increments (the device's cost,
// docs/eskf.md) against every 10 ms prediction over two gait cycles: the first-order blocks
// add up, so the variances stay within a few percent. With zero-velocity updates in between
// (on the covariance as last propagated) it stays symmetric and positive definite.
TEST(Eskf, CovarianceOverSummedPredictionsStaysNearTheOneOfEveryPrediction) {
  EskfSettings every3;
  every3.covariance_interval_s = real(0.03);
  Eskf each, summed(every3), updated(every3);
  const double dt = 0.01;
  double worst = 0;
  for (int i = 0; i < 240; ++i) {  // two gait cycles of 1.2 s
    const ImuSample s = gait_sample(i, dt);
    each.predict(s.accel_b, s.gyro_b, real(dt));
    summed.predict(s.accel_b, s.gyro_b, real(dt));
    updated.predict(s.accel_b, s.gyro_b, real(dt));
    if (std::fmod(s.t_s, 1.2) < 0.6) ASSERT_TRUE(updated.update_block(kEskfV, -updated.v_w(), {1e-4, 1e-4, 1e-4}));
    if (i % 3 != 2) continue;  // propagated here
    ASSERT_NEAR(summed.last_transition().dt_s, 0.03, 1e-12) << i;
    for (int k = 0; k < kEskfStates; ++k) {
      const double p1 = each.covariance()(k, k), p3 = summed.covariance()(k, k);
      worst = std::max(worst, std::fabs(p3 - p1) / p1);
    }
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst, 0.0);  // not the same computation
  EXPECT_EQ(max_asymmetry(updated.covariance()), 0.0);
  EXPECT_TRUE(is_positive_definite(updated.covariance()));
}

// The stance updates once per 40 ms after the first 0.2 s of a stance (the device's cost): the
// long stances of the simulated walk get fewer zero-velocity updates, the track stays the
// same within centimetres.
TEST(EskfTracker, StanceUpdatesOnceAnIntervalKeepTheTrack) {
  const auto sim = footnav::sim::simulate("rectangle", 3, 100);
  ASSERT_TRUE(sim.ok()) << sim.error;
  EskfTrackerSettings sparse;
  sparse.stance_update_interval_s = real(0.04);
  EskfTracker every, fewer(sparse);
  Pose a, b;
  for (const ImuSample& s : sim.simulation.samples) {
    a = every.push(s).pose;
    b = fewer.push(s).pose;
  }
  EXPECT_EQ(every.steps(), fewer.steps());
  EXPECT_LT(fewer.diagnostics().zupts, every.diagnostics().zupts * 2 / 3);
  EXPECT_GT(fewer.diagnostics().zupts, every.diagnostics().zupts / 5);
  EXPECT_LT((a.p_w - b.p_w).norm(), 0.1);
}

TEST(EskfTracker, SameWalkAtOneHundredTwoHundredAndFourHundredHertzGivesTheSameTrack) {
  Vec3 end[3];
  int k = 0;
  for (double rate : {100.0, 200.0, 400.0}) {
    const auto sim = footnav::sim::simulate("rectangle", 3, rate);
    ASSERT_TRUE(sim.ok()) << sim.error;
    EskfTracker tracker;
    Pose last;
    for (const ImuSample& s : sim.simulation.samples) last = tracker.push(s).pose;
    const Vec3 truth = sim.simulation.truth.back().p_w - sim.simulation.truth.front().p_w;
    // Each rate on its own: the closed rectangle ends near where the truth ends.
    EXPECT_LT((last.p_w - truth).norm(), 0.5) << rate << " Hz";
    end[k++] = last.p_w;
  }
  EXPECT_LT((end[0] - end[1]).norm(), 0.3);
  EXPECT_LT((end[1] - end[2]).norm(), 0.3);
}

// A standing foot whose vertical gyro bias appears after start-up: zero-velocity updates
// cannot see it (the heading drifts at the bias), the heading-rate update estimates it.
TEST(EskfTracker, HeadingRateUpdateEstimatesTheVerticalGyroBiasInStance) {
  const double dt = 0.01, bias_z = 0.01;
  double yaw_abs[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    EskfTrackerSettings st;
    st.use_yaw_rate_update = on != 0;
    EskfTracker tracker(st);
    Pose last;
    for (int i = 0; i < 3000; ++i) {
      ImuSample s;
      s.t_s = i * dt;
      s.accel_b = {0, 0, kStandardGravity_mps2};
      s.gyro_b = {0, 0, real(i < 100 ? 0.0 : bias_z)};  // clean during the start-up average
      last = tracker.push(s).pose;
    }
    yaw_abs[on] = std::fabs(double(last.q_b_to_w.to_euler().yaw));
    if (on) EXPECT_NEAR(tracker.filter().gyro_bias_b().z, bias_z, 0.2 * bias_z);
    if (on) EXPECT_GT(tracker.diagnostics().yaw_rate_updates, 2000u);
  }
  EXPECT_GT(yaw_abs[0], 0.2);               // 29 s at 0.01 rad/s unaided
  EXPECT_LT(yaw_abs[1], 0.25 * yaw_abs[0]);  // held once the bias is estimated
}

TEST(EskfTracker, StillRateGateKeepsAStancePivotOutOfTheGyroBias) {
  // A standing foot with a vertical gyro bias of 0.004 rad/s that pivots slowly about the
  // vertical (0.06 rad/s, 1 s in every 3 s) without leaving its stance: the pivot is rotation,
  // not bias. The ZARU on every stance sample takes part of it as bias; gated to the samples
  // below 0.03 rad/s it finds the bias alone.
  const double dt = 0.01, bias_z = 0.004, pivot_rad_s = 0.06;
  double bias_found[2] = {0, 0};
  uint64_t pivot_samples_in_stance = 0;
  for (int gated = 0; gated < 2; ++gated) {
    EskfTrackerSettings st;
    st.use_zaru = true;
    st.still_rate_max_rad_s = gated ? real(0.03) : real(0);
    EskfTracker tracker(st);
    for (int i = 0; i < 6000; ++i) {
      ImuSample s;
      s.t_s = i * dt;
      s.accel_b = {0, 0, kStandardGravity_mps2};
      const bool pivot = i >= 100 && std::fmod(s.t_s, 3.0) < 1.0;
      s.gyro_b = {0, 0, real(i < 100 ? 0.0 : bias_z + (pivot ? pivot_rad_s : 0.0))};
      tracker.push(s);
      if (pivot && !gated && tracker.in_stance()) ++pivot_samples_in_stance;
    }
    bias_found[gated] = double(tracker.filter().gyro_bias_b().z);
  }
  EXPECT_GT(pivot_samples_in_stance, 1500u);        // the pivot is stance to the detector
  EXPECT_GT(bias_found[0], bias_z + 0.005);          // ungated: the pivot leaks into the bias
  EXPECT_NEAR(bias_found[1], bias_z, 0.2 * bias_z);  // gated: the bias alone
}

// A foot that moves where it stands: 0.8 s of motion integrating to 10 cm while it turns at
// 1 rad/s at most (a stepping foot reaches 2.4 rad/s and more). The detector calls the swing in
// place and the tracker holds the foot; the same motion at a stepping rate moves it.
TEST(EskfTracker, AGivenStanceTakesTheDetectorsPlace) {
  const auto sim = footnav::sim::simulate("rectangle", 3, 100);
  ASSERT_TRUE(sim.ok()) << sim.error;
  EskfTracker by_detector, given_same, given_still;
  uint64_t differ = 0;
  for (const ImuSample& s : sim.simulation.samples) {
    const Pose a = by_detector.push(s).pose;
    // The detector's own verdict, given from outside: the same filter, bit for bit.
    const Pose b = given_same.push(s, a.stance).pose;
    ASSERT_EQ(a.p_w.x, b.p_w.x);
    ASSERT_EQ(a.p_w.y, b.p_w.y);
    ASSERT_EQ(a.stance, b.stance);
    // A foot said to stand all along takes no step, whatever the detector sees.
    given_still.push(s, true);
    differ += a.stance ? 0 : 1;
  }
  EXPECT_GT(differ, 100u);
  EXPECT_GT(by_detector.steps(), 10u);
  EXPECT_EQ(given_same.steps(), by_detector.steps());
  EXPECT_EQ(given_still.steps(), 0u);
}

TEST(EskfTracker, SwingInPlaceHoldsTheFootAndIsNoStep) {
  // A foot that rolls about x (at `rate` at most) while it moves `net` forward; the specific
  // force turns with it. Slow and short: a swing in place, held. Fast, or slow but far: a step.
  struct Case {
    double rate, net;
    bool held;
  };
  for (const Case c : {Case{1.0, 0.10, true}, Case{3.0, 0.10, false}, Case{1.0, 0.40, false}}) {
    EskfTracker tracker;
    const double dt = 0.005, duration = 0.8;
    const int T = int(duration / dt + 0.5);
    Pose last;
    int i = 0;
    double roll = 0;
    auto push = [&](double accel_x, double rate_x) {
      ImuSample s;
      s.t_s = i++ * dt;
      roll += rate_x * dt;
      const double g = kStandardGravity_mps2;
      s.accel_b = Vec3{real(accel_x), real(g * std::sin(roll)), real(g * std::cos(roll) + 0.01 * std::sin(i * 1.3))};
      s.gyro_b = Vec3{real(rate_x + 0.001 * std::cos(i * 0.7)), 0, 0};
      last = tracker.push(s).pose;
    };
    for (int k = 0; k < 400; ++k) push(0, 0);
    for (int k = 0; k < T; ++k)
      push(c.net * 2 * kPi / (duration * duration) * std::sin(2 * kPi * k / T), k < T / 2 ? c.rate : -c.rate);
    for (int k = 0; k < 200; ++k) push(0, 0);
    SCOPED_TRACE(::testing::Message() << "rate " << c.rate << " rad/s, net " << c.net << " m");
    if (c.held) {
      EXPECT_EQ(tracker.diagnostics().common.in_place_swings, 1u);
      EXPECT_EQ(tracker.steps(), 0u);
      EXPECT_LT(Vec3(last.p_w.x, last.p_w.y, 0).norm(), 0.01);
    } else {
      EXPECT_EQ(tracker.diagnostics().common.in_place_swings, 0u);
      EXPECT_EQ(tracker.steps(), 1u);
      EXPECT_NEAR(last.p_w.x, c.net, 0.3 * c.net);
    }
  }
}

namespace footnav::core {
namespace {

// A sensor 6 cm above the contact its foot rolls about: the estimator finds that height from the
// rigid-body accelerations alone, and a foot that never rolls leaves the prior in force.
TEST(RollingPivot, FindsTheSensorHeightOverTheContact) {
  RollingPivotSettings settings;
  settings.prior_height_m = real(0.05);
  settings.min_rate_rad_s = 0;  // every sample counts
  const Vec3 r_w{real(-0.10), real(0.01), real(0.06)};
  const real dt = real(0.005);
  RollingPivot pivot(settings);
  Vec3 prev;
  for (int k = 0; k < 2000; ++k) {
    const real t = k * dt;
    const Vec3 w{real(0.5 * std::sin(3 * t)), real(2.0 * std::sin(5 * t)), real(0.2 * std::cos(7 * t))};
    const Vec3 alpha = (w - prev) / dt;  // the estimator's own difference
    const Vec3 accel = alpha.cross(r_w) + w.cross(w.cross(r_w));
    pivot.add(w, accel, dt, k == 0);
    prev = w;
  }
  pivot.solve();
  // 10 s of rolling against a prior of 1 s: the blend is 10/11 of the samples' answer.
  EXPECT_NEAR(pivot.height_m(), (10 * 0.06 + 1 * 0.05) / 11, 2e-3);

  RollingPivot still(settings);
  for (int k = 0; k < 2000; ++k) still.add(Vec3{}, Vec3{0, 0, real(0.01)}, dt, k == 0);
  still.solve();
  EXPECT_EQ(still.height_m(), real(0.05));
}

}  // namespace
}  // namespace footnav::core

// A gyro set to +-250 deg/s clips the swing's pitch rate on every stride: the attitude misses
// that rotation. Told the range, the tracker takes the clipped readings as attitude noise and
// the zero-velocity updates correct it; the walk ends nearer the truth than without.
TEST(EskfTracker, AKnownGyroRangeTurnsClippedReadingsIntoAttitudeNoise) {
  footnav::sim::SensorModelSettings sensor;
  sensor.gyro.full_scale_dps = 250;
  const auto sim = footnav::sim::simulate("rectangle", 3, 200, sensor);
  ASSERT_TRUE(sim.ok()) << sim.error;
  ASSERT_GT(sim.simulation.diagnostics.gyro_saturated, 100u);  // the walk does clip
  EskfTrackerSettings told;
  told.gate.gyro_full_scale_rad_s = real(250 * kDegToRad);
  EskfTracker blind, knowing(told);
  Pose a, b;
  for (const ImuSample& s : sim.simulation.samples) {
    a = blind.push(s).pose;
    b = knowing.push(s).pose;
  }
  EXPECT_EQ(blind.diagnostics().clipped_rates, 0u);
  EXPECT_GT(knowing.diagnostics().clipped_rates, sim.simulation.diagnostics.gyro_saturated / 2);
  const Vec3 truth = sim.simulation.truth.back().p_w - sim.simulation.truth.front().p_w;
  const double blind_error = (a.p_w - truth).norm(), knowing_error = (b.p_w - truth).norm();
  EXPECT_LT(knowing_error, 0.5 * blind_error) << blind_error << " m without the range, " << knowing_error << " with it";
}
