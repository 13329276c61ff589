// What the firmware images need of the board: semihosting output and exit (qemu, or a
// debugger), an instruction counter and the stack high-water mark. No newlib stdio: the
// images stay small and the size report measures the tracker, not printf.
#pragma once

#include <cstdint>

namespace footnav::fw {

/// Writes a NUL-terminated string to the host (semihosting SYS_WRITE0).
void write(const char* s);
/// Ends the program: status 0 is success (semihosting SYS_EXIT).
[[noreturn]] void exit(int status);
/// Prints "fatal: <what>" and exits with failure.
[[noreturn]] void fail(const char* what);

/// Fills the free stack with a pattern (called from the start-up code, before main).
void paint_stack();
/// Bytes of stack ever used since paint_stack().
uint32_t stack_used_bytes();

/// SysTick running from the core clock, counting down over 24 bits (ARMv7-M B3.3).
void cycle_counter_start();
uint32_t cycle_counter_now();
/// Core-clock ticks from `start` to `end` (mod 2^24).
inline uint32_t ticks_between(uint32_t start, uint32_t end) { return (start - end) & 0xFFFFFFu; }
/// Emulated instructions per SysTick tick, measured on a loop of known length: under
/// `qemu -icount shift=0` one instruction takes 1 ns of emulated time, so the ratio turns
/// ticks into instructions. Returns instructions per 1024 ticks (0 if the clock is off).
uint32_t instructions_per_1024_ticks();

/// A small line builder: text, integers, and fixed point (value * 10^digits, rounded).
class Line {
 public:
  Line& text(const char* s);
  Line& integer(int64_t v);
  Line& fixed(double v, int digits);
  void send();  ///< appends '\n' and writes over semihosting
  /// Writes the text so far over semihosting without ending the line, and clears: a line
  /// longer than the buffer goes out in parts.
  void flush();
  int size() const { return n_; }  ///< characters held
  const char* finish();  ///< appends '\n', returns the text (for another transport), clears
 private:
  char buf_[192];
  int n_ = 0;
};

}  // namespace footnav::fw
