/* A tiny bare-metal RV32 program for the ELF loader test (never run): text, initialized data,
   bss, and the riscv-tests style tohost/fromhost pair. No headers: the cross compiler ships
   without a C library. */
volatile unsigned long long tohost __attribute__((section(".tohost"), aligned(8)));
volatile unsigned long long fromhost __attribute__((section(".tohost"), aligned(8)));

unsigned int probe_data[4] = {0x11223344u, 0x55667788u, 0x99aabbccu, 0xddeeff00u};
unsigned int probe_bss[64];

int main(void) {
  for (int i = 0; i < 64; ++i) probe_bss[i] = probe_data[i & 3];
  return (int)probe_bss[5];
}

void _start(void) {
  tohost = ((unsigned long long)main() << 1) | 1;
  for (;;) {
  }
}
