#pragma once
// The Arborist Manager's interface: the manager state table with its per-tree summaries
// (identity, lifecycle, overrider, Tree Unit, wavefront cost and size) and the decisions taken
// on it: Step 3 reactivation, the selection of a round's active trees and goal detection,
// waking a tree when none is active, the arbitration of an override (hibernation), the split
// grants and the migration of a split's nodes, and the Step 4 cross-tree optimality check
// against g(goal). The Manager reads the trees (their Tree Units' heaps and state tables,
// Point Memory) through ManagerReadIf and writes them through ManagerWriteIf, both served by
// the control unit; it keeps the Split Detector's tracked wavefronts (histogram mode) in step
// with the trees. Times are the caller's local time. The TLM model is ArboristManager.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/toolbox/split_detector_if.hpp"
#include "arborist/vp/toolbox/sram_heap.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::toolbox {

// The Manager's reads, on the Tree Unit `unit` or Point Memory; false: an error response.
class ManagerReadIf {
 public:
  virtual ~ManagerReadIf() = default;
  virtual bool heap_empty(int unit) const = 0;
  virtual SramHeap::Entry heap_top(int unit, sc_core::sc_time& t) = 0;
  virtual bool heap_pop(int unit, sc_core::sc_time& t) = 0;
  virtual bool heap_scan(int unit, std::vector<SramHeap::Entry>& out, sc_core::sc_time& t) = 0;
  virtual bool read_state(int unit, accel::Slot s, accel::NodeState& st, sc_core::sc_time& t) = 0;
  virtual bool read_point(accel::Slot s, float* p, sc_core::sc_time& t) = 0;  // the node's dims floats
};

// The Manager's writes, on the Tree Unit `unit`: a migration's state-table rewrites and heap pushes.
class ManagerWriteIf {
 public:
  enum class Push { Ok, HeapFull, Error };  // HeapFull: the heap SRAM and its spill region are full
  virtual ~ManagerWriteIf() = default;
  // The node's state entry, its flags field alone; false: an error response.
  virtual bool write_flags(int unit, accel::Slot s, uint32_t flags, sc_core::sc_time& t) = 0;
  virtual void heap_begin(int unit) = 0;  // an empty heap for a new tree (the unit's spill share)
  virtual Push heap_push(int unit, float g, accel::Slot s, sc_core::sc_time& t) = 0;
};

// A query as the Manager sees it.
struct ManagerQuery {
  unsigned units = 0;      // the Tree Units it hands out
  uint32_t max_trees = 1;  // NUM_TREES: splits only while fewer trees live
  accel::Slot goal = 0;    // the goal node (goal detection)
  bool heuristic = true;   // the check's bound is g + h(x, goal); false: g alone
  Metric<float> metric;    // h(x, goal): the datapath's metric from x's point to the goal
  std::array<float, 7> goal_point{};
  ManagerReadIf* reads = nullptr;
  ManagerWriteIf* writes = nullptr;
  // Histogram mode: the Split Detector whose tracked wavefronts (one per Tree Unit) follow the
  // trees' (its track_begin done); null: no tracking.
  SplitDetectorIf* tracker = nullptr;
};

// A round's selection: the validated wavefront top of every active tree, in ascending tree id.
struct ManagerTop {
  uint32_t tree;
  accel::Slot z;
  float g;
};
struct ManagerSelection {
  std::vector<ManagerTop> tops;
  bool goal = false;  // the goal is one of the tops
  bool ok = true;     // false: a read got an error response
};

// Where a decision failed: a Tree Unit access, a Point Memory read (the check's h, a
// migrated node's point), or a heap push that found the heap and its spill region full.
enum class ManagerFault { None, TreeUnit, PointMemory, HeapFull };

struct ManagerCheck {
  ManagerFault fault = ManagerFault::None;
  float g_goal = std::numeric_limits<float>::infinity();  // g(goal) as the check read it
  uint32_t pruned = 0;                                    // trees this check pruned
};

struct ManagerSplit {
  enum class Status { Ok, NoFreeUnit, TooManyTrees } status = Status::Ok;
  uint32_t tree = 0;  // the new tree (Ok, TooManyTrees)
  int unit = -1;      // its Tree Unit (Ok, TooManyTrees)
};

// A tree's front for a split attempt: its valid open nodes, in its heap's scan order.
struct ManagerFront {
  std::vector<accel::Slot> slots;
  std::vector<float> g;
};

struct ManagerMigration {
  ManagerFault fault = ManagerFault::None;  // the migration stopped at this fault
  bool tracked = true;                      // false: a tracking update's point read failed
  uint32_t moved = 0;                       // nodes moved to the new tree
};

class ArboristManagerIf {
 public:
  enum class Lifecycle : uint8_t { Active, Hibernating, Pruned };
  // One entry of the manager state table: a tree's summary.
  struct Tree {
    Lifecycle state = Lifecycle::Active;
    int64_t overrider = -1;  // the tree whose claim hibernated this one (-1: none)
    int unit = -1;           // the Tree Unit it holds (-1: none, pruned or wavefront emptied)
    // The wavefront cost: the tree's minimum open g as the Manager last read its top (+inf
    // once the wavefront emptied or the tree was pruned). Every decision reads it first.
    float wavefront = std::numeric_limits<float>::infinity();
    // The wavefront size: the nodes the state table holds open in this tree, as the tree's
    // nodes enter (opened, claimed, migrated in) and leave (closed, claimed away, migrated out).
    uint64_t open = 0;
    // This tree's share of the events (the Counters below count them for all trees).
    uint32_t born_from = 0;  // the tree it was split from (the root, tree 0, is born of no split: 0)
    uint64_t expansions = 0, splits = 0, overrides = 0, overridden = 0, hibernations = 0, reactivations = 0;
  };
  static constexpr int kNoUnit = -1;
  // The algorithmic events, counted as the golden planner counts them, and where a round's
  // cycles go: selecting and checking trees, the expansion (the slowest tree's), the commit
  // (closes, arbiter, winners), the splits.
  struct Counters {
    uint64_t rounds = 0, expansions = 0, splits = 0, overrides = 0, hibernations = 0, reactivations = 0,
             trees_pruned = 0, active_sum = 0, peak_active = 0, trees_created = 0, peak_units = 0, no_free_unit = 0;
    uint64_t manage_cycles = 0, expand_cycles = 0, commit_cycles = 0, split_cycles = 0;
  };

  virtual ~ArboristManagerIf() = default;
  virtual void begin(const ManagerQuery& q) = 0;  // a new query: no trees
  // The root tree, Active on the lowest free unit; -1 when none is free.
  virtual int64_t create_root(sc_core::sc_time& t) = 0;
  virtual const Tree& tree(uint32_t id) const = 0;
  virtual uint32_t trees() const = 0;
  // Step 3: every hibernating tree whose wavefront cost is below its overrider's wakes.
  // False: a read got an error response.
  virtual bool reactivate(sc_core::sc_time& t) = 0;
  // The tops of the active trees (stale tops are popped); sets reached() when the goal is one.
  virtual void select(ManagerSelection& out, sc_core::sc_time& t) = 0;
  // No tree active: the hibernating tree with the lowest wavefront cost wakes. The tree, or
  // -1 when none (the search ends); ok = false: a read got an error response (none wakes).
  virtual int64_t wake(sc_core::sc_time& t, bool& ok) = 0;
  virtual bool reached() const = 0;  // the goal has been a top
  // g(goal): the goal's cost as the state table holds it (+inf: never reached). False: a read error.
  virtual bool goal_cost(float& g, sc_core::sc_time& t) = 0;
  // Step 4 against g(goal) (read first): prunes every tree whose wavefront bound cannot beat it.
  virtual ManagerCheck check(sc_core::sc_time& t) = 0;
  // The trees that can still grow (not pruned, a non-empty wavefront). ok = false: a read error.
  virtual uint32_t live(sc_core::sc_time& t, bool& ok) = 0;
  // A round expands `tops` (manage_cycles: selecting and checking them).
  virtual void record_round(const std::vector<ManagerTop>& tops, uint64_t manage_cycles) = 0;
  // ResolveClaim: `winner` took a node of `victim`; a victim still active hibernates (true).
  virtual bool override_claim(uint32_t winner, uint32_t victim, sc_core::sc_time& t) = 0;
  // Node s enters (delta +1) or leaves (-1) the wavefront of `tree`, at t: the tree's open
  // count, and with a tracker the tracked wavefront of the tree's unit (none once it has none).
  // False: the tracking update's point read failed.
  virtual bool track(uint32_t tree, accel::Slot s, int delta, const sc_core::sc_time& t) = 0;
  // Step 1: the round's split window opens (the live trees counted once); may_split says
  // whether `tree` may try one now; split gives it a new tree on a free unit.
  virtual bool begin_splits(sc_core::sc_time& t) = 0;  // false: a read error
  virtual bool may_split(uint32_t tree) const = 0;
  virtual ManagerSplit split(uint32_t parent, sc_core::sc_time& t) = 0;
  // The front of `tree` (its unit's heap scanned, each entry checked against the state table:
  // the entry names the tree, open, at that g). False: a read error.
  virtual bool front(uint32_t tree, ManagerFront& out, sc_core::sc_time& t) = 0;
  // The migration after a granted split: the new tree gets an empty heap (and an empty tracked
  // wavefront), then every node of the parent's `front` whose coordinate on cut.dim is above
  // cut.cut (its point read in front order) is rewritten open in the new tree and pushed on its
  // heap; with a tracker each moved node leaves the parent's tracked wavefront and enters the
  // new tree's (one track_batch per node, issued between its rewrite and its push).
  virtual ManagerMigration migrate(uint32_t parent, const ManagerSplit& grant, const ManagerFront& front,
                                   const SplitDecision& cut, sc_core::sc_time& t) = 0;
  virtual Counters& counters() = 0;
};

}  // namespace arborist::vp::toolbox
