/* Linker script of every firmware image: everything runs from system RAM.
 *
 *   0x80000000  .text      _start first (section .text.init), then code
 *               .rodata    constants, .srodata, constructor tables
 *               .tohost    tohost / fromhost (own section, 64-byte aligned, 8 bytes each)
 *               .data      initialised data, then .sdata (gp = __global_pointer$)
 *               .tdata     TLS template = hart 0's TLS block (tp = __tls_base)
 *               .tbss      \  zeroed by start.S
 *               .bss       /  (.sbss first, near gp)
 *               heap       __heap_start .. __heap_end (picolibc's sbrk/malloc)
 *               stack      __stack_limit .. __stack = 0x84000000, grows down
 *
 * RAM is vp/regmap/platform.def's RAM region (the regmap test checks the two lines below).
 * The stack size defaults to 64 KiB; an app can pass -Wl,--defsym=__stack_size=N.
 */
OUTPUT_ARCH("riscv")
ENTRY(_start)

MEMORY
{
  RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 64M
}

__stack_size = DEFINED(__stack_size) ? __stack_size : 0x10000;

PHDRS
{
  text PT_LOAD FLAGS(5);   /* R X */
  data PT_LOAD FLAGS(6);   /* R W */
  tls  PT_TLS  FLAGS(4);   /* R   */
}

SECTIONS
{
  .text : {
    KEEP(*(.text.init))
    *(.text.unlikely .text.unlikely.*)
    *(.text.startup .text.startup.*)
    *(.text .text.*)
    *(.gnu.linkonce.t.*)
    PROVIDE(__etext = .);
  } >RAM :text

  .rodata : ALIGN(8) {
    *(.rodata .rodata.*)
    *(.gnu.linkonce.r.*)
    *(.srodata.cst16)
    *(.srodata.cst8)
    *(.srodata.cst4)
    *(.srodata.cst2)
    *(.srodata .srodata.*)
    *(.data.rel.ro .data.rel.ro.*)
    . = ALIGN(8);
    PROVIDE_HIDDEN(__preinit_array_start = .);
    KEEP(*(.preinit_array))
    PROVIDE_HIDDEN(__preinit_array_end = .);
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*) SORT_BY_INIT_PRIORITY(.ctors.*)))
    KEEP(*(.init_array .ctors))
    PROVIDE_HIDDEN(__init_array_end = .);
    PROVIDE_HIDDEN(__fini_array_start = .);
    KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*) SORT_BY_INIT_PRIORITY(.dtors.*)))
    KEEP(*(.fini_array .dtors))
    PROVIDE_HIDDEN(__fini_array_end = .);
  } >RAM :text

  .tohost : ALIGN(64) {
    KEEP(*(.tohost))
  } >RAM :data

  .data : ALIGN(8) {
    __data_start = .;
    *(.data .data.*)
    *(.gnu.linkonce.d.*)
    . = ALIGN(8);
    PROVIDE(__global_pointer$ = . + 0x800);
    *(.sdata .sdata.* .sdata2.*)
    *(.gnu.linkonce.s.*)
  } >RAM :data
  __data_source = LOADADDR(.data);

  .tdata : ALIGN(8) {
    __tls_base = .;
    *(.tdata .tdata.* .gnu.linkonce.td.*)
    . = ALIGN(4);
    __data_end = .;
  } >RAM :tls :data

  /* TLS zero-initialised data. .tbss does not advance the location counter of the
   * non-TLS sections, so .bss is placed after it explicitly. */
  .tbss (NOLOAD) : ALIGN(4) {
    __bss_start = .;
    *(.tbss .tbss.* .gnu.linkonce.tb.*)
    *(.tcommon)
    . = ALIGN(4);
  } >RAM :tls :data

  .bss ALIGN(ADDR(.tbss) + SIZEOF(.tbss), 8) (NOLOAD) : {
    *(.sbss .sbss.* .gnu.linkonce.sb.*)
    *(.scommon)
    *(.bss .bss.*)
    *(.gnu.linkonce.b.*)
    *(COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } >RAM :data

  PROVIDE(__end = __bss_end);
  PROVIDE(_end = __bss_end);
  PROVIDE(end = __bss_end);

  __stack = ORIGIN(RAM) + LENGTH(RAM);
  __stack_limit = __stack - __stack_size;
  __heap_start = ALIGN(__bss_end, 16);
  __heap_end = __stack_limit;

  /* Reserves the stack at the top of RAM, so an image that grows into it fails to link. */
  .stack __stack_limit (NOLOAD) : {
    . = . + __stack_size;
  } >RAM :NONE

  /DISCARD/ : {
    *(.note .note.*)
    *(.eh_frame .eh_frame.*)
    *(.eh_frame_hdr)
    *(.gcc_except_table .gcc_except_table.*)
  }
}

ASSERT(__tls_base == ADDR(.tdata), "link.ld: tp must point at the start of the TLS segment")
ASSERT(__heap_start <= __heap_end, "link.ld: the image does not fit below the stack")
ASSERT(tohost % 8 == 0, "link.ld: tohost must be 8-byte aligned")
