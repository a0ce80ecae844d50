#pragma once
// The accelerator's register block on the platform bus: the control layer that firmware
// programs. Its decoding comes from the one register specification (vp/regmap/arborist_regs.def)
// that also gives the firmware its header: offsets, access kinds and reset values are never
// copied by hand. This block gives the registers their access semantics (RW, RO, W1C, W1S, WO)
// and the interrupt line; the accelerator's blocks (the next stage) hook in through
// on_command() and set_hw().
#include <cstdint>
#include <functional>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "arborist/regmap/arborist_regs.hpp"

namespace arborist::vp {

class AccelRegBlock : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<AccelRegBlock> socket;
  sc_core::sc_out<bool> irq;  // (IRQ_STATUS & IRQ_ENABLE) != 0, level-sensitive

  AccelRegBlock(sc_core::sc_module_name name, sc_core::sc_time access_latency);

  // Hardware side: the value of a register, and a write that ignores the access kind.
  uint32_t value(regmap::Reg r) const;
  void set_hw(regmap::Reg r, uint32_t v);
  // Called with the bits written to a W1S register (CTRL): START, ABORT, and the initiator's
  // local time of the write (so the command takes effect when the write happened, whatever
  // the quantum).
  using CommandFn = std::function<void(regmap::Reg, uint32_t bits, const sc_core::sc_time& delay)>;
  void on_command(CommandFn fn) { command_ = std::move(fn); }
  // Called after a write to an RW register took effect (e.g. COUNTER_SELECT).
  using WriteFn = std::function<void(regmap::Reg, uint32_t value)>;
  void on_write(WriteFn fn) { write_ = std::move(fn); }
  // Consulted before an RW write: false drops it (configuration registers while BUSY).
  using AcceptFn = std::function<bool(regmap::Reg)>;
  void on_accept(AcceptFn fn) { accept_ = std::move(fn); }
  // While it answers true (a query runs), an access first brings the kernel to the
  // initiator's local time (and one delta further), so that it sees every change the
  // accelerator made up to that time and none after: what firmware reads does not depend on
  // the quantum. The initiator must be a thread (the core is); others are not synchronised.
  using SyncFn = std::function<bool()>;
  void sync_when(SyncFn fn) { sync_when_ = std::move(fn); }
  uint64_t syncs() const { return syncs_; }

  // The interrupt line's level now: (IRQ_STATUS & IRQ_ENABLE) != 0 (`irq` shows it a delta later).
  bool irq_level() const;
  uint64_t accesses() const { return accesses_; }
  uint64_t errors() const { return errors_; }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& trans);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi&) { return false; }
  int index_of(uint64_t offset) const;
  void update_irq();
  void start_of_simulation() override { update_irq(); }

  sc_core::sc_time latency_;
  std::vector<uint32_t> values_;
  std::vector<int> by_word_;  // word offset -> register index, -1 where no register is
  CommandFn command_;
  WriteFn write_;
  AcceptFn accept_;
  SyncFn sync_when_;
  uint64_t accesses_ = 0, errors_ = 0, syncs_ = 0;
};

}  // namespace arborist::vp
