// HMC5883L decoding against the datasheet's figures [DS Table 9, data output registers].
#include <gtest/gtest.h>

#include "footnav/core/sensors/hmc5883l.hpp"

using namespace footnav::core;
using namespace footnav::core::hmc5883l;

TEST(Hmc5883l, SensitivityAtEachGain) {
  const double lsb[] = {1370, 1090, 820, 660, 440, 390, 330, 230};  // [DS Table 9]
  const double range_ga[] = {0.88, 1.3, 1.9, 2.5, 4.0, 4.7, 5.6, 8.1};
  for (uint8_t i = 0; i < 8; ++i) {
    const Gain g = static_cast<Gain>(i);
    EXPECT_DOUBLE_EQ(lsb_per_gauss(g), lsb[i]);
    EXPECT_NEAR(field_uT(int16_t(lsb[i]), g), 100.0, 1e-9);  // 1 gauss = 100 uT
    // The recommended range fits in the 12-bit output (-2048..2047).
    EXPECT_LE(range_ga[i] * lsb[i], 2048.0 * 1.01);
    Gain back{};
    EXPECT_TRUE(gain_from_lsb_per_gauss(int(lsb[i]), &back));
    EXPECT_EQ(back, g);
    EXPECT_EQ(gain_from_config_b(uint8_t(i << 5)), g);
  }
  Gain g{};
  EXPECT_FALSE(gain_from_lsb_per_gauss(1000, &g));
  EXPECT_EQ(gain_from_config_b(0x20), Gain::ga1_3);  // the power-on default of register B
}

TEST(Hmc5883l, DataRegistersAreXZY) {
  const uint8_t regs[kDataBytes] = {0x01, 0x00, 0xFF, 0x00, 0x00, 0x80};  // X=256 Z=-256 Y=128
  const RawField f = parse_data_registers(regs);
  EXPECT_EQ(f.x, 256);
  EXPECT_EQ(f.z, -256);
  EXPECT_EQ(f.y, 128);
  const Reading r = decode(f, Gain::ga1_3);
  EXPECT_FALSE(r.overflow);
  EXPECT_NEAR(r.mag_b.x, 256 / 1090.0 * 100, 1e-9);
  EXPECT_NEAR(r.mag_b.y, 128 / 1090.0 * 100, 1e-9);
  EXPECT_NEAR(r.mag_b.z, -256 / 1090.0 * 100, 1e-9);
}

TEST(Hmc5883l, OverflowValueMarksTheReadingUnusable) {
  const uint8_t regs[kDataBytes] = {0x00, 0x10, 0xF0, 0x00, 0x00, 0x10};  // Z = -4096
  const RawField f = parse_data_registers(regs);
  EXPECT_EQ(f.z, kOverflow);
  const Reading r = decode(f, Gain::ga0_88);
  EXPECT_TRUE(r.overflow);
  EXPECT_EQ(r.mag_b.norm(), 0.0);
  // -4095 is an ordinary (if out of the documented span) value, not the flag.
  EXPECT_FALSE(decode(RawField{-4095, 0, 0}, Gain::ga0_88).overflow);
}
