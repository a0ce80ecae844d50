#pragma once
// The Tree Unit: one tree's open-set heap and the node state table (the paper's per-tree heap
// of 2 KiB SRAM and its state tables). The heap lives in the heap SRAM; when it is full,
// pushes go to a second-level heap in system RAM (HEAP_SPILL_ADDR), paid for with system-bus
// accesses, and a pop takes the smaller of the two tops, so the order stays exactly the
// golden (g, id) order. Without a spill region a full heap is the error CAPACITY_HEAP.
// The node state table (NodeState per slot) is in the state memory; every block that reads a
// node's g or set goes through its own port to that memory, this unit owns the writes. The
// table starts at the unit's state base (0 unless the query runs a table per tree: BFMT*).
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/toolbox/sram_heap.hpp"
#include "arborist/vp/toolbox/tree_unit_if.hpp"

namespace arborist::vp::toolbox {

// The Tree Unit's side that does not depend on how its heap is built: its ports, the node state
// table, the counters and the timeline. TreeUnit (below) is its TLM model; the RTL's transactor
// (rtl/transactors: TreeUnitRtl) is the other implementation. The heap's operations are the
// implementation's; it counts them in the protected counters, which add_counters lists.
class TreeUnitBase : public sc_core::sc_module, public TreeUnitIf {
 public:
  struct Config {
    uint32_t heap_bytes = 2048;      // the heap SRAM (8-byte entries)
    unsigned compare_cycles = 1;     // one (g, id) comparison in the sift datapath
    unsigned init_burst_entries = 8; // state entries written per access when the table is initialised
    unsigned scan_burst = 8;         // heap entries read per access by a wavefront scan
    accel::Clock clock;
  };

  // Its parameters under `prefix` (accel.tree), their defaults this Config's; the heap size is
  // its heap SRAM's and the unit count the top's.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  accel::MemPort heap_port;   // -> heap SRAM
  accel::MemPort spill_port;  // -> system bus (heap spill region)
  accel::MemPort state_port;  // -> state memory
  accel::MemPort index_port;  // -> KD index memory (slot -> id), read once at initialisation

  // The state memory byte address of slot 0's entry in this unit's table (set before begin()).
  void set_state_base(uint64_t base) override { state_base_ = base; }
  uint64_t state_base() const override { return state_base_; }
  // Starts a query over n nodes: an empty heap, the spill region (bytes 0: none) and every
  // state entry Unvisited with g = +inf and its id from the index memory.
  Status begin(uint32_t n, uint64_t spill_base, uint64_t spill_bytes, sc_core::sc_time& t) override;

  Status read_state(accel::Slot s, accel::NodeState& st, sc_core::sc_time& t) override;
  // A step's reads, served in issue-time order, each as read_state at its issue time.
  void read_state_batch(const std::vector<ReadRequest>& in, std::vector<ReadResponse>& out) override;
  Status write_state(accel::Slot s, const accel::NodeState& st, sc_core::sc_time& t);
  // Writes only some fields of the entry (one access with byte enables): a commit knows the
  // fields it changes, so it need not read the entry first.
  Status write_fields(accel::Slot s, const accel::NodeState& st, unsigned fields, sc_core::sc_time& t) override;

  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // Records each begin/push/pop/scan on `tl` (null: none) as unit `index` of the Tree Units.
  void set_timeline(Timeline* tl, size_t index) {
    tl_ = tl;
    if (tl) track_ = tl->track("tree", "unit " + std::to_string(index));
  }
  uint64_t pushes() const { return pushes_; }
  uint64_t busy_cycles() const { return busy_cycles_; }
  // The counters summed over several units under one prefix (max_open: the largest).
  static void add_total_counters(CounterList& list, const std::string& prefix,
                                 const std::vector<const TreeUnitBase*>& units);

 protected:
  TreeUnitBase(sc_core::sc_module_name name, const Config& cfg);
  // The node's id (a state read at t, counted as a tie read); a failed read sets id_error_.
  uint32_t id_of(accel::Slot s, sc_core::sc_time& t);
  // An operation that ran from local time t0 to t: its busy cycles and its timeline slice.
  void account(const sc_core::sc_time& t0, const sc_core::sc_time& t, const char* what);

  // The accesses to each heap level, counted by the implementation, and their reset.
  struct Accesses {
    uint64_t heap_reads = 0, heap_writes = 0, spill_reads = 0, spill_writes = 0;
  };
  virtual Accesses accesses() const = 0;
  virtual void reset_accesses() = 0;

  Config cfg_;
  // The heap's counters, kept by the implementation.
  uint64_t pushes_ = 0, pops_ = 0, spill_pushes_ = 0, spill_pops_ = 0, max_size_ = 0, tie_reads_ = 0, scans_ = 0,
           scanned_ = 0;
  bool id_error_ = false;  // an id read for a tie failed: the push or pop is a bus error

 private:
  Timeline* tl_ = nullptr;
  Timeline::Track track_ = 0;
  uint32_t n_ = 0;
  uint64_t state_base_ = 0;
  uint64_t state_reads_ = 0, state_writes_ = 0, busy_cycles_ = 0;
  std::vector<uint32_t> order_;  // read_state_batch: the issue order
};

// The Tree Unit's TLM model: its heap an SramHeap in the heap SRAM and one in the spill region.
class TreeUnit : public TreeUnitBase {
 public:
  TreeUnit(sc_core::sc_module_name name, const Config& cfg);

  // Empties the heap (and gives it its spill region) without touching the state table: the
  // other Tree Units of a multi-tree query, and a unit handed to a new tree.
  void begin_heap(uint64_t spill_base, uint64_t spill_bytes) override;

  bool empty() const override { return heap_.empty() && spill_.empty(); }
  // The open node with the lowest (g, id); defined when !empty(). Ties between the two levels
  // are resolved by id (a state read, paid in t).
  accel::Slot top(sc_core::sc_time& t) override;
  // The top entry, its cost with it (the manager validates it against the state table).
  SramHeap::Entry top_entry(sc_core::sc_time& t) override;
  // Every heap entry, both levels, in array order (the wavefront scan of a split or the
  // cross-tree check): `scan_burst` entries per access.
  Status scan(std::vector<SramHeap::Entry>& out, sc_core::sc_time& t) override;
  uint32_t size() const override { return heap_.size() + spill_.size(); }
  Status push(float g, accel::Slot s, sc_core::sc_time& t) override;
  Status pop(sc_core::sc_time& t) override;

 private:
  bool top_in_spill(sc_core::sc_time& t);
  Accesses accesses() const override { return {heap_.reads(), heap_.writes(), spill_.reads(), spill_.writes()}; }
  void reset_accesses() override {
    heap_.reset_counters();
    spill_.reset_counters();
  }

  SramHeap heap_, spill_;
  SramHeap::IdOf id_fn_;
};

}  // namespace arborist::vp::toolbox
