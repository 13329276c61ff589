// MPU-6050 and HMC5883L error model; datasheet references in sensor_model.hpp.
#include "footnav/sim/sensor_model.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::sim {
namespace {

using core::Mat3;
using core::real;
using core::Vec3;

// Streams of Rng: one per error source (see Rng's constructor).
enum Stream : uint64_t { kConstants = 1, kAccelNoise, kGyroNoise, kMagNoise, kTimeJitter };

// [MPU 6.2] accelerometer sensitivity per full-scale range, LSB/g.
double accel_lsb_per_g(int full_scale_g) {
  switch (full_scale_g) {
    case 2:
      return 16384;
    case 4:
      return 8192;
    case 8:
      return 4096;
    case 16:
      return 2048;
    default:
      return 0;
  }
}

// [MPU 6.1] gyroscope sensitivity per full-scale range, LSB/(deg/s).
double gyro_lsb_per_dps(int full_scale_dps) {
  switch (full_scale_dps) {
    case 250:
      return 131;
    case 500:
      return 65.5;
    case 1000:
      return 32.8;
    case 2000:
      return 16.4;
    default:
      return 0;
  }
}

bool valid_mag_gain(int g) {
  // [HMC] configuration register B, GN2..GN0.
  for (int v : {1370, 1090, 820, 660, 440, 390, 330, 230})
    if (g == v) return true;
  return false;
}

Vec3 random_sign_vector(Rng& rng, double magnitude) {
  const double x = rng.sign() * magnitude, y = rng.sign() * magnitude, z = rng.sign() * magnitude;
  return {real(x), real(y), real(z)};
}

// I + diag(scale) + cross-axis terms, each uniform in its bound.
Mat3 random_axis_matrix(Rng& rng, double scale_max, double cross_max) {
  Mat3 m = Mat3::identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m.m[i][j] +=
          real(i == j ? rng.uniform(-scale_max, scale_max) : rng.uniform(-cross_max, cross_max));
  return m;
}

Mat3 random_symmetric(Rng& rng, double diag_max) {
  Mat3 m = Mat3::identity();
  for (int i = 0; i < 3; ++i) m.m[i][i] += real(rng.uniform(-diag_max, diag_max));
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) m.m[i][j] = m.m[j][i] = real(rng.uniform(-0.5, 0.5) * diag_max);
  return m;
}

Vec3 normal_vector(Rng& rng, double sigma) {
  const double x = rng.normal() * sigma, y = rng.normal() * sigma, z = rng.normal() * sigma;
  return {real(x), real(y), real(z)};
}

// An MPU-6050 channel: 16-bit two's complement counts, clipped at the register's range.
// Returns true when clipped.
bool convert_mpu(Vec3& v, double lsb_per_unit, bool quantise, bool saturate) {
  bool clipped = false;
  for (int i = 0; i < 3; ++i) {
    double counts = double(v[i]) * lsb_per_unit;
    if (quantise) counts = std::nearbyint(counts);
    if (saturate && (counts > 32767 || counts < -32768)) {
      counts = std::clamp(counts, -32768.0, 32767.0);
      clipped = true;
    }
    v[i] = real(counts / lsb_per_unit);
  }
  return clipped;
}

}  // namespace

SensorModelSettings SensorModelSettings::ideal() {
  SensorModelSettings s;
  s.accel.bias_mps2 = 0;
  s.accel.bias_random_walk_mps2_rts = 0;
  s.accel.scale_error_max = 0;
  s.accel.cross_axis_max = 0;
  s.gyro.bias_rad_s = 0;
  s.gyro.bias_random_walk_rad_s_rts = 0;
  s.gyro.scale_error_max = 0;
  s.gyro.cross_axis_max = 0;
  s.mag.hard_iron_max_uT = 0;
  s.mag.soft_iron_max = 0;
  s.mag.disturbances = false;
  s.quantise = false;
  s.saturate = false;
  s.noise = false;
  s.timestamp_jitter_s = 0;
  return s;
}

std::string validate(const SensorModelSettings& s) {
  if (accel_lsb_per_g(s.accel.full_scale_g) == 0)
    return "accel.full_scale_g is " + std::to_string(s.accel.full_scale_g) +
           ", expected 2, 4, 8 or 16 (MPU-6050 AFS_SEL)";
  if (gyro_lsb_per_dps(s.gyro.full_scale_dps) == 0)
    return "gyro.full_scale_dps is " + std::to_string(s.gyro.full_scale_dps) +
           ", expected 250, 500, 1000 or 2000 (MPU-6050 FS_SEL)";
  if (!valid_mag_gain(s.mag.gain_lsb_per_gauss))
    return "mag.gain_lsb_per_gauss is " + std::to_string(s.mag.gain_lsb_per_gauss) +
           ", expected 1370, 1090, 820, 660, 440, 390, 330 or 230 (HMC5883L register B)";
  const double non_negative[] = {s.accel.noise_density_mps2_rthz,
                                 s.accel.bias_mps2,
                                 s.accel.bias_random_walk_mps2_rts,
                                 s.accel.scale_error_max,
                                 s.accel.cross_axis_max,
                                 s.gyro.noise_density_rad_s_rthz,
                                 s.gyro.bias_rad_s,
                                 s.gyro.bias_random_walk_rad_s_rts,
                                 s.gyro.scale_error_max,
                                 s.gyro.cross_axis_max,
                                 s.mag.noise_uT,
                                 s.mag.hard_iron_max_uT,
                                 s.mag.soft_iron_max,
                                 s.mag.output_rate_hz,
                                 s.timestamp_jitter_s,
                                 s.earth.total_uT};
  for (double v : non_negative)
    if (!(v >= 0) || !std::isfinite(v))
      return "a sensor error setting is negative or not finite, expected a finite value >= 0";
  return {};
}

SensorModel::SensorModel(const SensorModelSettings& settings, uint64_t seed, double rate_hz)
    : s_(settings),
      rate_hz_(rate_hz),
      accel_lsb_(accel_lsb_per_g(settings.accel.full_scale_g) / core::kStandardGravity_mps2),
      gyro_lsb_(gyro_lsb_per_dps(settings.gyro.full_scale_dps) / core::kDegToRad),
      mag_lsb_(settings.mag.gain_lsb_per_gauss / core::kGaussToMicrotesla),
      accel_rng_(seed, kAccelNoise),
      gyro_rng_(seed, kGyroNoise),
      mag_rng_(seed, kMagNoise),
      time_rng_(seed, kTimeJitter) {
  // The constants are drawn in a fixed order from their own stream, whatever is switched on.
  Rng rng(seed, kConstants);
  errors_.accel_bias_mps2 = random_sign_vector(rng, s_.accel.bias_mps2);
  errors_.gyro_bias_rad_s = random_sign_vector(rng, s_.gyro.bias_rad_s);
  errors_.accel_matrix = random_axis_matrix(rng, s_.accel.scale_error_max, s_.accel.cross_axis_max);
  errors_.gyro_matrix = random_axis_matrix(rng, s_.gyro.scale_error_max, s_.gyro.cross_axis_max);
  const double h = s_.mag.hard_iron_max_uT;
  const double hx = rng.uniform(-h, h), hy = rng.uniform(-h, h), hz = rng.uniform(-h, h);
  errors_.hard_iron_uT = {real(hx), real(hy), real(hz)};
  errors_.soft_iron = random_symmetric(rng, s_.mag.soft_iron_max);
  accel_bias_ = errors_.accel_bias_mps2;
  gyro_bias_ = errors_.gyro_bias_rad_s;
}

core::ImuSample SensorModel::measure(double t_s, const Vec3& f_b, const Vec3& w_b,
                                     const Vec3& m_b) {
  const double dt = 1.0 / rate_hz_;
  const double nyquist_sqrt = std::sqrt(rate_hz_ / 2);  // white noise sigma = density * this
  core::ImuSample out;
  out.t_s = t_s;
  if (s_.timestamp_jitter_s > 0) {
    const double j = std::clamp(time_rng_.normal() * s_.timestamp_jitter_s, -0.4 * dt, 0.4 * dt);
    out.t_s = t_s + j;
  }

  // Accelerometer.
  Vec3 a = errors_.accel_matrix * f_b + accel_bias_;
  if (s_.noise) a += normal_vector(accel_rng_, s_.accel.noise_density_mps2_rthz * nyquist_sqrt);
  if (convert_mpu(a, accel_lsb_, s_.quantise, s_.saturate)) ++diagnostics_.accel_saturated;
  out.accel_b = a;

  // Gyroscope.
  Vec3 g = errors_.gyro_matrix * w_b + gyro_bias_;
  if (s_.noise) g += normal_vector(gyro_rng_, s_.gyro.noise_density_rad_s_rthz * nyquist_sqrt);
  if (convert_mpu(g, gyro_lsb_, s_.quantise, s_.saturate)) ++diagnostics_.gyro_saturated;
  out.gyro_b = g;

  // In-run bias drift, a random walk from this sample to the next. Drawn after the noise so
  // that switching the walk off does not change the noise sequence.
  if (s_.accel.bias_random_walk_mps2_rts > 0)
    accel_bias_ += normal_vector(accel_rng_, s_.accel.bias_random_walk_mps2_rts * std::sqrt(dt));
  if (s_.gyro.bias_random_walk_rad_s_rts > 0)
    gyro_bias_ += normal_vector(gyro_rng_, s_.gyro.bias_random_walk_rad_s_rts * std::sqrt(dt));

  // Magnetometer: soft iron acts on the external field, hard iron adds to it.
  const bool new_reading = s_.mag.output_rate_hz <= 0 || t_s >= next_mag_t_s_ - 1e-9;
  if (new_reading) {
    Vec3 m = errors_.soft_iron * m_b + errors_.hard_iron_uT;
    if (s_.noise) m += normal_vector(mag_rng_, s_.mag.noise_uT);
    bool overflow = false;
    for (int i = 0; i < 3; ++i) {
      double counts = double(m[i]) * mag_lsb_;
      if (s_.quantise) counts = std::nearbyint(counts);
      // [HMC] 12-bit ADC, output range -2048..2047; on overflow the register reads -4096.
      if (s_.saturate && (counts > 2047 || counts < -2048)) {
        counts = -4096;
        overflow = true;
      }
      m[i] = real(counts / mag_lsb_);
    }
    if (overflow) ++diagnostics_.mag_overflow;
    mag_held_ = m;
    if (s_.mag.output_rate_hz > 0)
      next_mag_t_s_ = (next_mag_t_s_ < -1e299 ? t_s : next_mag_t_s_) + 1.0 / s_.mag.output_rate_hz;
  }
  out.mag_b = mag_held_;
  out.has_mag = true;
  ++count_;
  return out;
}

}  // namespace footnav::sim
