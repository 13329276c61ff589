// MPU-6050 decoding against the datasheet's figures [PS 6.1, 6.2; RM 4.4, 4.5, 4.17-4.19].
#include <gtest/gtest.h>

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/sensors/mpu6050.hpp"

using namespace footnav::core;
using namespace footnav::core::mpu6050;

TEST(Mpu6050, AccelSensitivityAtEachFullScale) {
  const AccelRange ranges[] = {AccelRange::g2, AccelRange::g4, AccelRange::g8, AccelRange::g16};
  const double lsb[] = {16384, 8192, 4096, 2048};  // [PS 6.2]
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(accel_lsb_per_g(ranges[i]), lsb[i]);
    // One g of counts reads one standard gravity, and the range ends at 2^i * 2 g.
    EXPECT_NEAR(accel_mps2(int16_t(lsb[i]), ranges[i]), 9.80665, 1e-12);
    EXPECT_NEAR(accel_mps2(-32768, ranges[i]), -(2 << i) * 9.80665, 1e-9);
  }
}

TEST(Mpu6050, GyroSensitivityAtEachFullScale) {
  const GyroRange ranges[] = {GyroRange::dps250, GyroRange::dps500, GyroRange::dps1000,
                              GyroRange::dps2000};
  const double lsb[] = {131, 65.5, 32.8, 16.4};  // [PS 6.1]
  const double fs[] = {250, 500, 1000, 2000};
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(gyro_lsb_per_dps(ranges[i]), lsb[i]);
    EXPECT_NEAR(gyro_rad_s(1310, ranges[i]), 1310 / lsb[i] * kDegToRad, 1e-12);
    // Full scale is within 1% of the nominal range (the sensitivities are rounded).
    EXPECT_NEAR(gyro_rad_s(32767, ranges[i]) / (fs[i] * kDegToRad), 1.0, 0.01);
  }
}

TEST(Mpu6050, TemperatureFormula) {
  // [RM 4.18]: T = TEMP_OUT / 340 + 36.53 deg C.
  EXPECT_NEAR(temperature_c(0), 36.53, 1e-12);
  EXPECT_NEAR(temperature_c(-521), 34.9977, 1e-3);
  EXPECT_NEAR(temperature_c(340), 37.53, 1e-12);
  // The operating range -40..85 C is inside the int16 span.
  EXPECT_LT(temperature_c(-32768), -40.0);
  EXPECT_GT(temperature_c(32767), 85.0);
}

TEST(Mpu6050, RangeFromConfigRegisters) {
  EXPECT_EQ(accel_range_from_config(0x00), AccelRange::g2);
  EXPECT_EQ(accel_range_from_config(0x10), AccelRange::g8);
  EXPECT_EQ(accel_range_from_config(0x18 | 0xE0 | 0x07), AccelRange::g16);  // other bits ignored
  EXPECT_EQ(gyro_range_from_config(0x08), GyroRange::dps500);
  EXPECT_EQ(gyro_range_from_config(0x18), GyroRange::dps2000);
  AccelRange ar{};
  GyroRange gr{};
  EXPECT_TRUE(accel_range_from_g(4, &ar));
  EXPECT_EQ(ar, AccelRange::g4);
  EXPECT_FALSE(accel_range_from_g(3, &ar));
  EXPECT_TRUE(gyro_range_from_dps(1000, &gr));
  EXPECT_EQ(gr, GyroRange::dps1000);
  EXPECT_FALSE(gyro_range_from_dps(100, &gr));
}

TEST(Mpu6050, BurstIsBigEndianInRegisterOrder) {
  // 0x3B..0x48: AX AY AZ TEMP GX GY GZ, high byte first.
  const uint8_t regs[kBurstBytes] = {0x40, 0x00, 0xC0, 0x00, 0x00, 0x01, 0xFE, 0x0C,
                                     0x00, 0x83, 0xFF, 0x7D, 0x80, 0x00};
  const RawBurst b = parse_burst(regs);
  EXPECT_EQ(b.accel[0], 16384);
  EXPECT_EQ(b.accel[1], -16384);
  EXPECT_EQ(b.accel[2], 1);
  EXPECT_EQ(b.temperature, -500);
  EXPECT_EQ(b.gyro[0], 131);
  EXPECT_EQ(b.gyro[1], -131);
  EXPECT_EQ(b.gyro[2], -32768);
  const Reading r = decode(b, AccelRange::g2, GyroRange::dps250);
  EXPECT_NEAR(r.accel_b.x, 9.80665, 1e-12);
  EXPECT_NEAR(r.accel_b.y, -9.80665, 1e-12);
  EXPECT_NEAR(r.gyro_b.x, kDegToRad, 1e-12);
  EXPECT_NEAR(r.gyro_b.y, -kDegToRad, 1e-12);
  EXPECT_NEAR(r.temperature_c, -500 / 340.0 + 36.53, 1e-12);
  EXPECT_FALSE(r.accel_saturated);
  EXPECT_TRUE(r.gyro_saturated);  // -32768 is the rail
}
