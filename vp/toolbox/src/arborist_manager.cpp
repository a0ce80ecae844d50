#include "arborist/vp/toolbox/arborist_manager.hpp"

#include <algorithm>
#include <limits>

namespace arborist::vp::toolbox {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

ArboristManager::ArboristManager(sc_core::sc_module_name name, const Config& cfg) : sc_module(name), cfg_(cfg) {}

void ArboristManager::begin(const ManagerQuery& q) {
  q_ = q;
  table_.clear();
  holders_.clear();
  unit_owner_.assign(q.units, -1);
  reached_ = false;
  live_ = 0;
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
  tr.wavefront = kInf;
  if (tr.unit == kNoUnit) return;
  unit_owner_[tr.unit] = -1;
  tr.unit = kNoUnit;
  holders_.erase(std::find(holders_.begin(), holders_.end(), id));
}

ArboristManager::Top ArboristManager::read_top(uint32_t id, SramHeap::Entry& top, sc_core::sc_time& t) {
  Tree& tr = table_[id];
  if (tr.unit == kNoUnit) return Top::None;
  ManagerReadIf& r = *q_.reads;
  while (!r.heap_empty(tr.unit)) {
    top = r.heap_top(tr.unit, t);
    accel::NodeState st{};
    if (!r.read_state(tr.unit, top.slot, st, t)) return Top::Error;
    if (st.tree() == id && st.set() == accel::NodeSet::Open && st.g == top.g) {
      tr.wavefront = top.g;
      return Top::Valid;
    }
    if (!r.heap_pop(tr.unit, t)) return Top::Error;
  }
  release(id);  // its wavefront emptied: it can never grow again
  return Top::None;
}

float ArboristManager::wavefront_cost(int64_t id, sc_core::sc_time& t, bool& error) {
  if (id < 0 || table_[id].state == Lifecycle::Pruned) return kInf;
  SramHeap::Entry top{};
  const Top r = read_top(uint32_t(id), top, t);
  if (r == Top::Error) error = true;
  return r == Top::Valid ? table_[id].wavefront : kInf;
}

bool ArboristManager::heuristic(accel::Slot s, float& h, sc_core::sc_time& t) {
  h = 0.0f;
  if (!q_.heuristic) return true;
  float p[7];
  if (!q_.reads->read_point(s, p, t)) return false;
  h = q_.metric.dist(p, q_.goal_point.data());
  return true;
}

void ArboristManager::prune(uint32_t id) {
  table_[id].state = Lifecycle::Pruned;
  ++c_.trees_pruned;
  release(id);
}

bool ArboristManager::reactivate(sc_core::sc_time& t) {
  bool error = false;
  for (uint32_t id : std::vector<uint32_t>(holders_)) {
    if (table_[id].state != Lifecycle::Hibernating) continue;
    charge_table(t);
    // An empty or pruned overrider counts as +inf.
    const float own = wavefront_cost(id, t, error);
    const float overrider = wavefront_cost(table_[id].overrider, t, error);
    if (own < overrider) {
      table_[id].state = Lifecycle::Active;
      ++table_[id].reactivations;
      ++c_.reactivations;
    }
  }
  return !error;
}

void ArboristManager::select(ManagerSelection& out, sc_core::sc_time& t) {
  out.tops.clear();
  out.goal = false;
  out.ok = true;
  charge_round(t);
  SramHeap::Entry top{};
  for (uint32_t id : std::vector<uint32_t>(holders_)) {
    if (table_[id].state != Lifecycle::Active) continue;
    const Top r = read_top(id, top, t);
    if (r == Top::Valid) out.tops.push_back({id, top.slot, top.g});
    if (r == Top::Error) out.ok = false;
  }
  for (const ManagerTop& z : out.tops)
    if (z.z == q_.goal) out.goal = true;
  reached_ = reached_ || out.goal;
}

int64_t ArboristManager::wake(sc_core::sc_time& t, bool& ok) {
  int64_t best = -1;
  float best_g = kInf;
  bool error = false;
  for (uint32_t id : std::vector<uint32_t>(holders_)) {
    if (table_[id].state != Lifecycle::Hibernating) continue;
    const float g = wavefront_cost(id, t, error);
    if (g < best_g) {
      best_g = g;
      best = id;
    }
  }
  ok = !error;
  if (error || best < 0) return -1;
  table_[best].state = Lifecycle::Active;
  ++table_[best].reactivations;
  ++c_.reactivations;
  return best;
}

bool ArboristManager::goal_cost(float& g, sc_core::sc_time& t) {
  // The Tree Units share one state table: unit 0's port reads it.
  accel::NodeState st{};
  const bool ok = q_.reads->read_state(0, q_.goal, st, t);
  g = st.g;
  return ok;
}

ManagerCheck ArboristManager::check(sc_core::sc_time& t) {
  ManagerCheck out;
  ManagerReadIf& r = *q_.reads;
  if (!goal_cost(out.g_goal, t)) {
    out.fault = ManagerFault::TreeUnit;
    return out;
  }
  const float g_goal = out.g_goal;
  for (uint32_t id = 0; id < table_.size(); ++id) {
    if (table_[id].state == Lifecycle::Pruned) continue;
    float bound = kInf, h = 0.0f;
    SramHeap::Entry top{};
    // The top alone already beats g(goal): the tree stays, no scan needed (same decision).
    const Top tp = read_top(id, top, t);
    if (tp == Top::Error) {
      out.fault = ManagerFault::TreeUnit;
      return out;
    }
    if (tp == Top::Valid) {
      if (!heuristic(top.slot, h, t)) {
        out.fault = ManagerFault::PointMemory;
        return out;
      }
      bound = top.g + h;
    }
    const int unit = table_[id].unit;
    if (!(bound < g_goal) && unit != kNoUnit) {
      bound = kInf;
      if (!r.heap_scan(unit, scan_, t)) {
        out.fault = ManagerFault::TreeUnit;
        return out;
      }
      for (const SramHeap::Entry& e : scan_) {
        accel::NodeState st{};
        if (!r.read_state(unit, e.slot, st, t)) {
          out.fault = ManagerFault::TreeUnit;
          return out;
        }
        if (st.tree() != id || st.set() != accel::NodeSet::Open || st.g != e.g) continue;
        if (!heuristic(e.slot, h, t)) {
          out.fault = ManagerFault::PointMemory;
          return out;
        }
        bound = std::min(bound, e.g + h);
      }
    }
    charge_table(t);
    if (!(bound < g_goal)) {
      prune(id);
      ++out.pruned;
    }
  }
  return out;
}

uint32_t ArboristManager::live(sc_core::sc_time& t, bool& ok) {
  uint32_t n = 0;
  ok = true;
  SramHeap::Entry top{};
  for (uint32_t id : std::vector<uint32_t>(holders_)) {
    if (table_[id].state == Lifecycle::Pruned) continue;
    const Top r = read_top(id, top, t);
    n += r == Top::Valid;
    if (r == Top::Error) ok = false;
  }
  return n;
}

void ArboristManager::record_round(const std::vector<ManagerTop>& tops, uint64_t manage_cycles) {
  c_.manage_cycles += manage_cycles;
  ++c_.rounds;
  c_.expansions += tops.size();
  c_.active_sum += tops.size();
  c_.peak_active = std::max<uint64_t>(c_.peak_active, tops.size());
  for (const ManagerTop& z : tops) ++table_[z.tree].expansions;
}

bool ArboristManager::override_claim(uint32_t winner, uint32_t victim, sc_core::sc_time& t) {
  ++c_.overrides;
  ++table_[winner].overrides;
  Tree& v = table_[victim];
  ++v.overridden;
  charge_table(t);
  if (v.state != Lifecycle::Active) return false;
  v.state = Lifecycle::Hibernating;
  v.overrider = winner;
  ++v.hibernations;
  ++c_.hibernations;
  return true;
}

bool ArboristManager::track(uint32_t id, accel::Slot s, int delta, const sc_core::sc_time& t) {
  Tree& tr = table_[id];
  tr.open += static_cast<uint64_t>(static_cast<int64_t>(delta));
  if (!q_.tracker || tr.unit == kNoUnit) return true;
  return q_.tracker->track(unsigned(tr.unit), s, delta, t);
}

bool ArboristManager::begin_splits(sc_core::sc_time& t) {
  bool ok = true;
  live_ = live(t, ok);
  return ok;
}

bool ArboristManager::may_split(uint32_t id) const {
  return live_ < q_.max_trees && table_[id].state != Lifecycle::Pruned && table_[id].unit != kNoUnit;
}

ManagerSplit ArboristManager::split(uint32_t parent, sc_core::sc_time& t) {
  ManagerSplit out;
  const int64_t nt = create(t);
  if (nt < 0) {
    out.status = ManagerSplit::Status::NoFreeUnit;
    return out;
  }
  out.tree = uint32_t(nt);
  out.unit = table_[nt].unit;
  if (uint64_t(nt) > accel::NodeState::kMaxTreeId) {
    out.status = ManagerSplit::Status::TooManyTrees;
    return out;
  }
  ++c_.splits;
  ++table_[parent].splits;
  table_[nt].born_from = parent;
  ++live_;
  return out;
}

bool ArboristManager::front(uint32_t id, ManagerFront& out, sc_core::sc_time& t) {
  out.slots.clear();
  out.g.clear();
  ManagerReadIf& r = *q_.reads;
  const int unit = table_[id].unit;
  if (!r.heap_scan(unit, scan_, t)) return false;
  for (const SramHeap::Entry& e : scan_) {
    accel::NodeState st{};
    if (!r.read_state(unit, e.slot, st, t)) return false;
    if (st.tree() == id && st.set() == accel::NodeSet::Open && st.g == e.g) {
      out.slots.push_back(e.slot);
      out.g.push_back(e.g);
    }
  }
  return true;
}

ManagerMigration ArboristManager::migrate(uint32_t parent, const ManagerSplit& grant, const ManagerFront& front,
                                          const SplitDecision& cut, sc_core::sc_time& t) {
  ManagerMigration out;
  ManagerWriteIf& w = *q_.writes;
  const uint32_t nt = grant.tree;
  w.heap_begin(grant.unit);
  if (q_.tracker) q_.tracker->track_clear(unsigned(grant.unit));
  const uint32_t flags = accel::NodeState::make_flags(accel::NodeSet::Open, nt);
  float p[7];
  for (size_t k = 0; k < front.slots.size(); ++k) {
    const accel::Slot s = front.slots[k];
    if (!q_.reads->read_point(s, p, t)) {
      out.fault = ManagerFault::PointMemory;
      return out;
    }
    if (!(p[cut.dim] > cut.cut)) continue;
    if (!w.write_flags(grant.unit, s, flags, t)) {
      out.fault = ManagerFault::TreeUnit;
      return out;
    }
    // The node leaves the parent's wavefront and enters the new tree's.
    table_[parent].open -= 1;
    table_[nt].open += 1;
    if (q_.tracker) {
      moves_.assign({{unsigned(table_[parent].unit), s, -1, t}, {unsigned(grant.unit), s, +1, t}});
      if (!q_.tracker->track_batch(moves_)) out.tracked = false;
    }
    const ManagerWriteIf::Push ps = w.heap_push(grant.unit, front.g[k], s, t);
    if (ps != ManagerWriteIf::Push::Ok) {
      out.fault = ps == ManagerWriteIf::Push::HeapFull ? ManagerFault::HeapFull : ManagerFault::TreeUnit;
      return out;
    }
    ++out.moved;
  }
  return out;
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
