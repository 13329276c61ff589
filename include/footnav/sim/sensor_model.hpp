// Error model of the paper's sensors: InvenSense MPU-6050 (accelerometer + gyroscope) and
// Honeywell HMC5883L (magnetometer). Datasheet figures cited per field:
//   [MPU] InvenSense PS-MPU-6000A-00 rev 3.4, Tables 6.1 (gyro) and 6.2 (accelerometer);
//   [HMC] Honeywell HMC5883L datasheet (3-Axis Digital Compass IC), specifications table and
//         configuration register B (gain) / data output registers (overflow -4096).
// One settings struct with documented defaults; every error is switched off by a zero (or a
// false), SensorModelSettings::ideal() switches them all off. Deterministic for a seed.
//
// measured = quantise(saturate(M * true + bias + noise)), with M = I + scale + cross-axis.
// White noise of density n (unit/sqrt(Hz), one-sided) sampled at f_s has a standard
// deviation of n * sqrt(f_s / 2) (the Nyquist band); the chip's low-pass filter is not modelled.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/tracker/sample.hpp"
#include "footnav/sim/magnetic_field.hpp"
#include "footnav/sim/random.hpp"

namespace footnav::sim {

struct AccelSettings {
  /// g, full-scale range: 2, 4, 8 or 16 [MPU 6.2] (16384/8192/4096/2048 LSB/g).
  /// Default 8 g: a foot reaches 4-6 g in swing and more at heel strike.
  int full_scale_g = 8;
  double noise_density_mps2_rthz =
      400e-6 * core::kStandardGravity_mps2;  ///< [MPU 6.2] 400 ug/sqrt(Hz)
  /// m/s^2 per axis, random sign: the residual offset after a start-up calibration. The
  /// datasheet's zero-g offset is +-50 mg (x, y), +-80 mg (z) [MPU 6.2]; 3 mg is left after.
  double bias_mps2 = 3e-3 * core::kStandardGravity_mps2;
  double bias_random_walk_mps2_rts = 5e-5;  ///< m/s^2/sqrt(s), in-run drift of the offset
  /// Uniform draw in +-this per axis; datasheet tolerance +-3% [MPU 6.2], a typical part less.
  double scale_error_max = 0.01;
  /// Uniform draw in +-this per off-diagonal term; datasheet +-2% [MPU 6.2].
  double cross_axis_max = 0.01;
};

struct GyroSettings {
  /// deg/s, full-scale range: 250, 500, 1000 or 2000 [MPU 6.1] (131/65.5/32.8/16.4 LSB/(deg/s)).
  /// Default 2000 deg/s: heel-off and heel strike reach 500-600 deg/s.
  int full_scale_dps = 2000;
  double noise_density_rad_s_rthz = 0.005 * core::kDegToRad;  ///< [MPU 6.1] 0.005 deg/s/sqrt(Hz)
  /// rad/s per axis, random sign: the residual zero-rate offset after a start-up calibration
  /// (the datasheet's initial ZRO tolerance is +-20 deg/s [MPU 6.1]). 0.025 deg/s makes a
  /// still gyro-only heading drift 3 deg in 2 min, as the paper's Fig. 4.
  double bias_rad_s = 0.025 * core::kDegToRad;
  double bias_random_walk_rad_s_rts = 3e-4 * core::kDegToRad;  ///< rad/s/sqrt(s), in-run drift
  double scale_error_max = 0.01;  ///< uniform +-this per axis; datasheet +-3% [MPU 6.1]
  double cross_axis_max = 0.01;   ///< uniform +-this per term; datasheet +-2% [MPU 6.1]
};

struct MagSettings {
  /// LSB/Gauss: 1370, 1090, 820, 660, 440, 390, 330 or 230 [HMC, register B]; the range is
  /// +-0.88, 1.3, 1.9, 2.5, 4.0, 4.7, 5.6, 8.1 Ga. Default 1090 (+-1.3 Ga).
  int gain_lsb_per_gauss = 1090;
  /// uT standard deviation per sample: the noise floor of 2 mGauss [HMC].
  double noise_uT = 2e-3 * core::kGaussToMicrotesla;
  double hard_iron_max_uT =
      30;  ///< uniform +-this per axis: magnetised parts of the shoe and board
  double soft_iron_max =
      0.1;  ///< uniform +-this on the diagonal, half of it off-diagonal (symmetric)
  bool disturbances = true;  ///< add the walk's and the extra local disturbances
  std::vector<MagDisturbance> extra_disturbances;  ///< in addition to the walk plan's
  /// Hz, 0: a new reading every sample; else held between readings (continuous mode is 75 Hz
  /// at most [HMC], single-measurement mode up to 160 Hz).
  double output_rate_hz = 0;
};

struct SensorModelSettings {
  AccelSettings accel;
  GyroSettings gyro;
  MagSettings mag;
  EarthField earth;
  bool quantise = true;           ///< round to the chosen range's LSB
  bool saturate = true;           ///< clip at full scale (MPU) / report -4096 on overflow (HMC)
  bool noise = true;              ///< white noise on all three sensors
  double timestamp_jitter_s = 0;  ///< s, standard deviation of the stamp error (clipped to 0.4 dt)

  /// Everything off: measurements are the true specific force, rate and field.
  static SensorModelSettings ideal();
};

/// Empty when usable, else what is wrong and what was expected.
std::string validate(const SensorModelSettings& settings);

/// What one seed drew.
struct SensorErrors {
  core::Vec3 accel_bias_mps2;                        ///< at t = 0
  core::Vec3 gyro_bias_rad_s;                        ///< at t = 0
  core::Mat3 accel_matrix = core::Mat3::identity();  ///< I + scale + cross-axis
  core::Mat3 gyro_matrix = core::Mat3::identity();
  core::Vec3 hard_iron_uT;
  core::Mat3 soft_iron = core::Mat3::identity();
};

/// Counts of what the converters did to the stream.
struct SensorDiagnostics {
  uint64_t accel_saturated = 0;  ///< samples with at least one axis clipped
  uint64_t gyro_saturated = 0;
  uint64_t mag_overflow = 0;  ///< samples with at least one axis at -4096
};

class SensorModel {
 public:
  /// settings must pass validate(); rate_hz > 0.
  SensorModel(const SensorModelSettings& settings, uint64_t seed, double rate_hz);

  /// One reading from the true specific force f_b (m/s^2), rate w_b (rad/s) and field m_b
  /// (uT), all in the body frame, at true time t_s. Call once per sample, in time order.
  core::ImuSample measure(double t_s, const core::Vec3& f_b, const core::Vec3& w_b,
                          const core::Vec3& m_b);

  const SensorErrors& errors() const { return errors_; }
  const SensorDiagnostics& diagnostics() const { return diagnostics_; }
  /// Sensitivities of the chosen ranges, in LSB per SI unit.
  double accel_lsb_per_mps2() const { return accel_lsb_; }
  double gyro_lsb_per_rad_s() const { return gyro_lsb_; }
  double mag_lsb_per_uT() const { return mag_lsb_; }

 private:
  SensorModelSettings s_;
  double rate_hz_;
  double accel_lsb_, gyro_lsb_, mag_lsb_;
  SensorErrors errors_;
  SensorDiagnostics diagnostics_;
  core::Vec3 accel_bias_, gyro_bias_;  // drifting in-run
  core::Vec3 mag_held_;
  double next_mag_t_s_ = -1e300;
  uint64_t count_ = 0;
  Rng accel_rng_, gyro_rng_, mag_rng_, time_rng_;
};

}  // namespace footnav::sim
