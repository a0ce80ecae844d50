#pragma once
// The Min-Connect Unit's RTL (rtl/toolbox/min_connect.sv, Verilated) behind the block's one
// interface, MinConnectIf: chosen by accel.min_connect.model=rtl. The units' pool is the TLM
// model's (a request goes to the unit free first, from the clock edge at or after its issue
// time); a unit keeps no state from one search to the next, so one Verilated unit runs every
// search. A call of find() clocks it itself, cycle by cycle from the search's start: it names
// the list entry to issue, the transactor reads that entry's state word through state_port (the
// platform's state-table SRAM, at the cycle the RTL issues it, so bank conflicts are the
// memory's), hands the word back in the cycle the read completes, and returns the completion
// at the cycle the RTL raises `done`, as the TLM model returns its own.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/min_connect.hpp"
#include "arborist/vp/toolbox/min_connect_if.hpp"

namespace arborist::rtl {

class MinConnectRtl : public sc_core::sc_module, public vp::toolbox::MinConnectIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/min_connect";
  // TieFlip: the test-only broken build (equal sums to the higher id). Slow: a test-only build
  // with another issue interval and compare stage (the timing calibration's second point).
  enum class Variant { Chip, TieFlip, Slow };
  // The build's issue interval and compare stage, and the state words it takes a cycle, fixed
  // when it is Verilated (rtl/CMakeLists.txt).
  static unsigned ii(Variant v = Variant::Chip);
  static unsigned compare_cycles(Variant v = Variant::Chip);
  static unsigned lanes();
  // "" when `c`, reading the state table `state_mem`, is what the build implements, else what
  // is not, naming the parameter (under `prefix` for the unit's own).
  static std::string config_error(const vp::toolbox::MinConnect::Config& c, const vp::MultiBankSram::Config& state_mem,
                                  const std::string& prefix, Variant v = Variant::Chip);

  vp::accel::MemPort state_port;  // -> the state table

  // Throws std::invalid_argument on a config_error.
  MinConnectRtl(sc_core::sc_module_name name, const vp::toolbox::MinConnect::Config& cfg,
                const vp::MultiBankSram::Config& state_mem, Variant variant = Variant::Chip);
  ~MinConnectRtl() override;

  void begin() override;
  void configure(int dims, const Metric<float>& metric) override;
  void set_state_base(uint64_t base) override { state_base_ = base; }
  Choice find(const std::vector<vp::accel::NeighbourEntry>& near_x, const float* x, sc_core::sc_time& t,
              const Eligibility& who) override;
  void find_batch(const std::vector<Request>& in, std::vector<Response>& out) override;

  // The TLM model's counters (MinConnect::add_counters), with its names.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override;
  void trace(const std::string& path) override;

  // What the RTL did in the last find(), in cycles from the search's start: the cycle of each
  // state read it issued (a refused one too), of each word's arrival, and the cycle `done` rose.
  struct Observed {
    std::vector<uint64_t> issued, arrived;
    uint64_t done = 0;
  };
  const Observed& last() const { return last_; }

 private:
  struct Model;

  vp::toolbox::MinConnect::Config cfg_;
  Variant variant_;
  std::unique_ptr<Model> m_;
  std::vector<sc_core::sc_time> free_;  // absolute time each unit is free
  std::vector<uint32_t> order_;         // find_batch: the issue order
  uint64_t state_base_ = 0;
  uint64_t trace_base_ = 0, trace_last_ = 0;
  Observed last_;
  struct Word {  // a state word in flight
    uint64_t at;
    uint32_t index, slot, cost, g, id, flags;
  };
  std::vector<Word> flight_;
  uint64_t requests_ = 0, entries_ = 0, open_candidates_ = 0, found_ = 0, busy_cycles_ = 0, stall_cycles_ = 0;
};

}  // namespace arborist::rtl
