#pragma once
// The thin SystemC runner of the host core: it steps the plain Rv32Core in one SC_THREAD,
// turns the core's cycles into simulated time through tlm_quantumkeeper, and is the core's
// BusPort onto the TLM-2.0 bus (with DMI to RAM when allowed). All timing comes from the
// core's cycle table and the targets' annotated delays, never from the quantum or from DMI:
// the local time handed to every transaction is the core's exact cycle position.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>

#include "arborist/vp/core/rv32_core.h"

namespace arborist::vp {

class Clint;

class CoreRunner : public sc_core::sc_module, public BusPort, public SemihostIo {
 public:
  struct Config {
    double clock_hz = 500e6;
    sc_core::sc_time quantum = sc_core::sc_time(1, sc_core::SC_US);
    bool dmi = true;
    uint64_t max_instructions = 0;                      // 0: no limit
    sc_core::sc_time max_time = sc_core::SC_ZERO_TIME;  // zero: no limit
    uint32_t boot_pc = 0x80000000;
    uint32_t ram_row_bytes = 4;  // RAM row width: a straddling fetch costs two accesses, also through DMI
    CycleTable cycles = CycleTable::defaults();
  };
  enum class Outcome { Running, Exited, Fault, InstructionLimit, TimeLimit, Killed };

  tlm_utils::simple_initiator_socket<CoreRunner> socket;
  sc_core::sc_in<bool> external_irq;  // the accelerator's interrupt line (machine external)
  // Traced signals: the interrupt inputs as the core sees them, and WFI.
  sc_core::sc_signal<bool> mtip_sig, msip_sig, wfi_sig;

  CoreRunner(sc_core::sc_module_name name, const Config& cfg, Clint& clint);

  Rv32Core& core() { return *core_; }
  void set_tohost(uint32_t addr) { core_->set_tohost(addr); }
  void set_limits(uint64_t max_instructions, sc_core::sc_time max_time) {
    cfg_.max_instructions = max_instructions;
    cfg_.max_time = max_time;
  }
  // A debugger session drives the core instead of the free run (see GdbBridge).
  void set_debug_session(std::function<void(CoreRunner&)> session) { session_ = std::move(session); }
  // The external line's source tells the earliest time its level may change (sc_max_time: not
  // before the core itself writes to it). A burst stops there and the core synchronises, so an
  // interrupt is taken at the first instruction boundary after it rises, whatever the quantum
  // (as for MTIP, whose change time the CLINT computes).
  void set_external_horizon(std::function<sc_core::sc_time()> fn) { horizon_ = std::move(fn); }
  // The line's level read from its source directly (the bound signal shows a write only a delta
  // later): the core's own write that lowers it is seen by the very next instruction.
  void set_external_level(std::function<bool()> fn) { level_ = std::move(fn); }

  Outcome outcome() const { return outcome_; }
  int exit_code() const { return exit_code_; }
  const std::string& message() const { return message_; }
  std::string semihost_output() const { return semihost_out_; }
  double clock_hz() const { return cfg_.clock_hz; }
  // Where the core slept in WFI: the cycles (as mcycle counts them) and the host seconds spent
  // waiting meanwhile (the rest of the platform simulating), so a speed figure can leave them out.
  uint64_t asleep_cycles() const { return asleep_cycles_; }
  double asleep_host_seconds() const { return asleep_host_s_; }
  sc_core::sc_time period() const { return period_; }
  // Simulated time of the core, including the part not yet synchronised.
  sc_core::sc_time local_now() const { return sc_core::sc_time_stamp() + qk_.get_local_time(); }

  // One step with all its timing, interrupt sampling and stop checks; false when the run ended.
  bool step_once();
  // Steps until the next point where something outside the core can change (a device access,
  // the CLINT's next timer match, the end of the quantum, a limit): the same instructions, the
  // same cycles and the same interrupt decisions as step_once() in a loop, with the SystemC
  // bookkeeping once per burst instead of once per instruction.
  bool run_burst();
  void finish(Outcome o, int code, const std::string& msg);
  StepStatus last_status() const { return last_status_; }
  // Debug access through the bus (transport_dbg): no timing, no counters.
  bool debug_access(bool write, uint32_t addr, uint8_t* data, size_t n);
  // The debugger's watchpoints: step_once() calls fn right before the core steps (after the
  // synchronisation, the interrupt sampling and any WFI sleep, so with the state the step will
  // see); when fn returns true it returns at once, nothing executed, no time spent, and
  // held() is true until the next step_once(). Empty: none. The check reads memory through the
  // debug path only, so it never changes timing: DMI stays as it is.
  void set_pre_step_check(std::function<bool()> fn) { pre_step_ = std::move(fn); }
  bool held() const { return held_; }

  // BusPort
  bool read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) override;
  bool write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) override;
  // SemihostIo
  void write(const std::string& text) override;

 private:
  void run();
  bool transport(tlm::tlm_command cmd, uint32_t addr, unsigned size, uint8_t* data, uint32_t& wait_cycles);
  void try_dmi(uint32_t addr);
  void sample_interrupts();
  void settle_sync_debt();
  void sleep_in_wfi();
  void invalidate_dmi(sc_dt::uint64 start, sc_dt::uint64 end);

  Config cfg_;
  Clint& clint_;
  sc_core::sc_time period_;
  tlm_utils::tlm_quantumkeeper qk_;
  std::unique_ptr<Rv32Core> core_;
  void refresh_interrupt_sources();

  uint64_t step_wait_ = 0;   // bus wait cycles already spent inside the current step
  // Kernel time a synchronising target advanced during the current burst: the burst's local
  // time is that much less once it ends (settle_sync_debt).
  sc_core::sc_time sync_debt_ = sc_core::SC_ZERO_TIME;
  uint64_t burst_base_ = 0;    // core elapsed() at the start of the current step or burst
  uint64_t last_elapsed_ = 0;  // elapsed() at the last bus access (a new value: a new instruction)
  // Interrupt sources change only at known points: MTIP when local time reaches the CLINT's
  // next match, MSIP and mtimecmp on a store to the CLINT, the external line when simulated time
  // advances (at a sync) or on an access to a device. So the per-step check is one compare.
  sc_core::sc_time mtip_deadline_ = sc_core::sc_max_time();
  bool sources_dirty_ = true;
  bool mtip_ = false, msip_ = false, meip_ = false;
  bool dmi_valid_ = false;
  uint32_t dmi_tried_page_ = 0xffffffff;
  Outcome outcome_ = Outcome::Running;
  int exit_code_ = 0;
  std::string message_;
  std::string semihost_out_;
  std::function<void(CoreRunner&)> session_;
  std::function<bool()> pre_step_;
  bool held_ = false;
  std::function<sc_core::sc_time()> horizon_;
  std::function<bool()> level_;
  // When the external line may next change (sc_max_time: no source, or not before the core acts).
  sc_core::sc_time horizon() const;
  // The quantum keeper's sync, then one delta more if the line's source resumes at h, now.
  void sync_now(const sc_core::sc_time& h);
  std::string instruction_limit_message() const;
  StepStatus last_status_ = StepStatus::Ok;
  uint64_t asleep_cycles_ = 0;
  double asleep_host_s_ = 0;
};

}  // namespace arborist::vp
