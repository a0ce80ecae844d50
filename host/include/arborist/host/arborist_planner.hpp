#pragma once
// Arborist (the paper's Algorithm 1, Steps 1-4), round-synchronous. See docs/planners.md.
#include "arborist/host/plan_types.hpp"
#include "arborist/host/roadmap.hpp"

namespace arborist {

template <class T>
PlanResult run_arborist(Roadmap<T>& rm, const PlannerOptions& opt);

}  // namespace arborist
