#pragma once
// The Tree Unit with its heap in RTL (rtl/toolbox/tree_unit_heap.sv, Verilated) behind the
// block's one interface, TreeUnitIf: chosen by accel.tree.model=rtl. The node state table, the
// ports and the counters are the Tree Unit's own (TreeUnitBase, shared with the TLM model);
// push, pop, top and scan run on the RTL. A call clocks the Verilated model itself, one cycle
// per clock period from the first clock edge at or after the call's local time: the command in
// the first cycle, then every request the RTL raises is served from the platform's memories at
// that cycle (the heap SRAM through heap_port, the spill region through spill_port, an id read
// of a tie through the state table) and its response handed back in the first cycle at or
// after its completion, until the RTL raises `done`. The call returns that cycle's time, as the
// TLM model returns its completion (a command that made no request, a top's compare stage
// alone, returns its local time plus its cycles): the cycles are the RTL's request stream's.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/tree_unit.hpp"

namespace arborist::rtl {

class TreeUnitRtl : public vp::toolbox::TreeUnitBase, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/tree_unit_heap";
  enum class Variant { Chip, TieFlip };  // TieFlip: the test-only broken build (id tie-break reversed)
  // The RTL's heap SRAM capacity (entries) and top compare stage, fixed when it is Verilated
  // (rtl/CMakeLists.txt).
  static unsigned depth();
  static unsigned compare_cycles();
  // "" when `c` is what the RTL implements, else what is not, naming the parameter (under
  // `prefix` for the unit's own, accel.heap_mem.size for the heap SRAM it is built for).
  static std::string config_error(const Config& c, const std::string& prefix);

  // Throws std::invalid_argument on a config_error.
  TreeUnitRtl(sc_core::sc_module_name name, const Config& cfg, Variant variant = Variant::Chip);
  ~TreeUnitRtl() override;

  void begin_heap(uint64_t spill_base, uint64_t spill_bytes) override;
  bool empty() const override;
  uint32_t size() const override;
  vp::accel::Slot top(sc_core::sc_time& t) override;
  vp::toolbox::SramHeap::Entry top_entry(sc_core::sc_time& t) override;
  Status scan(std::vector<vp::toolbox::SramHeap::Entry>& out, sc_core::sc_time& t) override;
  Status push(float g, vp::accel::Slot s, sc_core::sc_time& t) override;
  Status pop(sc_core::sc_time& t) override;

  // The Tree Unit's counters (TreeUnitBase::add_counters), counted from the RTL's outputs.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override {
    TreeUnitBase::add_counters(list, prefix);
  }
  void reset_counters() override { TreeUnitBase::reset_counters(); }
  void trace(const std::string& path) override;

  uint64_t last_cycles() const { return last_cycles_; }  // the RTL cycles of the last call

 private:
  struct Model;
  struct Outcome {
    bool full = false, err = false, spill = false;  // the RTL's done_full, done_err, done_spill
  };
  // Runs one command on the RTL (the op codes of tree_unit_heap.sv) from local time t; scan
  // reads land in `out`.
  Outcome run(unsigned op, float g, vp::accel::Slot slot, sc_core::sc_time& t,
              std::vector<vp::toolbox::SramHeap::Entry>* out = nullptr);
  void tick();
  Accesses accesses() const override { return acc_; }
  void reset_accesses() override { acc_ = {}; }

  std::unique_ptr<Model> m_;
  Accesses acc_;
  uint64_t spill_base_ = 0, spill_cap_ = 0;
  uint64_t trace_base_ = 0, trace_next_ = 0, cycle_ = 0;
  uint64_t last_cycles_ = 0;
};

}  // namespace arborist::rtl
