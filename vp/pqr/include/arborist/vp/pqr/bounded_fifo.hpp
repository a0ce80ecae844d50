#pragma once
// Parallel-Query Retrieval: the timing of a bounded, in-order FIFO between a producer and a
// consumer of one stream (docs/accel/pqr.md, "Bounded list and valid-query storage"). Entry i
// enters no earlier than it is ready, than entry i-1 entered (in order) and than entry
// i - entries left (a free slot): a producer that finds the FIFO full stalls until the consumer
// takes the oldest entry. Nothing is dropped or reordered, so only times change.
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::pqr {

class BoundedFifo {
 public:
  static constexpr uint32_t kMaxEntries = 1u << 20;  // a bound checked before anything is allocated

  struct Config {
    uint32_t entries = 64;  // slots (entries held at once), 1..kMaxEntries
    accel::Clock clock;
  };
  // Its parameter prefix.entries with the given default and description; read_params refuses a
  // size outside 1..kMaxEntries with an InputError naming prefix.entries.
  static void declare_params(ParamSet& p, const std::string& prefix, uint32_t entries, const std::string& what);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);
  static std::string config_error(const Config& config);

  explicit BoundedFifo(const Config& config);  // throws std::invalid_argument on a bad config

  uint32_t capacity() const { return cfg_.entries; }
  void begin();  // a new stream: the FIFO is empty
  // The next entry, ready at `ready` (caller's local time): returns when it is in the FIFO.
  // The entry `capacity()` ahead of it must have been popped (else the producer would wait
  // forever: std::logic_error).
  sc_core::sc_time push(const sc_core::sc_time& ready);
  // The oldest entry still held leaves at t (no earlier than it entered).
  void pop(const sc_core::sc_time& t);
  uint64_t held() const { return pushed_ - popped_; }

  struct Counters {
    uint64_t entries = 0;         // entries pushed
    uint64_t stalled = 0;         // entries that found the FIFO full
    uint64_t stall_cycles = 0;    // cycles the producer waited for a free slot
    uint64_t peak = 0;            // most entries pushed and not yet popped at a push
  };
  const Counters& counters() const { return c_; }
  void reset_counters() { c_ = Counters{}; }
  // prefix.{entries, stalled, stall_cycles, peak, capacity}.
  void add_counters(CounterList& list, const std::string& prefix) const;

 private:
  Config cfg_;
  Counters c_;
  std::vector<sc_core::sc_time> in_, out_;  // by entry index mod capacity
  uint64_t pushed_ = 0, popped_ = 0;
  sc_core::sc_time last_in_;
};

// Inline: the Query Identifier and the control unit call these once per entry.
inline sc_core::sc_time BoundedFifo::push(const sc_core::sc_time& ready) {
  const uint32_t n = cfg_.entries;
  sc_core::sc_time in = pushed_ == 0 ? ready : std::max(ready, last_in_);
  if (pushed_ >= n) {
    const uint64_t ahead = pushed_ - n;  // the entry whose slot this one takes
    if (popped_ <= ahead) throw std::logic_error("BoundedFifo: push into a full FIFO whose oldest entry never leaves");
    const sc_core::sc_time free = out_[ahead % n];
    if (free > in) {
      ++c_.stalled;
      c_.stall_cycles += cfg_.clock.cycles_between(in, free);
      in = free;
    }
  }
  in_[pushed_ % n] = in;
  last_in_ = in;
  ++pushed_;
  ++c_.entries;
  c_.peak = std::max(c_.peak, pushed_ - popped_);
  return in;
}

inline void BoundedFifo::pop(const sc_core::sc_time& t) {
  if (popped_ == pushed_) throw std::logic_error("BoundedFifo: pop from an empty FIFO");
  const uint32_t n = cfg_.entries;
  out_[popped_ % n] = std::max(t, in_[popped_ % n]);
  ++popped_;
}

}  // namespace arborist::vp::pqr
