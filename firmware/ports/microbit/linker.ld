/* BBC micro:bit (nRF51822, QEMU's microbit): 256 KiB flash at 0, 16 KiB RAM at
 * 0x20000000; the stack takes what the app's state leaves (see __StackSize). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 16K
}
ENTRY(Reset_Handler)
__StackSize = 0x2000;

SECTIONS
{
  .text :
  {
    KEEP(*(.isr_vector))
    *(.text*)
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx*) } > FLASH
  __etext = ALIGN(4);

  .data : AT(__etext)
  {
    __data_start__ = .;
    *(.data*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM

  .bss (NOLOAD) :
  {
    __bss_start__ = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  .stack (NOLOAD) :
  {
    . = ALIGN(8);
    . = . + __StackSize;
    __StackTop = .;
  } > RAM
  ASSERT(__StackTop <= ORIGIN(RAM) + LENGTH(RAM), "the app's state and the stack do not fit the nRF51's 16 KiB")
  end = .;  /* newlib's sbrk, unused: nothing here allocates */
}
