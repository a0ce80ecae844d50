#pragma once
// The paper's five workloads (Table "Evaluation Settings") and how each is loaded: from a
// real file given with --map, or from the project's embedded generator.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "arborist/workloads/validator.hpp"

namespace arborist {

struct WorkloadSpec {
  std::string name;
  int dims;
  size_t samples;  // N
  double beta;     // split aggressiveness
  int max_tree;    // MAX_TREE
  int lookahead;   // LPE depth L
  std::string summary;
};

const std::vector<WorkloadSpec>& workload_specs();
const WorkloadSpec& find_workload_spec(const std::string& name);  // throws InputError

struct WorkloadOptions {
  std::string map_path;   // empty: the embedded generator
  std::string cfg_path;   // arms: start/goal configurations (default: <map>_cfgs.txt beside the map)
  int scenario = -1;      // Moving AI .scen line / arm test index (default: see docs/workloads.md)
  uint64_t map_seed = 1;  // seed of the embedded generator
};

struct Workload {
  WorkloadSpec spec;
  std::string source;  // where the map came from
  std::shared_ptr<const StateValidator> validator;
  std::vector<double> start, goal;  // float-representable
  double free_volume = 0.0;         // mu(X_free) for r_n
  EdgeMode edge;                    // the default edge mode

  int dims() const { return spec.dims; }
};

Workload load_workload(const std::string& name, const WorkloadOptions& opt);

// Builders, one per map kind (each in its own source file).
Workload make_grid_workload(const WorkloadSpec& spec, const WorkloadOptions& opt);
Workload make_voxel_workload(const WorkloadSpec& spec, const WorkloadOptions& opt);
Workload make_arm_workload(const WorkloadSpec& spec, const WorkloadOptions& opt);

// Rounds a point to float32 (unless round_to_float32 is false: the point is used exactly as
// given) and checks it against the workload (start/goal given by the user or read from a
// file): throws InputError naming `what` if it lies outside or in an obstacle.
std::vector<double> checked_point(const StateValidator& v, std::vector<double> p, const std::string& what,
                                  bool round_to_float32 = true);

// Where a builder's start and goal came from, as a refusal names them (checked_point's `what`):
// "start", or the file, line and entry they were read from.
struct EndpointSource {
  std::string start = "start", goal = "goal";
};

// The last step of every builder: checks start and goal against the validator and attaches it.
void attach(Workload& w, std::shared_ptr<const StateValidator> v, const std::vector<double>& start,
            const std::vector<double>& goal, EdgeMode edge = EdgeMode{}, const EndpointSource& from = {});

}  // namespace arborist
