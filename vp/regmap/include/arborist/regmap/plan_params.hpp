#pragma once
// The plan parameter block: what the VP's loader leaves in system RAM at
// ARBORIST_PLAN_PARAMS_ADDR for the plan firmware (firmware/apps/plan), which copies it into
// the accelerator's registers. Freestanding (the firmware compiles it too). Float fields
// hold binary32 bit patterns, as the registers do. The firmware writes `status` back.
#include <stdint.h>

namespace arborist::regmap {

constexpr uint32_t kPlanParamsMagic = 0x4E4C5050u;  // "PPLN"
constexpr uint32_t kPlanParamsVersion = 5;

struct PlanParams {
  uint32_t magic;    // kPlanParamsMagic
  uint32_t version;  // kPlanParamsVersion
  uint32_t variant;  // Variant
  uint32_t num_trees;
  uint32_t dims;
  uint32_t num_samples;
  uint32_t radius;  // float32 bits
  uint32_t start[7], goal[7];  // float32 bits
  uint32_t samples_addr;
  uint32_t map_addr, map_bytes, map_kind, map_dim[3], map_res, map_origin[3];
  uint32_t arm_link_length, arm_base_x, arm_base_y;
  uint32_t edge_mode, edge_res;
  uint32_t result_addr, result_bytes;
  uint32_t point_spill_addr, point_spill_bytes;
  uint32_t heap_spill_addr, heap_spill_bytes;
  uint32_t counters_addr, counters_bytes;
  uint32_t tree_addr, tree_bytes;  // the trees dump (0: none)
  uint32_t beta;          // float32 bits: BETA
  uint32_t planner_opts;  // PLANNER_OPTS
  uint32_t iterations;    // ITERATIONS
  uint32_t lookahead;     // LOOKAHEAD
  uint32_t flags;  // bit 0: poll STATUS instead of sleeping in WFI (tests); bit 1: write START twice (tests START_WHILE_BUSY); bit 2: program no spill regions (tests the capacity errors); bit 3: compute until the interrupt handler runs (tests an interrupt taken mid-burst); bit 4: ABORT after a delay loop (tests ABORT mid-query); bit 5: ABORT at a host build's interrupt instead of building (tests ABORT while the chip waits); bit 6: never answer a host build (tests the run limit)
  // Written by the firmware before it exits:
  uint32_t fw_status;      // 0 done, 1 error (see fw_error), 2 bad parameter block
  uint32_t fw_error;       // ERROR_CODE at the end
  uint32_t fw_wakeups;     // interrupts taken while waiting
  // Version 3: the iterative variants' batch sampler (IAFMT/IABFMT).
  uint32_t batch_samples;  // BATCH_SAMPLES
  uint32_t seed_lo, seed_hi;  // SEED_LO, SEED_HI
  // Version 4: the host build (planner_opts' PLANNER_OPTS.KD_HOST_BUILD): its buffer.
  uint32_t host_kd_addr, host_kd_bytes;  // HOST_KD_ADDR, HOST_KD_BYTES (0: none)
  // Version 5: the query distributor's program (SETS, DISCARD).
  uint32_t hqd_ctrl;  // HQD_CTRL
};

}  // namespace arborist::regmap
