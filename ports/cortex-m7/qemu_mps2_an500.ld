/* Memory of QEMU's mps2-an500 board (ARM MPS2 with the AN500 Cortex-M7 image), the emulated
   target of quadgrasp-cortex-m7-emulator.elf: code in SSRAM1, data in SSRAM2/3 (4 MiB each). */
MEMORY
{
  SSRAM1  (rx)  : ORIGIN = 0x00000000, LENGTH = 4096K
  SSRAM23 (rw)  : ORIGIN = 0x20000000, LENGTH = 4096K
}

REGION_ALIAS("CODE", SSRAM1);
REGION_ALIAS("SMALL_RAM", SSRAM23);
REGION_ALIAS("LARGE_RAM", SSRAM23);
STACK_SIZE = 16K;

INCLUDE cortex_m7_sections.ld
