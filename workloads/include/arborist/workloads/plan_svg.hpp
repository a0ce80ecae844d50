#pragma once
// `--svg` of both front ends: the map, the trees (one colour per tree) and the path, since a
// plan is easier to look at than to read. A picture of a plan, not of a planner: the golden
// planners' result and the chip's result in RAM both fill a PlanPicture.
#include <cstdint>
#include <string>
#include <vector>

#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {

struct PlanPicture {
  std::string planner;                          // for the title
  const std::vector<double>* start = nullptr;   // node 0
  const std::vector<double>* goal = nullptr;    // node N + 1
  const SampleSet* samples = nullptr;           // nodes 1..N
  bool success = false;
  double path_cost = 0.0;
  std::vector<std::vector<double>> waypoints;   // the path's states, start to goal
  std::vector<int32_t> parent;                  // per node id: its parent's id, -1 none
  std::vector<int64_t> owner;                   // per node id: its tree, -1 unvisited
};

std::string plan_svg(const Workload& w, const PlanPicture& p);

}  // namespace arborist
