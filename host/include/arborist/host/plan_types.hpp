#pragma once
// What a planner is given and what it reports.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/validator.hpp"

namespace arborist {

enum class Precision { Float64, Float32 };
Precision parse_precision(const std::string& text);  // "float64" | "float32"
const char* to_string(Precision p);

// The roadmap's node set: id 0 is the start, ids 1..N the samples in file order, id N+1 the goal.
struct PlanProblem {
  std::shared_ptr<const StateValidator> validator;
  EdgeMode edge;
  std::vector<double> start, goal;
  SampleSet samples;
  double radius = 0.0;
};

enum class SplitMethod { Gap, Histogram };
enum class ParentSource { OwnTree, AllTrees };

struct PlannerOptions {
  Precision precision = Precision::Float64;
  uint32_t bucket_size = 32;  // KD-tree leaf bucket
  int threads = 1;
  // Arborist (Algorithm 1)
  int max_trees = 8;
  double beta = 0.75;
  SplitMethod split = SplitMethod::Gap;
  int histogram_bins = 256;  // Split Detector bins over each axis of the space
  ParentSource parents = ParentSource::OwnTree;
  bool overriding = true;        // Steps 2-3 (off: the naive-split ablation)
  bool termination_check = true; // Step 4 (off: stop when the goal is first reached)
  bool heuristic = true;         // Step 4 with the l2 heuristic (off: h = 0)
  // Informed anytime variants
  int iterations = 4;            // batches after the first solution
  uint64_t seed = 1;             // batch sampler seed
  size_t batch_samples = 0;      // 0: as many as the first batch
};

struct Counters {
  uint64_t expansions = 0, rounds = 0, neighbour_queries = 0, neighbours_returned = 0, collision_checks = 0;
  uint64_t splits = 0, overrides = 0, hibernations = 0, reactivations = 0, trees_pruned = 0;
  uint64_t max_trees_active = 0, iterations = 0;
  double avg_trees_active = 0.0;
};

struct PlanResult {
  std::string planner;
  bool success = false;
  double path_cost = 0.0;               // sum of the path's edge costs, in the planner's format
  std::vector<uint32_t> path;           // node ids, start to goal
  int path_iteration = 0;               // anytime planners: the batch whose node set `path` indexes
                                        // (0: the problem's start, samples, goal)
  std::vector<std::vector<double>> waypoints;
  Counters counters;
  double build_ms = 0.0, search_ms = 0.0;  // build: KD-tree construction (the front end adds sampling)
  // For drawing: the parent of each node (-1: none) and its owning tree (-1: unvisited).
  std::vector<int32_t> parent;
  std::vector<int16_t> owner;
  std::vector<double> cost_history;  // anytime planners: best cost after each iteration
};

}  // namespace arborist
