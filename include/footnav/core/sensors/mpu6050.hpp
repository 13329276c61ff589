// Decoding of the InvenSense MPU-6050's raw registers into SI units (the paper's IMU).
//
// References: MPU-6000/MPU-6050 Product Specification rev 3.4 [PS] and Register Map and
// Descriptions rev 4.2 [RM]. The measurement registers 0x3B..0x48 hold, big-endian, two's
// complement: ACCEL_XOUT, ACCEL_YOUT, ACCEL_ZOUT, TEMP_OUT, GYRO_XOUT, GYRO_YOUT, GYRO_ZOUT
// [RM 4.17-4.19]. Sensitivities are the datasheet's nominal figures; the per-part scale and
// offset errors [PS 6.1, 6.2] are left to calibration.
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core::mpu6050 {

inline constexpr uint8_t kRegAccelXoutH = 0x3B;  ///< first of the 14 measurement registers [RM 4.17]
inline constexpr uint8_t kRegGyroConfig = 0x1B;  ///< FS_SEL in bits 4:3 [RM 4.4]
inline constexpr uint8_t kRegAccelConfig = 0x1C; ///< AFS_SEL in bits 4:3 [RM 4.5]
inline constexpr int kBurstBytes = 14;           ///< 0x3B..0x48

/// AFS_SEL: accelerometer full scale +-2, 4, 8, 16 g [RM 4.5].
enum class AccelRange : uint8_t { g2 = 0, g4 = 1, g8 = 2, g16 = 3 };
/// FS_SEL: gyroscope full scale +-250, 500, 1000, 2000 deg/s [RM 4.4].
enum class GyroRange : uint8_t { dps250 = 0, dps500 = 1, dps1000 = 2, dps2000 = 3 };

/// LSB/g: 16384, 8192, 4096, 2048 [PS 6.2].
real accel_lsb_per_g(AccelRange r);
/// LSB/(deg/s): 131, 65.5, 32.8, 16.4 [PS 6.1].
real gyro_lsb_per_dps(GyroRange r);
/// rad/s: the largest rate the counts can hold, 32767 / (LSB/(deg/s)) in rad/s (8.73 at +-500 deg/s).
real gyro_full_scale_rad_s(GyroRange r);
/// The range in the ACCEL_CONFIG / GYRO_CONFIG register value (other bits ignored).
AccelRange accel_range_from_config(uint8_t accel_config);
GyroRange gyro_range_from_config(uint8_t gyro_config);
/// The range for a full scale in g (2, 4, 8, 16) or deg/s (250 ... 2000); false if none.
bool accel_range_from_g(int full_scale_g, AccelRange* out);
bool gyro_range_from_dps(int full_scale_dps, GyroRange* out);

/// The counts of one 14-byte burst read from 0x3B.
struct RawBurst {
  int16_t accel[3] = {0, 0, 0};  ///< LSB, x y z
  int16_t temperature = 0;       ///< LSB
  int16_t gyro[3] = {0, 0, 0};   ///< LSB, x y z
};

/// One reading in SI units, in the chip's own axes.
struct Reading {
  Vec3 accel_b;                ///< m/s^2, specific force (+g on the axis pointing up at rest)
  Vec3 gyro_b;                 ///< rad/s
  real temperature_c = 0;      ///< deg C, TEMP_OUT / 340 + 36.53 [RM 4.18]
  bool accel_saturated = false;  ///< an axis at -32768 or +32767: the value is clipped
  bool gyro_saturated = false;
};

/// Big-endian two's complement register pair.
constexpr int16_t be16(uint8_t high, uint8_t low) {
  return static_cast<int16_t>(static_cast<uint16_t>((uint16_t(high) << 8) | low));
}
/// Splits the 14 bytes read from ACCEL_XOUT_H on.
RawBurst parse_burst(const uint8_t* regs);

real accel_mps2(int16_t counts, AccelRange r);   ///< counts / (LSB/g) * 9.80665
real gyro_rad_s(int16_t counts, GyroRange r);    ///< counts / (LSB/(deg/s)) * pi / 180
real temperature_c(int16_t counts);              ///< deg C [RM 4.18]

Reading decode(const RawBurst& raw, AccelRange ar, GyroRange gr);

}  // namespace footnav::core::mpu6050
