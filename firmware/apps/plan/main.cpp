// plan: the firmware of a planning query. It reads the plan parameter block the VP's loader
// left at ARBORIST_PLAN_PARAMS_ADDR, programs the accelerator's control layer, starts the
// query, sleeps in WFI until the accelerator's interrupt, checks STATUS and ERROR_CODE,
// prints a summary on the UART and leaves the result where RESULT_ADDR points. With
// PLANNER_OPTS.KD_HOST_BUILD in the block's planner_opts, each interrupt that is a host-build
// request (IRQ_STATUS.HOST_BUILD) is served on the way: the core builds the KD-tree in the
// buffer at HOST_KD_ADDR and writes CTRL.KD_READY (arborist/hal/kd_host.hpp). Exit code 0:
// the query completed (path found or not); 1: the accelerator reported an error; 2: the
// parameter block is missing or of another version.
#include <stdio.h>
#include <stdlib.h>

#include "arborist/hal/accel.hpp"
#include "arborist/hal/irq.hpp"
#include "arborist/hal/kd_host.hpp"
#include "arborist/hal/trap.hpp"
#include "arborist/regmap/plan_params.hpp"

using namespace arborist::hal;
namespace rm = arborist::regmap;
using rm::Reg;

namespace {

void program(const rm::PlanParams& p) {
  accel::write(Reg::VARIANT, p.variant);
  accel::write(Reg::NUM_TREES, p.num_trees);
  accel::write(Reg::BETA, p.beta);
  accel::write(Reg::PLANNER_OPTS, p.planner_opts);
  accel::write(Reg::ITERATIONS, p.iterations);
  accel::write(Reg::BATCH_SAMPLES, p.batch_samples);
  accel::write(Reg::SEED_LO, p.seed_lo);
  accel::write(Reg::SEED_HI, p.seed_hi);
  accel::write(Reg::LOOKAHEAD, p.lookahead);
  accel::write(Reg::HQD_CTRL, p.hqd_ctrl);
  accel::write(Reg::DIMS, p.dims);
  accel::write(Reg::NUM_SAMPLES, p.num_samples);
  accel::write(Reg::RADIUS, p.radius);
  for (uint32_t d = 0; d < 7; ++d) {
    accel::write(static_cast<Reg>(rm::offset_of(Reg::START0) + 4 * d), p.start[d]);
    accel::write(static_cast<Reg>(rm::offset_of(Reg::GOAL0) + 4 * d), p.goal[d]);
  }
  accel::write(Reg::SAMPLES_ADDR, p.samples_addr);
  accel::write(Reg::MAP_ADDR, p.map_addr);
  accel::write(Reg::MAP_BYTES, p.map_bytes);
  accel::write(Reg::MAP_KIND, p.map_kind);
  accel::write(Reg::MAP_DIM0, p.map_dim[0]);
  accel::write(Reg::MAP_DIM1, p.map_dim[1]);
  accel::write(Reg::MAP_DIM2, p.map_dim[2]);
  accel::write(Reg::MAP_RES, p.map_res);
  accel::write(Reg::MAP_ORIGIN0, p.map_origin[0]);
  accel::write(Reg::MAP_ORIGIN1, p.map_origin[1]);
  accel::write(Reg::MAP_ORIGIN2, p.map_origin[2]);
  accel::write(Reg::ARM_LINK_LENGTH, p.arm_link_length);
  accel::write(Reg::ARM_BASE_X, p.arm_base_x);
  accel::write(Reg::ARM_BASE_Y, p.arm_base_y);
  accel::write(Reg::EDGE_MODE, p.edge_mode);
  accel::write(Reg::EDGE_RES, p.edge_res);
  accel::write(Reg::RESULT_ADDR, p.result_addr);
  accel::write(Reg::RESULT_BYTES, p.result_bytes);
  accel::write(Reg::POINT_SPILL_ADDR, p.point_spill_addr);
  // Flag bit 2 (tests): no spill regions, so what does not fit on chip is a capacity error.
  const bool spill = !(p.flags & 4u);
  accel::write(Reg::POINT_SPILL_BYTES, spill ? p.point_spill_bytes : 0);
  accel::write(Reg::HEAP_SPILL_ADDR, p.heap_spill_addr);
  accel::write(Reg::HEAP_SPILL_BYTES, spill ? p.heap_spill_bytes : 0);
  accel::write(Reg::COUNTERS_ADDR, p.counters_addr);
  accel::write(Reg::COUNTERS_BYTES, p.counters_bytes);
  accel::write(Reg::TREE_ADDR, p.tree_addr);
  accel::write(Reg::TREE_BYTES, p.tree_bytes);
  accel::write(Reg::HOST_KD_ADDR, p.host_kd_addr);
  accel::write(Reg::HOST_KD_BYTES, p.host_kd_bytes);
}

// A host-build request, taken: built and handed back, or (flag bit 5, tests) ABORT instead.
void serve(const rm::PlanParams& p, uint32_t& builds) {
  if (p.flags & 32u) {
    accel::write(Reg::IRQ_STATUS, rm::field::IRQ_STATUS_HOST_BUILD::mask);
    printf("plan: host build requested in state %lu: ABORT\n",
           static_cast<unsigned long>(rm::get<rm::field::STATUS_STATE>(accel::status())));
    accel::abort();
    return;
  }
  void* buf = reinterpret_cast<void*>(static_cast<uintptr_t>(p.host_kd_addr));
  if (!accel::serve_host_build(buf, p.host_kd_bytes)) printf("plan: the host-build request is malformed: ABORT\n");
  ++builds;
}

// Flag bit 3 (tests): the core computes while the query runs and the interrupt handler ends
// the loop, so the interrupt is taken in the middle of a burst of instructions.
volatile uint32_t g_irq_seen = 0;
volatile uint32_t g_spins = 0;

void handler(trap::TrapFrame& f) {
  if (trap::is_interrupt(f) && trap::code(f) == csr::IRQ_M_EXTERNAL) {
    accel::write(Reg::IRQ_ENABLE, 0);  // the line is level-sensitive: lower it, STATUS stays
    g_irq_seen = 1;
    return;
  }
  printf("plan: unexpected trap mcause=0x%08lx mepc=0x%08lx\n", static_cast<unsigned long>(f.mcause),
         static_cast<unsigned long>(f.mepc));
  exit(2);
}

}  // namespace

int main() {
  auto* p = reinterpret_cast<volatile rm::PlanParams*>(rm::ARBORIST_PLAN_PARAMS_ADDR);
  if (p->magic != rm::kPlanParamsMagic || p->version != rm::kPlanParamsVersion) {
    printf("plan: no plan parameter block at 0x%08lx\n", static_cast<unsigned long>(rm::ARBORIST_PLAN_PARAMS_ADDR));
    p->fw_status = 2;
    return 2;
  }
  if (accel::read(Reg::ID) != rm::ARBORIST_ACCEL_ID_VALUE) {
    printf("plan: no ArboristAccel\n");
    p->fw_status = 2;
    return 2;
  }
  const rm::PlanParams params = *const_cast<const rm::PlanParams*>(p);
  program(params);
  // Host build: its requests interrupt too; flag bit 6 (tests) leaves them unanswered.
  const bool host = rm::get<rm::field::PLANNER_OPTS_KD_HOST_BUILD>(params.planner_opts) && !(params.flags & 64u);
  const uint32_t irqs = rm::field::IRQ_ENABLE_DONE::mask | rm::field::IRQ_ENABLE_ERROR::mask |
                        (host ? rm::field::IRQ_ENABLE_HOST_BUILD::mask : 0u);
  uint32_t builds = 0;
  accel::write(Reg::IRQ_STATUS, 0xFFFFFFFFu);
  accel::write(Reg::IRQ_ENABLE, irqs);
  // The line wakes WFI with mstatus.MIE clear: no trap handler is needed to sleep on it.
  irq::enable_external();
  accel::write(Reg::CTRL, rm::field::CTRL_START::mask);
  if (params.flags & 2u) {  // tests: START while busy is refused with an error code, the query runs on
    accel::write(Reg::CTRL, rm::field::CTRL_START::mask);
    const uint32_t code = accel::read(Reg::ERROR_CODE);
    printf("plan: second START: %s\n", rm::to_string(static_cast<rm::ErrorCode>(code)));
    accel::write(Reg::IRQ_STATUS, rm::field::IRQ_STATUS_ERROR::mask);
  }
  uint32_t wakeups = 0;
  if (params.flags & 16u) {  // tests: ABORT after a while, in the middle of the query
    for (volatile uint32_t i = 0; i < 20000; i = i + 1) {
    }
    accel::abort();
  }
  if (params.flags & 8u) {
    trap::install(handler);
    irq::enable();
    while (!g_irq_seen) g_spins = g_spins + 1;
    irq::disable();
    printf("plan: %lu loop iterations before the interrupt\n", static_cast<unsigned long>(g_spins));
    if (host) accel::write(Reg::IRQ_ENABLE, irqs);  // the handler lowered the line: a request may be waiting
  }
  for (;;) {
    const uint32_t st = accel::status();
    if (!rm::get<rm::field::STATUS_BUSY>(st)) break;
    if (host && accel::host_build_pending()) {
      serve(params, builds);
      continue;
    }
    if (!(params.flags & 1u)) {
      irq::wfi();
      ++wakeups;
    }
  }
  accel::write(Reg::IRQ_STATUS, 0xFFFFFFFFu);
  const uint32_t st = accel::status();
  const uint32_t code = accel::read(Reg::ERROR_CODE);
  p->fw_wakeups = wakeups;
  p->fw_error = code;
  if (rm::get<rm::field::STATUS_ERROR>(st)) {
    printf("plan: error %s (register 0x%03lx)\n", rm::to_string(static_cast<rm::ErrorCode>(code)),
           static_cast<unsigned long>(rm::get<rm::field::ERROR_REG_OFFSET>(accel::read(Reg::ERROR_REG))));
    p->fw_status = 1;
    return 1;
  }
  if (builds) printf("plan: KD-trees built by the host core: %lu\n", static_cast<unsigned long>(builds));
  const uint64_t cycles = accel::read64(Reg::CYCLES_LO);
  const float cost = accel::read_f32(Reg::PATH_COST);
  const long cost_milli = static_cast<long>(cost * 1000.0f);
  if (rm::get<rm::field::STATUS_FOUND>(st))
    printf("plan: path of %lu states, cost %ld.%03ld, %lu expansions, %lu cycles\n",
           static_cast<unsigned long>(accel::read(Reg::PATH_POINTS)), cost_milli / 1000, cost_milli % 1000,
           static_cast<unsigned long>(accel::read(Reg::EXPANSIONS)), static_cast<unsigned long>(cycles));
  else
    printf("plan: no path, %lu expansions, %lu cycles\n", static_cast<unsigned long>(accel::read(Reg::EXPANSIONS)),
           static_cast<unsigned long>(cycles));
  p->fw_status = 0;
  return 0;
}
