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
  // Called with the bits written to a W1S register (CTRL): START, ABORT.
  void on_command(std::function<void(regmap::Reg, uint32_t bits)> fn) { command_ = std::move(fn); }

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
  std::function<void(regmap::Reg, uint32_t)> command_;
  uint64_t accesses_ = 0, errors_ = 0;
};

}  // namespace arborist::vp
