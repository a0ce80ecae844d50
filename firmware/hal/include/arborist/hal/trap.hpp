#pragma once
// A machine-mode trap handler in C++ for the apps that want one.
//
//   trap::install(handler);   // mtvec = arborist_trap_entry (direct mode)
//
// arborist_trap_entry (hal/src/trap_entry.S) saves every register into a TrapFrame on the
// current stack, calls the handler with it, writes frame.mepc and frame.mstatus back to the
// CSRs, restores the registers and returns with mret. A handler skips an instruction with
// frame.mepc += trap::instruction_length(frame.mepc). Without install() mtvec keeps its
// reset value (start.S does not touch it).
#include <stdint.h>

namespace arborist {
namespace hal {
namespace trap {

struct TrapFrame {
  uint32_t x[32];  // x[0] is 0, x[2] is sp at the trap
  uint32_t mepc;
  uint32_t mcause;
  uint32_t mtval;
  uint32_t mstatus;
};
static_assert(sizeof(TrapFrame) == 144, "trap_entry.S hard-codes the frame layout");

using Handler = void (*)(TrapFrame& frame);

// Installs `handler` (nullptr: the default one, which prints the trap and exits with
// 128 + mcause code) and points mtvec at arborist_trap_entry.
void install(Handler handler);

// 2 for a compressed instruction at `pc`, else 4.
inline uint32_t instruction_length(uint32_t pc) {
  const uint16_t low = *reinterpret_cast<const volatile uint16_t*>(pc);
  return (low & 0x3u) == 0x3u ? 4u : 2u;
}

inline bool is_interrupt(const TrapFrame& f) { return (f.mcause & 0x80000000u) != 0; }
inline uint32_t code(const TrapFrame& f) { return f.mcause & 0x7FFFFFFFu; }

}  // namespace trap
}  // namespace hal
}  // namespace arborist

extern "C" void arborist_trap_entry();
extern "C" void arborist_trap_dispatch(arborist::hal::trap::TrapFrame* frame);
