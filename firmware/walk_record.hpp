// One sample of the embedded walk exactly as the board reads it: a timestamp and the raw
// register bytes of the MPU-6050 burst (0x3B..0x48) and of the HMC5883L (0x03..0x08).
// Shared by the firmware and the host comparison so that both decode the same bytes.
#pragma once

#include <cstdint>

#include "footnav/core/sensors/hmc5883l.hpp"
#include "footnav/core/sensors/mpu6050.hpp"
#include "footnav/core/tracker/sample.hpp"

namespace footnav::fw {

struct RawRecord {
  uint32_t t_us;                                 ///< us since the first sample
  uint8_t mpu[core::mpu6050::kBurstBytes];       ///< ACCEL_XOUT_H .. GYRO_ZOUT_L
  uint8_t hmc[core::hmc5883l::kDataBytes];       ///< DATA X MSB .. DATA Y LSB (X, Z, Y)
};

/// The sensors' configuration registers the walk was recorded with.
struct SensorConfig {
  uint8_t mpu_accel_config;  ///< ACCEL_CONFIG (0x1C)
  uint8_t mpu_gyro_config;   ///< GYRO_CONFIG (0x1B)
  uint8_t hmc_config_b;      ///< configuration register B (0x01)
};

/// rad/s: the gyro's full scale in the configuration the walk is decoded with, for the ESKF's
/// clipped readings (gyro_clip.hpp): the image knows its sensor's configuration.
inline core::real gyro_range_rad_s(const SensorConfig& c) {
  return core::mpu6050::gyro_full_scale_rad_s(core::mpu6050::gyro_range_from_config(c.mpu_gyro_config));
}

/// Decodes one record into the core's sample (SI units, chip axes; the walk's chips are
/// taken as aligned, as on the paper's board).
inline core::ImuSample decode_record(const RawRecord& r, const SensorConfig& c) {
  using namespace core;
  const mpu6050::Reading imu = mpu6050::decode(mpu6050::parse_burst(r.mpu),
                                               mpu6050::accel_range_from_config(c.mpu_accel_config),
                                               mpu6050::gyro_range_from_config(c.mpu_gyro_config));
  const hmc5883l::Reading mag = hmc5883l::decode(hmc5883l::parse_data_registers(r.hmc),
                                                 hmc5883l::gain_from_config_b(c.hmc_config_b));
  ImuSample s;
  s.t_s = double(r.t_us) * 1e-6;
  s.accel_b = imu.accel_b;
  s.gyro_b = imu.gyro_b;
  s.mag_b = mag.mag_b;
  s.has_mag = !mag.overflow;
  return s;
}

}  // namespace footnav::fw
