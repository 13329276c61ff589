// Decoding of the Honeywell HMC5883L's raw registers into microtesla (the paper's compass).
//
// Reference: HMC5883L datasheet, Honeywell 900405 rev E [DS]. Data output registers 0x03..0x08
// hold X, Z, Y (in that order!), big-endian two's complement, range -2048..2047; an axis that
// overflowed or underflowed reads -4096 until the next valid measurement [DS, Data Output X
// Registers]. The gain is GN2..GN0, bits 7:5 of configuration register B (0x01) [DS Table 9].
#pragma once

#include <cstdint>

#include "footnav/core/math/vec3.hpp"

namespace footnav::core::hmc5883l {

inline constexpr uint8_t kRegConfigB = 0x01;      ///< gain in bits 7:5 [DS Table 9]
inline constexpr uint8_t kRegDataXMsb = 0x03;     ///< first of the 6 data registers
inline constexpr int kDataBytes = 6;
inline constexpr int16_t kOverflow = -4096;       ///< value of an axis out of range [DS]

/// GN: recommended sensor field range +-0.88, 1.3, 1.9, 2.5, 4.0, 4.7, 5.6, 8.1 Ga [DS Table 9].
enum class Gain : uint8_t {
  ga0_88 = 0, ga1_3 = 1, ga1_9 = 2, ga2_5 = 3, ga4_0 = 4, ga4_7 = 5, ga5_6 = 6, ga8_1 = 7
};

/// LSB/gauss: 1370, 1090 (default), 820, 660, 440, 390, 330, 230 [DS Table 9].
real lsb_per_gauss(Gain g);
Gain gain_from_config_b(uint8_t config_b);
/// The gain whose sensitivity is `lsb_per_gauss` (1370 ... 230); false if none.
bool gain_from_lsb_per_gauss(int lsb_per_gauss, Gain* out);

struct RawField {
  int16_t x = 0, y = 0, z = 0;  ///< LSB, the chip's axes
};

struct Reading {
  Vec3 mag_b;             ///< uT, the chip's axes; zero when overflow
  bool overflow = false;  ///< an axis read -4096: the reading is not usable
};

/// Splits the 6 bytes read from 0x03 on (X, Z, Y order).
RawField parse_data_registers(const uint8_t* regs);
real field_uT(int16_t counts, Gain g);  ///< counts / (LSB/gauss) * 100
Reading decode(const RawField& raw, Gain g);

}  // namespace footnav::core::hmc5883l
