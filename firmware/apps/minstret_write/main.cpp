// minstret_write: writes all ones to minstreth and minstret, retires one instruction and reads
// both halves back: a 64-bit counter has wrapped to zero in both. Then runs a loop of about
// 60,000 instructions. The simulator counts retired instructions apart from the CSR, so its
// --max-instructions limit and its summary do not move with the write. Exit code 0 when both
// halves read zero, 1 otherwise.
#include <stdint.h>
#include <stdio.h>

namespace {
volatile uint32_t g_sink = 0;
}

int main() {
  uint32_t lo = 1, hi = 1;
  asm volatile(
      "li t0, -1\n"
      "csrw minstreth, t0\n"
      "csrw minstret, t0\n"
      "nop\n"
      "csrr %0, minstret\n"
      "csrr %1, minstreth\n"
      : "=r"(lo), "=r"(hi)
      :
      : "t0");
  for (uint32_t i = 0; i < 10000; ++i) g_sink = g_sink + i;
  printf("minstret_write: after all ones and one instruction minstret = %lu, minstreth = %lu\n",
         static_cast<unsigned long>(lo), static_cast<unsigned long>(hi));
  return lo == 0 && hi == 0 ? 0 : 1;
}
