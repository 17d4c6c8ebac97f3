/* Memory of the example board: an STM32H743-class Cortex-M7. Edit MEMORY and the aliases for
   another part; the sections (cortex_m7_sections.ld) only assume code memory, a fast RAM for
   the stack and small data, and a large RAM for the planner's workspace and frame buffer. */
MEMORY
{
  FLASH   (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K
  DTCM    (rw)  : ORIGIN = 0x20000000, LENGTH = 128K
  AXISRAM (rw)  : ORIGIN = 0x24000000, LENGTH = 512K
}

REGION_ALIAS("CODE", FLASH);
REGION_ALIAS("SMALL_RAM", DTCM);
REGION_ALIAS("LARGE_RAM", AXISRAM);
STACK_SIZE = 16K;

INCLUDE cortex_m7_sections.ld

