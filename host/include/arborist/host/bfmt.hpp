#pragma once
// Bidirectional FMT* (Starek et al. 2015). See docs/planners.md.
#include "arborist/host/plan_types.hpp"
#include "arborist/host/roadmap.hpp"

namespace arborist {

template <class T>
PlanResult run_bfmt(Roadmap<T>& rm, const PlannerOptions& opt);

}  // namespace arborist
