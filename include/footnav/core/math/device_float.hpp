// A cheaper float multiply-add for the device's hot loops (docs/firmware.md, "Float arithmetic").
//
// Without an FPU every float operation of the Cortex-M3 is a call into libgcc's IEEE-exact
// routines: 40-50 instructions each, most of them for what the covariance never holds (NaN,
// infinities, denormals, the other rounding cases). soft_fma(a, b, c) computes a * b + c for
// finite normal floats with 32-bit integer operations, one 32x32->64 multiplication (UMULL)
// and CLZ: the product kept to 32 bits (low bits as a sticky bit), the sum aligned to it, one
// rounding to nearest (ties to even) at the end, so it is closer to the exact a * b + c than
// the IEEE multiply then add; soft_mul and soft_add are its two halves alone, IEEE's results
// for normal inputs and results. Denormal inputs and results are flushed to zero; a result too
// large for a float is an infinity (the filter's finiteness checks still catch it); an
// infinite or NaN input goes to the IEEE operations.
//
// The helper fma_real(a, b, c) is it, in Thumb-2, only on the soft-float Cortex-M3 build
// (FOOTNAV_REAL_FLOAT without an FPU); everywhere else it is the plain a * b + c, so the host's
// results do not change. soft_fma itself is portable C++, tested on the host against the IEEE
// operations (tests/core/test_device_float.cpp); the Thumb-2 version is checked against it in
// the walk image.
#pragma once

#include <cstdint>
#include <cstring>

#include "footnav/core/math/real.hpp"

namespace footnav::core {

namespace device_float {

inline uint32_t bits_of(float x) {
  uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

inline float float_of(uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

inline int leading_zeros(uint32_t x) {  // x != 0
#if defined(__GNUC__)
  return __builtin_clz(x);
#else
  int n = 0;
  while (!(x & 0x80000000u)) {
    x <<= 1;
    ++n;
  }
  return n;
#endif
}

#if defined(__GNUC__)
#define FOOTNAV_DF_INLINE inline __attribute__((always_inline))
#define FOOTNAV_DF_OUTLINE inline __attribute__((noinline))
#define FOOTNAV_DF_COLD inline __attribute__((noinline, cold))
#else
#define FOOTNAV_DF_INLINE inline
#define FOOTNAV_DF_OUTLINE inline
#define FOOTNAV_DF_COLD inline
#endif

// The operands are held with their leading one at bit 28 (c, a + c) or at 28 or 29 (a
// product, not normalised), e the biased exponent of m / 2^28: their sum stays below 2^31.
// Bit 0 is sticky: set when anything below it is not zero. The result is normalised with CLZ
// to its leading one at bit 30, 7 bits below the float's 24, and rounded there once.

// 1 <= biased exponent <= 254: neither zero, denormal, infinite nor NaN.
FOOTNAV_DF_INLINE bool normal(uint32_t u) { return ((u >> 23) & 0xFFu) - 1u < 0xFEu; }

// A normal float's mantissa, leading one at bit 28.
FOOTNAV_DF_INLINE uint32_t working_mantissa(uint32_t u) { return ((u << 8) | 0x80000000u) >> 3; }

// Round to nearest, ties to even, on the 7 bits below the float's mantissa (m's leading one at
// bit 30), and pack: infinity above the float's range, zero below it (no denormals). The range
// is checked on the exponent before rounding: a mantissa rounded up to 2^24 carries into the
// exponent's field (to an infinity from the largest exponent), one just below the smallest
// normal is zero.
FOOTNAV_DF_INLINE float round_pack(uint32_t m, int e, uint32_t s) {
  if (uint32_t(e - 1) >= 0xFEu) return float_of(e <= 0 ? s : (s | 0x7F800000u));
  m = (m + 0x3Fu + ((m >> 7) & 1u)) >> 7;
  return float_of(s | ((uint32_t(e - 1) << 23) + m));
}

// m (nonzero, below 2^31) 2^(e - 155) normalised and rounded.
FOOTNAV_DF_INLINE float normalise_round_pack(uint32_t m, int e, uint32_t s) {
  const int n = leading_zeros(m) - 1;
  return round_pack(m << n, e + 2 - n, s);
}

// The product of two normal floats, its leading one at bit 28 or 29 (exact but for the sticky
// bit), e = ea + eb - 127.
FOOTNAV_DF_INLINE uint32_t product_mantissa(uint32_t ua, uint32_t ub, int* e) {
  const uint64_t p = uint64_t((ua << 8) | 0x80000000u) * uint64_t(((ub << 8) | 0x80000000u) >> 2);
  *e = int((ua >> 23) & 0xFFu) + int((ub >> 23) & 0xFFu) - 127;
  return uint32_t(p >> 32) | (uint32_t(p) != 0);  // in [2^28, 2^30)
}

// m 2^(e-155) (sign s) + mc 2^(ec-155) (sign sc), rounded once.
FOOTNAV_DF_INLINE float add_working(uint32_t m, int e, uint32_t s, uint32_t mc, int ec, uint32_t sc) {
  const uint32_t differ = (s ^ sc) >> 31;
  int d = e - ec;
  if (d < 0) {  // c the larger: swap so that m is
    const uint32_t t = m;
    m = mc;
    mc = t;
    s = sc;
    e = ec;
    d = -d;
  }
  if (d > 30)
    mc = 1;  // only its sticky bit is left
  else
    mc = (mc >> d) | ((mc & ~(0xFFFFFFFFu << d)) != 0);
  if (!differ) {
    m += mc;
  } else {
    if (m < mc) {  // only with equal exponents
      m = mc - m;
      s ^= 0x80000000u;
    } else {
      m -= mc;
    }
    if (m == 0) return 0.0f;
  }
  return normalise_round_pack(m, e, s);
}

// The cases the fast paths leave out: a zero or denormal (as zero), an infinity or NaN (IEEE).
FOOTNAV_DF_COLD float mul_special(float a, float b) {
  const uint32_t ua = bits_of(a), ub = bits_of(b);
  if ((ua & 0x7F800000u) == 0x7F800000u || (ub & 0x7F800000u) == 0x7F800000u) return a * b;
  return float_of((ua ^ ub) & 0x80000000u);
}

FOOTNAV_DF_COLD float add_special(float a, float c) {
  const uint32_t ua = bits_of(a), uc = bits_of(c);
  if ((ua & 0x7F800000u) == 0x7F800000u || (uc & 0x7F800000u) == 0x7F800000u) return a + c;
  if ((ua & 0x7F800000u) == 0) return (uc & 0x7F800000u) == 0 ? float_of(ua & uc & 0x80000000u) : c;
  return a;  // c is zero or denormal
}

FOOTNAV_DF_COLD float fma_special(float a, float b, float c) {
  const uint32_t ua = bits_of(a), ub = bits_of(b), uc = bits_of(c);
  if ((ua & 0x7F800000u) == 0x7F800000u || (ub & 0x7F800000u) == 0x7F800000u ||
      (uc & 0x7F800000u) == 0x7F800000u)
    return a * b + c;
  // A zero product (a or b zero or denormal): c, or a zero with IEEE's sign.
  return (uc & 0x7F800000u) == 0 ? float_of((ua ^ ub) & uc & 0x80000000u) : c;
}

// a * b, rounded to nearest: IEEE's result for normal inputs and results.
FOOTNAV_DF_OUTLINE float soft_mul(float a, float b) {
  const uint32_t ua = bits_of(a), ub = bits_of(b);
  if (!normal(ua) || !normal(ub)) return mul_special(a, b);
  int e;
  const uint32_t m = product_mantissa(ua, ub, &e);
  return normalise_round_pack(m, e, (ua ^ ub) & 0x80000000u);
}

// a + c, rounded to nearest: IEEE's result for normal inputs and results.
FOOTNAV_DF_OUTLINE float soft_add(float a, float c) {
  const uint32_t ua = bits_of(a), uc = bits_of(c);
  if (!normal(ua) || !normal(uc)) return add_special(a, c);
  return add_working(working_mantissa(ua), int((ua >> 23) & 0xFFu), ua & 0x80000000u, working_mantissa(uc),
                     int((uc >> 23) & 0xFFu), uc & 0x80000000u);
}

// a * b + c, rounded once to nearest (the product's bits beyond 32 only as a sticky bit).
FOOTNAV_DF_OUTLINE float soft_fma(float a, float b, float c) {
  const uint32_t ua = bits_of(a), ub = bits_of(b), uc = bits_of(c);
  if (!normal(ua) || !normal(ub)) return fma_special(a, b, c);
  if (!normal(uc)) return (uc & 0x7F800000u) == 0 ? soft_mul(a, b) : a * b + c;
  int e;
  const uint32_t m = product_mantissa(ua, ub, &e);
  return add_working(m, e, (ua ^ ub) & 0x80000000u, working_mantissa(uc), int((uc >> 23) & 0xFFu),
                     uc & 0x80000000u);
}

}  // namespace device_float

#if defined(FOOTNAV_REAL_FLOAT) && defined(__ARM_ARCH_7M__) && !defined(__ARM_FP)
#define FOOTNAV_DEVICE_FLOAT 1

// soft_fma's slow cases for the Thumb-2 version below (a or b zero, denormal, infinite or NaN;
// c infinite or NaN): the portable code.
extern "C" __attribute__((used, noinline)) inline float footnav_soft_fma_slow(float a, float b, float c) {
  return device_float::soft_fma(a, b, c);
}

// soft_fma in Thumb-2, the same algorithm to the bit (the walk image checks it against the
// portable code: firmware/device_float_check.hpp): r0 = a, r1 = b, r2 = c, the result in r0.
// The normal path is some 60 instructions with the call (timed in a loop with its loads and
// store: 67, libgcc's multiply then add 89). The path where c has the larger exponent (an
// accumulator taking a small product, the covariance's usual case) aligns the product in place.
__attribute__((naked, noinline)) inline float device_fma(float, float, float) {
  asm volatile(
      // Exponents: a and b must be normal, c normal or zero (a zero c is the product alone).
      "ubfx r3, r0, #23, #8\n"
      "ubfx r12, r1, #23, #8\n"
      "subs r3, r3, #1\n"
      "sub r12, r12, #1\n"
      "cmp r3, #254\n"
      "it lo\n"
      "cmplo r12, #254\n"
      "bhs 9f\n"
      "add r3, r3, r12\n"
      "subs r3, r3, #125\n"  // e = ea + eb - 127
      "ubfx r12, r2, #23, #8\n"
      "cmp r12, #255\n"
      "beq 9f\n"
      "push {r4, r5, lr}\n"
      // The product's mantissa, leading one at bit 28 or 29, sticky bit 0; r4 its sign (bit 31).
      "eor r4, r0, r1\n"
      "lsls r0, r0, #8\n"
      "orr r0, r0, #0x80000000\n"
      "lsls r1, r1, #8\n"
      "orr r1, r1, #0x80000000\n"
      "lsrs r1, r1, #2\n"
      "umull r1, r0, r0, r1\n"
      "cmp r1, #0\n"
      "it ne\n"
      "orrne r0, r0, #1\n"
      "cmp r12, #0\n"
      "beq 4f\n"  // c zero: round the product
      // c's mantissa in r1, leading one at bit 28; r2 bit 31: the signs differ.
      "lsls r1, r2, #8\n"
      "orr r1, r1, #0x80000000\n"
      "lsrs r1, r1, #3\n"
      "eors r2, r2, r4\n"
      "subs r5, r3, r12\n"  // d = e - ec
      "bmi 7f\n"
      // r0 the larger (exponent r3, sign r4), r1 the smaller, d >= 0 in r5: align r1.
      "1:\n"
      "cmp r5, #31\n"
      "bhs 8f\n"
      "rsb r12, r5, #32\n"
      "lsls r12, r1, r12\n"  // the bits shifted out (none for d = 0: a shift by 32 is zero)
      "lsr r1, r1, r5\n"     // (no flags: the sticky bit's test reads the lsls')
      "it ne\n"
      "orrne r1, r1, #1\n"
      "2:\n"
      "cmp r2, #0\n"
      "bmi 3f\n"
      "adds r0, r0, r1\n"  // same signs: the sum, below 2^31
      "b 4f\n"
      // Signs differ: subtract (a borrow only with equal exponents).
      "3:\n"
      "subs r0, r0, r1\n"
      "bcc 6f\n"
      "beq 10f\n"
      "b 4f\n"
      "7:\n"  // c the larger (the accumulator, mostly): align the product to it instead,
      "rsbs r5, r5, #0\n"  // its exponent and sign
      "mov r3, r12\n"
      "eors r4, r4, r2\n"
      "cmp r5, #31\n"
      "bhs 12f\n"
      "rsb r12, r5, #32\n"
      "lsls r12, r0, r12\n"
      "lsr r0, r0, r5\n"
      "it ne\n"
      "orrne r0, r0, #1\n"
      "13:\n"
      "cmp r2, #0\n"
      "bmi 14f\n"
      "adds r0, r0, r1\n"
      // Normalise with CLZ, leading one to bit 30: r3 = e + 1 - n is the result's exponent - 1.
      "4:\n"
      "clz r1, r0\n"
      "subs r1, r1, #1\n"
      "lsls r0, r0, r1\n"
      "subs r3, r3, r1\n"
      "adds r3, r3, #1\n"
      // Out of range: zero or infinity. Else round to nearest even on the low 7 bits and
      // pack, the mantissa's leading one (or a rounding's carry) added into the exponent.
      "and r4, r4, #0x80000000\n"
      "cmp r3, #254\n"
      "bhs 11f\n"
      "ubfx r1, r0, #7, #1\n"
      "adds r0, r0, r1\n"
      "adds r0, r0, #0x3F\n"
      "add r4, r4, r3, lsl #23\n"
      "add r0, r4, r0, lsr #7\n"
      "pop {r4, r5, pc}\n"
      "14:\n"  // c minus the product: a borrow when the product's leading one is at bit 29
      "subs r0, r1, r0\n"
      "bcc 6f\n"
      "bne 4b\n"
      "movs r0, #0\n"
      "pop {r4, r5, pc}\n"
      "12:\n"
      "movs r0, #1\n"
      "b 13b\n"
      "6:\n"  // a borrow: negate, the other operand's sign
      "rsbs r0, r0, #0\n"
      "eor r4, r4, #0x80000000\n"
      "b 4b\n"
      "8:\n"  // the smaller is below all the bits: only its sticky bit is left
      "movs r1, #1\n"
      "b 2b\n"
      "10:\n"  // exact cancellation
      "movs r0, #0\n"
      "pop {r4, r5, pc}\n"
      "11:\n"  // r3 = e - 1 negative: zero, else infinity
      "cmp r3, #0\n"
      "ite lt\n"
      "movlt r0, r4\n"
      "orrge r0, r4, #0x7F800000\n"
      "pop {r4, r5, pc}\n"
      "9:\n"
      "b footnav_soft_fma_slow\n");
}

inline real fma_real(real a, real b, real c) { return device_fma(a, b, c); }
#else
// The host: the plain expression, rounded as before (a * b, then + c).
inline real fma_real(real a, real b, real c) { return a * b + c; }
#endif

}  // namespace footnav::core

#undef FOOTNAV_DF_INLINE
#undef FOOTNAV_DF_OUTLINE
#undef FOOTNAV_DF_COLD
