#pragma once
// One entry point for the golden planners, by name, in either number format.
#include <string>
#include <vector>

#include "arborist/host/plan_types.hpp"

namespace arborist {

// fmt | arborist | naive-split | bfmt | iafmt | iabfmt
const std::vector<std::string>& planner_names();

// Builds the roadmap (KD-tree) in the options' precision and runs the planner. Throws
// InputError for an unknown planner or inconsistent input.
PlanResult plan(const std::string& planner, const PlanProblem& problem, const PlannerOptions& opt);

// Options for `planner` with the named ablation applied (naive-split: no overriding, no
// hibernation, no termination check).
PlannerOptions options_for(const std::string& planner, PlannerOptions base);

}  // namespace arborist
