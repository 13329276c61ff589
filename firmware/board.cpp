#include "board.hpp"

extern "C" uint32_t __bss_end, __stack_top;

namespace footnav::fw {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysExit = 0x18;
constexpr uint32_t kAppExit = 0x20026;       // ADP_Stopped_ApplicationExit
constexpr uint32_t kRunTimeError = 0x20023;  // ADP_Stopped_RunTimeErrorUnknown
constexpr uint32_t kStackPattern = 0x5A5AA5A5u;

// ARM semihosting: operation in r0, argument in r1, "bkpt 0xAB" on M-profile.
int semihost(int op, const void* arg) {
  register int r0 asm("r0") = op;
  register const void* r1 asm("r1") = arg;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// SysTick registers (ARMv7-M B3.3.2).
volatile uint32_t* const kSystCsr = reinterpret_cast<volatile uint32_t*>(0xE000E010);
volatile uint32_t* const kSystRvr = reinterpret_cast<volatile uint32_t*>(0xE000E014);
volatile uint32_t* const kSystCvr = reinterpret_cast<volatile uint32_t*>(0xE000E018);

uint32_t stack_pointer() {
  uint32_t sp;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

}  // namespace

void write(const char* s) { semihost(kSysWrite0, s); }

void exit(int status) {
  const uint32_t reason = status == 0 ? kAppExit : kRunTimeError;
  semihost(kSysExit, reinterpret_cast<const void*>(reason));
  for (;;) {
  }
}

void fail(const char* what) {
  write("fatal: ");
  write(what);
  write("\n");
  exit(1);
}

void paint_stack() {
  // From the end of .bss up to 64 bytes below the current stack pointer.
  const uint32_t sp = stack_pointer() - 64;
  for (uint32_t* p = &__bss_end; reinterpret_cast<uint32_t>(p) < sp; ++p) *p = kStackPattern;
}

uint32_t stack_used_bytes() {
  const uint32_t* p = &__bss_end;
  while (p < &__stack_top && *p == kStackPattern) ++p;
  return reinterpret_cast<uint32_t>(&__stack_top) - reinterpret_cast<uint32_t>(p);
}

void cycle_counter_start() {
  *kSystCsr = 0;
  *kSystRvr = 0xFFFFFFu;
  *kSystCvr = 0;
  *kSystCsr = 0x5;  // ENABLE | CLKSOURCE = processor clock, no interrupt
}

uint32_t cycle_counter_now() { return *kSystCvr & 0xFFFFFFu; }

uint32_t instructions_per_1024_ticks() {
  // 2 instructions per iteration (subs + bne), 2^21 iterations: 4 194 304 instructions.
  constexpr uint32_t kIterations = 1u << 21;
  const uint32_t t0 = cycle_counter_now();
  uint32_t n = kIterations;
  asm volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(n)
      :
      : "cc");
  const uint32_t ticks = ticks_between(t0, cycle_counter_now());
  if (ticks == 0) return 0;
  return static_cast<uint32_t>((uint64_t(2 * kIterations) * 1024 + ticks / 2) / ticks);
}

Line& Line::text(const char* s) {
  while (*s && n_ < int(sizeof(buf_)) - 2) buf_[n_++] = *s++;
  return *this;
}

Line& Line::integer(int64_t v) {
  char tmp[24];
  int k = 0;
  const bool neg = v < 0;
  uint64_t u = neg ? uint64_t(0) - uint64_t(v) : uint64_t(v);
  do {
    tmp[k++] = char('0' + u % 10);
    u /= 10;
  } while (u);
  if (neg) tmp[k++] = '-';
  while (k && n_ < int(sizeof(buf_)) - 2) buf_[n_++] = tmp[--k];
  return *this;
}

Line& Line::fixed(double v, int digits) {
  if (!(v == v)) return text("nan");
  double scale = 1;
  for (int i = 0; i < digits; ++i) scale *= 10;
  const double r = v * scale;
  const int64_t q = static_cast<int64_t>(r < 0 ? r - 0.5 : r + 0.5);
  const uint64_t mag = q < 0 ? uint64_t(0) - uint64_t(q) : uint64_t(q);
  const uint64_t s = static_cast<uint64_t>(scale);
  if (q < 0) text("-");
  integer(int64_t(mag / s));
  if (digits > 0) {
    text(".");
    uint64_t frac = mag % s;
    char tmp[20];
    for (int i = digits - 1; i >= 0; --i) {
      tmp[i] = char('0' + frac % 10);
      frac /= 10;
    }
    tmp[digits] = 0;
    text(tmp);
  }
  return *this;
}

void Line::send() { write(finish()); }

void Line::flush() {
  buf_[n_] = 0;
  write(buf_);
  n_ = 0;
}

const char* Line::finish() {
  buf_[n_++] = '\n';
  buf_[n_] = 0;
  n_ = 0;
  return buf_;
}

}  // namespace footnav::fw
