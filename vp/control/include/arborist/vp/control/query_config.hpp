#pragma once
// A query's configuration as the query decoder read it from the registers at START, checked.
#include <array>
#include <cstdint>

namespace arborist::vp {

struct QueryConfig {
  uint32_t variant = 0, num_trees = 1, dims = 0, num_samples = 0;
  float radius = 0.0f;
  std::array<float, 7> start{}, goal{};
  uint64_t samples_addr = 0, map_addr = 0, map_bytes = 0;
  uint32_t map_kind = 0, map_dim[3] = {0, 0, 1};
  float map_res = 1.0f, map_origin[3] = {0, 0, 0};
  float arm_link_length = 10.0f, arm_base_x = 0.0f, arm_base_y = 0.0f;
  uint32_t edge_mode = 0;
  float edge_res = 0.0f;
  uint64_t result_addr = 0, result_bytes = 0;
  uint64_t point_spill_addr = 0, point_spill_bytes = 0;
  uint64_t heap_spill_addr = 0, heap_spill_bytes = 0;
  uint64_t counters_addr = 0, counters_bytes = 0;
  uint64_t tree_addr = 0, tree_bytes = 0;  // the trees dump (0: none)
  // PLANNER_OPTS.KD_HOST_BUILD: the host core builds the KD-tree in the buffer at HOST_KD_ADDR.
  bool kd_host_build = false;
  uint64_t host_kd_addr = 0, host_kd_bytes = 0;
  // The control layer's algorithmic switches (PLANNER_OPTS, BETA, LOOKAHEAD, ITERATIONS).
  float beta = 0.75f;
  uint32_t lookahead = 0, iterations = 0;
  uint32_t batch_samples = 0;  // BATCH_SAMPLES as written (0: NUM_SAMPLES)
  uint64_t seed = 1;           // SEED_HI:SEED_LO
  bool overriding = true, termination_check = true, heuristic = true, parents_all_trees = false;
  bool split_histogram = false;
  uint32_t hist_bins = 256;
  // HQD_CTRL: the query distributor's TTU sets (0: the instance's default) and discard switch.
  uint32_t hqd_sets = 0;
  bool hqd_discard = true;

  uint32_t nodes() const { return num_samples + 2; }  // start, samples, goal
  uint32_t batch() const { return batch_samples ? batch_samples : num_samples; }  // IAFMT/IABFMT
};

}  // namespace arborist::vp
