/* Memory of the example board: an STM32H743-class Cortex-M7. Edit MEMORY for another part;
   the sections below only assume one flash, one fast RAM for stack and small data, and one
   large RAM for the planner's workspace and the frame buffer. */
ENTRY(Reset_Handler)

MEMORY
{
  FLASH   (rx)  : ORIGIN = 0x08000000, LENGTH = 2048K
  DTCM    (rw)  : ORIGIN = 0x20000000, LENGTH = 128K
  AXISRAM (rw)  : ORIGIN = 0x24000000, LENGTH = 512K
}

STACK_SIZE = 16K;

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > DTCM AT > FLASH
  __data_load_start = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > DTCM

  /* Objects the firmware places with __attribute__((section(".axisram"))): the workspace and
     the frame buffer. Zeroed by Reset_Handler, never copied from flash. */
  .axisram (NOLOAD) :
  {
    . = ALIGN(8);
    __axisram_start = .;
    *(.axisram .axisram.*)
    . = ALIGN(4);
    __axisram_end = .;
  } > AXISRAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + STACK_SIZE;
    __stack_top = .;
  } > DTCM

  /* No C library startup, no exit: the fini arrays would never run. */
  /DISCARD/ : { *(.fini_array*) *(.fini) *(.init) }
}
