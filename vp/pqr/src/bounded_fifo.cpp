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

void BoundedFifo::add_counters(CounterList& list, const std::string& prefix) const {
  list.add(prefix + ".entries", c_.entries);
  list.add(prefix + ".stalled", c_.stalled);
  list.add(prefix + ".stall_cycles", c_.stall_cycles);
  list.add(prefix + ".peak", c_.peak);
  list.add(prefix + ".capacity", cfg_.entries);
}

}  // namespace arborist::vp::pqr
