#include "arborist/host/result_json.hpp"

#include "arborist/workloads/result_schema.hpp"

namespace arborist {

std::string result_json(const PlanResult& r, const RunInfo& info) {
  results::PlanRecord o;
  o.success = r.success;
  if (r.success) o.path_cost = r.path_cost;
  o.path.assign(r.path.begin(), r.path.end());
  o.path_iteration = r.path_iteration;
  o.waypoints = r.waypoints;
  const Counters& c = r.counters;
  o.counters = {c.expansions, c.rounds, c.neighbour_queries, c.neighbours_returned, c.collision_checks, c.splits,
                c.overrides, c.hibernations, c.reactivations, c.trees_pruned, c.max_trees_active, c.iterations,
                c.avg_trees_active};
  o.planner = r.planner;
  o.workload = info.workload;
  o.map = info.source;
  o.precision = info.precision;
  o.rounded_to_float32 = {info.rounded.samples, info.rounded.start, info.rounded.goal};
  o.edge_check = info.edge_check;
  o.seed = info.seed;
  o.samples = info.samples;
  o.radius = info.radius;
  o.cost_history = r.cost_history;
  if (const PlanResult* f = info.fmt_reference) {
    o.fmt_reference = results::FmtReference{f->success, std::nullopt, f->counters.expansions};
    if (f->success) o.fmt_reference->path_cost = f->path_cost;
  }
  o.timing_ms = {info.sampling_ms, r.build_ms, info.sampling_ms + r.build_ms, r.search_ms};
  o.provenance = info.provenance;
  return results::to_text(o);
}

}  // namespace arborist
