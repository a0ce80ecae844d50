#include "arborist/host/bfmt.hpp"

#include <algorithm>

#include "arborist/host/fmt.hpp"
#include "arborist/host/open_heap.hpp"

namespace arborist {

// Bidirectional FMT* (Starek et al. 2015), the swap variant. See bfmt.hpp for the rules.
template <class T>
PlanResult run_bfmt(Roadmap<T>& rm, const PlannerOptions&) {
  enum : uint8_t { kUnvisited, kNew, kOpen, kClosed };
  constexpr int kF = 0, kB = 1;
  const uint32_t n = rm.size(), goal = rm.goal_id();
  PlanResult res;
  res.planner = "bfmt";

  // Per tree: cost-to-come (from the start for F, to the goal for B), set, parent, open set.
  std::vector<T> g[2] = {std::vector<T>(n, Roadmap<T>::kInf), std::vector<T>(n, Roadmap<T>::kInf)};
  std::vector<uint8_t> set[2] = {std::vector<uint8_t>(n, kUnvisited), std::vector<uint8_t>(n, kUnvisited)};
  std::vector<int32_t> par[2] = {std::vector<int32_t>(n, -1), std::vector<int32_t>(n, -1)};
  OpenHeap<T> open[2];
  const uint32_t root[2] = {rm.start_id(), goal};
  for (int t = 0; t < 2; ++t) {
    g[t][root[t]] = T(0);
    set[t][root[t]] = kOpen;
    open[t].push(T(0), root[t]);
  }

  // Best meeting node: reached (open or closed) in both trees, lowest gF + gB, ties to the lower id.
  T best = Roadmap<T>::kInf;
  int64_t meet = -1;
  auto offer_meeting = [&](uint32_t m) {
    const T c = g[kF][m] + g[kB][m];
    if (c < best || (c == best && m < meet)) {
      best = c;
      meet = m;
    }
  };

  std::vector<uint32_t> fresh;
  int t = kF;
  while (true) {
    // An exhausted tree can grow no further: stop; success iff the trees have met.
    if (open[kF].empty() || open[kB].empty()) break;
    // The bidirectional Dijkstra stop rule (see bfmt.hpp): minOpen(F) + minOpen(B) >= best meeting.
    if (meet >= 0 && !(open[kF].top().g + open[kB].top().g < best)) break;

    // One FMT* expansion of tree t, exactly as run_fmt does it.
    std::vector<T>& gt = g[t];
    std::vector<uint8_t>& st = set[t];
    const uint32_t z = open[t].top().id;
    ++res.counters.expansions;
    for (const auto& nz : rm.neighbours(z)) {
      const uint32_t x = nz.id;
      if (st[x] != kUnvisited) continue;
      T c_best = Roadmap<T>::kInf;
      int64_t y_best = -1;
      for (const auto& nx : rm.neighbours(x)) {
        if (st[nx.id] != kOpen) continue;
        const T c = gt[nx.id] + nx.cost;
        if (c < c_best || (c == c_best && nx.id < y_best)) {
          c_best = c;
          y_best = nx.id;
        }
      }
      if (y_best < 0) continue;
      const uint32_t y = static_cast<uint32_t>(y_best);
      // Checked in the direction the final path runs (start to goal): y -> x forward,
      // x -> y backward (x lies on the start side of its backward parent).
      if (t == kF ? rm.edge_valid(y, x) : rm.edge_valid(x, y)) {
        gt[x] = c_best;
        par[t][x] = static_cast<int32_t>(y);
        st[x] = kNew;
        fresh.push_back(x);
      }
    }
    open[t].pop();  // z is the top
    st[z] = kClosed;
    for (uint32_t x : fresh) {
      st[x] = kOpen;
      open[t].push(gt[x], x);
      if (set[1 - t][x] != kUnvisited) offer_meeting(x);
    }
    fresh.clear();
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
    if (set[kF][i] != kUnvisited) {
      res.parent[i] = par[kF][i];
      res.owner[i] = 0;
    } else if (set[kB][i] != kUnvisited) {
      res.parent[i] = par[kB][i];
      res.owner[i] = 1;
    }
  }

  if (meet >= 0) {
    res.success = true;
    // start .. m along the forward parents, then m .. goal along the backward parents.
    const uint32_t m = static_cast<uint32_t>(meet);
    res.path.clear();
    for (int64_t v = m; v >= 0; v = par[kF][v]) {
      res.path.push_back(static_cast<uint32_t>(v));
      if (res.path.size() > n) break;  // a cycle would be a planner bug; never loop forever
    }
    std::reverse(res.path.begin(), res.path.end());
    const size_t limit = res.path.size() + n;
    for (int64_t v = par[kB][m]; v >= 0; v = par[kB][v]) {
      res.path.push_back(static_cast<uint32_t>(v));
      if (res.path.size() > limit) break;
    }
    T cost = T(0);
    for (size_t k = 1; k < res.path.size(); ++k) cost = cost + rm.dist(res.path[k - 1], res.path[k]);
    res.path_cost = static_cast<double>(cost);
    res.waypoints.clear();
    for (uint32_t v : res.path) res.waypoints.emplace_back(rm.point_d(v), rm.point_d(v) + rm.dims());
  }
  return res;
}

template PlanResult run_bfmt<float>(Roadmap<float>&, const PlannerOptions&);
template PlanResult run_bfmt<double>(Roadmap<double>&, const PlannerOptions&);

}  // namespace arborist
