#include "arborist/vp/soc/gdb_bridge.hpp"

#include "arborist/vp/debug/gdb_server.hpp"

namespace arborist::vp {

GdbBridge::GdbBridge(CoreRunner& runner, uint16_t port) : runner_(runner), port_(port) {
  runner_.core().set_debug_break(true);  // ebreak stops in the debugger instead of trapping
  runner_.set_debug_session([this](CoreRunner&) { session(); });
}

void GdbBridge::session() {
  GdbServer server(*this, port_);
  const GdbServer::SessionEnd end = server.serve();
  // After a detach (or a closed connection) the firmware runs on to its end, as on hardware.
  if (end != GdbServer::SessionEnd::Killed) {
    runner_.core().set_debug_break(false);
    while (runner_.step_once()) {
    }
  }
}

uint32_t GdbBridge::read_reg(unsigned i) { return i < 32 ? runner_.core().reg(i) : runner_.core().pc(); }

void GdbBridge::write_reg(unsigned i, uint32_t v) {
  if (i < 32) runner_.core().set_reg(i, v);
  else runner_.core().set_pc(v);
}

bool GdbBridge::read_mem(uint32_t addr, uint8_t* out, size_t n) { return runner_.debug_access(false, addr, out, n); }

bool GdbBridge::write_mem(uint32_t addr, const uint8_t* in, size_t n) {
  return runner_.debug_access(true, addr, const_cast<uint8_t*>(in), n);
}

DebugTarget::Stop GdbBridge::stop_after_step() {
  switch (runner_.outcome()) {
    case CoreRunner::Outcome::Exited: return {StopReason::Exited, runner_.exit_code()};
    case CoreRunner::Outcome::Running:
      return {runner_.last_status() == StepStatus::DebugBreak ? StopReason::Breakpoint : StopReason::Step, 0};
    case CoreRunner::Outcome::Fault: return {StopReason::Fault, 0};
    default: return {StopReason::Interrupted, 0};
  }
}

DebugTarget::Stop GdbBridge::step() {
  runner_.step_once();
  return stop_after_step();
}

DebugTarget::Stop GdbBridge::resume(const std::function<bool(uint32_t pc)>& should_stop) {
  while (true) {
    if (should_stop(runner_.core().pc())) return {StopReason::Breakpoint, 0};
    runner_.step_once();
    const Stop s = stop_after_step();
    if (s.reason != StopReason::Step) return s;
  }
}

void GdbBridge::kill() { runner_.finish(CoreRunner::Outcome::Killed, 0, "killed by the debugger"); }

}  // namespace arborist::vp
