#include "stm32f103.hpp"

namespace footnav::board {
namespace {

inline volatile uint32_t& reg(uint32_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

// Base addresses, RM0008 Table 3.
constexpr uint32_t kRcc = 0x40021000, kFlash = 0x40022000, kGpioA = 0x40010800,
                   kGpioB = 0x40010C00, kI2c1 = 0x40005400, kUsart1 = 0x40013800,
                   kSysTick = 0xE000E010;

volatile uint32_t g_ms = 0;
constexpr uint32_t kCoreHz = 72000000, kApb1Hz = 36000000, kApb2Hz = 72000000;
constexpr int kI2cTimeout = 100000;  // polls before a transfer is given up

bool wait_sr1(uint32_t mask) {
  for (int i = 0; i < kI2cTimeout; ++i) {
    const uint32_t sr1 = reg(kI2c1 + 0x14);
    if (sr1 & (1u << 10)) {  // AF: no acknowledge
      reg(kI2c1 + 0x14) = ~(1u << 10);
      reg(kI2c1 + 0x00) |= 1u << 9;  // STOP
      return false;
    }
    if (sr1 & mask) return true;
  }
  return false;
}

bool start(uint8_t addr8) {
  reg(kI2c1 + 0x00) |= 1u << 8;  // START
  if (!wait_sr1(1u << 0)) return false;  // SB
  reg(kI2c1 + 0x10) = addr8;
  if (!wait_sr1(1u << 1)) return false;  // ADDR
  const uint32_t sr2 = reg(kI2c1 + 0x18);  // reading SR2 clears ADDR
  (void)sr2;
  return true;
}

}  // namespace
}  // namespace footnav::board

extern "C" void footnav_systick_handler() { footnav::board::g_ms = footnav::board::g_ms + 1; }

namespace footnav::board {

void clock_72mhz() {
  reg(kRcc + 0x00) |= 1u << 16;  // HSEON
  while (!(reg(kRcc + 0x00) & (1u << 17))) {
  }
  reg(kFlash + 0x00) = (1u << 4) | 2u;  // prefetch, 2 wait states for 48-72 MHz (RM0008 3.3.3)
  // PLL source HSE, x9; APB1 = HCLK / 2 (36 MHz at most), APB2 = HCLK.
  reg(kRcc + 0x04) = (1u << 16) | (7u << 18) | (4u << 8);
  reg(kRcc + 0x00) |= 1u << 24;  // PLLON
  while (!(reg(kRcc + 0x00) & (1u << 25))) {
  }
  reg(kRcc + 0x04) = (reg(kRcc + 0x04) & ~3u) | 2u;  // SW = PLL
  while (((reg(kRcc + 0x04) >> 2) & 3u) != 2u) {
  }
}

void systick_1khz() {
  reg(kSysTick + 0x4) = kCoreHz / 1000 - 1;
  reg(kSysTick + 0x8) = 0;
  reg(kSysTick + 0x0) = 0x7;  // processor clock, interrupt, enable
}

uint32_t millis() { return g_ms; }

uint64_t micros() {
  uint32_t ms, cvr;
  do {  // read again if the tick moved meanwhile
    ms = g_ms;
    cvr = reg(kSysTick + 0x8);
  } while (ms != g_ms);
  return uint64_t(ms) * 1000 + (kCoreHz / 1000 - 1 - cvr) / (kCoreHz / 1000000);
}

void i2c1_init() {
  reg(kRcc + 0x18) |= (1u << 3) | (1u << 0);  // IOPBEN, AFIOEN
  reg(kRcc + 0x1C) |= 1u << 21;               // I2C1EN
  // PB6 SCL, PB7 SDA: alternate function open drain, 50 MHz (CNF = 11, MODE = 11).
  reg(kGpioB + 0x00) = (reg(kGpioB + 0x00) & 0x00FFFFFFu) | 0xFF000000u;
  reg(kI2c1 + 0x04) = kApb1Hz / 1000000;          // FREQ in MHz
  reg(kI2c1 + 0x1C) = kApb1Hz / (2 * 100000);     // standard mode, 100 kHz
  reg(kI2c1 + 0x20) = kApb1Hz / 1000000 + 1;      // TRISE for 1000 ns
  reg(kI2c1 + 0x00) = 1u;                         // PE
}

bool i2c1_write(uint8_t addr7, uint8_t r, uint8_t value) {
  if (!start(uint8_t(addr7 << 1))) return false;
  reg(kI2c1 + 0x10) = r;
  if (!wait_sr1(1u << 7)) return false;  // TXE
  reg(kI2c1 + 0x10) = value;
  if (!wait_sr1(1u << 2)) return false;  // BTF
  reg(kI2c1 + 0x00) |= 1u << 9;          // STOP
  return true;
}

bool i2c1_read(uint8_t addr7, uint8_t r, uint8_t* out, int n) {
  if (!start(uint8_t(addr7 << 1))) return false;
  reg(kI2c1 + 0x10) = r;
  if (!wait_sr1(1u << 2)) return false;  // BTF: register address sent
  reg(kI2c1 + 0x00) |= 1u << 10;         // ACK every byte but the last
  if (!start(uint8_t((addr7 << 1) | 1u))) return false;
  for (int i = 0; i < n; ++i) {
    if (i == n - 1) {
      reg(kI2c1 + 0x00) &= ~(1u << 10);  // NACK the last byte, then STOP
      reg(kI2c1 + 0x00) |= 1u << 9;
    }
    if (!wait_sr1(1u << 6)) return false;  // RXNE
    out[i] = uint8_t(reg(kI2c1 + 0x10));
  }
  return true;
}

void usart1_init() {
  reg(kRcc + 0x18) |= (1u << 14) | (1u << 2);  // USART1EN, IOPAEN
  // PA9 TX: alternate function push-pull, 50 MHz (CNF = 10, MODE = 11).
  reg(kGpioA + 0x04) = (reg(kGpioA + 0x04) & ~(0xFu << 4)) | (0xBu << 4);
  reg(kUsart1 + 0x08) = kApb2Hz / 115200;  // BRR = 625: 115200 baud
  reg(kUsart1 + 0x0C) = (1u << 13) | (1u << 3);  // UE, TE
}

void usart1_write(const char* s) {
  for (; *s; ++s) {
    while (!(reg(kUsart1 + 0x00) & (1u << 7))) {  // TXE
    }
    reg(kUsart1 + 0x04) = uint8_t(*s);
  }
}

}  // namespace footnav::board
