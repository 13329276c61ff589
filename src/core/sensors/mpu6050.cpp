#include "footnav/core/sensors/mpu6050.hpp"

#include "footnav/core/math/conventions.hpp"

namespace footnav::core::mpu6050 {

real accel_lsb_per_g(AccelRange r) {
  switch (r) {
    case AccelRange::g2: return real(16384);
    case AccelRange::g4: return real(8192);
    case AccelRange::g8: return real(4096);
    case AccelRange::g16: return real(2048);
  }
  return real(16384);
}

real gyro_lsb_per_dps(GyroRange r) {
  switch (r) {
    case GyroRange::dps250: return real(131);
    case GyroRange::dps500: return real(65.5);
    case GyroRange::dps1000: return real(32.8);
    case GyroRange::dps2000: return real(16.4);
  }
  return real(131);
}

real gyro_full_scale_rad_s(GyroRange r) { return real(INT16_MAX) * (kDegToRad / gyro_lsb_per_dps(r)); }

AccelRange accel_range_from_config(uint8_t v) { return static_cast<AccelRange>((v >> 3) & 3u); }
GyroRange gyro_range_from_config(uint8_t v) { return static_cast<GyroRange>((v >> 3) & 3u); }

bool accel_range_from_g(int fs, AccelRange* out) {
  for (uint8_t i = 0; i < 4; ++i)
    if (fs == (2 << i)) { *out = static_cast<AccelRange>(i); return true; }
  return false;
}

bool gyro_range_from_dps(int fs, GyroRange* out) {
  for (uint8_t i = 0; i < 4; ++i)
    if (fs == (250 << i)) { *out = static_cast<GyroRange>(i); return true; }
  return false;
}

RawBurst parse_burst(const uint8_t* regs) {
  RawBurst b;
  for (int i = 0; i < 3; ++i) b.accel[i] = be16(regs[2 * i], regs[2 * i + 1]);
  b.temperature = be16(regs[6], regs[7]);
  for (int i = 0; i < 3; ++i) b.gyro[i] = be16(regs[8 + 2 * i], regs[9 + 2 * i]);
  return b;
}

real accel_mps2(int16_t counts, AccelRange r) {
  return real(counts) * (kStandardGravity_mps2 / accel_lsb_per_g(r));
}

real gyro_rad_s(int16_t counts, GyroRange r) {
  return real(counts) * (kDegToRad / gyro_lsb_per_dps(r));
}

real temperature_c(int16_t counts) { return real(counts) / real(340) + real(36.53); }

namespace {
bool at_rail(const int16_t* v) {
  for (int i = 0; i < 3; ++i)
    if (v[i] == INT16_MIN || v[i] == INT16_MAX) return true;
  return false;
}
}  // namespace

Reading decode(const RawBurst& raw, AccelRange ar, GyroRange gr) {
  Reading r;
  r.accel_b = {accel_mps2(raw.accel[0], ar), accel_mps2(raw.accel[1], ar),
               accel_mps2(raw.accel[2], ar)};
  r.gyro_b = {gyro_rad_s(raw.gyro[0], gr), gyro_rad_s(raw.gyro[1], gr),
              gyro_rad_s(raw.gyro[2], gr)};
  r.temperature_c = temperature_c(raw.temperature);
  r.accel_saturated = at_rail(raw.accel);
  r.gyro_saturated = at_rail(raw.gyro);
  return r;
}

}  // namespace footnav::core::mpu6050
