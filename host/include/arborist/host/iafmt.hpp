#pragma once
// Informed anytime FMT* (IAFMT*, Xu et al. 2020) and its bidirectional form IABFMT*: a first
// solution, then batches of informed samples with the roadmap (and its KD-tree) rebuilt,
// keeping the best path. See docs/planners.md.
#include "arborist/host/plan_types.hpp"

namespace arborist {

template <class T>
PlanResult run_informed_anytime(const PlanProblem& problem, const PlannerOptions& opt, bool bidirectional);

}  // namespace arborist
