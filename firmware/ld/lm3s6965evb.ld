/* The board qemu emulates (qemu-system-arm -M lm3s6965evb): LM3S6965, Cortex-M3,
   256 KB flash at 0x0, 64 KB SRAM at 0x20000000 (LM3S6965 datasheet, memory map). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}
INCLUDE sections.ld
