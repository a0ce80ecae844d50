#pragma once
// The Arborist Manager: the manager state table (one entry per tree the query creates: its
// lifecycle and the tree that overrode it) and the Tree Units it hands out. A tree holds a
// Tree Unit from its creation until it is pruned or its wavefront empties (a tree whose
// wavefront has emptied can never grow again: nodes join the tree that claims them); the unit
// then serves the next split. The paper gives the table no size: it holds every tree of the
// query, and trees_created reports how many that was.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp::toolbox {

class ArboristManager : public sc_core::sc_module {
 public:
  enum class Lifecycle : uint8_t { Active, Hibernating, Pruned };
  struct Config {
    unsigned table_cycles = 1;  // one read-modify-write of a table entry
    unsigned round_cycles = 1;  // selecting the active trees of a round
    accel::Clock clock;
  };
  struct Tree {
    Lifecycle state = Lifecycle::Active;
    int64_t overrider = -1;  // the tree whose claim hibernated this one (-1: none)
    int unit = -1;           // the Tree Unit it holds (-1: none, pruned or wavefront emptied)
  };
  static constexpr int kNoUnit = -1;

  ArboristManager(sc_core::sc_module_name name, const Config& cfg);

  // A new query on `units` Tree Units: no trees.
  void begin(unsigned units);
  // A new tree, Active, on the lowest free Tree Unit; -1 when none is free (the caller checks
  // the live-tree count first, so this does not happen with units >= NUM_TREES).
  int64_t create(sc_core::sc_time& t);
  // The tree gives its unit back (pruned, or its wavefront emptied).
  void release(uint32_t tree);
  Tree& tree(uint32_t id) { return table_[id]; }
  const Tree& tree(uint32_t id) const { return table_[id]; }
  uint32_t trees() const { return static_cast<uint32_t>(table_.size()); }
  // The trees holding a unit, in ascending id (the order the golden planner visits trees in).
  const std::vector<uint32_t>& holders() const { return holders_; }
  void charge_table(sc_core::sc_time& t) const { t += cfg_.clock.cycles(cfg_.table_cycles); }
  void charge_round(sc_core::sc_time& t) const { t += cfg_.clock.cycles(cfg_.round_cycles); }

  // The algorithmic events, counted as the golden planner counts them.
  struct Counters {
    uint64_t rounds = 0, expansions = 0, splits = 0, overrides = 0, hibernations = 0, reactivations = 0,
             trees_pruned = 0, active_sum = 0, peak_active = 0, trees_created = 0, peak_units = 0, no_free_unit = 0;
    // Where a round's cycles go: selecting and checking trees, the expansion (the slowest
    // tree's), the commit (closes, arbiter, winners), the splits.
    uint64_t manage_cycles = 0, expand_cycles = 0, commit_cycles = 0, split_cycles = 0;
  };
  Counters& counters() { return c_; }
  const Counters& counters() const { return c_; }
  // prefix.{rounds, expansions, splits, overrides, hibernations, reactivations, trees_pruned,
  // active_trees_sum, peak_active_trees, trees_created, peak_units_held, manage_cycles,
  // expand_cycles, commit_cycles, split_cycles}.
  void add_counters(CounterList& list, const std::string& prefix) const;

 private:
  Config cfg_;
  std::vector<Tree> table_;
  std::vector<int64_t> unit_owner_;  // per Tree Unit: the tree holding it, -1 free
  std::vector<uint32_t> holders_;
  Counters c_;
};

}  // namespace arborist::vp::toolbox
