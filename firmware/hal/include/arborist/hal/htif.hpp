#pragma once
// The host-target interface words (defined in common/start.S, section .tohost).
#include <stdint.h>

extern "C" volatile uint64_t tohost;
extern "C" volatile uint64_t fromhost;

namespace arborist {
namespace hal {
namespace htif {

// Ends the run with exit code `code`: one 32-bit store of (code << 1) | 1 to tohost's low
// word (the high word stays 0). Does not return.
[[noreturn]] inline void exit(int code) {
  volatile uint32_t* low = reinterpret_cast<volatile uint32_t*>(&tohost);
  *low = (static_cast<uint32_t>(code) << 1) | 1u;
  for (;;) {
    __asm__ volatile("" ::: "memory");
  }
}

}  // namespace htif
}  // namespace hal
}  // namespace arborist
