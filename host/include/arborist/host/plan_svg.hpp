#pragma once
// `arborist plan --svg`: the map, the trees (one colour per tree) and the path, since a plan
// is easier to look at than to read.
#include <string>

#include "arborist/host/plan_types.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {

std::string plan_svg(const Workload& w, const PlanProblem& p, const PlanResult& r);

}  // namespace arborist
