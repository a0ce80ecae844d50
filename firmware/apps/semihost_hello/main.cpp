// semihost_hello: linked with picolibc's semihost library (--oslib=semihost) instead of the
// UART runtime. printf goes out one character at a time as SYS_WRITEC (0x03); returning 0
// calls exit(0) -> _exit: SYS_OPEN(":semihosting-features") to probe for SYS_EXIT_EXTENDED,
// then SYS_EXIT (0x18) with ADP_Stopped_ApplicationExit (0x20026) (or SYS_EXIT_EXTENDED (0x20)
// with {0x20026, 0} when the probe says the host has it). Each call is the RISC-V semihosting
// sequence slli x0,x0,0x1f; ebreak; srai x0,x0,7 with a0 = operation, a1 = parameter.
#include <stdio.h>

int main() {
  printf("hello from arborist firmware (semihosting)\n");
  return 0;
}
