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
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/toolbox/arborist_manager_if.hpp"

namespace arborist::vp::toolbox {

class ArboristManager : public sc_core::sc_module, public ArboristManagerIf {
 public:
  struct Config {
    unsigned table_cycles = 1;  // one read-modify-write of a table entry
    unsigned round_cycles = 1;  // selecting the active trees of a round
    accel::Clock clock;
  };

  // Its parameters under `prefix`, their defaults this Config's (docs/accelerator.md).
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  ArboristManager(sc_core::sc_module_name name, const Config& cfg);

  // A new query on `units` Tree Units: no trees.
  void begin(unsigned units) override;
  // A new tree, Active, on the lowest free Tree Unit; -1 when none is free (the caller checks
  // the live-tree count first, so this does not happen with units >= NUM_TREES).
  int64_t create(sc_core::sc_time& t) override;
  // The tree gives its unit back (pruned, or its wavefront emptied).
  void release(uint32_t tree) override;
  Tree& tree(uint32_t id) override { return table_[id]; }
  const Tree& tree(uint32_t id) const { return table_[id]; }
  uint32_t trees() const override { return static_cast<uint32_t>(table_.size()); }
  // The trees holding a unit, in ascending id (the order the golden planner visits trees in).
  const std::vector<uint32_t>& holders() const override { return holders_; }
  void charge_table(sc_core::sc_time& t) const override { t += cfg_.clock.cycles(cfg_.table_cycles); }
  void charge_round(sc_core::sc_time& t) const override { t += cfg_.clock.cycles(cfg_.round_cycles); }

  Counters& counters() override { return c_; }
  const Counters& counters() const { return c_; }
  // prefix.{rounds, expansions, splits, overrides, hibernations, reactivations, trees_pruned,
  // active_trees_sum, peak_active_trees, avg_active_trees_milli, trees_created, peak_units_held,
  // manage_cycles, expand_cycles, commit_cycles, split_cycles}, then per tree k of the table
  // prefix.tree<k>.{born_from, expansions, splits, overrides, overridden, hibernations,
  // reactivations, pruned}.
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();

 private:
  Config cfg_;
  std::vector<Tree> table_;
  std::vector<int64_t> unit_owner_;  // per Tree Unit: the tree holding it, -1 free
  std::vector<uint32_t> holders_;
  Counters c_;
};

}  // namespace arborist::vp::toolbox
