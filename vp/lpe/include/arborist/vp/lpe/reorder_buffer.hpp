#pragma once
// The Look-ahead Planning Engine's reorder buffer (docs/accel/lpe.md): one per Tree Unit, a
// circular buffer of `rob_bytes / entry_bytes` entries indexed by sequence number modulo its
// capacity, with a head (h_seq: the oldest entry not committed) and a tail (t_seq: the next
// sequence number to allocate). An entry holds a wavefront node z the tree issued ahead of
// its commit: its slot and g(z) (8 B), its state (ISSUED, READY) and the times the control
// layer's scheduler reads. Issue is allowed while the entries beyond the head number fewer
// than L (the paper's `t_seq - h_seq < L`, t_seq there the youngest entry's): L + 1 entries in
// flight at most, L = 0 the sequential datapath.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::lpe {

class ReorderBuffer {
 public:
  struct Config {
    bool enabled = false;         // the LPE is built (CAPS.MAX_LOOKAHEAD > 0)
    uint32_t rob_bytes = 128;     // one Tree Unit's reorder buffer
    uint32_t entry_bytes = 8;     // z's slot (4 B) and g(z) (4 B)
    unsigned validate_cycles = 1;  // commit: the head entry read and the order check's compare
    unsigned flush_cycles = 1;     // mismatch handling: per flushed entry (tail rewind, heap hand-back)
    unsigned pin_share_pct = 50;   // issue stalls while the pinned lists hold this share of the neighbour cache
  };
  static void declare_params(ParamSet& p, const std::string& prefix);
  // Throws InputError when the entries hold fewer than two (no look-ahead possible).
  static Config read_params(const ParamSet& p, const std::string& prefix);
  static uint32_t capacity_of(const Config& c) { return c.entry_bytes ? c.rob_bytes / c.entry_bytes : 0; }
  // The largest L an entry count allows: the head and L entries beyond it.
  static uint32_t max_lookahead(const Config& c) { return c.enabled && capacity_of(c) > 1 ? capacity_of(c) - 1 : 0; }

  enum class State : uint8_t { Free, Issued, Ready };
  struct Entry {
    uint64_t seq = 0;
    accel::Slot z = accel::kNoSlot;
    float g = 0.0f;
    State state = State::Free;
    sc_core::sc_time issued, ready;  // absolute times
  };

  explicit ReorderBuffer(const Config& c);
  const Config& config() const { return cfg_; }
  uint32_t capacity() const { return static_cast<uint32_t>(ring_.size()); }

  // A query with look-ahead L (at most max_lookahead): empty, h_seq = t_seq = 0.
  void begin(uint32_t lookahead);
  bool empty() const { return t_seq_ == h_seq_; }
  uint64_t in_flight() const { return t_seq_ - h_seq_; }
  // Whether issue may allocate: the ring is empty, or fewer than L entries lie beyond the head.
  bool can_issue() const { return empty() || t_seq_ - 1 - h_seq_ < lookahead_; }
  uint64_t head_seq() const { return h_seq_; }
  uint64_t tail_seq() const { return t_seq_; }
  // The entry at sequence number `seq` (h_seq <= seq < t_seq).
  Entry& at(uint64_t seq) { return ring_[seq % ring_.size()]; }
  const Entry& at(uint64_t seq) const { return ring_[seq % ring_.size()]; }
  Entry& head() { return at(h_seq_); }
  // Allocates the tail entry for z (can_issue() must hold): ISSUED at `t`.
  Entry& allocate(accel::Slot z, float g, const sc_core::sc_time& t);
  void mark_ready(uint64_t seq, const sc_core::sc_time& t);
  // The head commits: h_seq advances.
  void retire();
  // Mismatch handling: the entries from `seq` to the tail are dropped, the tail rewinds to seq.
  // Returns how many were dropped.
  uint64_t flush_from(uint64_t seq);

  // Counters of the control layer's use (the scheduler counts what the ring cannot see).
  struct Counters {
    uint64_t issued = 0, committed = 0, flushed = 0;
    uint64_t order_mismatches = 0;   // the head's z is no longer the open set's minimum
    uint64_t choice_mismatches = 0;  // Eq. 1 recomputed at commit differs from the speculation
    uint64_t window_full = 0;        // issue found L entries beyond the head
    uint64_t window_full_cycles = 0;
    uint64_t peak_in_flight = 0;
    uint64_t wraps = 0;  // allocations that wrapped the ring's index past its end
    uint64_t hits = 0;   // Arborist: a round's top that had been issued ahead (its speculation used)
    uint64_t pin_stalls = 0;  // issue found the neighbour cache's pinned share full
  };
  Counters& counters() { return c_; }
  const Counters& counters() const { return c_; }
  void reset_counters() { c_ = Counters{}; }
  // prefix.{issued,committed,flushed,order_mismatches,choice_mismatches,window_full,
  // window_full_cycles,peak_in_flight,wraps,hits,pin_stalls}
  void add_counters(CounterList& list, const std::string& prefix) const { add_counters(c_, list, prefix); }
  static void add_counters(const Counters& c, CounterList& list, const std::string& prefix);

 private:
  Config cfg_;
  std::vector<Entry> ring_;
  uint64_t h_seq_ = 0, t_seq_ = 0;
  uint32_t lookahead_ = 0;
  Counters c_;
};

}  // namespace arborist::vp::lpe
