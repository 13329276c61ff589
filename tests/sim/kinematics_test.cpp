// The truth kinematics and the ideal IMU must agree: integrating the noise-free specific
// force and rate from the true initial state reproduces the true trajectory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "footnav/core/math/conventions.hpp"
#include "footnav/sim/simulate.hpp"

namespace footnav::sim {
namespace {

using core::Quat;
using core::Vec3;

Simulation ideal(std::string_view scenario, double rate_hz) {
  SimulationResult r = simulate(scenario, 1, rate_hz, SensorModelSettings::ideal());
  EXPECT_TRUE(r.ok()) << r.error;
  return r.simulation;
}

// dq/dt = q (0, w) / 2 over one sample interval by Runge-Kutta 4, with the rate at the start,
// the middle and the end of the interval.
Quat rk4(const Quat& q, const Vec3& w0, const Vec3& wm, const Vec3& w1, double dt) {
  auto f = [](const Quat& qq, const Vec3& w) {
    const Quat d = qq * Quat{0, w.x, w.y, w.z};
    return Quat{d.w / 2, d.x / 2, d.y / 2, d.z / 2};
  };
  auto add = [](const Quat& a, const Quat& b, double s) {
    return Quat{a.w + b.w * s, a.x + b.x * s, a.y + b.y * s, a.z + b.z * s};
  };
  const Quat k1 = f(q, w0), k2 = f(add(q, k1, dt / 2), wm), k3 = f(add(q, k2, dt / 2), wm),
             k4 = f(add(q, k3, dt), w1);
  Quat out{q.w + dt / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w),
           q.x + dt / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
           q.y + dt / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
           q.z + dt / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z)};
  return out.normalized();
}

struct Drift {
  double position_m = 0;
  double attitude_rad = 0;
};

// Strapdown integration of the ideal samples from the true initial state.
Drift integrate(const Simulation& sim) {
  Quat q = sim.truth[0].q_b_to_w;
  Vec3 v = sim.truth[0].v_w, p = sim.truth[0].p_w;
  Vec3 a_prev = q.rotate(sim.samples[0].accel_b) + core::kGravity_w;
  Drift d;
  const size_t n = sim.samples.size();
  auto w = [&](size_t i) { return sim.samples[i].gyro_b; };
  for (size_t k = 1; k < n; ++k) {
    const double dt = sim.samples[k].t_s - sim.samples[k - 1].t_s;
    // The rate at mid-interval by cubic interpolation through four samples: the attitude
    // then stays within dt^4 of the truth even where the rate changes fast (heel strike).
    const Vec3 wm = (k >= 2 && k + 1 < n) ? (w(k - 1) * 9 + w(k) * 9 - w(k - 2) - w(k + 1)) / 16
                                          : (w(k - 1) + w(k)) / 2;
    q = rk4(q, w(k - 1), wm, w(k), dt);
    const Vec3 a = q.rotate(sim.samples[k].accel_b) + core::kGravity_w;
    const Vec3 v_next = v + (a_prev + a) * (dt / 2);
    p += (v + v_next) * (dt / 2);
    v = v_next;
    a_prev = a;
    d.position_m = std::max(d.position_m, double((p - sim.truth[k].p_w).norm()));
    const Quat e = sim.truth[k].q_b_to_w.conjugate() * q;
    d.attitude_rad =
        std::max(d.attitude_rad, 2 * std::asin(std::min(1.0, double(Vec3{e.x, e.y, e.z}.norm()))));
  }
  return d;
}

TEST(Kinematics, IdealImuIntegratesBackToTheTruthOnAStraightWalk) {
  const Simulation sim = ideal("straight", 400);  // 10 strides, 11 m
  ASSERT_GT(sim.truth.back().p_w.norm(), 10);
  const Drift d = integrate(sim);
  EXPECT_LT(d.position_m, 0.01);
  EXPECT_LT(d.attitude_rad, 1e-4);
}

TEST(Kinematics, IdealImuIntegratesBackToTheTruthOnTurnsAndStairs) {
  for (const char* name : {"rectangle", "stairs-up", "stairs-down"}) {
    const Drift d = integrate(ideal(name, 400));
    EXPECT_LT(d.position_m, 0.02) << name;
    EXPECT_LT(d.attitude_rad, 2e-4) << name;
  }
}

TEST(Kinematics, TruthVelocityIsTheDerivativeOfTruthPosition) {
  const Simulation sim = ideal("stairs-up", 1000);
  const double dt = 1.0 / sim.rate_hz;
  double worst = 0;
  for (size_t k = 1; k + 1 < sim.truth.size(); ++k) {
    const Vec3 fd = (sim.truth[k + 1].p_w - sim.truth[k - 1].p_w) / (2 * dt);
    worst = std::max(worst, double((fd - sim.truth[k].v_w).norm()));
  }
  EXPECT_LT(worst, 0.01);  // central difference error ~ dt^2 / 6 x jerk
}

TEST(Kinematics, StanceIsExactlyStillAndReadsGravity) {
  const Simulation sim = ideal("paper-4", kPaperRate_hz);
  size_t stance = 0;
  for (size_t k = 0; k < sim.truth.size(); ++k) {
    if (!sim.truth[k].stance) continue;
    ++stance;
    ASSERT_EQ(sim.truth[k].v_w.norm(), 0) << "t = " << sim.truth[k].t_s;
    ASSERT_EQ(sim.samples[k].gyro_b.norm(), 0) << "t = " << sim.truth[k].t_s;
    ASSERT_NEAR(sim.samples[k].accel_b.norm(), core::kStandardGravity_mps2, 1e-9);
    // Specific force points up: rotated into the world it is +g along z.
    const Vec3 f_w = sim.truth[k].q_b_to_w.rotate(sim.samples[k].accel_b);
    ASSERT_NEAR(f_w.z, core::kStandardGravity_mps2, 1e-9);
  }
  EXPECT_GT(stance, sim.truth.size() / 3);
}

TEST(Kinematics, StanceFlagAndStrideCounterFollowTheStrides) {
  const Simulation sim = ideal("paper-2", 200);
  for (const TruthSample& t : sim.truth) {
    bool in_stride = false;
    uint32_t done = 0;
    for (const TruthStride& s : sim.strides) {
      in_stride = in_stride || (t.t_s > s.t_start_s && t.t_s < s.t_end_s);
      done += t.t_s >= s.t_end_s;
    }
    ASSERT_EQ(t.stance, !in_stride) << "t = " << t.t_s;
    ASSERT_EQ(t.stride, done) << "t = " << t.t_s;
  }
}

TEST(Kinematics, FootMotionIsLikeRealGait) {
  const Simulation sim = ideal("paper-3", kPaperRate_hz);
  double f_max = 0, w_max = 0, lift_max = 0, v_max = 0;
  for (size_t k = 0; k < sim.samples.size(); ++k) {
    f_max = std::max(f_max, double(sim.samples[k].accel_b.norm()));
    w_max = std::max(w_max, double(sim.samples[k].gyro_b.norm()));
    lift_max = std::max(lift_max, double(sim.truth[k].p_w.z));
    v_max = std::max(v_max, double(sim.truth[k].v_w.norm()));
  }
  const double g = core::kStandardGravity_mps2;
  EXPECT_GT(f_max, 2.5 * g);  // a few g in swing and heel strike
  EXPECT_LT(f_max, 8 * g);    // within the default +-8 g range
  EXPECT_GT(w_max, 400 * core::kDegToRad);
  EXPECT_LT(w_max, 700 * core::kDegToRad);
  EXPECT_GT(lift_max, 0.08);
  EXPECT_LT(lift_max, 0.3);
  EXPECT_GT(v_max, 2.5);  // peak foot speed of walking: 3-6 m/s (this profile is a bit fast)
  EXPECT_LT(v_max, 7.5);
}

TEST(Kinematics, StanceFractionIsAsSet) {
  WalkPlan plan;
  plan.gait.stance_fraction = 0.45;
  plan.stand(2).straight(6).stand(0);
  const SimulationResult r = simulate(plan, 1, 500, SensorModelSettings::ideal());
  ASSERT_TRUE(r.ok()) << r.error;
  for (const TruthStride& s : r.simulation.strides)
    EXPECT_NEAR(s.t_end_s - s.t_start_s, 0.55 * plan.gait.period_s, 1e-9);
  EXPECT_NEAR(r.simulation.strides.back().p_end_w.x, 6 * plan.gait.stride_length_m, 1e-9);
}

TEST(Kinematics, InitialHeadingTurnsTheWholeWalk) {
  ScenarioOptions north;
  north.initial_heading_rad = core::kPi / 2;
  const SimulationResult r = simulate("straight", 1, 200, SensorModelSettings::ideal(), north);
  ASSERT_TRUE(r.ok()) << r.error;
  const Vec3 end = r.simulation.truth.back().p_w;
  EXPECT_NEAR(end.x, 0, 1e-9);
  EXPECT_NEAR(end.y, 11, 1e-9);
  EXPECT_NEAR(r.simulation.truth.front().p_w.norm(), 0, 1e-12);
}

}  // namespace
}  // namespace footnav::sim
