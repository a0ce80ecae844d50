#pragma once
// The Arborist Manager: the manager state table (one entry per tree the query creates: its
// summary, arborist_manager_if.hpp) and the Tree Units it hands out, and the decisions of the
// paper's Algorithm 1 taken on it, each as the golden planner (host/src/arborist.cpp) takes
// it. A tree holds a Tree Unit from its creation until it is pruned or its wavefront empties
// (a tree whose wavefront has emptied can never grow again: nodes join the tree that claims
// them); the unit then serves the next split. The paper gives the table no size: it holds
// every tree of the query, and trees_created reports how many that was.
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

  void begin(const ManagerQuery& q) override;
  int64_t create_root(sc_core::sc_time& t) override { return create(t); }
  const Tree& tree(uint32_t id) const override { return table_[id]; }
  uint32_t trees() const override { return static_cast<uint32_t>(table_.size()); }
  // The trees holding a unit, in ascending id (the order the golden planner visits trees in).
  const std::vector<uint32_t>& holders() const { return holders_; }

  bool reactivate(sc_core::sc_time& t) override;
  void select(ManagerSelection& out, sc_core::sc_time& t) override;
  int64_t wake(sc_core::sc_time& t, bool& ok) override;
  bool reached() const override { return reached_; }
  bool goal_cost(float& g, sc_core::sc_time& t) override;
  ManagerCheck check(sc_core::sc_time& t) override;
  uint32_t live(sc_core::sc_time& t, bool& ok) override;
  void record_round(const std::vector<ManagerTop>& tops, uint64_t manage_cycles) override;
  bool override_claim(uint32_t winner, uint32_t victim, sc_core::sc_time& t) override;
  bool track(uint32_t tree, accel::Slot s, int delta, const sc_core::sc_time& t) override;
  bool begin_splits(sc_core::sc_time& t) override;
  bool may_split(uint32_t tree) const override;
  ManagerSplit split(uint32_t parent, sc_core::sc_time& t) override;
  bool front(uint32_t tree, ManagerFront& out, sc_core::sc_time& t) override;
  ManagerMigration migrate(uint32_t parent, const ManagerSplit& grant, const ManagerFront& front,
                           const SplitDecision& cut, sc_core::sc_time& t) override;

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
  enum class Top { Valid, None, Error };
  // A new tree, Active, on the lowest free Tree Unit; -1 when none is free.
  int64_t create(sc_core::sc_time& t);
  // The tree gives its unit back (pruned, or its wavefront emptied).
  void release(uint32_t tree);
  // The tree's wavefront top, validated against the state table: a top whose entry no longer
  // names the tree, open, at that cost is stale and is popped (lazy deletion). None: no unit,
  // or the wavefront emptied (the unit is released). Updates the tree's wavefront cost.
  Top read_top(uint32_t tree, SramHeap::Entry& top, sc_core::sc_time& t);
  // The tree's wavefront cost read now; +inf for no tree (-1), a pruned tree, an empty
  // wavefront or a read error (error set).
  float wavefront_cost(int64_t tree, sc_core::sc_time& t, bool& error);
  // h(x, goal) of a node (0 without the heuristic); false: a Point Memory error.
  bool heuristic(accel::Slot s, float& h, sc_core::sc_time& t);
  void prune(uint32_t tree);
  void charge_table(sc_core::sc_time& t) const { t += cfg_.clock.cycles(cfg_.table_cycles); }
  void charge_round(sc_core::sc_time& t) const { t += cfg_.clock.cycles(cfg_.round_cycles); }

  Config cfg_;
  ManagerQuery q_;
  std::vector<Tree> table_;
  std::vector<int64_t> unit_owner_;  // per Tree Unit: the tree holding it, -1 free
  std::vector<uint32_t> holders_;
  std::vector<SramHeap::Entry> scan_;
  std::vector<TrackUpdate> moves_;  // a migrated node's tracking updates
  bool reached_ = false;
  uint32_t live_ = 0;  // the split window's live trees
  Counters c_;
};

}  // namespace arborist::vp::toolbox
