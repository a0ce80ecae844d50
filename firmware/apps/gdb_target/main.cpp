// gdb_target: a small loop over a global counter for a gdb batch session, built with -Og -g.
//   break gdb_step / continue / print g_counter / print i / finish / watch g_counter ...
// gdb_widths gives the watchpoint tests accesses of every width: byte stores into g_bytes (a
// word watch on it sees each), word stores to g_word (a byte watch inside it sees each) and a
// halfword load of g_word's upper half (a read watch on its byte 3 sees it).
// Exit code 0 when g_counter ends at 55 (1 + 2 + ... + 10) and g_sum too (gdb_widths adds the
// byte it reads back), so a session that changes either (set var ...) shows in the exit code.
#include <stdint.h>
#include <stdio.h>

volatile uint32_t g_counter = 0;
volatile uint32_t g_word = 0;
volatile uint8_t g_bytes[4] __attribute__((aligned(4))) = {0, 0, 0, 0};
volatile uint32_t g_sum = 0;

extern "C" __attribute__((noinline)) void gdb_step(uint32_t i) { g_counter = g_counter + i; }

extern "C" __attribute__((noinline)) void gdb_widths(uint32_t i) {
  g_bytes[i & 3] = static_cast<uint8_t>(i);                          // sb
  g_word = i * 0x01010101u;                                           // sw
  const uint32_t upper = reinterpret_cast<volatile uint16_t*>(&g_word)[1];  // lhu
  g_sum = g_sum + (upper & 0xff);
}

int main() {
  for (uint32_t i = 1; i <= 10; ++i) {
    gdb_step(i);
    gdb_widths(i);
  }
  const uint32_t total = g_counter;
  const uint32_t sum = g_sum;
  printf("gdb_target: g_counter = %lu, g_sum = %lu\n", static_cast<unsigned long>(total),
         static_cast<unsigned long>(sum));
  return total == 55 && sum == 55 ? 0 : 1;
}
