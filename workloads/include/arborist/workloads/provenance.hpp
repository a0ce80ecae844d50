#pragma once
// The provenance both tools record in their results (docs/results.md, "Provenance"): content
// hashes of the input files and of the parameters, and the problem and planner parts as the
// shared flags resolved them.
#include <string>
#include <utility>
#include <vector>

#include "arborist/workloads/problem_flags.hpp"
#include "arborist/workloads/result_schema.hpp"

namespace arborist {

// "fnv1a64:" and the 16 hex digits of the 64-bit FNV-1a hash of `bytes`.
std::string text_hash(const std::string& bytes);
// text_hash of a file's bytes; InputError naming `what` and the path when it cannot be read.
std::string file_hash(const std::string& path, const std::string& what);
// text_hash of "name=value\n" for every pair, in order (a configuration's hash).
std::string params_hash(const std::vector<std::pair<std::string, std::string>>& values);

// The tool, this build's version and commit; no problem, planner or platform part yet.
results::Provenance build_provenance(const std::string& tool);
// The problem as resolved: the flags as given, the files' hashes, the start, goal, N, radius and
// edge mode in use.
results::ProblemProvenance problem_provenance(const ProblemFlags& flags, const Problem& problem);
// The planner with the workload's defaults applied (p.with_defaults), and the tool's own options.
results::PlannerProvenance planner_provenance(const PlannerFlags& p,
                                              std::vector<std::pair<std::string, std::string>> options);

}  // namespace arborist
