#include "arborist/host/fmt.hpp"

#include <algorithm>

#include "arborist/host/fmt_tree.hpp"

namespace arborist {

template <class T>
void extract_path(const Roadmap<T>& rm, const std::vector<int32_t>& parent, uint32_t goal, PlanResult& out) {
  out.path.clear();
  for (int64_t v = goal; v >= 0; v = parent[v]) {
    out.path.push_back(static_cast<uint32_t>(v));
    if (out.path.size() > rm.size()) break;  // a cycle would be a planner bug; never loop forever
  }
  std::reverse(out.path.begin(), out.path.end());
  fill_path_geometry(rm, out);
}

template <class T>
void fill_path_geometry(const Roadmap<T>& rm, PlanResult& out) {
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
  const uint32_t n = rm.size(), goal = rm.goal_id();
  PlanResult res;
  res.planner = "fmt";
  FmtTree<T> tree(n, rm.start_id());
  std::vector<uint32_t> fresh;
  while (!tree.open.empty()) {
    if (tree.open.top().id == goal) {
      res.success = true;
      break;
    }
    ++res.counters.expansions;
    tree.expand(rm, false, fresh);
  }
  res.counters.rounds = res.counters.expansions;
  res.counters.max_trees_active = 1;
  res.counters.avg_trees_active = 1.0;
  collect_roadmap_counters(rm, res);
  res.parent = tree.parent;
  res.owner.assign(n, -1);
  for (uint32_t i = 0; i < n; ++i)
    if (tree.reached(i)) res.owner[i] = 0;
  if (res.success) extract_path(rm, res.parent, goal, res);
  return res;
}

template PlanResult run_fmt<float>(Roadmap<float>&, const PlannerOptions&);
template PlanResult run_fmt<double>(Roadmap<double>&, const PlannerOptions&);
template void extract_path<float>(const Roadmap<float>&, const std::vector<int32_t>&, uint32_t, PlanResult&);
template void extract_path<double>(const Roadmap<double>&, const std::vector<int32_t>&, uint32_t, PlanResult&);
template void fill_path_geometry<float>(const Roadmap<float>&, PlanResult&);
template void fill_path_geometry<double>(const Roadmap<double>&, PlanResult&);
template void collect_roadmap_counters<float>(const Roadmap<float>&, PlanResult&);
template void collect_roadmap_counters<double>(const Roadmap<double>&, PlanResult&);

}  // namespace arborist
