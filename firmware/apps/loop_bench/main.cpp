// loop_bench: a compute-bound loop of about 100 million instructions (per iteration: a
// multiply and adds of a linear congruential generator, a shift, a data-dependent branch and
// the loop branch, 7 or 8 instructions; no memory traffic, no output; the kernel alone is
// 100,000,668 instructions at -O2) for measuring the simulator's speed. Then
// prints the checksum, mcycle and minstret. Exit code 0 when the checksum equals the one the
// same C++ computes on the host (kExpected), 1 otherwise: a wrong result is a core bug.
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>

#include "arborist/hal/csr.hpp"

using namespace arborist::hal;

namespace {

constexpr uint32_t kIterations = 13333333;  // x 7.5 instructions (see loop_bench.dis) = 100.0M
constexpr uint32_t kSeed = 12345;
constexpr uint32_t kExpected = 0xE9AA1E2Bu;  // the same loop compiled for the host

volatile uint32_t g_iterations = kIterations;  // not a compile-time constant

__attribute__((noinline)) uint32_t kernel(uint32_t n, uint32_t seed) {
  uint32_t x = seed;
  uint32_t acc = 0;
  for (uint32_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    acc += x >> 11;
    if (x & 0x80000000u) {
      acc += i;
    }
  }
  return acc ^ x;
}

}  // namespace

int main() {
  const uint32_t n = g_iterations;
  const uint64_t c0 = csr::mcycle64();
  const uint64_t i0 = csr::minstret64();
  const uint32_t sum = kernel(n, kSeed);
  const uint64_t c1 = csr::mcycle64();
  const uint64_t i1 = csr::minstret64();
  printf("loop_bench: %lu iterations, checksum 0x%08lx (expected 0x%08lx), %" PRIu64 " cycles, %" PRIu64
         " instructions\n",
         static_cast<unsigned long>(n), static_cast<unsigned long>(sum), static_cast<unsigned long>(kExpected), c1 - c0,
         i1 - i0);
  return sum == kExpected ? 0 : 1;
}
