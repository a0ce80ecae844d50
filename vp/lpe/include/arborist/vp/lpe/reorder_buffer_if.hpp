#pragma once
// The reorder buffer's interface (docs/accel/lpe.md): the transactions the LPE's scheduler runs on
// one Tree Unit's buffer. Every entry the scheduler sees is a copy; it never holds a reference into
// the buffer's storage. ReorderBuffer (vp/lpe) is the TLM model, ReorderBufferRtl (rtl/transactors)
// the RTL's transactor. Sequence numbers are 64 bits: h_seq the head (the oldest entry not
// committed), t_seq the tail (the next to allocate); an entry is addressable while h_seq <= seq < t_seq.
#include <cstdint>
#include <functional>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp::lpe {

class ReorderBufferIf {
 public:
  enum class State : uint8_t { Issued, Ready };
  struct Entry {
    uint64_t seq = 0;
    accel::Slot z = accel::kNoSlot;
    float g = 0.0f;
    State state = State::Issued;
    sc_core::sc_time issued, ready;  // absolute times (the scheduler's; not the RTL's state)
  };
  struct Occupancy {
    uint64_t head = 0, tail = 0;  // h_seq, t_seq
    bool can_issue = true;        // empty, or fewer than L entries beyond the head
    bool empty() const { return head == tail; }
    uint64_t in_flight() const { return tail - head; }
  };
  // A flushed entry handed back (its node pushed into the heap from t on, t advanced); false stops
  // the flush with the buffer as it was.
  using HandBack = std::function<bool(const Entry&, sc_core::sc_time&)>;
  struct FlushResult {
    bool ok = false;       // from lay in [h_seq, t_seq] and every hand-back succeeded
    uint64_t flushed = 0;  // entries dropped (the tail rewound by as many)
  };
  // The ring's own counters (summed over the Tree Units as accel.lpe.rob.*).
  struct Counters {
    uint64_t issued = 0, committed = 0, flushed = 0, peak_in_flight = 0;
    uint64_t wraps = 0;  // allocations that wrapped the ring's index past its end
  };

  virtual ~ReorderBufferIf() = default;
  virtual uint32_t capacity() const = 0;
  // A query with look-ahead L (clamped to capacity - 1): empty, h_seq = t_seq = 0. No cycles.
  virtual void begin(uint32_t lookahead) = 0;
  // Head, tail and the t_seq - h_seq < L issue check (t_seq there the youngest entry's). No cycles.
  virtual Occupancy occupancy() = 0;
  // A copy of entry `seq`; false outside [h_seq, t_seq). No cycles (a read port).
  virtual bool read(uint64_t seq, Entry& out) = 0;
  // Issue: z and g(z) into the tail entry, ISSUED at `at`; its sequence number in `seq`. Refused
  // (false, nothing changes) when the issue check fails. No cycles (inside the scheduler's issue).
  virtual bool allocate(accel::Slot z, float g, const sc_core::sc_time& at, uint64_t& seq) = 0;
  // Complete: entry `seq` READY at `at`; false outside [h_seq, t_seq). No cycles.
  virtual bool mark_ready(uint64_t seq, const sc_core::sc_time& at) = 0;
  // The commit stage reads the head: validate_cycles from t (whether or not there is one); false
  // when the buffer is empty.
  virtual bool validate(Entry& head, sc_core::sc_time& t) = 0;
  // In-order commit: `seq` retires if it is the head and READY, else false and nothing changes.
  virtual bool commit(uint64_t seq) = 0;
  // Mismatch handling: entries from..t_seq - 1 handed back in sequence order, each flush_cycles
  // after the previous hand-back ended; then the tail rewinds to `from`. `from` outside
  // [h_seq, t_seq] is refused with nothing done.
  virtual FlushResult flush(uint64_t from, const HandBack& back, sc_core::sc_time& t) = 0;
  virtual const Counters& counters() const = 0;
  virtual void reset_counters() = 0;
};

}  // namespace arborist::vp::lpe
