#pragma once
// The Query Filter's interface (HQD-QF's Query History, query_distributor.hpp): per TTU set the
// ids (keys) of recently issued queries, FIFO replacement. An entry is named by its index in its
// set; the distributor keeps each entry's list at that index. Times are absolute (the wave
// trace's); the lookup's cost is its `cycles`. The TLM model is QueryFilter.
#include <cstdint>
#include <string>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::kdtree {

class QueryFilterIf {
 public:
  struct Lookup {
    bool hit = false;
    unsigned entry = 0;   // the hit's index in its set
    unsigned cycles = 0;  // selection -> discarded or at the local issuer
  };
  virtual ~QueryFilterIf() = default;
  // `sets` sets of entries() / sets each (0 above entries()); every id forgotten.
  virtual void configure(unsigned sets) = 0;
  virtual void clear() = 0;  // every id forgotten (query start, a new radius or tree)
  virtual Lookup lookup(unsigned set, accel::Slot key, const sc_core::sc_time& at) = 0;
  // Records `key` in `set` (which holds entries), replacing its oldest entry: the index written.
  virtual unsigned record(unsigned set, accel::Slot key, const sc_core::sc_time& at) = 0;
  virtual unsigned entries() const = 0;  // the history in all
  // prefix.{lookups,hits,records,evictions,clears}.
  virtual void add_counters(CounterList& list, const std::string& prefix) const = 0;
  virtual void reset_counters() = 0;
};

}  // namespace arborist::vp::kdtree
