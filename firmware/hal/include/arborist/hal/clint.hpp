#pragma once
// CLINT (SiFive layout, vp/regmap/platform.def): msip +0x0, mtimecmp +0x4000, mtime +0xBFF8,
// 10 MHz timebase. 64-bit registers are accessed as two 32-bit words.
#include <stdint.h>

#include "arborist/hal/mmio.hpp"
#include "arborist/regmap/platform.hpp"

namespace arborist {
namespace hal {
namespace clint {

namespace pf = ::arborist::regmap::platform;
inline constexpr uint32_t TIMEBASE_HZ = pf::ARBORIST_CLINT_TIMEBASE_HZ;
inline constexpr uint32_t TICKS_PER_MS = TIMEBASE_HZ / 1000u;
inline constexpr uint32_t TICKS_PER_US = TIMEBASE_HZ / 1000000u;

inline uint64_t mtime() {
  uint32_t hi, lo, hi2;
  do {
    hi = read32(pf::CLINT_BASE + pf::CLINT_MTIME_HI);
    lo = read32(pf::CLINT_BASE + pf::CLINT_MTIME_LO);
    hi2 = read32(pf::CLINT_BASE + pf::CLINT_MTIME_HI);
  } while (hi != hi2);
  return (static_cast<uint64_t>(hi) << 32) | lo;
}

inline uint64_t mtimecmp() {
  const uint32_t lo = read32(pf::CLINT_BASE + pf::CLINT_MTIMECMP_LO);
  const uint32_t hi = read32(pf::CLINT_BASE + pf::CLINT_MTIMECMP_HI);
  return (static_cast<uint64_t>(hi) << 32) | lo;
}

// Sets mtimecmp without a spurious interrupt in between: the high word goes to all ones
// first, so the intermediate values are never below the target.
inline void set_mtimecmp(uint64_t when) {
  write32(pf::CLINT_BASE + pf::CLINT_MTIMECMP_HI, 0xFFFFFFFFu);
  write32(pf::CLINT_BASE + pf::CLINT_MTIMECMP_LO, static_cast<uint32_t>(when));
  write32(pf::CLINT_BASE + pf::CLINT_MTIMECMP_HI, static_cast<uint32_t>(when >> 32));
}
// No timer interrupt until mtime wraps (in 58,000 years at 10 MHz).
inline void disarm() { set_mtimecmp(~static_cast<uint64_t>(0)); }

inline void set_msip(bool pending) { write32(pf::CLINT_BASE + pf::CLINT_MSIP, pending ? 1u : 0u); }

// Busy-waits for `ticks` of mtime.
inline void delay_ticks(uint64_t ticks) {
  const uint64_t until = mtime() + ticks;
  while (mtime() < until) {
  }
}

}  // namespace clint
}  // namespace hal
}  // namespace arborist
