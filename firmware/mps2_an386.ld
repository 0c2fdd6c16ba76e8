/* Memory of QEMU's mps2-an386 (ARM AN386, Cortex-M4): code in ZBT SSRAM1 at 0, where the core
 * finds its vector table at reset; data, heap and stack in ZBT SSRAM2/3 at 0x20000000. Both are
 * RAM that QEMU's ELF loader fills, so nothing is copied at start-up. */
MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
    __init_array_start = .;    KEEP(*(.init_array*))  __init_array_end = .;
    __fini_array_start = .;    KEEP(*(.fini_array*))  __fini_array_end = .;
  } > CODE

  /* Unwind tables that newlib's objects carry; nothing here throws. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > CODE

  .data : { *(.data .data.*) } > RAM

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    __bss_start__ = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  /* librdimon's _sbrk grows the heap (newlib's stdio buffers) from `end` up towards the stack,
   * which grows down from the top of RAM. */
  . = ALIGN(8);
  end = .;
  __end__ = .;
  __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
