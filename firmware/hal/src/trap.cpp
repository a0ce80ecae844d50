// The C++ side of the trap entry: one installable handler and a default that reports.
#include <stdio.h>
#include <stdlib.h>

#include "arborist/hal/csr.hpp"
#include "arborist/hal/trap.hpp"

namespace arborist {
namespace hal {
namespace trap {

namespace {

Handler g_handler = nullptr;

void default_handler(TrapFrame& f) {
  printf("unhandled %s: mcause=0x%08lx mepc=0x%08lx mtval=0x%08lx\n", is_interrupt(f) ? "interrupt" : "exception",
         static_cast<unsigned long>(f.mcause), static_cast<unsigned long>(f.mepc), static_cast<unsigned long>(f.mtval));
  exit(128 + static_cast<int>(code(f) & 0x7Fu));
}

}  // namespace

void install(Handler handler) {
  g_handler = handler != nullptr ? handler : default_handler;
  csr::mtvec::write(static_cast<uint32_t>(reinterpret_cast<uintptr_t>(&arborist_trap_entry)));
}

}  // namespace trap
}  // namespace hal
}  // namespace arborist

extern "C" void arborist_trap_dispatch(arborist::hal::trap::TrapFrame* frame) {
  using namespace arborist::hal::trap;
  (g_handler != nullptr ? g_handler : default_handler)(*frame);
}
