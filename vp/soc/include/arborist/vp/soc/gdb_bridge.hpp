#pragma once
// The debugger's view of the host core: a DebugTarget over the same CoreRunner that free-runs
// the firmware, so a gdb session steps the core with all of its timing. The GDB server runs
// inside the core's SC_THREAD (set_debug_session), where stepping may advance simulated time.
//
// Sessions: gdb's kill ends the run (Outcome::Killed, exit code kExitKilled); a detach or a
// lost connection lets the firmware run on at full speed while the server listens on the same
// port, and the next gdb that connects stops it at an instruction boundary for a new session.
// Watchpoints are data watchpoints on the core's loads and stores, checked before each
// instruction (a hit stops before the access, as gdb's riscv target expects); `monitor` shows
// the accelerator's registers and counters.
#include <cstdint>
#include <string>
#include <vector>

#include "arborist/vp/debug/debug_target.hpp"
#include "arborist/vp/soc/core_runner.hpp"

namespace arborist::vp {

class ArboristSoc;

class GdbBridge : public DebugTarget {
 public:
  // The exit code of `arborist-vp run` when gdb kills the run.
  static constexpr int kExitKilled = 7;

  // `monitor regs` / `monitor counters` need the SoC's accelerator (the first form has none).
  GdbBridge(CoreRunner& runner, uint16_t port);
  GdbBridge(ArboristSoc& soc, uint16_t port);

  uint32_t read_reg(unsigned i) override;
  void write_reg(unsigned i, uint32_t v) override;
  bool read_csr(uint16_t csr, uint32_t& v) override;
  bool write_csr(uint16_t csr, uint32_t v) override;
  bool read_mem(uint32_t addr, uint8_t* out, size_t n) override;
  bool write_mem(uint32_t addr, const uint8_t* in, size_t n) override;
  bool add_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) override;
  bool remove_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) override;
  Stop step() override;
  Stop resume(const std::function<bool(uint32_t pc)>& should_stop) override;
  bool monitor(const std::string& cmd, std::string& out) override;
  void kill() override;

 private:
  struct Watch {
    WatchKind kind;
    uint32_t addr, len;
  };
  void session();
  Stop stop_after_step();
  // CoreRunner's pre-step check: notes the first watchpoint the next instruction's access hits.
  bool watch_hit();

  CoreRunner& runner_;
  ArboristSoc* soc_ = nullptr;
  uint16_t port_;
  std::vector<Watch> watches_;
  WatchKind hit_kind_ = WatchKind::Write;
  uint32_t hit_addr_ = 0;
};

}  // namespace arborist::vp
