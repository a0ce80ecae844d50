#include "arborist/vp/toolbox/arborist_manager.hpp"

#include <algorithm>

namespace arborist::vp::toolbox {

ArboristManager::ArboristManager(sc_core::sc_module_name name, const Config& cfg) : sc_module(name), cfg_(cfg) {}

void ArboristManager::begin(unsigned units) {
  table_.clear();
  holders_.clear();
  unit_owner_.assign(units, -1);
  c_ = Counters{};
}

int64_t ArboristManager::create(sc_core::sc_time& t) {
  charge_table(t);
  const auto free = std::find(unit_owner_.begin(), unit_owner_.end(), -1);
  if (free == unit_owner_.end()) {
    ++c_.no_free_unit;
    return -1;
  }
  const uint32_t id = static_cast<uint32_t>(table_.size());
  Tree tr;
  tr.unit = static_cast<int>(free - unit_owner_.begin());
  *free = id;
  table_.push_back(tr);
  holders_.push_back(id);  // ids grow, so the list stays sorted
  ++c_.trees_created;
  c_.peak_units = std::max<uint64_t>(c_.peak_units, holders_.size());
  return id;
}

void ArboristManager::release(uint32_t id) {
  Tree& tr = table_[id];
  if (tr.unit == kNoUnit) return;
  unit_owner_[tr.unit] = -1;
  tr.unit = kNoUnit;
  holders_.erase(std::find(holders_.begin(), holders_.end(), id));
}

void ArboristManager::add_counters(CounterList& list, const std::string& p) const {
  list.add(p + ".rounds", c_.rounds);
  list.add(p + ".expansions", c_.expansions);
  list.add(p + ".splits", c_.splits);
  list.add(p + ".overrides", c_.overrides);
  list.add(p + ".hibernations", c_.hibernations);
  list.add(p + ".reactivations", c_.reactivations);
  list.add(p + ".trees_pruned", c_.trees_pruned);
  list.add(p + ".active_trees_sum", c_.active_sum);
  list.add(p + ".peak_active_trees", c_.peak_active);
  // 1000 x the mean active trees per round, rounded to nearest (0 without rounds).
  list.add(p + ".avg_active_trees_milli", c_.rounds ? (c_.active_sum * 1000 + c_.rounds / 2) / c_.rounds : 0);
  list.add(p + ".trees_created", c_.trees_created);
  list.add(p + ".peak_units_held", c_.peak_units);
  list.add(p + ".manage_cycles", c_.manage_cycles);
  list.add(p + ".expand_cycles", c_.expand_cycles);
  list.add(p + ".commit_cycles", c_.commit_cycles);
  list.add(p + ".split_cycles", c_.split_cycles);
  for (size_t k = 0; k < table_.size(); ++k) {
    const Tree& tr = table_[k];
    const std::string t = p + ".tree" + std::to_string(k);
    list.add(t + ".born_from", tr.born_from);
    list.add(t + ".expansions", tr.expansions);
    list.add(t + ".splits", tr.splits);
    list.add(t + ".overrides", tr.overrides);
    list.add(t + ".overridden", tr.overridden);
    list.add(t + ".hibernations", tr.hibernations);
    list.add(t + ".reactivations", tr.reactivations);
    list.add(t + ".pruned", tr.state == Lifecycle::Pruned ? 1 : 0);
  }
}

void ArboristManager::reset_counters() {
  c_ = Counters{};
  table_.clear();  // the per-tree groups are the last query's trees
  holders_.clear();
  std::fill(unit_owner_.begin(), unit_owner_.end(), -1);
}

void ArboristManager::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".table_cycles", std::to_string(d.table_cycles), "cycles", "Arborist Manager: one tree-table update");
  p.declare(n + ".round_cycles", std::to_string(d.round_cycles), "cycles",
            "Arborist Manager: selecting a round's active trees");
}

ArboristManager::Config ArboristManager::read_params(const ParamSet& p, const std::string& n,
                                                     const accel::Clock& clock) {
  Config c;
  c.table_cycles = p.get_unsigned(n + ".table_cycles", 0);
  c.round_cycles = p.get_unsigned(n + ".round_cycles", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::toolbox
