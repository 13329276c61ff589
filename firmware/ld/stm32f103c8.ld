/* The paper's part: STM32F103C8, Cortex-M3, 64 KB flash at 0x08000000, 20 KB SRAM at
   0x20000000 (RM0008 section 3.3, DS5319 Table 2). Linking against it proves the image fits. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 64K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 20K
}
INCLUDE sections.ld
