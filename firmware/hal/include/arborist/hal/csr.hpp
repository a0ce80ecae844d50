#pragma once
// Machine-mode CSR access through inline assembly (rv32, Zicsr: -misa-spec=2.2 accepts it).
//
//   csr::mstatus::read(), write(v), set(bits), clear(bits)   (set/clear return the old value)
//   csr::mcycle64(), csr::minstret64()                        consistent 64-bit counter reads
#include <stdint.h>

namespace arborist {
namespace hal {
namespace csr {

#define ARBORIST_HAL_CSR(NAME)                                                  \
  namespace NAME {                                                              \
  inline uint32_t read() {                                                      \
    uint32_t v;                                                                 \
    __asm__ volatile("csrr %0, " #NAME : "=r"(v)::"memory");                    \
    return v;                                                                   \
  }                                                                             \
  inline void write(uint32_t v) { __asm__ volatile("csrw " #NAME ", %0" ::"r"(v) : "memory"); } \
  inline uint32_t set(uint32_t bits) {                                          \
    uint32_t old;                                                               \
    __asm__ volatile("csrrs %0, " #NAME ", %1" : "=r"(old) : "r"(bits) : "memory"); \
    return old;                                                                 \
  }                                                                             \
  inline uint32_t clear(uint32_t bits) {                                        \
    uint32_t old;                                                               \
    __asm__ volatile("csrrc %0, " #NAME ", %1" : "=r"(old) : "r"(bits) : "memory"); \
    return old;                                                                 \
  }                                                                             \
  }

ARBORIST_HAL_CSR(mstatus)
ARBORIST_HAL_CSR(misa)
ARBORIST_HAL_CSR(mie)
ARBORIST_HAL_CSR(mip)
ARBORIST_HAL_CSR(mtvec)
ARBORIST_HAL_CSR(mscratch)
ARBORIST_HAL_CSR(mepc)
ARBORIST_HAL_CSR(mcause)
ARBORIST_HAL_CSR(mtval)
ARBORIST_HAL_CSR(mcycle)
ARBORIST_HAL_CSR(mcycleh)
ARBORIST_HAL_CSR(minstret)
ARBORIST_HAL_CSR(minstreth)
ARBORIST_HAL_CSR(pmpcfg0)
ARBORIST_HAL_CSR(pmpaddr0)
#undef ARBORIST_HAL_CSR

// Read-only identification registers (writing them is an illegal instruction).
inline uint32_t mhartid() {
  uint32_t v;
  __asm__ volatile("csrr %0, mhartid" : "=r"(v));
  return v;
}

// mstatus
inline constexpr uint32_t MSTATUS_MIE = 1u << 3;
inline constexpr uint32_t MSTATUS_MPIE = 1u << 7;
inline constexpr uint32_t MSTATUS_MPP_MASK = 3u << 11;
inline constexpr uint32_t MSTATUS_MPP_U = 0u << 11;
inline constexpr uint32_t MSTATUS_MPP_M = 3u << 11;
// mie / mip
inline constexpr uint32_t MIE_MSIE = 1u << 3;
inline constexpr uint32_t MIE_MTIE = 1u << 7;
inline constexpr uint32_t MIE_MEIE = 1u << 11;
// mcause
inline constexpr uint32_t MCAUSE_INTERRUPT = 1u << 31;
inline constexpr uint32_t MCAUSE_CODE_MASK = 0x7FFFFFFFu;
inline constexpr uint32_t CAUSE_MISALIGNED_FETCH = 0;
inline constexpr uint32_t CAUSE_FETCH_ACCESS = 1;
inline constexpr uint32_t CAUSE_ILLEGAL_INSTRUCTION = 2;
inline constexpr uint32_t CAUSE_BREAKPOINT = 3;
inline constexpr uint32_t CAUSE_MISALIGNED_LOAD = 4;
inline constexpr uint32_t CAUSE_LOAD_ACCESS = 5;
inline constexpr uint32_t CAUSE_MISALIGNED_STORE = 6;
inline constexpr uint32_t CAUSE_STORE_ACCESS = 7;
inline constexpr uint32_t CAUSE_ECALL_U = 8;
inline constexpr uint32_t CAUSE_ECALL_M = 11;
inline constexpr uint32_t IRQ_M_SOFTWARE = 3;
inline constexpr uint32_t IRQ_M_TIMER = 7;
inline constexpr uint32_t IRQ_M_EXTERNAL = 11;

// 64-bit counters on rv32: hi, lo, hi again until hi is stable.
inline uint64_t mcycle64() {
  uint32_t hi, lo, hi2;
  do {
    hi = mcycleh::read();
    lo = mcycle::read();
    hi2 = mcycleh::read();
  } while (hi != hi2);
  return (static_cast<uint64_t>(hi) << 32) | lo;
}
inline uint64_t minstret64() {
  uint32_t hi, lo, hi2;
  do {
    hi = minstreth::read();
    lo = minstret::read();
    hi2 = minstreth::read();
  } while (hi != hi2);
  return (static_cast<uint64_t>(hi) << 32) | lo;
}

}  // namespace csr
}  // namespace hal
}  // namespace arborist
