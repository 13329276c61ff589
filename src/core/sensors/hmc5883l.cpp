#include "footnav/core/sensors/hmc5883l.hpp"

#include "footnav/core/math/conventions.hpp"
#include "footnav/core/sensors/mpu6050.hpp"

namespace footnav::core::hmc5883l {

namespace {
constexpr int16_t kLsbPerGauss[8] = {1370, 1090, 820, 660, 440, 390, 330, 230};  // [DS Table 9]
}

real lsb_per_gauss(Gain g) { return real(kLsbPerGauss[static_cast<uint8_t>(g) & 7u]); }

Gain gain_from_config_b(uint8_t v) { return static_cast<Gain>((v >> 5) & 7u); }

bool gain_from_lsb_per_gauss(int lsb, Gain* out) {
  for (uint8_t i = 0; i < 8; ++i)
    if (kLsbPerGauss[i] == lsb) { *out = static_cast<Gain>(i); return true; }
  return false;
}

RawField parse_data_registers(const uint8_t* regs) {
  RawField f;
  f.x = mpu6050::be16(regs[0], regs[1]);
  f.z = mpu6050::be16(regs[2], regs[3]);  // Z comes before Y [DS Table 2]
  f.y = mpu6050::be16(regs[4], regs[5]);
  return f;
}

real field_uT(int16_t counts, Gain g) { return real(counts) * (kGaussToMicrotesla / lsb_per_gauss(g)); }

Reading decode(const RawField& raw, Gain g) {
  Reading r;
  r.overflow = raw.x == kOverflow || raw.y == kOverflow || raw.z == kOverflow;
  if (!r.overflow) r.mag_b = {field_uT(raw.x, g), field_uT(raw.y, g), field_uT(raw.z, g)};
  return r;
}

}  // namespace footnav::core::hmc5883l
