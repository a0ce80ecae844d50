#include "arborist/vp/soc/gdb_bridge.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "arborist/vp/debug/gdb_server.hpp"
#include "arborist/vp/soc/accel_monitor.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"

namespace arborist::vp {

namespace {
// While detached: how often the free run looks for a new gdb (host time).
constexpr auto kAttachPoll = std::chrono::milliseconds(10);

const char* kMonitorHelp =
    "monitor commands:\n"
    "  regs [NAME]        the accelerator's registers (or one), decoded by the register map:\n"
    "                     offset, access, value, each field (enumerations by name), float32\n"
    "  counters           every accelerator block's counters now (ArboristAccel::add_counters)\n"
    "  counters window    the counter window: the snapshot the control unit took when the\n"
    "                     last query ended (COUNTER_SELECT / COUNTER_VALUE read these)\n"
    "  help               this list\n"
    "Register values are those of the last synchronisation of the core with the platform.\n";
}  // namespace

GdbBridge::GdbBridge(CoreRunner& runner, uint16_t port) : runner_(runner), port_(port) {
  runner_.core().set_debug_break(true);  // ebreak stops in the debugger instead of trapping
  runner_.set_debug_session([this](CoreRunner&) { session(); });
}

GdbBridge::GdbBridge(ArboristSoc& soc, uint16_t port) : GdbBridge(*soc.cpu, port) { soc_ = &soc; }

void GdbBridge::session() {
  GdbServer server(*this, port_);
  server.listen();
  for (;;) {
    runner_.core().set_debug_break(true);
    const GdbServer::SessionEnd end = server.serve();
    // Killed or Exited: the run is over. After a detach (or a closed connection) the firmware
    // runs on as on hardware, until it ends or the next gdb connects.
    if (end != GdbServer::SessionEnd::Detached && end != GdbServer::SessionEnd::Disconnected) return;
    runner_.core().set_debug_break(false);
    auto next_poll = std::chrono::steady_clock::now() + kAttachPoll;
    bool attach = false;
    while (!attach && runner_.run_burst()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= next_poll) {
        next_poll = now + kAttachPoll;
        attach = server.client_waiting();
      }
    }
    if (!attach) return;
  }
}

uint32_t GdbBridge::read_reg(unsigned i) { return i < 32 ? runner_.core().reg(i) : runner_.core().pc(); }

void GdbBridge::write_reg(unsigned i, uint32_t v) {
  if (i < 32) runner_.core().set_reg(i, v);
  else runner_.core().set_pc(v);
}

bool GdbBridge::read_csr(uint16_t csr, uint32_t& v) { return runner_.core().read_csr(csr, v); }

bool GdbBridge::write_csr(uint16_t csr, uint32_t v) { return runner_.core().write_csr(csr, v); }

bool GdbBridge::read_mem(uint32_t addr, uint8_t* out, size_t n) { return runner_.debug_access(false, addr, out, n); }

bool GdbBridge::write_mem(uint32_t addr, const uint8_t* in, size_t n) {
  return runner_.debug_access(true, addr, const_cast<uint8_t*>(in), n);
}

bool GdbBridge::add_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) {
  if (len == 0) return false;
  watches_.push_back({kind, addr, len});
  runner_.set_pre_step_check([this] { return watch_hit(); });
  return true;
}

bool GdbBridge::remove_watchpoint(WatchKind kind, uint32_t addr, uint32_t len) {
  const auto it = std::find_if(watches_.begin(), watches_.end(),
                               [&](const Watch& w) { return w.kind == kind && w.addr == addr && w.len == len; });
  if (it == watches_.end()) return false;
  watches_.erase(it);
  if (watches_.empty()) runner_.set_pre_step_check(nullptr);
  return true;
}

bool GdbBridge::watch_hit() {
  Rv32Core& core = runner_.core();
  // The instruction as the core will fetch it, read without timing (a 16-bit one may be the
  // last halfword of a memory).
  uint8_t b[4] = {0, 0, 0, 0};
  if (!runner_.debug_access(false, core.pc(), b, 4) && !runner_.debug_access(false, core.pc(), b, 2)) return false;
  const uint32_t insn = uint32_t{b[0]} | uint32_t{b[1]} << 8 | uint32_t{b[2]} << 16 | uint32_t{b[3]} << 24;
  Rv32Core::DataAccess a;
  if (!core.next_data_access(insn, a)) return false;
  for (const Watch& w : watches_) {
    if (a.write ? w.kind == WatchKind::Read : w.kind == WatchKind::Write) continue;
    const uint64_t lo = std::max<uint64_t>(a.addr, w.addr);
    const uint64_t hi = std::min<uint64_t>(uint64_t{a.addr} + a.size, uint64_t{w.addr} + w.len);
    if (lo < hi) {
      hit_kind_ = w.kind;
      hit_addr_ = static_cast<uint32_t>(lo);
      return true;
    }
  }
  return false;
}

DebugTarget::Stop GdbBridge::stop_after_step() {
  switch (runner_.outcome()) {
    case CoreRunner::Outcome::Exited: return {StopReason::Exited, runner_.exit_code()};
    case CoreRunner::Outcome::Running:
      if (runner_.held()) {
        Stop s{StopReason::Watchpoint, 0};
        s.watch_kind = hit_kind_;
        s.watch_addr = hit_addr_;
        return s;
      }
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
    const Stop s = step();
    if (s.reason != StopReason::Step) return s;
  }
}

bool GdbBridge::monitor(const std::string& cmd, std::string& out) {
  std::istringstream in(cmd);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  if (w.empty()) return false;
  if (w[0] == "help" && w.size() == 1) {
    out = kMonitorHelp;
    return true;
  }
  if (w[0] != "regs" && w[0] != "counters") return false;
  if (!soc_ || !soc_->accel) {
    out = "monitor " + w[0] + ": this platform has no accelerator\n";
    return true;
  }
  if (w[0] == "regs" && w.size() <= 2) {
    format_accel_registers(soc_->accel->regs, w.size() == 2 ? w[1] : std::string(), out);
    return true;
  }
  if (w[0] == "counters" && w.size() == 1) {
    CounterList now;
    soc_->accel->add_counters(now);
    out = "accelerator counters now:\n" + format_counters(now, "(none)");
    return true;
  }
  if (w[0] == "counters" && w.size() == 2 && w[1] == "window") {
    out = "counter window (the snapshot at the end of the last query):\n" +
          format_counters(soc_->accel->control.counters(), "(empty: no query has ended yet)");
    return true;
  }
  out = "monitor " + w[0] + ": unexpected arguments in '" + cmd + "' (`monitor help` lists the commands)\n";
  return true;
}

void GdbBridge::kill() {
  runner_.finish(CoreRunner::Outcome::Killed, kExitKilled, "killed by the debugger (gdb kill)");
}

}  // namespace arborist::vp
