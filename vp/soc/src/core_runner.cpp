#include "arborist/vp/soc/core_runner.hpp"

#include <chrono>
#include <cmath>
#include <iostream>

#include "arborist/vp/platform/clint.hpp"

namespace arborist::vp {

namespace {
constexpr const char* kMsg = "arborist/vp/core";
constexpr uint16_t kCsrMie = 0x304;
constexpr unsigned kMsip = 3, kMtip = 7, kMeip = 11;

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

uint64_t cycles_of(const sc_core::sc_time& t, const sc_core::sc_time& period) {
  // Ceiling division on the kernel's integer time: never a rounding error.
  const sc_dt::uint64 a = t.value(), p = period.value();
  return (a + p - 1) / p;
}
}  // namespace

CoreRunner::CoreRunner(sc_core::sc_module_name name, const Config& cfg, Clint& clint)
    : sc_module(name), socket("socket"), external_irq("external_irq"), mtip_sig("mtip"), msip_sig("msip"), wfi_sig("wfi"),
      cfg_(cfg), clint_(clint) {
  if (!(cfg.clock_hz > 0)) SC_REPORT_FATAL(kMsg, "core clock must be positive");
  period_ = sc_core::sc_time(1.0 / cfg.clock_hz, sc_core::SC_SEC);
  if (period_ == sc_core::SC_ZERO_TIME)
    SC_REPORT_FATAL(kMsg, "the core clock period is below the time resolution");
  tlm_utils::tlm_quantumkeeper::set_global_quantum(cfg.quantum);
  qk_.reset();
  core_ = std::make_unique<Rv32Core>(*this, cfg.cycles);
  core_->reset(cfg.boot_pc);
  core_->set_semihosting(this);
  socket.register_invalidate_direct_mem_ptr(this, &CoreRunner::invalidate_dmi);
  SC_HAS_PROCESS(CoreRunner);
  SC_THREAD(run);
}

void CoreRunner::run() {
  SC_REPORT_INFO_VERB(kMsg, ("starts at pc " + hex32(core_->pc())).c_str(), sc_core::SC_DEBUG);
  if (session_) session_(*this);
  else
    while (run_burst()) {
    }
  qk_.sync();
  SC_REPORT_INFO_VERB(kMsg,
                      ("stops at pc " + hex32(core_->pc()) + " after " + std::to_string(core_->retired()) +
                       " instructions" + (message_.empty() ? "" : ": " + message_)).c_str(),
                      sc_core::SC_DEBUG);
  sc_core::sc_stop();
}

void CoreRunner::finish(Outcome o, int code, const std::string& msg) {
  if (outcome_ != Outcome::Running) return;
  outcome_ = o;
  exit_code_ = code;
  message_ = msg;
}

void CoreRunner::refresh_interrupt_sources() {
  sources_dirty_ = false;
  mtip_deadline_ = clint_.next_mtip_time();
  const bool msip = clint_.msip(), meip = level_ ? level_() : external_irq.read();
  if (msip != msip_) {
    msip_ = msip;
    core_->set_irq(kMsip, msip);
    msip_sig.write(msip);
  }
  if (meip != meip_) {
    meip_ = meip;
    core_->set_irq(kMeip, meip);
  }
}


void CoreRunner::settle_sync_debt() {
  if (sync_debt_ == sc_core::SC_ZERO_TIME) return;
  qk_.set(qk_.get_local_time() - sync_debt_);  // never negative: the debt is part of the burst's time
  sync_debt_ = sc_core::SC_ZERO_TIME;
}

void CoreRunner::sample_interrupts() {
  if (sources_dirty_) refresh_interrupt_sources();
  const bool mtip = local_now() >= mtip_deadline_;
  if (mtip != mtip_) {
    mtip_ = mtip;
    core_->set_irq(kMtip, mtip);
    mtip_sig.write(mtip);
  }
}

// WFI: synchronise, then sleep until the earliest event that can wake the core — the CLINT's
// next timer match if MTIE is set, or a change of the external line if MEIE is set — and wake
// on the core clock grid. The wake-up time depends only on those events, never on the quantum.
void CoreRunner::sleep_in_wfi() {
  uint32_t mie = 0;
  core_->read_csr(kCsrMie, mie);
  const bool timer = mie & (1u << kMtip), external = mie & (1u << kMeip);
  if (!timer && !external) {
    finish(Outcome::Fault, 3,
           "wfi at pc " + hex32(core_->pc()) +
               " with no enabled interrupt that could wake the core (mie = 0x" +
               [&] { char b[16]; std::snprintf(b, sizeof b, "%x", mie); return std::string(b); }() + ")");
    return;
  }
  qk_.sync();
  // The sync let the kernel run: a line may have risen meanwhile (an sc_signal written by a
  // device during the core's burst takes its value only in a later delta). Sleeping now would
  // wait for a change that already happened.
  refresh_interrupt_sources();
  sample_interrupts();
  if (core_->interrupt_pending()) return;
  const sc_core::sc_time now = sc_core::sc_time_stamp();
  sc_core::sc_time wake = sc_core::sc_max_time();
  if (timer) wake = clint_.next_mtip_time();
  if (wake < now) wake = now;
  bool limited = false;
  if (cfg_.max_time != sc_core::SC_ZERO_TIME && cfg_.max_time < wake) {
    wake = cfg_.max_time;
    limited = true;
  }
  if (!wfi_sig.read()) wfi_sig.write(true);
  const auto host_t0 = std::chrono::steady_clock::now();
  if (wake == sc_core::sc_max_time()) sc_core::wait(external_irq.value_changed_event());
  else if (external) sc_core::wait(wake - now, external_irq.value_changed_event());
  else sc_core::wait(wake - now);
  asleep_host_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - host_t0).count();
  wfi_sig.write(false);
  sources_dirty_ = true;
  // Onto the clock grid.
  const sc_core::sc_time t = sc_core::sc_time_stamp();
  const uint64_t idle = cycles_of(t - now, period_);
  qk_.inc(period_ * static_cast<double>(idle) - (t - now));
  core_->add_idle_cycles(idle);
  asleep_cycles_ += idle;
  if (limited && sc_core::sc_time_stamp() + qk_.get_local_time() >= cfg_.max_time)
    finish(Outcome::TimeLimit, 5, "stopped at the time limit (--max-time) while sleeping in wfi");
}

sc_core::sc_time CoreRunner::horizon() const { return horizon_ ? horizon_() : sc_core::sc_max_time(); }

std::string CoreRunner::instruction_limit_message() const {
  return "stopped after " + std::to_string(core_->retired()) + " instructions at pc " + hex32(core_->pc()) +
         " (--max-instructions)";
}

void CoreRunner::sync_now(const sc_core::sc_time& h) {
  qk_.sync();
  // The line's source resumes at h: if that is this very time, it runs first (one delta), so
  // what it does now is seen now, in whatever order the kernel wakes the two.
  if (h != sc_core::sc_max_time() && h <= sc_core::sc_time_stamp()) sc_core::wait(sc_core::SC_ZERO_TIME);
  sources_dirty_ = true;  // other processes ran: the external line may have changed
}

bool CoreRunner::step_once() {
  held_ = false;
  if (outcome_ != Outcome::Running) return false;
  // The line's source must run first: synchronise; the step still executes.
  if (const sc_core::sc_time h = horizon(); h <= local_now()) sync_now(h);
  sample_interrupts();
  if (core_->in_wfi() && !core_->interrupt_pending()) {
    sleep_in_wfi();
    if (outcome_ != Outcome::Running) return false;
    sample_interrupts();
  }
  if (pre_step_ && pre_step_()) {
    held_ = true;
    return true;
  }
  burst_base_ = core_->elapsed();
  const StepResult r = core_->step();
  last_status_ = r.status;
  qk_.inc(sc_core::sc_time::from_value(period_.value() * r.cycles));
  settle_sync_debt();
  if (r.status == StepStatus::Exit) finish(Outcome::Exited, r.exit_code, "");
  else if (r.status == StepStatus::Fault) finish(Outcome::Fault, 3, r.message);
  if (outcome_ == Outcome::Running && cfg_.max_instructions && core_->retired() >= cfg_.max_instructions)
    finish(Outcome::InstructionLimit, 4, instruction_limit_message());
  if (outcome_ == Outcome::Running && cfg_.max_time != sc_core::SC_ZERO_TIME && local_now() >= cfg_.max_time)
    finish(Outcome::TimeLimit, 5, "stopped at simulated time " + local_now().to_string() + " (--max-time)");
  if (qk_.need_sync()) sync_now(horizon());
  return outcome_ == Outcome::Running;
}

bool CoreRunner::run_burst() {
  if (outcome_ != Outcome::Running) return false;
  const sc_core::sc_time h = horizon();  // where the external line may change
  if (h <= local_now()) {  // its source must run first
    sync_now(h);
    return true;
  }
  sample_interrupts();
  if (core_->in_wfi() && !core_->interrupt_pending()) {
    sleep_in_wfi();
    if (outcome_ != Outcome::Running) return false;
    sample_interrupts();
  }
  // The burst may run up to the end of the quantum, and must stop where MTIP would change.
  const sc_core::sc_time now = local_now();
  const sc_core::sc_time quantum = tlm_utils::tlm_quantumkeeper::get_global_quantum();
  const sc_dt::uint64 p = period_.value();
  uint64_t limit = quantum > qk_.get_local_time() ? (quantum - qk_.get_local_time()).value() / p : 0;
  const auto stop_at = [&](const sc_core::sc_time& at) {  // the first cycle boundary at or after `at`
    if (at != sc_core::sc_max_time() && at > now) limit = std::min<uint64_t>(limit, ((at - now).value() + p - 1) / p);
  };
  if (!mtip_) stop_at(mtip_deadline_);
  if (cfg_.max_time != sc_core::SC_ZERO_TIME) stop_at(cfg_.max_time);
  stop_at(h);
  limit = std::max<uint64_t>(limit, 1);
  burst_base_ = core_->elapsed();
  uint64_t spent = 0;
  if (cfg_.max_instructions == 0) {
    // The core's own loop: it stops at the budget, at anything but Ok, or after a device access
    // (request_stop from transport), exactly where the step-by-step loop below would.
    const StepResult r = core_->run(limit);
    last_status_ = r.status;
    spent = r.cycles;
    if (r.status == StepStatus::Exit) finish(Outcome::Exited, r.exit_code, "");
    else if (r.status == StepStatus::Fault) finish(Outcome::Fault, 3, r.message);
  } else {
    while (true) {
      const StepResult r = core_->step();
      last_status_ = r.status;
      spent += r.cycles;
      if (r.status == StepStatus::Exit) finish(Outcome::Exited, r.exit_code, "");
      else if (r.status == StepStatus::Fault) finish(Outcome::Fault, 3, r.message);
      else if (core_->retired() >= cfg_.max_instructions)
        finish(Outcome::InstructionLimit, 4, instruction_limit_message());
      if (r.status != StepStatus::Ok || outcome_ != Outcome::Running || sources_dirty_ || spent >= limit) break;
    }
  }
  qk_.inc(sc_core::sc_time::from_value(p * spent));
  settle_sync_debt();
  if (outcome_ == Outcome::Running && cfg_.max_time != sc_core::SC_ZERO_TIME && local_now() >= cfg_.max_time)
    finish(Outcome::TimeLimit, 5, "stopped at simulated time " + local_now().to_string() + " (--max-time)");
  if (qk_.need_sync()) sync_now(horizon());
  return outcome_ == Outcome::Running;
}

bool CoreRunner::transport(tlm::tlm_command cmd, uint32_t addr, unsigned size, uint8_t* data, uint32_t& wait_cycles) {
  tlm::tlm_generic_payload trans;
  trans.set_command(cmd);
  trans.set_address(addr);
  trans.set_data_ptr(data);
  trans.set_data_length(size);
  trans.set_streaming_width(size);
  trans.set_byte_enable_ptr(nullptr);
  trans.set_dmi_allowed(false);
  trans.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  // The transaction starts where the core is: the quantum's local time plus what this step
  // has already waited on the bus.
  // Instructions retired so far in this burst have advanced elapsed(); waits of the current
  // instruction's earlier accesses are in step_wait_.
  const uint64_t now_elapsed = core_->elapsed();
  if (now_elapsed != last_elapsed_) {
    last_elapsed_ = now_elapsed;
    step_wait_ = 0;
  }
  const sc_core::sc_time start =
      qk_.get_local_time() +
      sc_core::sc_time::from_value(period_.value() * (now_elapsed - burst_base_ + core_->dmi_fetch_wait() + step_wait_)) -
      sync_debt_;
  sc_core::sc_time delay = start;
  const sc_core::sc_time kernel = sc_core::sc_time_stamp();
  socket->b_transport(trans, delay);
  // A target may synchronise (wait) in b_transport: the kernel then moved on and `delay` is
  // relative to the new time. The burst's local time owes what the kernel advanced.
  const sc_core::sc_time advanced = sc_core::sc_time_stamp() - kernel;
  if (advanced != sc_core::SC_ZERO_TIME) {
    sync_debt_ += advanced;
    delay += advanced;
  }
  // A device access (anything but DMI-able memory) may change an interrupt source.
  if (!trans.is_dmi_allowed()) {
    sources_dirty_ = true;
    core_->request_stop();
  }
  if (trans.is_response_error()) return false;
  wait_cycles = static_cast<uint32_t>(cycles_of(delay - start, period_));
  step_wait_ += wait_cycles;
  if (cfg_.dmi && trans.is_dmi_allowed() && !dmi_valid_) try_dmi(addr);
  return true;
}

bool CoreRunner::debug_access(bool write, uint32_t addr, uint8_t* data, size_t n) {
  tlm::tlm_generic_payload trans;
  trans.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  trans.set_address(addr);
  trans.set_data_ptr(data);
  trans.set_data_length(static_cast<unsigned>(n));
  trans.set_streaming_width(static_cast<unsigned>(n));
  return socket->transport_dbg(trans) == n;
}

void CoreRunner::try_dmi(uint32_t addr) {
  if (dmi_tried_page_ == (addr >> 12)) return;  // one attempt per page, not per access
  dmi_tried_page_ = addr >> 12;
  tlm::tlm_generic_payload trans;
  trans.set_address(addr);
  trans.set_command(tlm::TLM_READ_COMMAND);
  tlm::tlm_dmi dmi;
  if (!socket->get_direct_mem_ptr(trans, dmi)) return;
  if (!dmi.is_read_write_allowed() || dmi.get_end_address() > 0xffffffffULL) return;
  const uint64_t size = dmi.get_end_address() - dmi.get_start_address() + 1;
  core_->set_dmi(dmi.get_dmi_ptr(), static_cast<uint32_t>(dmi.get_start_address()), static_cast<uint32_t>(size),
                 static_cast<uint32_t>(cycles_of(dmi.get_read_latency(), period_)),
                 static_cast<uint32_t>(cycles_of(dmi.get_write_latency(), period_)), true, cfg_.ram_row_bytes);
  dmi_valid_ = true;
}

void CoreRunner::invalidate_dmi(sc_dt::uint64, sc_dt::uint64) {
  core_->set_dmi(nullptr, 0, 0, 0, 0);
  dmi_valid_ = false;
  dmi_tried_page_ = 0xffffffff;
}

bool CoreRunner::read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) {
  uint8_t b[4] = {0, 0, 0, 0};
  if (!transport(tlm::TLM_READ_COMMAND, addr, size, b, wait_cycles)) return false;
  value = static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 | static_cast<uint32_t>(b[2]) << 16 |
          static_cast<uint32_t>(b[3]) << 24;
  return true;
}

bool CoreRunner::write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) {
  uint8_t b[4] = {static_cast<uint8_t>(value), static_cast<uint8_t>(value >> 8), static_cast<uint8_t>(value >> 16),
                  static_cast<uint8_t>(value >> 24)};
  return transport(tlm::TLM_WRITE_COMMAND, addr, size, b, wait_cycles);
}

void CoreRunner::write(const std::string& text) {
  semihost_out_ += text;
  std::cout << text << std::flush;
}

}  // namespace arborist::vp
