// Arborist, round-synchronous as Algorithm 1 writes it. Each round:
//  1. Step 3 reactivation: a hibernating tree wakes when its wavefront minimum drops below
//     its overrider's (an empty or pruned overrider counts as +inf).
//  2. Z = the lowest-cost wavefront node of every active tree (lazy-deleted heaps).
//  3. Step 4: once the goal has been taken from a wavefront, every live tree whose wavefront
//     satisfies g(x) + h(x, goal) >= g(goal) for all x is pruned; when none is left, done.
//  4. Expansion (parallel over Z, read-only on the node table): for each x in
//     PropagatingPoints(z) (unvisited, or owned by another tree with g(x) > g(z)), the best
//     eligible OPEN parent y (z's own tree by default), and only if g(y) + c(y, x) < g(x) the
//     lazy collision check of (y, x); a valid edge becomes a claim (x, cost, tree, y).
//  5. The Commit Arbiter: z's leave the wavefront, then per node the minimum claim by
//     (cost, tree, parent) wins (ResolveClaim): the node joins the winner's wavefront; a
//     victim tree that is still active hibernates.
//  6. Step 1: each tree that expanded tries a split while fewer than MAX_TREE trees live.
#include <algorithm>
#include <limits>
#include <memory>

#include "arborist/host/arborist_planner.hpp"
#include "arborist/host/fmt.hpp"
#include "arborist/host/open_heap.hpp"
#include "arborist/host/split_rule.hpp"

namespace arborist {

namespace {

enum class TreeState { Active, Hibernating, Pruned };
enum : uint8_t { kUnvisited, kOpen, kClosed };

template <class T>
struct Claim {
  uint32_t x;
  T cost;
  int32_t tree;
  uint32_t parent;
};

template <class T>
bool claim_less(const Claim<T>& a, const Claim<T>& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.cost != b.cost) return a.cost < b.cost;
  if (a.tree != b.tree) return a.tree < b.tree;
  return a.parent < b.parent;
}

template <class T>
class ArboristSearch {
 public:
  ArboristSearch(Roadmap<T>& rm, const PlannerOptions& opt)
      : rm_(rm), opt_(opt), n_(rm.size()), g_(n_, Roadmap<T>::kInf), parent_(n_, -1), owner_(n_, -1), state_(n_, kUnvisited) {
    if (opt.threads > 1) pool_ = std::make_unique<WorkerPool>(opt.threads);
  }

  PlanResult run() {
    PlanResult res;
    res.planner = "arborist";
    const uint32_t goal = rm_.goal_id();
    new_tree();
    g_[0] = T(0);
    owner_[0] = 0;
    state_[0] = kOpen;
    trees_[0].heap.push(T(0), 0);
    bool reached = false;
    uint64_t active_sum = 0;
    while (true) {
      reactivate();
      std::vector<std::pair<int32_t, uint32_t>> Z = wavefront_tops();
      if (Z.empty()) {
        if (!wake_any()) break;
        continue;
      }
      for (const auto& [t, z] : Z)
        if (z == goal) reached = true;
      if (reached) {
        if (!opt_.termination_check) break;
        prune(res.counters);
        if (live_trees() == 0) break;
        Z = wavefront_tops();
        if (Z.empty()) continue;
      }
      ++res.counters.rounds;
      res.counters.expansions += Z.size();
      active_sum += Z.size();
      res.counters.max_trees_active = std::max<uint64_t>(res.counters.max_trees_active, Z.size());
      expand_and_commit(Z, res.counters);
      for (const auto& [t, z] : Z)
        if (live_trees() < opt_.max_trees && trees_[t].state != TreeState::Pruned) try_split(t, res.counters);
    }
    res.success = reached && g_[goal] < Roadmap<T>::kInf;
    res.counters.reactivations = reactivations_;  // also those after the last expansion
    res.counters.avg_trees_active = res.counters.rounds ? static_cast<double>(active_sum) / res.counters.rounds : 0.0;
    collect_roadmap_counters(rm_, res);
    res.parent = parent_;
    res.owner.assign(owner_.begin(), owner_.end());
    if (res.success) extract_path(rm_, parent_, goal, res);
    return res;
  }

 private:
  struct Tree {
    OpenHeap<T> heap;
    TreeState state = TreeState::Active;
    int32_t overrider = -1;
  };

  int32_t new_tree() {
    trees_.emplace_back();
    return static_cast<int32_t>(trees_.size() - 1);
  }

  // Trees that hold a tree unit: not pruned and with a non-empty wavefront. A tree whose
  // wavefront has emptied can never grow again (nodes join the tree that claims them), so
  // its unit is free for the next split.
  int live_trees() {
    int n = 0;
    for (int32_t t = 0; t < static_cast<int32_t>(trees_.size()); ++t)
      n += trees_[t].state != TreeState::Pruned && clean_top(t);
    return n;
  }

  // Drops stale heap entries (the node left the tree, or was re-claimed at another cost).
  bool clean_top(int32_t t) {
    auto& h = trees_[t].heap;
    while (!h.empty()) {
      const auto& e = h.top();
      if (owner_[e.id] == t && state_[e.id] == kOpen && g_[e.id] == e.g) return true;
      h.pop();
    }
    return false;
  }

  T wavefront_min(int32_t t) {
    if (t < 0 || trees_[t].state == TreeState::Pruned || !clean_top(t)) return Roadmap<T>::kInf;
    return trees_[t].heap.top().g;
  }

  void reactivate() {
    for (int32_t t = 0; t < static_cast<int32_t>(trees_.size()); ++t) {
      Tree& tr = trees_[t];
      if (tr.state != TreeState::Hibernating) continue;
      if (wavefront_min(t) < wavefront_min(tr.overrider)) {
        tr.state = TreeState::Active;
        ++reactivations_;
      }
    }
  }

  // No active tree can expand: wake the hibernating tree with the lowest wavefront, if any
  // (trees hibernated by each other at equal cost would otherwise wait forever).
  bool wake_any() {
    int32_t best = -1;
    T best_g = Roadmap<T>::kInf;
    for (int32_t t = 0; t < static_cast<int32_t>(trees_.size()); ++t) {
      if (trees_[t].state != TreeState::Hibernating) continue;
      const T m = wavefront_min(t);
      if (m < best_g) {
        best_g = m;
        best = t;
      }
    }
    if (best < 0) return false;
    trees_[best].state = TreeState::Active;
    ++reactivations_;
    return true;
  }

  std::vector<std::pair<int32_t, uint32_t>> wavefront_tops() {
    std::vector<std::pair<int32_t, uint32_t>> Z;
    for (int32_t t = 0; t < static_cast<int32_t>(trees_.size()); ++t)
      if (trees_[t].state == TreeState::Active && clean_top(t)) Z.emplace_back(t, trees_[t].heap.top().id);
    return Z;
  }

  // Step 4, the cross-tree optimality check.
  void prune(Counters& c) {
    const uint32_t goal = rm_.goal_id();
    const T g_goal = g_[goal];
    for (int32_t t = 0; t < static_cast<int32_t>(trees_.size()); ++t) {
      Tree& tr = trees_[t];
      if (tr.state == TreeState::Pruned) continue;
      T bound = Roadmap<T>::kInf;
      for (const auto& e : tr.heap.entries()) {
        if (owner_[e.id] != t || state_[e.id] != kOpen || g_[e.id] != e.g) continue;
        const T h = opt_.heuristic ? rm_.heuristic(e.id) : T(0);
        bound = std::min(bound, e.g + h);
      }
      if (!(bound < g_goal)) {
        tr.state = TreeState::Pruned;
        ++c.trees_pruned;
      }
    }
  }

  bool eligible_parent(uint32_t y, int32_t t) const {
    if (state_[y] != kOpen) return false;
    return opt_.parents == ParentSource::AllTrees || owner_[y] == t;
  }

  bool propagating(uint32_t x, int32_t t, T gz) const {
    if (state_[x] == kUnvisited) return true;
    return opt_.overriding && owner_[x] != t && g_[x] > gz;
  }

  void expand_and_commit(const std::vector<std::pair<int32_t, uint32_t>>& Z, Counters& c) {
    // Neighbourhoods first (the KD-tree queries), then the claims.
    std::vector<uint32_t> zs;
    for (const auto& e : Z) zs.push_back(e.second);
    rm_.prefetch(zs, pool_.get());
    std::vector<uint32_t> xs;
    for (const auto& [t, z] : Z)
      for (const auto& nz : rm_.neighbours(z))
        if (!rm_.has_neighbours(nz.id) && propagating(nz.id, t, g_[z])) xs.push_back(nz.id);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    rm_.prefetch(xs, pool_.get());

    std::vector<std::vector<Claim<T>>> claims(Z.size());
    auto expand = [&](size_t k) {
      const auto [t, z] = Z[k];
      const T gz = g_[z];
      for (const auto& nz : rm_.neighbours_ready(z)) {
        const uint32_t x = nz.id;
        if (!propagating(x, t, gz)) continue;
        T best = Roadmap<T>::kInf;
        int64_t y_best = -1;
        for (const auto& nx : rm_.neighbours_ready(x)) {
          if (!eligible_parent(nx.id, t)) continue;
          const T cst = g_[nx.id] + nx.cost;
          if (cst < best || (cst == best && nx.id < y_best)) {
            best = cst;
            y_best = nx.id;
          }
        }
        if (y_best < 0 || !(best < g_[x])) continue;
        if (rm_.edge_valid(static_cast<uint32_t>(y_best), x)) claims[k].push_back({x, best, t, static_cast<uint32_t>(y_best)});
      }
    };
    if (pool_) pool_->run(Z.size(), expand);
    else
      for (size_t k = 0; k < Z.size(); ++k) expand(k);

    // The expanded nodes leave the wavefront before the claims commit, so a node expanded
    // in this round and overridden in the same round reopens in the winner's tree.
    for (const auto& [t, z] : Z) {
      trees_[t].heap.pop();
      state_[z] = kClosed;
    }
    std::vector<Claim<T>> all;
    for (auto& v : claims) all.insert(all.end(), v.begin(), v.end());
    std::sort(all.begin(), all.end(), claim_less<T>);
    for (size_t i = 0; i < all.size(); ++i) {
      if (i > 0 && all[i].x == all[i - 1].x) continue;  // the arbiter keeps the minimum
      const Claim<T>& cl = all[i];
      if (!(cl.cost < g_[cl.x])) continue;
      const int32_t victim = owner_[cl.x];
      if (victim >= 0 && victim != cl.tree) {
        ++c.overrides;
        if (trees_[victim].state == TreeState::Active) {
          trees_[victim].state = TreeState::Hibernating;
          trees_[victim].overrider = cl.tree;
          ++c.hibernations;
        }
      }
      g_[cl.x] = cl.cost;
      parent_[cl.x] = static_cast<int32_t>(cl.parent);
      owner_[cl.x] = static_cast<int16_t>(cl.tree);
      state_[cl.x] = kOpen;
      trees_[cl.tree].heap.push(cl.cost, cl.x);
    }
  }

  // Step 1: split tree t's wavefront at the midpoint of the widest gap along any axis when
  // it is at least beta * r_n (the gap test, or the Split Detector's histogram form:
  // split_rule.hpp).
  void try_split(int32_t t, Counters& c) {
    std::vector<uint32_t> front;
    for (const auto& e : trees_[t].heap.entries())
      if (owner_[e.id] == t && state_[e.id] == kOpen && g_[e.id] == e.g) front.push_back(e.id);
    const SplitChoice<T> sc = split_rule<T>(
        front.size(), rm_.dims(), [&](size_t i) { return rm_.point(front[i]); }, rm_.space(), opt_.split, opt_.beta,
        rm_.radius(), opt_.histogram_bins);
    if (!sc.split()) return;
    const int32_t nt = new_tree();
    for (uint32_t x : front)
      if (rm_.point(x)[sc.dim] > sc.cut) {
        owner_[x] = static_cast<int16_t>(nt);
        trees_[nt].heap.push(g_[x], x);
      }
    ++c.splits;
  }

  Roadmap<T>& rm_;
  const PlannerOptions& opt_;
  uint32_t n_;
  std::vector<T> g_;
  std::vector<int32_t> parent_;
  std::vector<int16_t> owner_;
  std::vector<uint8_t> state_;
  std::vector<Tree> trees_;
  std::unique_ptr<WorkerPool> pool_;
  uint64_t reactivations_ = 0;
};

}  // namespace

template <class T>
PlanResult run_arborist(Roadmap<T>& rm, const PlannerOptions& opt) {
  ArboristSearch<T> s(rm, opt);
  return s.run();
}

template PlanResult run_arborist<float>(Roadmap<float>&, const PlannerOptions&);
template PlanResult run_arborist<double>(Roadmap<double>&, const PlannerOptions&);

}  // namespace arborist
