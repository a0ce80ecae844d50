#pragma once
// `arborist plan --svg`: a golden planner's result drawn by the shared plan picture
// (arborist/workloads/plan_svg.hpp).
#include <string>

#include "arborist/host/plan_types.hpp"
#include "arborist/workloads/plan_svg.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {

inline std::string plan_svg(const Workload& w, const PlanProblem& p, const PlanResult& r) {
  PlanPicture pic;
  pic.planner = r.planner;
  pic.start = &p.start;
  pic.goal = &p.goal;
  pic.samples = &p.samples;
  pic.success = r.success;
  pic.path_cost = r.path_cost;
  pic.waypoints = r.waypoints;
  pic.parent = r.parent;
  pic.owner.assign(r.owner.begin(), r.owner.end());
  return plan_svg(w, pic);
}

}  // namespace arborist
