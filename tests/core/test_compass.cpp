// The ESKF's heading aids: the compass (the calibration from a walk's stances,
// walk_mag_calibration.hpp; the stance verdicts, mag_heading.hpp; a 30-minute simulated walk with
// and without it) and, without a magnetometer, the building's dominant directions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "footnav/core/eskf/eskf_tracker.hpp"
#include "footnav/core/eskf/dominant_directions.hpp"
#include "footnav/core/eskf/mag_heading.hpp"
#include "footnav/core/math/conventions.hpp"
#include "footnav/core/sensors/mag_calibration.hpp"
#include "footnav/core/sensors/walk_mag_calibration.hpp"
#include "footnav/sim/scenarios.hpp"
#include "footnav/sim/simulate.hpp"

using namespace footnav::core;

namespace {

/// The levelled reading of a horizontal field of 30 uT at heading yaw through a 2D iron:
/// h = S Rz(-yaw) (0, 30) + b.
Vec3 levelled_reading(real yaw, real s00, real s01, real s11, real bx, real by) {
  const real fx = 30 * std::sin(yaw), fy = 30 * std::cos(yaw);
  return Vec3{s00 * fx + s01 * fy + bx, s01 * fx + s11 * fy + by, real(-20)};
}

/// Worst heading error (deg) and relative radius error of a calibration fitted on 8 headings,
/// 5 stances each, of an ellipse of 8 % soft iron and a 28 uT hard iron.
std::pair<double, double> ellipse_errors(const WalkMagCalibrationSettings& settings) {
  WalkMagCalibrator cal(settings);
  for (int k = 0; k < 40; ++k) {
    const real yaw = real(k % 8) * kPi / 4 - kPi + real(0.1);
    for (int i = 0; i < 10; ++i)
      cal.add(levelled_reading(yaw, real(1.08), real(0.04), real(0.93), real(-25), real(12)), std::cos(yaw), std::sin(yaw));
    cal.end_stance();
  }
  const WalkMagSolution& sol = cal.solution();
  EXPECT_TRUE(sol.solved);
  EXPECT_TRUE(sol.quality.ok);
  EXPECT_EQ(sol.quality.sectors, 8u);
  // Differences of headings: the one rotation an ellipse cannot tell is the reference's.
  double worst_deg = 0, worst_radius = 0;
  const Vec3 h0 = sol.calibration.apply(levelled_reading(0, real(1.08), real(0.04), real(0.93), real(-25), real(12)));
  for (int k = 1; k < 16; ++k) {
    const real yaw = real(k) * kPi / 8;
    const Vec3 h = sol.calibration.apply(levelled_reading(yaw, real(1.08), real(0.04), real(0.93), real(-25), real(12)));
    const real turned = wrap_angle(std::atan2(h.x, h.y) - std::atan2(h0.x, h0.y));
    worst_deg = std::max(worst_deg, double(std::fabs(wrap_angle(turned - yaw))) / double(kDegToRad));
    worst_radius = std::max(worst_radius, double(std::fabs(std::hypot(h.x, h.y) / sol.calibration.radius - 1)));
  }
  return {worst_deg, worst_radius};
}

TEST(WalkMagCalibration, MapsTheIronsEllipseBackOntoACircle) {
  // Without the prior towards a circle the fit is exact.
  WalkMagCalibrationSettings exact;
  exact.circle_prior_stances = 0;
  exact.circle_prior_fraction = 0;
  const auto [deg0, radius0] = ellipse_errors(exact);
  EXPECT_LT(deg0, 0.01);
  EXPECT_LT(radius0, 1e-4);
  // The default prior, there for walks along four headings, costs up to 2 deg on this ellipse
  // walked in all eight (docs/eskf.md, "Compass").
  const auto [deg, radius] = ellipse_errors(WalkMagCalibrationSettings{});
  std::printf("default prior: worst heading error %.2f deg, radius %.2f %%\n", deg, 100 * radius);
  EXPECT_LT(deg, 2.0);
  EXPECT_LT(radius, 0.02);
}

TEST(WalkMagCalibration, RefusesTooFewHeadingsAndAFieldThatIsNoEllipse) {
  WalkMagCalibrator one_way;
  for (int k = 0; k < 40; ++k) {
    one_way.add(levelled_reading(real(0.01) * k, 1, 0, 1, -25, 12), std::cos(real(0.01) * k), std::sin(real(0.01) * k));
    one_way.end_stance();
  }
  EXPECT_FALSE(one_way.solution().quality.ok);
  EXPECT_LT(one_way.solution().quality.sectors, 4u);

  // The strength changes from place to place by +-20 %: no one ellipse holds them.
  WalkMagCalibrator disturbed;
  for (int k = 0; k < 60; ++k) {
    const real yaw = real(k % 4) * kPi / 2 - kPi + real(0.2);
    const real f = real(1) + real(0.2) * std::sin(real(1.7) * k);
    Vec3 h = levelled_reading(yaw, f, 0, f, -25, 12);
    disturbed.add(h, std::cos(yaw), std::sin(yaw));
    disturbed.end_stance();
  }
  EXPECT_FALSE(disturbed.solution().quality.ok);
  EXPECT_GT(disturbed.solution().quality.residual + real(disturbed.solution().quality.outliers), real(0.05));
}

/// One stance of quiet samples of a field.
MagHeadingMeasurement stance(MagHeadingAid* aid, const Vec3& f, real wobble = 0) {
  aid->begin_stance();
  for (int i = 0; i < 50; ++i) aid->add(f * (real(1) + wobble * std::sin(real(0.5) * i)), real(0.01));
  return aid->end_stance();
}

TEST(MagHeading, LearnsItsReferenceThenMeasuresAndRefusesWhatIsNotTheBuildingsField) {
  MagHeadingAid aid;
  const Vec3 field{real(10), real(28), real(-35)};
  for (uint32_t k = 0; k < aid.settings().reference_stances; ++k) EXPECT_EQ(stance(&aid, field).verdict, MagStance::kLearning);
  ASSERT_TRUE(aid.diagnostics().reference_set);
  EXPECT_NEAR(aid.diagnostics().reference_heading_rad, std::atan2(field.y, field.x), 1e-6);

  // The same field turned by 5 deg: a heading measurement of 5 deg off the reference.
  const real c = std::cos(5 * kDegToRad), s = std::sin(5 * kDegToRad);
  const MagHeadingMeasurement m = stance(&aid, Vec3{c * field.x - s * field.y, s * field.x + c * field.y, field.z});
  EXPECT_EQ(m.verdict, MagStance::kHeading);
  EXPECT_NEAR(wrap_angle(m.heading_rad - m.reference_rad), 5 * kDegToRad, 1e-5);

  // Changing over the stance (a foot rolling near iron): unsteady.
  EXPECT_EQ(stance(&aid, field, real(0.1)).verdict, MagStance::kUnsteady);
  // Steady but 20 % stronger (standing by a radiator): disturbed.
  EXPECT_EQ(stance(&aid, field * real(1.2)).verdict, MagStance::kDisturbed);
  // Steady, the same strength, the dip 10 deg off: disturbed.
  const real h = std::hypot(field.x, field.y), dip = std::atan2(-field.z, h) + 10 * kDegToRad, n = std::sqrt(field.squared_norm());
  const Vec3 dipped{field.x / h * n * std::cos(dip), field.y / h * n * std::cos(dip), -n * std::sin(dip)};
  EXPECT_EQ(stance(&aid, dipped).verdict, MagStance::kDisturbed);
  EXPECT_EQ(aid.diagnostics().headings, 1u);
  EXPECT_EQ(aid.diagnostics().unsteady, 1u);
  EXPECT_EQ(aid.diagnostics().disturbed, 2u);
}

struct LongWalkRun {
  double heading_drift_deg = 0;
  double calibrated_at_s = -1;
};

/// The ESKF on the simulated 30-minute walk; its heading drift against the truth.
LongWalkRun run_long_walk(const footnav::sim::Simulation& sim, bool use_magnetometer, const MagCalibration* given) {
  EskfTrackerSettings s;
  s.use_magnetometer = use_magnetometer;
  if (given) {
    s.has_mag_calibration = true;
    s.mag_calibration = *given;
  }
  EskfTracker t(s);
  Quat first, last;
  bool have_first = false;
  for (const ImuSample& x : sim.samples) {
    const TrackerOutput o = t.push(x);
    if (!have_first && t.diagnostics().common.initialised) {
      first = o.pose.q_b_to_w;
      have_first = true;
    }
    last = o.pose.q_b_to_w;
  }
  t.finish();
  const double est = last.to_euler().yaw - first.to_euler().yaw;
  const double truth = sim.truth.back().q_b_to_w.to_euler().yaw - sim.truth.front().q_b_to_w.to_euler().yaw;
  return {double(wrap_angle(real(est - truth))) / double(kDegToRad), t.diagnostics().walk_mag_ready_s};
}

TEST(CompassEskf, ThirtyMinutesOfWalkingKeepTheHeadingWhereTheGyroAloneLosesIt) {
  // Five seeds of the sensor model (hard iron to 30 uT, soft iron to 10 %, two iron
  // disturbances on the loop): the drift of the gyro alone, with the compass calibrated from the
  // walk, and with the paper's dedicated calibration (the ellipsoid fit of the turning motion).
  double worst_gyro = 1e9, worst_walk = 0, worst_dedicated = 0, worst_gap = 0, latest_cal_s = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const auto walk = footnav::sim::simulate(footnav::sim::long_walk_plan(), seed);
    ASSERT_TRUE(walk.ok()) << walk.error;
    const auto turn = footnav::sim::simulate("mag-calibration", seed);
    ASSERT_TRUE(turn.ok()) << turn.error;
    MagCalibrator calibrator;
    for (const ImuSample& x : turn.simulation.samples) calibrator.update(x.mag_b);
    const MagCalibration dedicated = calibrator.calibration(MagCalibrationModel::kEllipsoid);

    const LongWalkRun gyro = run_long_walk(walk.simulation, false, nullptr);
    const LongWalkRun from_walk = run_long_walk(walk.simulation, true, nullptr);
    const LongWalkRun with_dedicated = run_long_walk(walk.simulation, true, &dedicated);
    std::printf("seed %llu: heading drift after 30 min: gyro alone %.2f deg, compass calibrated from the walk %.2f deg "
                "(at %.0f s), with the dedicated calibration %.2f deg\n",
                static_cast<unsigned long long>(seed), gyro.heading_drift_deg, from_walk.heading_drift_deg,
                from_walk.calibrated_at_s, with_dedicated.heading_drift_deg);
    worst_gyro = std::min(worst_gyro, std::fabs(gyro.heading_drift_deg));
    worst_walk = std::max(worst_walk, std::fabs(from_walk.heading_drift_deg));
    worst_dedicated = std::max(worst_dedicated, std::fabs(with_dedicated.heading_drift_deg));
    worst_gap = std::max(worst_gap, std::fabs(from_walk.heading_drift_deg - with_dedicated.heading_drift_deg));
    latest_cal_s = std::max(latest_cal_s, from_walk.calibrated_at_s);
  }
  std::printf("worst: gyro alone at least %.1f deg; from the walk %.2f; dedicated %.2f; walk - dedicated %.2f deg\n",
              worst_gyro, worst_walk, worst_dedicated, worst_gap);
  EXPECT_GT(worst_gyro, 30);          // the gyro alone: tens of degrees
  EXPECT_LE(worst_dedicated, 2.0);    // the compass holds the heading within 2 deg
  EXPECT_LE(worst_walk, 6.0);         // from the walk: what it reaches today (docs/eskf.md)
  EXPECT_GT(latest_cal_s, 0);         // every walk calibrated itself ...
  EXPECT_LE(latest_cal_s, 63);        // ... within its first minute (3 s standing, 60 s walking)
}

}  // namespace

namespace {

TEST(DominantDirections, StraightStepsAlongTheAxesGiveTheDriftAndTurnsNothing) {
  DominantDirections dd;
  real r = 0;
  const auto step = [](real heading_rad) { return Vec3{real(0.7) * std::cos(heading_rad), real(0.7) * std::sin(heading_rad), 0}; };
  EXPECT_FALSE(dd.step(step(real(0.30)), &r));  // the first step: nothing to compare with
  EXPECT_FALSE(dd.step(step(real(0.31)), &r));  // straight: sets the axes at 0.31 rad
  EXPECT_TRUE(dd.step(step(real(0.33)), &r));   // along them, 0.02 rad of drift
  EXPECT_NEAR(r, real(-0.02), 1e-5);
  EXPECT_FALSE(dd.step(step(real(1.1)), &r));   // turning: not straight
  EXPECT_FALSE(dd.step(step(real(0.31) + kPi / 2 + real(0.05)), &r));  // 1.1 -> 1.93 rad: still turning
  EXPECT_TRUE(dd.step(step(real(0.31) + kPi / 2 + real(0.04)), &r));  // the next axis, 0.04 rad off
  EXPECT_NEAR(r, real(-0.04), 1e-5);
  EXPECT_FALSE(dd.step(step(real(0.31) + kPi / 4), &r));              // between the axes: a turn
  EXPECT_FALSE(dd.step(step(real(0.31) + kPi / 4 + real(0.01)), &r)); // straight but 45 deg off: no axis
  EXPECT_FALSE(dd.step(Vec3{real(0.1), 0, 0}, &r));                    // a shuffle says nothing
}

}  // namespace
