#include "arborist/host/fmt.hpp"

#include <algorithm>

#include "arborist/host/open_heap.hpp"

namespace arborist {

template <class T>
void extract_path(const Roadmap<T>& rm, const std::vector<int32_t>& parent, uint32_t goal, PlanResult& out) {
  out.path.clear();
  for (int64_t v = goal; v >= 0; v = parent[v]) {
    out.path.push_back(static_cast<uint32_t>(v));
    if (out.path.size() > rm.size()) break;  // a cycle would be a planner bug; never loop forever
  }
  std::reverse(out.path.begin(), out.path.end());
  T cost = T(0);
  for (size_t k = 1; k < out.path.size(); ++k) cost = cost + rm.dist(out.path[k - 1], out.path[k]);
  out.path_cost = static_cast<double>(cost);
  out.waypoints.clear();
  for (uint32_t v : out.path) out.waypoints.emplace_back(rm.point_d(v), rm.point_d(v) + rm.dims());
}

template <class T>
void collect_roadmap_counters(const Roadmap<T>& rm, PlanResult& out) {
  out.counters.neighbour_queries = rm.neighbour_queries();
  out.counters.neighbours_returned = rm.neighbours_returned();
  out.counters.collision_checks = rm.collision_checks();
}

template <class T>
PlanResult run_fmt(Roadmap<T>& rm, const PlannerOptions&) {
  enum : uint8_t { kUnvisited, kNew, kOpen, kClosed };
  const uint32_t n = rm.size(), goal = rm.goal_id();
  PlanResult res;
  res.planner = "fmt";
  std::vector<T> g(n, Roadmap<T>::kInf);
  std::vector<uint8_t> set(n, kUnvisited);
  res.parent.assign(n, -1);
  OpenHeap<T> open;
  g[0] = T(0);
  set[0] = kOpen;
  open.push(T(0), 0);
  std::vector<uint32_t> fresh;
  uint32_t z = 0;
  while (true) {
    if (z == goal) {
      res.success = true;
      break;
    }
    ++res.counters.expansions;
    for (const auto& nz : rm.neighbours(z)) {
      const uint32_t x = nz.id;
      if (set[x] != kUnvisited) continue;
      T best = Roadmap<T>::kInf;
      int64_t y_best = -1;
      for (const auto& nx : rm.neighbours(x)) {
        if (set[nx.id] != kOpen) continue;
        const T c = g[nx.id] + nx.cost;
        if (c < best || (c == best && nx.id < y_best)) {
          best = c;
          y_best = nx.id;
        }
      }
      if (y_best < 0) continue;
      if (rm.edge_valid(static_cast<uint32_t>(y_best), x)) {
        g[x] = best;
        res.parent[x] = static_cast<int32_t>(y_best);
        set[x] = kNew;
        fresh.push_back(x);
      }
    }
    open.pop();  // z is the top
    set[z] = kClosed;
    for (uint32_t x : fresh) {
      set[x] = kOpen;
      open.push(g[x], x);
    }
    fresh.clear();
    if (open.empty()) break;
    z = open.top().id;
  }
  res.counters.rounds = res.counters.expansions;
  res.counters.max_trees_active = 1;
  res.counters.avg_trees_active = 1.0;
  collect_roadmap_counters(rm, res);
  res.owner.assign(n, -1);
  for (uint32_t i = 0; i < n; ++i)
    if (set[i] != kUnvisited) res.owner[i] = 0;
  if (res.success) extract_path(rm, res.parent, goal, res);
  return res;
}

template PlanResult run_fmt<float>(Roadmap<float>&, const PlannerOptions&);
template PlanResult run_fmt<double>(Roadmap<double>&, const PlannerOptions&);
template void extract_path<float>(const Roadmap<float>&, const std::vector<int32_t>&, uint32_t, PlanResult&);
template void extract_path<double>(const Roadmap<double>&, const std::vector<int32_t>&, uint32_t, PlanResult&);
template void collect_roadmap_counters<float>(const Roadmap<float>&, PlanResult&);
template void collect_roadmap_counters<double>(const Roadmap<double>&, PlanResult&);

}  // namespace arborist
