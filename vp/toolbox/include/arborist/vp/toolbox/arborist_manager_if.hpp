#pragma once
// The Arborist Manager's interface: the manager state table (per tree its lifecycle, its
// overrider and its Tree Unit) and the Tree Units it hands out. Times are the caller's local
// time. The TLM model is ArboristManager.
#include <cstdint>
#include <vector>

#include <systemc>

namespace arborist::vp::toolbox {

class ArboristManagerIf {
 public:
  enum class Lifecycle : uint8_t { Active, Hibernating, Pruned };
  struct Tree {
    Lifecycle state = Lifecycle::Active;
    int64_t overrider = -1;  // the tree whose claim hibernated this one (-1: none)
    int unit = -1;           // the Tree Unit it holds (-1: none, pruned or wavefront emptied)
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
  virtual void begin(unsigned units) = 0;                  // a new query on `units` Tree Units
  virtual int64_t create(sc_core::sc_time& t) = 0;         // a new tree on the lowest free unit; -1: none free
  virtual void release(uint32_t tree) = 0;                 // the tree gives its unit back
  virtual Tree& tree(uint32_t id) = 0;
  virtual uint32_t trees() const = 0;
  virtual const std::vector<uint32_t>& holders() const = 0;  // trees holding a unit, ascending id
  virtual void charge_table(sc_core::sc_time& t) const = 0;
  virtual void charge_round(sc_core::sc_time& t) const = 0;
  virtual Counters& counters() = 0;
};

}  // namespace arborist::vp::toolbox
