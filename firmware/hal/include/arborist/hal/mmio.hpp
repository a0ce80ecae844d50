#pragma once
// Memory-mapped I/O: 32-bit volatile accesses and the fences that order them against RAM.
#include <stdint.h>

namespace arborist {
namespace hal {

inline uint32_t read32(uintptr_t address) { return *reinterpret_cast<volatile const uint32_t*>(address); }
inline void write32(uintptr_t address, uint32_t value) { *reinterpret_cast<volatile uint32_t*>(address) = value; }

// RAM stores before a device write that makes a device read them (a DMA start).
inline void fence_ram_to_device() { __asm__ volatile("fence w, o" ::: "memory"); }
// A device read (a status saying DMA is done) before the RAM loads of what the device wrote.
inline void fence_device_to_ram() { __asm__ volatile("fence i, r" ::: "memory"); }
// Compiler-only barrier.
inline void compiler_barrier() { __asm__ volatile("" ::: "memory"); }

}  // namespace hal
}  // namespace arborist
