#pragma once
// The Look-ahead Planning Engine's reorder buffer (docs/accel/lpe.md): one per Tree Unit, a
// circular buffer of `rob_bytes / entry_bytes` entries indexed by sequence number modulo its
// capacity, with a head (h_seq: the oldest entry not committed) and a tail (t_seq: the next
// sequence number to allocate). An entry holds a wavefront node z the tree issued ahead of
// its commit: its slot and g(z) (8 B) and its state (ISSUED, READY); beside it the model keeps
// the times the control layer's scheduler reads. Issue is allowed while the entries beyond the
// head number fewer than L (the paper's `t_seq - h_seq < L`, t_seq there the youngest entry's):
// L + 1 entries in flight at most, L = 0 the sequential datapath.
// ReorderBufferBase is what every implementation shares (its parameters, its counters);
// ReorderBuffer is the TLM model, ReorderBufferRtl (rtl/transactors) the RTL's transactor.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/lpe/reorder_buffer_if.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::lpe {

// The scheduler's counts of its use of one buffer (what the ring cannot see).
struct ScheduleCounters {
  uint64_t order_mismatches = 0;   // the head's z is no longer the open set's minimum
  uint64_t choice_mismatches = 0;  // Eq. 1 recomputed at commit differs from the speculation
  uint64_t window_full = 0;        // issue found L entries beyond the head
  uint64_t window_full_cycles = 0;
  uint64_t hits = 0;        // Arborist: a round's top that had been issued ahead (its speculation used)
  uint64_t pin_stalls = 0;  // issue found the neighbour cache's pinned share full
};

class ReorderBufferBase : public sc_core::sc_module, public ReorderBufferIf {
 public:
  struct Config {
    bool enabled = false;          // the LPE is built (CAPS.MAX_LOOKAHEAD > 0)
    uint32_t rob_bytes = 128;      // one Tree Unit's reorder buffer
    uint32_t entry_bytes = 8;      // z's slot (4 B) and g(z) (4 B)
    unsigned validate_cycles = 1;  // commit: the head entry read and the order check's compare
    unsigned flush_cycles = 1;     // mismatch handling: per flushed entry (tail rewind, heap hand-back)
    unsigned pin_share_pct = 50;   // issue stalls while the pinned lists hold this share of the neighbour cache
    accel::Clock clock;            // the chip's (set by the top)
  };
  static void declare_params(ParamSet& p, const std::string& prefix);
  // Throws InputError when the entries hold fewer than two (no look-ahead possible).
  static Config read_params(const ParamSet& p, const std::string& prefix);
  static uint32_t capacity_of(const Config& c) { return c.entry_bytes ? c.rob_bytes / c.entry_bytes : 0; }
  // The largest L an entry count allows: the head and L entries beyond it.
  static uint32_t max_lookahead(const Config& c) { return c.enabled && capacity_of(c) > 1 ? capacity_of(c) - 1 : 0; }

  const Config& config() const { return cfg_; }
  uint32_t capacity() const override { return capacity_of(cfg_) ? capacity_of(cfg_) : 1; }
  const Counters& counters() const override { return c_; }
  void reset_counters() override { c_ = Counters{}; }

  // prefix.{issued,committed,flushed,order_mismatches,choice_mismatches,window_full,
  // window_full_cycles,peak_in_flight,wraps,hits,pin_stalls}
  static void add_counters(const Counters& ring, const ScheduleCounters& s, CounterList& list,
                           const std::string& prefix);

 protected:
  ReorderBufferBase(sc_core::sc_module_name name, const Config& c) : sc_module(name), cfg_(c) {}
  Config cfg_;
  Counters c_;  // kept by the implementation
};

class ReorderBuffer : public ReorderBufferBase {
 public:
  ReorderBuffer(sc_core::sc_module_name name, const Config& c);

  void begin(uint32_t lookahead) override;
  Occupancy occupancy() override;
  bool read(uint64_t seq, Entry& out) override;
  bool allocate(accel::Slot z, float g, const sc_core::sc_time& at, uint64_t& seq) override;
  bool mark_ready(uint64_t seq, const sc_core::sc_time& at) override;
  bool validate(Entry& head, sc_core::sc_time& t) override;
  bool commit(uint64_t seq) override;
  FlushResult flush(uint64_t from, const HandBack& back, sc_core::sc_time& t) override;

 private:
  bool held(uint64_t seq) const { return seq >= h_seq_ && seq < t_seq_; }
  bool can_issue() const { return t_seq_ == h_seq_ || t_seq_ - 1 - h_seq_ < lookahead_; }
  std::vector<Entry> ring_;
  uint64_t h_seq_ = 0, t_seq_ = 0;
  uint32_t lookahead_ = 0;
};

}  // namespace arborist::vp::lpe
