#pragma once
// The Balance FIFO's RTL (rtl/pqr/balance_fifo.sv, Verilated) behind the block's one
// interface, BalanceFifoIf: chosen by accel.pqr.bfifo.model=rtl. A call of balance() clocks
// the Verilated model itself, one cycle per clock period from the first clock edge at or after
// the call's local time: each entry is offered from the cycle it arrives in (up to
// in_per_cycle a cycle, in list order), in_end from the list's end on, and each round's
// entries leave at the end of its cycle, as the TLM model's (BalanceFifo::balance). Cycles in
// which nothing is offered and no round goes are skipped (the RTL's state holds through them).
// The disabled FIFO (enabled=false) is a pass-through without the RTL, as in the TLM model.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/pqr/balance_fifo.hpp"
#include "arborist/vp/pqr/balance_fifo_if.hpp"

namespace arborist::rtl {

class BalanceFifoRtl : public sc_core::sc_module, public vp::pqr::BalanceFifoIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/balance_fifo";
  enum class Variant { Chip, Reversed };  // Reversed: the test-only broken build (rounds in descending lane order)
  // The RTL's lanes, lane depth, input width and round size, fixed when it is Verilated
  // (rtl/CMakeLists.txt).
  static unsigned lanes();
  static unsigned threshold();
  static unsigned in_per_cycle();
  static unsigned min_round_lanes();
  // "" when `c` is what the RTL implements, else what is not, naming the parameter (under
  // `prefix` for the FIFO's own, under accel.point_mem for the layout its lanes follow). A
  // disabled FIFO uses no RTL: any configuration is accepted.
  static std::string config_error(const vp::pqr::BalanceFifo::Config& c, const std::string& prefix);

  // Throws std::invalid_argument on a config_error.
  BalanceFifoRtl(sc_core::sc_module_name name, const vp::pqr::BalanceFifo::Config& cfg,
                 Variant variant = Variant::Chip);
  ~BalanceFifoRtl() override;

  void set_dims(unsigned dims) override;
  void balance(const std::vector<vp::accel::NeighbourEntry>& in, const std::vector<sc_core::sc_time>& in_at,
               const sc_core::sc_time& end, std::vector<vp::accel::NeighbourEntry>& out,
               std::vector<sc_core::sc_time>& out_at, sc_core::sc_time& t) override;

  // The TLM model's counters (BalanceFifo::add_counters), with its names.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override;
  void trace(const std::string& path) override;

  uint64_t last_cycles() const { return last_cycles_; }  // the RTL cycles of the last balance()

 private:
  struct Model;
  void tick(uint64_t cycle);

  vp::pqr::BalanceFifo::Config cfg_;
  std::unique_ptr<Model> m_;
  uint64_t trace_base_ = 0, trace_last_ = 0;
  uint64_t last_cycles_ = 0;
  vp::pqr::BalanceFifo::Counters c_;
  std::vector<uint64_t> lane_entries_;
  bool warned_wide_ = false;
};

}  // namespace arborist::rtl
