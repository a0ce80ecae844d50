#pragma once
// The Min-Connect Units: for a node x about to join the tree, the open neighbour y with the
// lowest g(y) + c(y, x) (float32, ties to the lower id), from x's cached neighbour list and
// the node state table. `units` of them work on different x in parallel; each streams the
// list's state reads into its comparator, one per `ii` cycles.
#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "arborist/vp/accel/mem_port.hpp"
#include "arborist/vp/accel/types.hpp"
#include "arborist/vp/platform/counter_list.hpp"

namespace arborist::vp {

class MinConnect : public sc_core::sc_module {
 public:
  struct Config {
    unsigned units = 8;
    unsigned ii = 1;              // cycles between two state reads issued by one unit
    unsigned compare_cycles = 1;  // the add-compare stage after the last read
    accel::Clock clock;
  };
  struct Choice {
    accel::Slot parent = accel::kNoSlot;
    float cost = std::numeric_limits<float>::infinity();
    uint32_t parent_id = 0;
    bool ok = true;  // false: a state read got a bus error
  };

  accel::MemPort state_port;  // -> state memory

  MinConnect(sc_core::sc_module_name name, const Config& cfg);
  void begin();  // a new query: all units free
  // t: when x's list is available (caller's local time); on return, when the choice is out.
  Choice find(const std::vector<accel::NeighbourEntry>& near_x, sc_core::sc_time& t);

  void add_counters(CounterList& list, const std::string& prefix) const;

 private:
  Config cfg_;
  std::vector<sc_core::sc_time> free_;  // absolute time each unit is free
  uint64_t requests_ = 0, entries_ = 0, open_candidates_ = 0, found_ = 0, busy_cycles_ = 0, stall_cycles_ = 0;
};

}  // namespace arborist::vp
