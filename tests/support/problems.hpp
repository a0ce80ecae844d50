#pragma once
// Test support: a workload with its samples and radius, as `arborist plan` builds them.
#include <cstdlib>
#include <string>

#include "arborist/host/planners.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist::test {

struct Case {
  Workload workload;
  PlanProblem problem;
  PlannerOptions options;
};

// `samples` = 0 takes the workload's N. `map_path` empty: the embedded generator.
inline Case make_case(const std::string& name, uint64_t seed, size_t samples = 0, const std::string& map_path = "") {
  Case c;
  WorkloadOptions wo;
  wo.map_path = map_path;
  c.workload = load_workload(name, wo);
  const size_t n = samples ? samples : c.workload.spec.samples;
  c.problem.validator = c.workload.validator;
  c.problem.edge = c.workload.edge;
  c.problem.start = c.workload.start;
  c.problem.goal = c.workload.goal;
  c.problem.samples = sample_free(*c.workload.validator, n, seed);
  c.problem.radius = fmt_radius(c.workload.dims(), n, c.workload.free_volume);
  c.options.beta = c.workload.spec.beta;
  c.options.max_trees = c.workload.spec.max_tree;
  c.options.seed = seed;
  return c;
}

// The real data folder, when the build found it (ARBORIST_WORKLOAD_DATA); empty otherwise.
inline std::string data_dir() {
  const char* d = std::getenv("ARBORIST_WORKLOAD_DATA");
  return d ? d : "";
}

}  // namespace arborist::test
