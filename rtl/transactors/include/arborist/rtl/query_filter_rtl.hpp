#pragma once
// The Query Filter's RTL (rtl/kdtree/query_filter.sv, Verilated) behind the block's one
// interface, QueryFilterIf: chosen by accel.kd.hqd.qf.model=rtl. Each call clocks the Verilated
// model itself: a lookup is driven in the cycle of its selection time and the model is clocked
// until lk_done, the cycles it took being the lookup's cost; a record is one cycle of wr_valid
// (the entry it names is the RTL's wr_entry), a clear one of clr. The history's size is the
// run-time per_set port (history_entries / sets), up to the ENTRIES it is Verilated with.
#include <cstdint>
#include <memory>
#include <string>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/kdtree/query_filter.hpp"
#include "arborist/vp/kdtree/query_filter_if.hpp"

namespace arborist::rtl {

class QueryFilterRtl : public sc_core::sc_module, public vp::kdtree::QueryFilterIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/query_filter";
  enum class Variant { Chip, EvictFlip };  // EvictFlip: the test-only broken build (a full set's newest goes)
  // The RTL's entries and lookup stages, fixed when it is Verilated (rtl/CMakeLists.txt).
  static unsigned max_entries();
  static unsigned cycles();
  // "" when `c` is what the RTL implements, else what is not, naming the parameter under
  // `prefix` (accel.kd.hqd). A filter the distributor does not ask (used false) is not checked.
  static std::string config_error(const vp::kdtree::QueryFilter::Config& c, const std::string& prefix);

  // Throws std::invalid_argument on a config_error.
  QueryFilterRtl(sc_core::sc_module_name name, const vp::kdtree::QueryFilter::Config& cfg,
                 Variant variant = Variant::Chip);
  ~QueryFilterRtl() override;

  void configure(unsigned sets) override;
  void clear() override;
  Lookup lookup(unsigned set, vp::accel::Slot key, const sc_core::sc_time& at) override;
  unsigned record(unsigned set, vp::accel::Slot key, const sc_core::sc_time& at) override;
  unsigned entries() const override { return cfg_.entries; }
  // The TLM model's counters (QueryFilter::list_counters), read off the RTL's ports.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override { c_ = vp::kdtree::QueryFilter::Counters{}; }
  void trace(const std::string& path) override;

  const vp::kdtree::QueryFilter::Counters& counters() const { return c_; }

 private:
  struct Model;
  void tick(uint64_t cycle);  // one clock edge, stamped at `cycle` (or after the last)

  vp::kdtree::QueryFilter::Config cfg_;
  std::unique_ptr<Model> m_;
  unsigned sets_ = 1, per_set_ = 0;
  uint64_t trace_last_ = 0;
  vp::kdtree::QueryFilter::Counters c_;
};

}  // namespace arborist::rtl
