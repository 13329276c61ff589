// The few STM32F103 peripherals the board loop uses, register level (RM0008 rev 21):
// clock to 72 MHz from the 8 MHz crystal, SysTick at 1 kHz, I2C1 master on PB6/PB7 at
// 100 kHz, USART1 transmit on PA9 at 115200 baud. Blocking and polled: the loop has one job.
#pragma once

#include <cstdint>

namespace footnav::board {

void clock_72mhz();            ///< HSE 8 MHz x 9 (RM0008 7.2, 7.3)
void systick_1khz();           ///< 1 ms tick from 72 MHz (ARMv7-M B3.3)
uint32_t millis();             ///< ms since systick_1khz()
uint64_t micros();             ///< us since systick_1khz(), from the tick and the counter
void i2c1_init();              ///< RM0008 26.6
bool i2c1_write(uint8_t addr7, uint8_t reg, uint8_t value);
bool i2c1_read(uint8_t addr7, uint8_t reg, uint8_t* out, int n);
void usart1_init();            ///< RM0008 27.6
void usart1_write(const char* s);

}  // namespace footnav::board
