/* Reset entry of every firmware image (linked first, at 0x80000000 by link.ld).
 *
 *   gp, sp, tp  -> __global_pointer$, __stack (top of RAM), __tls_base (picolibc's errno is
 *                  thread-local: the image's own .tdata/.tbss is hart 0's TLS block)
 *   .data       -> copied from its load address only if that differs (never with link.ld:
 *                  everything is loaded into RAM where it runs)
 *   .tbss/.bss  -> zeroed
 *   C++ constructors (__libc_init_array), then exit(main(0, 0)).
 *
 * exit() runs the destructors/atexit handlers and calls _exit(code): the UART runtime's
 * _exit (exit_tohost.cpp) writes (code << 1) | 1 to tohost, picolibc's semihost library's
 * does SYS_EXIT. mtvec is left alone: an app that wants a trap handler installs one
 * (arborist::hal::trap::install). Harts other than 0 park in a wfi loop.
 */
    .section .text.init, "ax", @progbits
    .globl _start
    .type _start, @function
_start:
    .cfi_startproc
    .cfi_undefined ra
    .option push
    .option norelax
    la      gp, __global_pointer$
    .option pop
    la      sp, __stack
    csrr    t0, mhartid
    bnez    t0, .Lpark
    la      tp, __tls_base

    /* .data: copy if the load address differs from the run address */
    la      a0, __data_start
    la      a1, __data_source
    la      a2, __data_end
    beq     a0, a1, .Lzero_bss
.Lcopy_data:
    bgeu    a0, a2, .Lzero_bss
    lw      t0, 0(a1)
    sw      t0, 0(a0)
    addi    a0, a0, 4
    addi    a1, a1, 4
    j       .Lcopy_data

    /* .tbss and .bss (both 4-aligned, see link.ld) */
.Lzero_bss:
    la      a0, __bss_start
    la      a1, __bss_end
.Lzero_loop:
    bgeu    a0, a1, .Lrun
    sw      zero, 0(a0)
    addi    a0, a0, 4
    j       .Lzero_loop

.Lrun:
    call    __libc_init_array
    li      a0, 0               /* argc */
    li      a1, 0               /* argv */
    call    main
    call    exit                /* does not return */
.Lpark:
    wfi
    j       .Lpark
    .cfi_endproc
    .size _start, . - _start

/* The host-target interface words (HTIF convention): the simulator watches tohost; a store
 * of (code << 1) | 1 to its low word ends the run with exit code `code` (the simulator reads
 * value >> 1, arithmetically for negative codes). fromhost is reserved for the host. */
    .section .tohost, "aw", @progbits
    .balign 64
    .globl tohost
    .type tohost, @object
tohost:
    .dword 0
    .size tohost, 8
    .globl fromhost
    .type fromhost, @object
fromhost:
    .dword 0
    .size fromhost, 8
