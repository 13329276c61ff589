// The walk image's check of the device's multiply-add (core/math/device_float.hpp): its
// Thumb-2 version against the portable code it must equal to the bit (that code is tested
// against the IEEE operations on the host), and the instructions each takes against libgcc's
// multiply then add. tests/firmware reads the line it prints.
#pragma once

#include <cstdint>
#include <cstring>

#include "board.hpp"
#include "footnav/core/math/device_float.hpp"

namespace footnav::fw {

#if defined(FOOTNAV_DEVICE_FLOAT)
namespace device_float_check {

inline uint32_t next(uint32_t* state) {  // xorshift32
  uint32_t x = *state;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  return *state = x;
}

// A float of either sign with a random mantissa and an exponent within 2^-spread..2^spread.
inline float random_float(uint32_t* state, uint32_t spread) {
  const uint32_t r = next(state);
  const uint32_t e = 127u - spread + (next(state) % (2u * spread + 1u));
  return core::device_float::float_of((r & 0x80000000u) | (e << 23) | (r & 0x7FFFFFu));
}

// The triples: random ones, c nearly cancelling a b, zeros, and now and then an infinity.
inline void triple(uint32_t* state, uint32_t i, float* a, float* b, float* c) {
  *a = random_float(state, 20);
  *b = random_float(state, 20);
  *c = random_float(state, 40);
  switch (i % 8) {
    case 1:  // near cancellation: -a b with its low bits changed
      *c = core::device_float::float_of(core::device_float::bits_of(-(*a * *b)) ^ (next(state) & 0xFFu));
      break;
    case 2: *c = 0.0f; break;
    case 3: if (i % 64 == 3) *a = 0.0f; break;
    case 4: if (i % 256 == 4) *c = core::device_float::float_of(0x7F800000u); break;
    case 5: *c = random_float(state, 3) * *a; break;  // c near a b in size
    default: break;
  }
}

}  // namespace device_float_check

/// Prints "device_float checked=N differ=M fma_instr=X ieee_instr=Y" (instructions per call,
/// with the loop's loads and stores).
inline void check_device_float(uint32_t instr_per_1024_ticks) {
  using namespace device_float_check;
  constexpr uint32_t kChecks = 20000;
  uint32_t state = 0x2545F491u, differ = 0;
  for (uint32_t i = 0; i < kChecks; ++i) {
    float a, b, c;
    triple(&state, i, &a, &b, &c);
    const uint32_t fast = core::device_float::bits_of(core::device_fma(a, b, c));
    const uint32_t portable = core::device_float::bits_of(core::device_float::soft_fma(a, b, c));
    if (fast != portable && !((fast & 0x7FFFFFFFu) > 0x7F800000u && (portable & 0x7FFFFFFFu) > 0x7F800000u)) ++differ;
  }
  // The cost on the covariance's kind of values: random triples without the special cases.
  constexpr int kTimed = 256;
  static float xa[kTimed], xb[kTimed], xc[kTimed];
  [[maybe_unused]] static volatile float out[kTimed];  // read by no one: volatile keeps the timed work
  for (int i = 0; i < kTimed; ++i) {
    xa[i] = random_float(&state, 10);
    xb[i] = random_float(&state, 10);
    xc[i] = random_float(&state, 20);
  }
  uint32_t t0 = cycle_counter_now();
  for (int i = 0; i < kTimed; ++i) out[i] = core::device_fma(xa[i], xb[i], xc[i]);
  const uint32_t fast_ticks = ticks_between(t0, cycle_counter_now());
  t0 = cycle_counter_now();
  for (int i = 0; i < kTimed; ++i) out[i] = xa[i] * xb[i] + xc[i];
  const uint32_t ieee_ticks = ticks_between(t0, cycle_counter_now());
  const uint64_t scale = instr_per_1024_ticks;
  Line().text("device_float checked=").integer(kChecks).text(" differ=").integer(differ)
      .text(" fma_instr=").integer(int64_t(uint64_t(fast_ticks) * scale / 1024 / kTimed))
      .text(" ieee_instr=").integer(int64_t(uint64_t(ieee_ticks) * scale / 1024 / kTimed)).send();
}
#else
inline void check_device_float(uint32_t) { Line().text("device_float none").send(); }
#endif

}  // namespace footnav::fw
