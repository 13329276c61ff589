// Start-up for a Cortex-M3: the vector table, then copy .data, zero .bss, paint the stack
// (for its high-water mark), run the static constructors and main (ARMv7-M ARM B1.5.3).
#include <cstdint>

#include "board.hpp"

extern "C" {
extern uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int main();
void footnav_reset_handler();
}

extern "C" {
void footnav_fault_handler() { footnav::fw::fail("hard fault"); }
void footnav_default_handler() { footnav::fw::fail("unexpected interrupt"); }
// An image defines the ones it uses (the board example: SysTick).
void footnav_systick_handler() __attribute__((weak, alias("footnav_default_handler")));
}

// Initial stack pointer, reset and the 14 system exceptions of ARMv7-M.
extern "C" __attribute__((section(".vectors"), used)) void (*const footnav_vectors[16])() = {
    reinterpret_cast<void (*)()>(&__stack_top),
    footnav_reset_handler,
    footnav_default_handler,  // NMI
    footnav_fault_handler,    // HardFault
    footnav_fault_handler,    // MemManage
    footnav_fault_handler,    // BusFault
    footnav_fault_handler,    // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    footnav_default_handler,  // SVCall
    footnav_default_handler,  // DebugMonitor
    nullptr,
    footnav_default_handler,  // PendSV
    footnav_systick_handler,
};

extern "C" __attribute__((noreturn)) void footnav_reset_handler() {
  for (uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (uint32_t* p = &__bss_start; p < &__bss_end; ++p) *p = 0;
  footnav::fw::paint_stack();
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  footnav::fw::exit(main());
}
