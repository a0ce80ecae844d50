#pragma once
// Global machine-mode interrupt enable, per-source enables and wfi.
#include <stdint.h>

#include "arborist/hal/csr.hpp"

namespace arborist {
namespace hal {
namespace irq {

inline void enable() { csr::mstatus::set(csr::MSTATUS_MIE); }
inline void disable() { csr::mstatus::clear(csr::MSTATUS_MIE); }
// Disables interrupts and returns the previous state for restore().
inline uint32_t save_and_disable() { return csr::mstatus::clear(csr::MSTATUS_MIE) & csr::MSTATUS_MIE; }
inline void restore(uint32_t saved) {
  if (saved != 0) csr::mstatus::set(csr::MSTATUS_MIE);
}

inline void enable_timer() { csr::mie::set(csr::MIE_MTIE); }
inline void disable_timer() { csr::mie::clear(csr::MIE_MTIE); }
inline void enable_software() { csr::mie::set(csr::MIE_MSIE); }
inline void disable_software() { csr::mie::clear(csr::MIE_MSIE); }
// The accelerator's line (machine external interrupt, no PLIC).
inline void enable_external() { csr::mie::set(csr::MIE_MEIE); }
inline void disable_external() { csr::mie::clear(csr::MIE_MEIE); }

// Waits for an interrupt that mie enables; wakes even with mstatus.MIE clear (the interrupt
// is then taken only once MIE is set). Sleeping race-free on a flag set by a handler:
//   irq::disable(); while (!flag) { irq::wfi(); irq::enable(); irq::disable(); } irq::enable();
inline void wfi() { __asm__ volatile("wfi" ::: "memory"); }

}  // namespace irq
}  // namespace hal
}  // namespace arborist
