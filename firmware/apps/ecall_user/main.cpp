// ecall_user: drops from M-mode to U-mode with mret and does an ecall there; the M-mode
// handler checks mcause == 8 (environment call from U-mode), that the trap came from U-mode
// (mstatus.MPP == 0) and the argument in a0, then exits 0. Exit code 1: wrong ecall, 2: any
// other trap.
//
// Before the drop, PMP entry 0 opens the whole address space to U-mode (NAPOT, RWX): on a
// core with PMP, U-mode can otherwise access nothing. A core without the PMP CSRs raises an
// illegal-instruction trap on them; the handler skips those writes (nothing to configure).
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "arborist/hal/csr.hpp"
#include "arborist/hal/trap.hpp"

using namespace arborist::hal;

namespace {

constexpr uint32_t kMagic = 0x0EC0A11u;

volatile bool g_setting_up_pmp = false;
volatile bool g_pmp_skipped = false;
alignas(16) uint8_t g_user_stack[1024];

void handler(trap::TrapFrame& f) {
  const uint32_t cause = f.mcause;
  if (g_setting_up_pmp && cause == csr::CAUSE_ILLEGAL_INSTRUCTION) {
    g_pmp_skipped = true;
    f.mepc += trap::instruction_length(f.mepc);
    return;
  }
  if (cause == csr::CAUSE_ECALL_U) {
    const uint32_t mpp = (f.mstatus & csr::MSTATUS_MPP_MASK) >> 11;
    const uint32_t arg = f.x[10];
    if (mpp != 0 || arg != kMagic) {
      printf("ecall_user: ERROR: ecall with MPP=%lu a0=0x%08lx (expected MPP=0 a0=0x%08lx)\n",
             static_cast<unsigned long>(mpp), static_cast<unsigned long>(arg), static_cast<unsigned long>(kMagic));
      exit(1);
    }
    printf("ecall_user: ecall from U-mode: mcause=%lu mepc=0x%08lx a0=0x%08lx%s\n", static_cast<unsigned long>(cause),
           static_cast<unsigned long>(f.mepc), static_cast<unsigned long>(arg),
           g_pmp_skipped ? " (no PMP CSRs)" : "");
    exit(0);
  }
  printf("ecall_user: unexpected trap mcause=0x%08lx mepc=0x%08lx mtval=0x%08lx\n", static_cast<unsigned long>(cause),
         static_cast<unsigned long>(f.mepc), static_cast<unsigned long>(f.mtval));
  exit(2);
}

// Runs in U-mode: ecall with a0 = kMagic. The handler does not return here.
[[noreturn]] void user_code() {
  register uint32_t a0 __asm__("a0") = kMagic;
  __asm__ volatile("ecall" : : "r"(a0) : "memory");
  for (;;) {
    __asm__ volatile("" ::: "memory");
  }
}

}  // namespace

int main() {
  trap::install(handler);

  g_setting_up_pmp = true;
  csr::pmpaddr0::write(0xFFFFFFFFu);  // NAPOT over the whole address space
  csr::pmpcfg0::write(0x1Fu);         // entry 0: R | W | X | A = NAPOT
  g_setting_up_pmp = false;

  printf("ecall_user: dropping to U-mode at 0x%08lx\n",
         static_cast<unsigned long>(reinterpret_cast<uintptr_t>(&user_code)));
  csr::mepc::write(static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&user_code)));
  csr::mstatus::clear(csr::MSTATUS_MPP_MASK);  // MPP = U
  __asm__ volatile(
      "mv sp, %0\n\t"
      "mret"
      :
      : "r"(g_user_stack + sizeof g_user_stack)
      : "memory");
  __builtin_unreachable();
}
