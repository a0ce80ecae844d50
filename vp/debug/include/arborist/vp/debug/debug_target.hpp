#pragma once
// What the GDB server needs of a core. The core (or its wrapper) implements it; the server calls
// every method from the thread that runs GdbServer::serve().
#include <cstddef>
#include <cstdint>
#include <functional>

namespace arborist::vp {

class DebugTarget {
 public:
  virtual ~DebugTarget() = default;

  // 0..31 = x0..x31, 32 = pc. (The server reports x0 as 0 and never writes it.)
  virtual uint32_t read_reg(unsigned i) = 0;
  virtual void write_reg(unsigned i, uint32_t v) = 0;

  // Debug access: no timing side effects, no device side effects where avoidable. False when
  // any byte of [addr, addr + n) is unmapped (the server then retries byte by byte, so that gdb
  // gets the readable prefix).
  virtual bool read_mem(uint32_t addr, uint8_t* out, size_t n) = 0;
  virtual bool write_mem(uint32_t addr, const uint8_t* in, size_t n) = 0;

  enum class StopReason { Breakpoint, Step, Exited, Fault, Interrupted };
  struct Stop {
    StopReason reason;
    int exit_code = 0;  // for Exited (gdb sees it modulo 256)
  };

  // Executes exactly one instruction; returns Step, or Exited / Fault if that instruction ended
  // the program or faulted.
  virtual Stop step() = 0;

  // Runs until should_stop(pc) returns true (then returns Breakpoint, with pc not executed), the
  // program exits or faults. Call should_stop before every instruction, with the pc of the
  // instruction about to execute; while the core idles (wfi) keep calling it with the current pc
  // every few microseconds of host time: that is how the server delivers gdb's Ctrl-C and notices
  // a closed connection. Once it returned true, stop promptly. Interrupted is for stops the
  // target decides on its own (e.g. the simulation ends).
  virtual Stop resume(const std::function<bool(uint32_t pc)>& should_stop) = 0;

  // gdb's "kill": the session ends and the owner should end the simulation.
  virtual void kill() = 0;
};

}  // namespace arborist::vp
