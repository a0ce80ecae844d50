#pragma once
// What the GDB server needs of a core. The core (or its wrapper) implements it; the server calls
// every method from the thread that runs GdbServer::serve().
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace arborist::vp {

class DebugTarget {
 public:
  virtual ~DebugTarget() = default;

  // 0..31 = x0..x31, 32 = pc. (The server reports x0 as 0 and never writes it.)
  virtual uint32_t read_reg(unsigned i) = 0;
  virtual void write_reg(unsigned i, uint32_t v) = 0;

  // A CSR by its number (0..0xfff), as machine mode sees it, without side effects. False when
  // the core has no such CSR (write: or it is read-only). The default has none.
  virtual bool read_csr(uint16_t csr, uint32_t& v) {
    (void)csr;
    (void)v;
    return false;
  }
  virtual bool write_csr(uint16_t csr, uint32_t v) {
    (void)csr;
    (void)v;
    return false;
  }

  // Debug access: no timing side effects, no device side effects where avoidable. False when
  // any byte of [addr, addr + n) is unmapped (the server then retries byte by byte, so that gdb
  // gets the readable prefix).
  virtual bool read_mem(uint32_t addr, uint8_t* out, size_t n) = 0;
  virtual bool write_mem(uint32_t addr, const uint8_t* in, size_t n) = 0;

  // Data watchpoints (gdb's Z2 / Z3 / Z4) on [addr, addr + len), len >= 1: a load (Read), a
  // store (Write) or either (Access) of any width that overlaps the range stops the run at that
  // instruction, before it executes (pc at the load or store, its access not made), with
  // StopReason::Watchpoint: gdb's riscv target treats watchpoints as non-steppable, so it then
  // removes them, steps the instruction and compares the value. Instruction fetches do not
  // count. add returns false when the target cannot watch (the default); remove returns false
  // when there was no such watchpoint.
  enum class WatchKind { Write, Read, Access };
  virtual bool add_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) {
    (void)kind;
    (void)addr;
    (void)len;
    return false;
  }
  virtual bool remove_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) {
    (void)kind;
    (void)addr;
    (void)len;
    return false;
  }

  enum class StopReason { Breakpoint, Step, Exited, Fault, Interrupted, Watchpoint };
  struct Stop {
    StopReason reason;
    int exit_code = 0;  // for Exited (gdb sees it modulo 256)
    // For Watchpoint: which kind of watchpoint fired, and the first watched byte the access
    // touched (inside the watchpoint's range, as gdb matches it).
    WatchKind watch_kind = WatchKind::Write;
    uint32_t watch_addr = 0;
  };

  // Executes exactly one instruction; returns Step, or Exited / Fault if that instruction ended
  // the program or faulted, or Watchpoint (nothing executed) if it would access a watched range.
  virtual Stop step() = 0;

  // Runs until should_stop(pc) returns true (then returns Breakpoint, with pc not executed), the
  // program exits or faults, or an instruction would hit a watchpoint. Call should_stop before every
  // instruction, with the pc of the instruction about to execute; while the core idles (wfi)
  // keep calling it with the current pc every few microseconds of host time: that is how the
  // server delivers gdb's Ctrl-C and notices a closed connection. Once it returned true, stop
  // promptly. Interrupted is for stops the target decides on its own (e.g. the simulation ends).
  virtual Stop resume(const std::function<bool(uint32_t pc)>& should_stop) = 0;

  // gdb's `monitor CMD` (qRcmd, CMD without surrounding blanks): true with the text to show when
  // the target knows the command. The default knows none; the server answers an unknown
  // command with a message that names it.
  virtual bool monitor(const std::string& cmd, std::string& out) {
    (void)cmd;
    (void)out;
    return false;
  }

  // gdb's "kill": the session ends and the owner should end the simulation.
  virtual void kill() = 0;
};

}  // namespace arborist::vp
