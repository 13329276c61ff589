// Bytes -> IMU samples for fuzzing the core: each sample is one mode byte and 11 x int16.
// The int16 fields give plausible readings (so the tracker initialises and walks), the mode
// byte breaks them on purpose: NaN, Inf, huge values, time steps that repeat, go backwards
// or jump. Shared by the fuzz target, the seed writer and the regression tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "footnav/core/tracker/sample.hpp"

namespace footnav::fuzz {

constexpr size_t kTrackerRecordBytes = 1 + 11 * 2;

/// The reading one field stands for, or a fault the mode asks for.
inline double fault_value(uint8_t mode, double plain) {
  switch (mode & 0x7) {
    case 1: return std::numeric_limits<double>::quiet_NaN();
    case 2: return std::numeric_limits<double>::infinity();
    case 3: return -1e300;
    case 4: return 3.0e5;  // beyond any MEMS range
    default: return plain;
  }
}

/// Decodes whole records; a trailing partial record is ignored.
inline std::vector<core::ImuSample> decode_tracker_bytes(const uint8_t* data, size_t size) {
  std::vector<core::ImuSample> out;
  out.reserve(size / kTrackerRecordBytes);
  double t = 0;
  for (size_t at = 0; at + kTrackerRecordBytes <= size; at += kTrackerRecordBytes) {
    const uint8_t mode = data[at];
    int16_t f[11];
    std::memcpy(f, data + at + 1, sizeof f);
    // Time: the first field is the step in 0.1 ms units (so 2.5 ms = 25), bits 4-5 of the
    // mode make it repeat, run backwards or jump by up to 3276 s.
    const double step = double(f[0]) * 1e-4;
    switch ((mode >> 4) & 0x3) {
      case 1: break;                              // repeated timestamp
      case 2: t -= step < 0 ? -step : step; break;  // backwards
      case 3: t += double(f[0]) * 0.1; break;       // a long gap (or a long jump back)
      default: t += step; break;
    }
    core::ImuSample s;
    s.t_s = (mode & 0xc0) == 0xc0 ? fault_value(mode, t) : t;
    const uint8_t field_fault = (mode & 0x8) ? mode : 0;
    for (int j = 0; j < 3; ++j) {
      s.accel_b[j] = fault_value(j == 0 ? field_fault : 0, double(f[1 + j]) * 2e-3);  // +-65 m/s^2
      s.gyro_b[j] = fault_value(j == 1 ? field_fault : 0, double(f[4 + j]) * 5e-4);   // +-16 rad/s
      s.mag_b[j] = fault_value(j == 2 ? (mode & 0x7) : 0, double(f[7 + j]) * 5e-3);   // +-164 uT
    }
    s.has_mag = (f[10] & 1) != 0;
    out.push_back(s);
  }
  return out;
}

/// The inverse for writing seeds: plain readings (mode 0) as bytes.
inline void encode_tracker_record(std::vector<uint8_t>& out, uint8_t mode, double dt_s,
                                  const core::Vec3& accel_b, const core::Vec3& gyro_b,
                                  const core::Vec3& mag_b, bool has_mag) {
  auto clamp16 = [](double v) {
    if (v > 32767) return int16_t(32767);
    if (v < -32768) return int16_t(-32768);
    return int16_t(v);
  };
  int16_t f[11];
  f[0] = clamp16(dt_s * 1e4 + 0.5);
  for (int j = 0; j < 3; ++j) {
    f[1 + j] = clamp16(accel_b[j] / 2e-3);
    f[4 + j] = clamp16(gyro_b[j] / 5e-4);
    f[7 + j] = clamp16(mag_b[j] / 5e-3);
  }
  f[10] = has_mag ? 1 : 0;
  out.push_back(mode);
  const size_t at = out.size();
  out.resize(at + sizeof f);
  std::memcpy(out.data() + at, f, sizeof f);
}

}  // namespace footnav::fuzz
