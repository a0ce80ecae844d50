#include "arborist/host/bfmt.hpp"

#include <algorithm>

#include "arborist/host/fmt.hpp"
#include "arborist/host/fmt_tree.hpp"

namespace arborist {

// Bidirectional FMT* (Starek et al. 2015), the swap variant. See bfmt.hpp for the rules.
template <class T>
PlanResult run_bfmt(Roadmap<T>& rm, const PlannerOptions&) {
  constexpr int kF = 0, kB = 1;
  const uint32_t n = rm.size(), goal = rm.goal_id();
  PlanResult res;
  res.planner = "bfmt";
  // Forward from the start (cost-to-come) and backward from the goal (cost-to-go).
  FmtTree<T> tree[2] = {FmtTree<T>(n, rm.start_id()), FmtTree<T>(n, goal)};

  // Best meeting node: reached (open or closed) in both trees, lowest gF + gB, ties to the lower id.
  T best = Roadmap<T>::kInf;
  int64_t meet = -1;
  std::vector<uint32_t> fresh;
  int t = kF;
  while (true) {
    // An exhausted tree can grow no further: stop; success iff the trees have met.
    if (tree[kF].open.empty() || tree[kB].open.empty()) break;
    // The bidirectional Dijkstra stop rule (see bfmt.hpp): minOpen(F) + minOpen(B) >= best meeting.
    if (meet >= 0 && !(tree[kF].open.top().g + tree[kB].open.top().g < best)) break;
    ++res.counters.expansions;
    // Edges are checked in the direction the final path runs (start to goal): y -> x in the
    // forward tree, x -> y in the backward one (x lies on the start side of its parent).
    tree[t].expand(rm, t == kB, fresh);
    for (uint32_t m : fresh) {
      if (!tree[1 - t].reached(m)) continue;
      const T c = tree[kF].g[m] + tree[kB].g[m];
      if (c < best || (c == best && m < meet)) {
        best = c;
        meet = m;
      }
    }
    t = 1 - t;  // swap strategy: alternate the trees every expansion
  }

  res.counters.rounds = res.counters.expansions;
  res.counters.max_trees_active = 2;
  res.counters.avg_trees_active = 2.0;
  collect_roadmap_counters(rm, res);

  // For drawing: a node of the forward tree shows its forward parent; a node reached only by
  // the backward tree shows its backward parent.
  res.parent.assign(n, -1);
  res.owner.assign(n, -1);
  for (uint32_t i = 0; i < n; ++i) {
    for (int k : {kF, kB})
      if (tree[k].reached(i)) {
        res.parent[i] = tree[k].parent[i];
        res.owner[i] = static_cast<int16_t>(k);
        break;
      }
  }

  if (meet >= 0) {
    res.success = true;
    // start .. m along the forward parents, then m .. goal along the backward parents.
    const uint32_t m = static_cast<uint32_t>(meet);
    for (int64_t v = m; v >= 0; v = tree[kF].parent[v]) {
      res.path.push_back(static_cast<uint32_t>(v));
      if (res.path.size() > n) break;  // a cycle would be a planner bug; never loop forever
    }
    std::reverse(res.path.begin(), res.path.end());
    const size_t limit = res.path.size() + n;
    for (int64_t v = tree[kB].parent[m]; v >= 0; v = tree[kB].parent[v]) {
      res.path.push_back(static_cast<uint32_t>(v));
      if (res.path.size() > limit) break;
    }
    fill_path_geometry(rm, res);
  }
  return res;
}

template PlanResult run_bfmt<float>(Roadmap<float>&, const PlannerOptions&);
template PlanResult run_bfmt<double>(Roadmap<double>&, const PlannerOptions&);

}  // namespace arborist
