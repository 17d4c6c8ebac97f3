/* Sections of the Cortex-M7 images, included by a memory file that defines the regions
   CODE (flash, or the RAM a debugger loads code into), SMALL_RAM (stack, .data, .bss) and
   LARGE_RAM (the .axisram objects: the workspace and the frame buffer), and STACK_SIZE. */
ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > CODE

  .text :
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
  } > CODE

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > CODE

  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE

  .data :
  {
    . = ALIGN(4);
    __data_start = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end = .;
  } > SMALL_RAM AT > CODE
  __data_load_start = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end = .;
  } > SMALL_RAM

  /* Objects the firmware places with __attribute__((section(".axisram"))): the workspace and
     the frame buffer. Zeroed by Reset_Handler, never copied from flash. */
  .axisram (NOLOAD) :
  {
    . = ALIGN(8);
    __axisram_start = .;
    *(.axisram .axisram.*)
    . = ALIGN(4);
    __axisram_end = .;
  } > LARGE_RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + STACK_SIZE;
    __stack_top = .;
  } > SMALL_RAM

  /* No C library startup, no exit: the fini arrays would never run. */
  /DISCARD/ : { *(.fini_array*) *(.fini) *(.init) }
}
