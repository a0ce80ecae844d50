#include "arborist/vp/lpe/reorder_buffer.hpp"

#include <algorithm>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::lpe {

ReorderBuffer::ReorderBuffer(const Config& c) : cfg_(c), ring_(std::max<uint32_t>(1, capacity_of(c))) {}

void ReorderBuffer::begin(uint32_t lookahead) {
  lookahead_ = std::min<uint32_t>(lookahead, capacity() - 1);
  h_seq_ = t_seq_ = 0;
  for (Entry& e : ring_) e = Entry{};
}

ReorderBuffer::Entry& ReorderBuffer::allocate(accel::Slot z, float g, const sc_core::sc_time& t) {
  Entry& e = at(t_seq_);
  e.seq = t_seq_;
  e.z = z;
  e.g = g;
  e.state = State::Issued;
  e.issued = e.ready = t;
  if (t_seq_ > 0 && t_seq_ % ring_.size() == 0) ++c_.wraps;
  ++t_seq_;
  ++c_.issued;
  c_.peak_in_flight = std::max<uint64_t>(c_.peak_in_flight, t_seq_ - h_seq_);
  return e;
}

void ReorderBuffer::mark_ready(uint64_t seq, const sc_core::sc_time& t) {
  Entry& e = at(seq);
  e.state = State::Ready;
  e.ready = t;
}

void ReorderBuffer::retire() {
  head().state = State::Free;
  ++h_seq_;
  ++c_.committed;
}

uint64_t ReorderBuffer::flush_from(uint64_t seq) {
  const uint64_t n = t_seq_ > seq ? t_seq_ - seq : 0;
  for (uint64_t s = seq; s < t_seq_; ++s) at(s).state = State::Free;
  if (n) t_seq_ = seq;
  c_.flushed += n;
  return n;
}

void ReorderBuffer::add_counters(const Counters& c, CounterList& list, const std::string& p) {
  list.add(p + ".issued", c.issued);
  list.add(p + ".committed", c.committed);
  list.add(p + ".flushed", c.flushed);
  list.add(p + ".order_mismatches", c.order_mismatches);
  list.add(p + ".choice_mismatches", c.choice_mismatches);
  list.add(p + ".window_full", c.window_full);
  list.add(p + ".window_full_cycles", c.window_full_cycles);
  list.add(p + ".peak_in_flight", c.peak_in_flight);
  list.add(p + ".wraps", c.wraps);
  list.add(p + ".hits", c.hits);
  list.add(p + ".pin_stalls", c.pin_stalls);
}

void ReorderBuffer::declare_params(ParamSet& p, const std::string& n) {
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

ReorderBuffer::Config ReorderBuffer::read_params(const ParamSet& p, const std::string& n) {
  Config c;
  c.enabled = p.get_bool(n + ".enabled");
  c.rob_bytes = p.get_unsigned(n + ".rob_bytes");
  c.entry_bytes = p.get_unsigned(n + ".entry_bytes");
  c.validate_cycles = p.get_unsigned(n + ".validate_cycles", 0);
  c.flush_cycles = p.get_unsigned(n + ".flush_cycles", 0);
  c.pin_share_pct = p.get_unsigned(n + ".pin_share");
  if (capacity_of(c) < 2)
    throw InputError(n + ".rob_bytes=" + p.get(n + ".rob_bytes"),
                     "holds fewer than two entries of " + std::to_string(c.entry_bytes) + " B: no look-ahead possible");
  if (capacity_of(c) > 256)
    throw InputError(n + ".rob_bytes=" + p.get(n + ".rob_bytes"),
                     "holds more than 256 entries of " + std::to_string(c.entry_bytes) +
                         " B (CAPS.MAX_LOOKAHEAD is 8 bits)");
  return c;
}

}  // namespace arborist::vp::lpe
