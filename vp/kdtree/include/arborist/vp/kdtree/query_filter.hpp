#pragma once
// The Query Filter's TLM model (QueryFilterIf, docs/accel/kdtree.md): the Query History's ids,
// entries() in all, the sets' shares side by side (set k holds entries k * E .. k * E + E - 1,
// E = entries() / sets), each share a ring with FIFO replacement. A lookup compares the key with
// every valid entry of its set and takes `cycles`; a record writes the set's oldest entry (a
// hit does not refresh it). Timeless but for the lookup's cycles.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/kdtree/query_filter_if.hpp"

namespace arborist::vp::kdtree {

class QueryFilter : public sc_core::sc_module, public QueryFilterIf {
 public:
  struct Config {
    unsigned entries = 64;  // accel.kd.hqd.history_entries
    unsigned cycles = 1;    // accel.kd.hqd.filter_cycles
    bool used = true;       // the distributor asks it (accel.kd.hqd.enabled)
    accel::Clock clock;
  };
  struct Counters {
    uint64_t lookups = 0, hits = 0, records = 0, evictions = 0, clears = 0;
  };
  static void list_counters(CounterList& list, const std::string& prefix, const Counters& c);

  QueryFilter(sc_core::sc_module_name name, const Config& config);

  void configure(unsigned sets) override;
  void clear() override;
  Lookup lookup(unsigned set, accel::Slot key, const sc_core::sc_time& at) override;
  unsigned record(unsigned set, accel::Slot key, const sc_core::sc_time& at) override;
  unsigned entries() const override { return cfg_.entries; }
  void add_counters(CounterList& list, const std::string& prefix) const override;
  void reset_counters() override { c_ = Counters{}; }
  const Counters& counters() const { return c_; }

 private:
  Config cfg_;
  unsigned per_set_ = 0;
  std::vector<accel::Slot> key_;  // entries(), set-major
  std::vector<bool> valid_;       // entries()
  std::vector<unsigned> next_;    // per set: its oldest entry (the next written)
  Counters c_;
};

}  // namespace arborist::vp::kdtree
