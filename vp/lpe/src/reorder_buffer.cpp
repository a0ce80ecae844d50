#include "arborist/vp/lpe/reorder_buffer.hpp"

#include <algorithm>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::lpe {

ReorderBuffer::ReorderBuffer(sc_core::sc_module_name name, const Config& c)
    : ReorderBufferBase(name, c), ring_(capacity()) {}

void ReorderBuffer::begin(uint32_t lookahead) {
  lookahead_ = std::min<uint32_t>(lookahead, capacity() - 1);
  h_seq_ = t_seq_ = 0;
  for (Entry& e : ring_) e = Entry{};
}

ReorderBufferIf::Occupancy ReorderBuffer::occupancy() { return Occupancy{h_seq_, t_seq_, can_issue()}; }

bool ReorderBuffer::read(uint64_t seq, Entry& out) {
  if (!held(seq)) return false;
  out = ring_[seq % ring_.size()];
  return true;
}

bool ReorderBuffer::allocate(accel::Slot z, float g, const sc_core::sc_time& at, uint64_t& seq) {
  if (!can_issue()) return false;
  Entry& e = ring_[t_seq_ % ring_.size()];
  e.seq = seq = t_seq_;
  e.z = z;
  e.g = g;
  e.state = State::Issued;
  e.issued = e.ready = at;
  if (t_seq_ > 0 && t_seq_ % ring_.size() == 0) ++c_.wraps;
  ++t_seq_;
  ++c_.issued;
  c_.peak_in_flight = std::max<uint64_t>(c_.peak_in_flight, t_seq_ - h_seq_);
  return true;
}

bool ReorderBuffer::mark_ready(uint64_t seq, const sc_core::sc_time& at) {
  if (!held(seq)) return false;
  Entry& e = ring_[seq % ring_.size()];
  e.state = State::Ready;
  e.ready = at;
  return true;
}

bool ReorderBuffer::validate(Entry& head, sc_core::sc_time& t) {
  t += cfg_.clock.cycles(cfg_.validate_cycles);
  return read(h_seq_, head);
}

bool ReorderBuffer::commit(uint64_t seq) {
  if (seq != h_seq_ || !held(seq) || ring_[seq % ring_.size()].state != State::Ready) return false;
  ++h_seq_;
  ++c_.committed;
  return true;
}

ReorderBufferIf::FlushResult ReorderBuffer::flush(uint64_t from, const HandBack& back, sc_core::sc_time& t) {
  if (from < h_seq_ || from > t_seq_) return FlushResult{};
  for (uint64_t s = from; s < t_seq_; ++s) {
    t += cfg_.clock.cycles(cfg_.flush_cycles);
    const Entry e = ring_[s % ring_.size()];
    if (!back(e, t)) return FlushResult{};
  }
  const uint64_t n = t_seq_ - from;
  t_seq_ = from;
  c_.flushed += n;
  return FlushResult{true, n};
}

void ReorderBufferBase::add_counters(const Counters& c, const ScheduleCounters& s, CounterList& list,
                                     const std::string& p) {
  list.add(p + ".issued", c.issued);
  list.add(p + ".committed", c.committed);
  list.add(p + ".flushed", c.flushed);
  list.add(p + ".order_mismatches", s.order_mismatches);
  list.add(p + ".choice_mismatches", s.choice_mismatches);
  list.add(p + ".window_full", s.window_full);
  list.add(p + ".window_full_cycles", s.window_full_cycles);
  list.add(p + ".peak_in_flight", c.peak_in_flight);
  list.add(p + ".wraps", c.wraps);
  list.add(p + ".hits", s.hits);
  list.add(p + ".pin_stalls", s.pin_stalls);
}

void ReorderBufferBase::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".enabled", d.enabled ? "true" : "false", "bool",
            "Look-ahead Planning Engine: a reorder buffer per Tree Unit (CAPS.MAX_LOOKAHEAD > 0)");
  p.declare(n + ".rob_bytes", std::to_string(d.rob_bytes), "bytes", "reorder buffer per Tree Unit",
            ParamSet::Range::integer(8, 1u << 16));
  p.declare(n + ".entry_bytes", std::to_string(d.entry_bytes), "bytes", "reorder-buffer entry (z's slot and g(z))",
            ParamSet::Range::integer(4, 64));
  p.declare(n + ".validate_cycles", std::to_string(d.validate_cycles), "cycles",
            "commit: head read and the order check", ParamSet::Range::integer(0, 1u << 16));
  p.declare(n + ".flush_cycles", std::to_string(d.flush_cycles), "cycles", "mismatch handling per flushed entry",
            ParamSet::Range::integer(0, 1u << 16));
  p.declare(n + ".pin_share", std::to_string(d.pin_share_pct), "percent",
            "issue stalls while the lists entries pin hold this share of the neighbour cache",
            ParamSet::Range::integer(1, 100));
}

ReorderBufferBase::Config ReorderBufferBase::read_params(const ParamSet& p, const std::string& n) {
  Config c;
  c.enabled = p.get_bool(n + ".enabled");
  c.rob_bytes = p.get_unsigned(n + ".rob_bytes");
  c.entry_bytes = p.get_unsigned(n + ".entry_bytes");
  c.validate_cycles = p.get_unsigned(n + ".validate_cycles", 0);
  c.flush_cycles = p.get_unsigned(n + ".flush_cycles", 0);
  c.pin_share_pct = p.get_unsigned(n + ".pin_share");
  if (capacity_of(c) < 2)
    throw InputError(
        n + ".rob_bytes=" + p.get(n + ".rob_bytes"),
        "holds fewer than two entries of " + std::to_string(c.entry_bytes) + " B: no look-ahead possible");
  if (capacity_of(c) > 256)
    throw InputError(
        n + ".rob_bytes=" + p.get(n + ".rob_bytes"),
        "holds more than 256 entries of " + std::to_string(c.entry_bytes) + " B (CAPS.MAX_LOOKAHEAD is 8 bits)");
  return c;
}

}  // namespace arborist::vp::lpe
