#include "arborist/vp/pqr/bounded_fifo.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::pqr {

using sc_core::sc_time;

std::string BoundedFifo::config_error(const Config& c) {
  if (c.entries == 0) return "entries is 0 (a FIFO holds at least one entry)";
  if (c.entries > kMaxEntries) return "entries " + std::to_string(c.entries) + " above " + std::to_string(kMaxEntries);
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period is 0";
  return {};
}

void BoundedFifo::declare_params(ParamSet& p, const std::string& prefix, uint32_t entries, const std::string& what) {
  p.declare(prefix + ".entries", std::to_string(entries), "entries", what,
            ParamSet::Range::integer(1, kMaxEntries));
}

BoundedFifo::Config BoundedFifo::read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock) {
  Config c;
  const std::string n = prefix + ".entries";
  const unsigned v = p.get_unsigned(n, 1);
  if (v > kMaxEntries) throw InputError(n + "=" + p.get(n), "at most " + std::to_string(kMaxEntries) + " entries");
  c.entries = v;
  c.clock = clock;
  const std::string err = config_error(c);
  if (!err.empty()) throw InputError(n + "=" + p.get(n), err);
  return c;
}

BoundedFifo::BoundedFifo(const Config& config) : cfg_(config) {
  const std::string err = config_error(cfg_);
  if (!err.empty()) throw std::invalid_argument("BoundedFifo: " + err);
  in_.resize(cfg_.entries);
  out_.resize(cfg_.entries);
}

void BoundedFifo::begin() {
  pushed_ = popped_ = 0;
  last_in_ = sc_core::SC_ZERO_TIME;
}

sc_time BoundedFifo::push(const sc_time& ready) {
  const uint32_t n = cfg_.entries;
  sc_time in = pushed_ == 0 ? ready : std::max(ready, last_in_);
  if (pushed_ >= n) {
    const uint64_t ahead = pushed_ - n;  // the entry whose slot this one takes
    if (popped_ <= ahead) throw std::logic_error("BoundedFifo: push into a full FIFO whose oldest entry never leaves");
    const sc_time free = out_[ahead % n];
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

void BoundedFifo::pop(const sc_time& t) {
  if (popped_ == pushed_) throw std::logic_error("BoundedFifo: pop from an empty FIFO");
  const uint32_t n = cfg_.entries;
  out_[popped_ % n] = std::max(t, in_[popped_ % n]);
  ++popped_;
}

void BoundedFifo::add_counters(CounterList& list, const std::string& prefix) const {
  list.add(prefix + ".entries", c_.entries);
  list.add(prefix + ".stalled", c_.stalled);
  list.add(prefix + ".stall_cycles", c_.stall_cycles);
  list.add(prefix + ".peak", c_.peak);
  list.add(prefix + ".capacity", cfg_.entries);
}

}  // namespace arborist::vp::pqr
