// gdb_target: a small loop over a global counter for a gdb batch session, built with -Og -g.
//   break gdb_step / continue / print g_counter / print i / finish / watch g_counter ...
// Exit code 0 when g_counter ends at 55 (1 + 2 + ... + 10), so a session that changes it
// (set var g_counter = ...) is visible in the exit code.
#include <stdint.h>
#include <stdio.h>

volatile uint32_t g_counter = 0;

extern "C" __attribute__((noinline)) void gdb_step(uint32_t i) { g_counter = g_counter + i; }

int main() {
  for (uint32_t i = 1; i <= 10; ++i) {
    gdb_step(i);
  }
  const uint32_t total = g_counter;
  printf("gdb_target: g_counter = %lu\n", static_cast<unsigned long>(total));
  return total == 55 ? 0 : 1;
}
