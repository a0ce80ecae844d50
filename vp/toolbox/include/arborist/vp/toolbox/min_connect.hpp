#pragma once
// The Min-Connect Units: for a node x about to join the tree, the open neighbour y with the
// lowest g(y) + c(y, x) (float32, ties to the lower id), from x's neighbour list and the node
// state table. `units` of them work on different x in parallel; each streams the list's state
// reads into its comparator, one per `ii` cycles.
//
// With the PQR neighbour cache the list carries each edge cost (computed once, during the
// radius search). Without it (the Tigris baseline) a list is addresses only: for every open
// candidate the unit fetches y's point from Point Memory and recomputes c(y, x) in its own
// distance datapath (dims_per_cycle wide), the same IEEE operations, hence the same value.
#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/toolbox/min_connect_if.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::toolbox {

class MinConnect : public sc_core::sc_module, public MinConnectIf {
 public:
  struct Config {
    unsigned units = 8;
    unsigned ii = 1;              // cycles between two state reads issued by one unit
    unsigned compare_cycles = 1;  // the add-compare stage after the last read
    bool costs_in_list = true;    // false: recompute c(y, x) from Point Memory (no neighbour cache)
    unsigned dims_per_cycle = 4;  // distance datapath width when recomputing
    unsigned distance_cycles = 2; // distance pipeline latency (sqrt) after the last beat
    accel::Clock clock;
  };

  // Its parameters under `prefix` (accel.min_connect), their defaults this Config's; whether the
  // lists carry costs and the datapath width follow other blocks (the top sets them).
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  accel::MemPort state_port;  // -> state memory
  accel::MemPort point_port;  // -> Point Memory (only used when costs are not in the list)

  MinConnect(sc_core::sc_module_name name, const Config& cfg);
  void begin() override;  // a new query: all units free
  void configure(int dims, const Metric<float>& metric) override {
    dims_ = dims;
    metric_ = metric;
  }
  // The state memory byte address of slot 0's entry in the table read (a tree's own table: BFMT*).
  void set_state_base(uint64_t base) override { state_base_ = base; }
  // t: when x's list is available (caller's local time); on return, when the choice is out.
  // x: x's point (used when the costs are recomputed).
  Choice find(const std::vector<accel::NeighbourEntry>& near_x, const float* x, sc_core::sc_time& t,
              const Eligibility& who) override;
  // A step's requests, served in issue-time order, each as find at its issue time.
  void find_batch(const std::vector<Request>& in, std::vector<Response>& out) override;
  Choice find(const std::vector<accel::NeighbourEntry>& near_x, const float* x, sc_core::sc_time& t) {
    return find(near_x, x, t, Eligibility{0, false});
  }

  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // Records each unit's searches ("min-connect") on `tl` (null: none).
  void set_timeline(Timeline* tl) {
    tl_ = tl;
    tracks_.clear();
    if (tl)
      for (unsigned u = 0; u < std::max(1u, cfg_.units); ++u)
        tracks_.push_back(tl->track("min_connect", "unit " + std::to_string(u)));
  }

 private:
  Timeline* tl_ = nullptr;
  std::vector<Timeline::Track> tracks_;  // per unit
  Config cfg_;
  std::vector<sc_core::sc_time> free_;  // absolute time each unit is free
  std::vector<uint32_t> order_;         // find_batch: the issue order
  int dims_ = 0;
  uint64_t state_base_ = 0;
  Metric<float> metric_;
  uint64_t point_reads_ = 0, recomputed_ = 0;
  uint64_t requests_ = 0, entries_ = 0, open_candidates_ = 0, found_ = 0, busy_cycles_ = 0, stall_cycles_ = 0;
};

}  // namespace arborist::vp::toolbox
