// timer_irq: machine timer interrupts from the CLINT. Installs a trap handler, programs
// mtimecmp 1 ms ahead, enables mie.MTIE and mstatus.MIE and sleeps in wfi; the handler
// counts each interrupt and re-arms mtimecmp 1 ms later, three times, then disarms. Prints
// the mtime seen at each interrupt and mcycle; exit code 0 when every interrupt came no
// earlier than its deadline, 1 otherwise, 2 on an unexpected trap.
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "arborist/hal/clint.hpp"
#include "arborist/hal/csr.hpp"
#include "arborist/hal/irq.hpp"
#include "arborist/hal/trap.hpp"

using namespace arborist::hal;

namespace {

constexpr uint32_t kInterrupts = 3;
constexpr uint64_t kPeriod = clint::TICKS_PER_MS;  // 1 ms at 10 MHz = 10000 ticks

volatile uint32_t g_count = 0;
volatile uint64_t g_deadline[kInterrupts];  // mtimecmp of each interrupt
volatile uint64_t g_seen[kInterrupts];      // mtime in the handler

void handler(trap::TrapFrame& f) {
  if (trap::is_interrupt(f) && trap::code(f) == csr::IRQ_M_TIMER) {
    const uint32_t n = g_count;
    const uint64_t deadline = clint::mtimecmp();
    if (n < kInterrupts) {
      g_deadline[n] = deadline;
      g_seen[n] = clint::mtime();
    }
    g_count = n + 1;
    if (n + 1 < kInterrupts) {
      clint::set_mtimecmp(deadline + kPeriod);  // re-arm: drift-free, 1 ms after the last deadline
    } else {
      clint::disarm();
    }
    return;
  }
  printf("timer_irq: unexpected trap mcause=0x%08lx mepc=0x%08lx mtval=0x%08lx\n",
         static_cast<unsigned long>(f.mcause), static_cast<unsigned long>(f.mepc), static_cast<unsigned long>(f.mtval));
  exit(2);
}

}  // namespace

int main() {
  trap::install(handler);
  const uint64_t cycles0 = csr::mcycle64();
  const uint64_t t0 = clint::mtime();
  clint::set_mtimecmp(t0 + kPeriod);
  // Test the count with MIE clear so that an interrupt between the test and wfi is not lost:
  // wfi wakes on the pending (mie-enabled) interrupt, which is taken once MIE is set.
  irq::disable();
  irq::enable_timer();
  while (g_count < kInterrupts) {
    irq::wfi();
    irq::enable();
    irq::disable();
  }
  irq::disable_timer();
  irq::enable();
  const uint64_t cycles1 = csr::mcycle64();

  int rc = 0;
  printf("timer_irq: start mtime=%" PRIu64 ", period %" PRIu64 " ticks\n", t0, kPeriod);
  for (uint32_t i = 0; i < kInterrupts; ++i) {
    const uint64_t deadline = g_deadline[i];
    const uint64_t seen = g_seen[i];
    printf("timer_irq: interrupt %lu: mtimecmp=%" PRIu64 " mtime=%" PRIu64 " (+%" PRIu64 " ticks after start)\n",
           static_cast<unsigned long>(i + 1), deadline, seen, seen - t0);
    if (deadline != t0 + (i + 1) * kPeriod || seen < deadline) rc = 1;
  }
  printf("timer_irq: mcycle=%" PRIu64 " (%" PRIu64 " cycles for %lu interrupts)\n", cycles1, cycles1 - cycles0,
         static_cast<unsigned long>(kInterrupts));
  if (rc != 0) printf("timer_irq: ERROR: an interrupt came before its deadline\n");
  return rc;
}
