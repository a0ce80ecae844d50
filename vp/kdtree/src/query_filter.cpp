#include "arborist/vp/kdtree/query_filter.hpp"

#include <algorithm>

#include "arborist/vp/common/counter_list.hpp"

namespace arborist::vp::kdtree {

QueryFilter::QueryFilter(sc_core::sc_module_name name, const Config& config)
    : sc_module(name), cfg_(config), key_(config.entries, 0), valid_(config.entries, false) {
  configure(1);
  c_ = Counters{};
}

void QueryFilter::configure(unsigned sets) {
  per_set_ = sets ? cfg_.entries / sets : 0;
  next_.assign(per_set_ ? sets : 0, 0);
  clear();
}

void QueryFilter::clear() {
  std::fill(valid_.begin(), valid_.end(), false);
  std::fill(next_.begin(), next_.end(), 0);
  ++c_.clears;
}

QueryFilterIf::Lookup QueryFilter::lookup(unsigned set, accel::Slot key, const sc_core::sc_time&) {
  Lookup r;
  r.cycles = cfg_.cycles;
  ++c_.lookups;
  if (set >= next_.size()) return r;  // a set with no entries
  const size_t base = size_t(set) * per_set_;
  for (unsigned k = 0; k < per_set_; ++k)
    if (valid_[base + k] && key_[base + k] == key) {
      r.hit = true;
      r.entry = k;
      ++c_.hits;
      break;
    }
  return r;
}

unsigned QueryFilter::record(unsigned set, accel::Slot key, const sc_core::sc_time&) {
  if (set >= next_.size()) return 0;  // nothing to write (the caller records only where there are entries)
  unsigned& n = next_[set];
  const unsigned k = n;
  const size_t i = size_t(set) * per_set_ + k;
  if (valid_[i]) ++c_.evictions;
  key_[i] = key;
  valid_[i] = true;
  n = k + 1 == per_set_ ? 0 : k + 1;
  ++c_.records;
  return k;
}

void QueryFilter::list_counters(CounterList& list, const std::string& p, const Counters& c) {
  list.add(p + ".lookups", c.lookups);
  list.add(p + ".hits", c.hits);
  list.add(p + ".records", c.records);
  list.add(p + ".evictions", c.evictions);
  list.add(p + ".clears", c.clears);
}

void QueryFilter::add_counters(CounterList& list, const std::string& prefix) const { list_counters(list, prefix, c_); }

}  // namespace arborist::vp::kdtree
