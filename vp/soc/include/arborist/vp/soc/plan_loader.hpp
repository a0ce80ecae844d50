#pragma once
// What `arborist-vp run --workload` does around the plan firmware: lays a planning query out
// in system RAM (samples, map, result, spill regions and the parameter block of
// arborist/regmap/plan_params.hpp), and reads the result back after the run.
#include <cstdint>
#include <string>
#include <vector>

#include "arborist/regmap/plan_params.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist::vp {

class MultiBankSram;

struct PlanQuery {
  std::vector<double> start, goal;
  SampleSet samples;
  double radius = 0.0;
  EdgeMode edge;
  uint32_t flags = 0;  // PlanParams::flags
  // The control layer's program: the planner and its options (registers of the same names).
  uint32_t variant = 0, num_trees = 1, planner_opts = 0x807, iterations = 4, lookahead = 0;
  uint32_t hqd_ctrl = 1;  // HQD_CTRL: SETS 0 (the instance's), DISCARD 1 (its reset value)
  uint32_t batch_samples = 0;  // IAFMT/IABFMT: BATCH_SAMPLES (0: as many as the samples)
  uint64_t seed = 1;           // IAFMT/IABFMT: SEED, the batch sampler's
  double beta = 0.75;
  bool trees = false;  // ask for the trees dump (TREE_ADDR): each node's parent and tree
  // With PLANNER_OPTS.KD_HOST_BUILD in planner_opts: the chip's leaf bucket size, which sizes
  // the host-build buffer (HOST_KD_ADDR) for the largest node set of the query.
  uint32_t kd_bucket_size = 32;
};

struct PlanLayout {
  regmap::PlanParams params{};
  uint64_t ram_base = 0;
};

// Writes everything into RAM through the backdoor; throws InputError naming what does not fit.
PlanLayout place_plan(const Workload& w, const PlanQuery& q, MultiBankSram& ram, uint64_t ram_base);

struct PlanReadback {
  bool found = false, overflow = false;
  uint32_t points = 0;
  float cost = 0.0f;
  std::vector<uint32_t> path;
  std::vector<std::vector<float>> states;
  std::vector<uint64_t> counters;  // the counter snapshot at COUNTERS_ADDR
  std::vector<int32_t> parent;     // the trees dump, per node id (-1: none); empty when not asked for
  std::vector<int64_t> owner;      // per node id: its tree (-1: unvisited)
  uint32_t fw_status = 0, fw_error = 0;
};
PlanReadback read_plan_result(const PlanLayout& layout, const MultiBankSram& ram, size_t counters);

}  // namespace arborist::vp
