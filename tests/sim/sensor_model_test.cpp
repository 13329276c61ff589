#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "footnav/core/math/conventions.hpp"
#include "footnav/sim/simulate.hpp"

namespace footnav::sim {
namespace {

using core::Vec3;

Simulation run(std::string_view scenario, uint64_t seed, double rate_hz,
               const SensorModelSettings& s, double stand_s = 60) {
  ScenarioOptions o;
  o.stand_still_duration_s = stand_s;
  SimulationResult r = simulate(scenario, seed, rate_hz, s, o);
  EXPECT_TRUE(r.ok()) << r.error;
  return r.simulation;
}

// One-sided power spectral density level of a white signal, by averaged periodograms of
// 256-sample segments (mean removed), over bins away from DC where the bias walk lives.
double measured_density(const std::vector<double>& x, double rate_hz) {
  const size_t n = 256;
  const double pi = core::kPi;
  double sum = 0;
  size_t count = 0;
  for (size_t start = 0; start + n <= x.size(); start += n) {
    double mean = 0;
    for (size_t i = 0; i < n; ++i) mean += x[start + i];
    mean /= double(n);
    for (size_t bin = 8; bin < n / 2; ++bin) {
      std::complex<double> acc = 0;
      for (size_t i = 0; i < n; ++i)
        acc += (x[start + i] - mean) * std::polar(1.0, -2 * pi * double(bin * i) / double(n));
      sum += 2 * std::norm(acc) / (rate_hz * double(n));
      ++count;
    }
  }
  return std::sqrt(sum / double(count));
}

TEST(SensorModel, SameSeedSameSamplesOtherSeedOtherNoise) {
  const SensorModelSettings s;
  const Simulation a = run("paper-1", 5, kPaperRate_hz, s);
  const Simulation b = run("paper-1", 5, kPaperRate_hz, s);
  const Simulation c = run("paper-1", 6, kPaperRate_hz, s);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.samples.size(), c.samples.size());
  size_t differ = 0;
  for (size_t k = 0; k < a.samples.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(a.samples[k].accel_b[i], b.samples[k].accel_b[i]);
      ASSERT_EQ(a.samples[k].gyro_b[i], b.samples[k].gyro_b[i]);
      ASSERT_EQ(a.samples[k].mag_b[i], b.samples[k].mag_b[i]);
    }
    ASSERT_EQ(a.samples[k].t_s, b.samples[k].t_s);
    // Quantised channels may round to the same count; all nine rarely do.
    bool any = false;
    for (int i = 0; i < 3; ++i)
      any = any || a.samples[k].accel_b[i] != c.samples[k].accel_b[i] ||
            a.samples[k].gyro_b[i] != c.samples[k].gyro_b[i] ||
            a.samples[k].mag_b[i] != c.samples[k].mag_b[i];
    differ += any;
  }
  EXPECT_GT(differ, a.samples.size() * 9 / 10);
  // The truth does not depend on the seed.
  EXPECT_EQ(a.truth.back().p_w.x, c.truth.back().p_w.x);
}

TEST(SensorModel, NoiseDensityMatchesTheSettings) {
  SensorModelSettings s;
  s.quantise = false;  // quantisation noise would add to the white noise
  for (double rate : {kPaperRate_hz, 1000.0}) {
    const Simulation sim = run("stand-still", 11, rate, s, 30);
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> a, g;
      for (const core::ImuSample& m : sim.samples) {
        a.push_back(m.accel_b[axis]);
        g.push_back(m.gyro_b[axis]);
      }
      EXPECT_NEAR(measured_density(a, rate) / s.accel.noise_density_mps2_rthz, 1, 0.2)
          << "accel axis " << axis << " at " << rate << " Hz";
      EXPECT_NEAR(measured_density(g, rate) / s.gyro.noise_density_rad_s_rthz, 1, 0.2)
          << "gyro axis " << axis << " at " << rate << " Hz";
    }
  }
}

TEST(SensorModel, MagnetometerNoiseAndIronAreAsDrawn) {
  SensorModelSettings s;
  s.quantise = false;
  const Simulation sim = run("stand-still", 2, 200, s, 20);
  // m = S m_b + h + noise, with m_b the Earth's field in the (still) body frame.
  const core::Quat q = sim.truth[0].q_b_to_w;
  const Vec3 expect =
      sim.errors.soft_iron * q.rotate_inverse(s.earth.field_w()) + sim.errors.hard_iron_uT;
  double sum2 = 0;
  for (const core::ImuSample& m : sim.samples) sum2 += (m.mag_b - expect).squared_norm();
  const double sigma = std::sqrt(sum2 / (3.0 * double(sim.samples.size())));
  EXPECT_NEAR(sigma / s.mag.noise_uT, 1, 0.1);
  EXPECT_GT(sim.errors.hard_iron_uT.norm(), 1);  // tens of uT by default
}

TEST(SensorModel, IdealModelMeasuresTheTruth) {
  const Simulation sim = run("stand-still", 1, 100, SensorModelSettings::ideal(), 3);
  const EarthField earth;
  for (size_t k = 0; k < sim.samples.size(); ++k) {
    const core::Quat& q = sim.truth[k].q_b_to_w;
    const Vec3 f = q.rotate_inverse(-core::kGravity_w), m = q.rotate_inverse(earth.field_w());
    ASSERT_NEAR((sim.samples[k].accel_b - f).norm(), 0, 1e-12);
    ASSERT_NEAR((sim.samples[k].mag_b - m).norm(), 0, 1e-12);
    ASSERT_EQ(sim.samples[k].gyro_b.norm(), 0);
    ASSERT_TRUE(sim.samples[k].has_mag);
    ASSERT_EQ(sim.samples[k].t_s, sim.truth[k].t_s);
  }
}

TEST(SensorModel, ResidualGyroBiasDriftsAboutThreeDegreesInTwoMinutes) {
  // Paper Fig. 4: a still gyro-only heading drifted about 3 deg in 2 min.
  SensorModelSettings s;
  for (uint64_t seed : {1, 2, 3}) {
    const Simulation sim = run("stand-still", seed, 100, s, 120);
    double yaw = 0;
    for (size_t k = 1; k < sim.samples.size(); ++k)
      yaw += sim.truth[k].q_b_to_w.rotate(sim.samples[k].gyro_b).z * 0.01;
    EXPECT_GT(std::abs(yaw) / core::kDegToRad, 1.5) << "seed " << seed;
    EXPECT_LT(std::abs(yaw) / core::kDegToRad, 6) << "seed " << seed;
  }
}

TEST(SensorModel, QuantisesToTheLsbOfTheChosenRange) {
  SensorModelSettings s;
  s.accel.full_scale_g = 4;
  s.gyro.full_scale_dps = 500;
  s.mag.gain_lsb_per_gauss = 820;
  const Simulation sim = run("straight", 1, 200, s);
  const double a_lsb = core::kStandardGravity_mps2 / 8192, g_lsb = core::kDegToRad / 65.5,
               m_lsb = 100.0 / 820;
  std::vector<double> distinct;
  for (const core::ImuSample& m : sim.samples)
    for (int i = 0; i < 3; ++i) {
      const double ca = m.accel_b[i] / a_lsb, cg = m.gyro_b[i] / g_lsb, cm = m.mag_b[i] / m_lsb;
      ASSERT_NEAR(ca, std::round(ca), 1e-6);
      ASSERT_NEAR(cg, std::round(cg), 1e-6);
      ASSERT_NEAR(cm, std::round(cm), 1e-6);
      if (i == 0 && distinct.size() < 50) distinct.push_back(ca);
    }
  std::sort(distinct.begin(), distinct.end());
  EXPECT_GT(std::unique(distinct.begin(), distinct.end()) - distinct.begin(), 10);
}

TEST(SensorModel, SaturatesAtFullScale) {
  SensorModelSettings s;
  s.accel.full_scale_g = 2;
  s.gyro.full_scale_dps = 250;
  const Simulation sim = run("straight", 1, 200, s);
  const double a_max = 32767 * core::kStandardGravity_mps2 / 16384;
  const double g_max = 32768 * core::kDegToRad / 131;  // -32768 is the far end
  double a_seen = 0, g_seen = 0;
  for (const core::ImuSample& m : sim.samples)
    for (int i = 0; i < 3; ++i) {
      a_seen = std::max(a_seen, double(m.accel_b[i]));
      g_seen = std::max(g_seen, std::abs(double(m.gyro_b[i])));
    }
  EXPECT_NEAR(a_seen, a_max, 1e-9);  // the walk exceeds 2 g and 250 deg/s
  EXPECT_LE(g_seen, g_max + 1e-9);
  EXPECT_GT(g_seen, 32767 * core::kDegToRad / 131 - 1e-9);
  EXPECT_GT(sim.diagnostics.accel_saturated, 0u);
  EXPECT_GT(sim.diagnostics.gyro_saturated, 0u);

  s.saturate = false;  // the same walk unclipped goes beyond the range
  const Simulation free = run("straight", 1, 200, s);
  double beyond = 0;
  for (const core::ImuSample& m : free.samples) beyond = std::max(beyond, double(m.accel_b.z));
  EXPECT_GT(beyond, a_max * 1.2);
  EXPECT_EQ(free.diagnostics.accel_saturated, 0u);
}

TEST(SensorModel, MagnetometerOverflowReadsMinus4096) {
  SensorModelSettings s;
  s.mag.gain_lsb_per_gauss = 1370;  // +-0.88 Ga: 2047 LSB is 149 uT
  s.mag.extra_disturbances.push_back({Vec3{0, 0, 0}, 5, 10, Vec3{0, 0, -200}});
  const Simulation sim = run("stand-still", 1, 100, s, 3);
  EXPECT_EQ(sim.diagnostics.mag_overflow, sim.samples.size());
  const double minus4096 = -4096 * 100.0 / 1370;
  bool seen = false;
  for (int i = 0; i < 3; ++i) seen = seen || std::abs(sim.samples[0].mag_b[i] - minus4096) < 1e-9;
  EXPECT_TRUE(seen);
}

TEST(SensorModel, TimestampJitterIsSmallAndKeepsTimeIncreasing) {
  SensorModelSettings s;
  s.timestamp_jitter_s = 0.5e-3;
  const Simulation sim = run("stand-still", 4, 200, s, 10);
  double worst = 0;
  for (size_t k = 0; k < sim.samples.size(); ++k) {
    worst = std::max(worst, std::abs(sim.samples[k].t_s - sim.truth[k].t_s));
    if (k) ASSERT_GT(sim.samples[k].t_s, sim.samples[k - 1].t_s);
  }
  EXPECT_GT(worst, 0.5e-3);  // some stamps off by more than one sigma
  EXPECT_LE(worst, 0.4 / 200 + 1e-12);
}

TEST(SensorModel, SwitchingOneErrorOffLeavesTheOthersAlone) {
  SensorModelSettings s;
  const Simulation a = run("stand-still", 9, 100, s, 3);
  s.noise = false;
  const Simulation b = run("stand-still", 9, 100, s, 3);
  EXPECT_EQ(a.errors.gyro_bias_rad_s.x, b.errors.gyro_bias_rad_s.x);
  EXPECT_EQ(a.errors.hard_iron_uT.y, b.errors.hard_iron_uT.y);
  EXPECT_EQ(a.errors.accel_matrix.m[0][1], b.errors.accel_matrix.m[0][1]);
}

TEST(SensorModel, ValidateNamesTheBadSetting) {
  SensorModelSettings s;
  EXPECT_TRUE(validate(s).empty());
  s.gyro.full_scale_dps = 300;
  EXPECT_NE(validate(s).find("full_scale_dps"), std::string::npos);
  s = {};
  s.mag.gain_lsb_per_gauss = 1000;
  EXPECT_NE(validate(s).find("gain_lsb_per_gauss"), std::string::npos);
  s = {};
  s.gyro.noise_density_rad_s_rthz = -1;
  EXPECT_FALSE(validate(s).empty());
}

}  // namespace
}  // namespace footnav::sim
