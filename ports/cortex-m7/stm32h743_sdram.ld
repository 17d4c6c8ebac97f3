/* Memory of a 640x480 controller: an STM32H743-class Cortex-M7 with 2 MiB of external SDRAM on
   its FMC (bank 1 at 0xC0000000, e.g. one 16-bit IS42S16100-class part, or the first 2 MiB of a
   larger one). Code and constant tables run from the internal flash, the stack and small data
   sit in the DTCM; the workspace and the frame buffer, 1.3 MiB at 640x480, go to the SDRAM.
   The board's start-up must bring the FMC and the SDRAM up before Reset_Handler zeroes the
   .axisram section there (a board file; the emulator image needs none). */
MEMORY
{
  FLASH   (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K
  DTCM    (rw)  : ORIGIN = 0x20000000, LENGTH = 128K
  SDRAM   (rw)  : ORIGIN = 0xC0000000, LENGTH = 2048K
}

REGION_ALIAS("CODE", FLASH);
REGION_ALIAS("SMALL_RAM", DTCM);
REGION_ALIAS("LARGE_RAM", SDRAM);
STACK_SIZE = 16K;

INCLUDE cortex_m7_sections.ld
