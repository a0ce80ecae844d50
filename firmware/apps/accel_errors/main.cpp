// accel_errors: drives the accelerator's control layer through its registers with good and
// bad configurations, one query each, and checks what the register map promises: a path on a
// small open map, "no path" (DONE, not an error) when a wall cuts the goal off, a result
// header in RAM, the counter window, and one defined ERROR_CODE (with ERROR_REG) for every
// kind of bad input. Exit code 0 when every case behaves as specified, 1 otherwise.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "arborist/hal/accel.hpp"
#include "arborist/hal/kd_host.hpp"

using namespace arborist::hal;
namespace rm = arborist::regmap;
using rm::ErrorCode;
using rm::Reg;

namespace {

constexpr uint32_t kW = 16, kH = 16, kN = 56;
uint8_t g_map[kW * kH];
float g_samples[kN * 2];
uint32_t g_result[64 + 3 * (kN + 2)] __attribute__((aligned(8)));
uint32_t g_result_chip[64 + 3 * (kN + 2)];
// The host-build buffer: room for the largest node set of the cases at bucket size 1.
uint8_t g_kd[24 * 1024] __attribute__((aligned(16)));
int g_failures = 0, g_cases = 0;

accel::Query base_query(bool wall) {
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) g_map[y * kW + x] = (wall && x == 8) ? 1 : 0;
  // Samples on a jittered lattice, all in free cells (x != 8), float-exact.
  uint32_t k = 0;
  for (uint32_t j = 0; j < 8 && k < kN; ++j)
    for (uint32_t i = 0; i < 8 && k < kN; ++i) {
      const float x = 1.25f + 1.75f * static_cast<float>(i) + 0.125f * static_cast<float>(j % 3);
      if (x >= 8.0f && x < 9.0f) continue;
      g_samples[2 * k] = x;
      g_samples[2 * k + 1] = 1.5f + 1.75f * static_cast<float>(j);
      ++k;
    }
  accel::Query q;
  q.variant = rm::Variant::FMT;
  q.num_trees = 1;
  q.num_samples = k;
  q.dims = 2;
  q.radius = 4.0f;
  q.start[0] = 0.5f;
  q.start[1] = 0.5f;
  q.goal[0] = 15.5f;
  q.goal[1] = 15.5f;
  q.samples = g_samples;
  q.map = g_map;
  q.map_bytes = sizeof g_map;
  q.map_kind = rm::MapKind::GRID2D;
  q.map_dim[0] = kW;
  q.map_dim[1] = kH;
  q.map_dim[2] = 1;
  q.result = g_result;
  q.result_bytes = sizeof g_result;
  return q;
}

uint32_t run(const accel::Query& q) {
  accel::program(q);
  accel::start();
  return accel::wait();
}

void expect(const char* name, bool ok, const char* detail = "") {
  ++g_cases;
  if (!ok) ++g_failures;
  printf("accel_errors: %-34s %s %s\n", name, ok ? "ok" : "FAILED", detail);
}

void expect_error(const char* name, const accel::Query& q, ErrorCode want, int reg = -1) {
  const uint32_t st = run(q);
  const ErrorCode got = accel::error_code();
  const uint32_t er = accel::read(Reg::ERROR_REG);
  bool ok = rm::get<rm::field::STATUS_ERROR>(st) && !rm::get<rm::field::STATUS_DONE>(st) && got == want;
  if (reg >= 0) ok = ok && rm::get<rm::field::ERROR_REG_VALID>(er) && rm::get<rm::field::ERROR_REG_OFFSET>(er) == uint32_t(reg);
  char buf[96];
  snprintf(buf, sizeof buf, "(%s, ERROR_REG 0x%03lx)", rm::to_string(got), static_cast<unsigned long>(er & 0xFFF));
  expect(name, ok, buf);
  accel::ack_irqs();
}

}  // namespace

int main() {
  if (!accel::present()) {
    printf("accel_errors: no ArboristAccel\n");
    return 1;
  }
  // A path on the open map, its header in RAM and the counter window.
  {
    const uint32_t st = run(base_query(false));
    const uint32_t points = accel::read(Reg::PATH_POINTS);
    const bool header = (g_result[0] & 1u) && g_result[1] == points && g_result[2] == accel::read(Reg::PATH_COST);
    const uint32_t* ids = g_result + rm::ARBORIST_RESULT_HEADER_BYTES / 4;
    const bool ends = points >= 2 && ids[0] == 0 && ids[points - 1] == base_query(false).num_samples + 1;
    expect("path on an open map", rm::get<rm::field::STATUS_DONE>(st) && rm::get<rm::field::STATUS_FOUND>(st) && header && ends);
    const uint32_t n = accel::read(Reg::COUNTER_COUNT);
    accel::write(Reg::COUNTER_SELECT, 0);
    const uint64_t c0 = accel::read64(Reg::COUNTER_VALUE_LO);
    accel::write(Reg::COUNTER_SELECT, n);
    const uint64_t past = accel::read64(Reg::COUNTER_VALUE_LO);
    expect("counter window", n > 10 && c0 == accel::read64(Reg::CYCLES_LO) && past == 0);
    accel::ack_irqs();
  }
  {
    const uint32_t st = run(base_query(true));
    expect("unreachable goal is 'no path'", rm::get<rm::field::STATUS_DONE>(st) && !rm::get<rm::field::STATUS_FOUND>(st) &&
                                                !rm::get<rm::field::STATUS_ERROR>(st) && accel::read(Reg::PATH_POINTS) == 0);
    accel::ack_irqs();
  }
  accel::Query q = base_query(false);
  q.num_samples = 0;
  expect_error("zero samples", q, ErrorCode::ZERO_SAMPLES, rm::offset_of(Reg::NUM_SAMPLES));
  q = base_query(false);
  q.dims = 9;
  expect_error("dims out of range", q, ErrorCode::DIMS_OUT_OF_RANGE, rm::offset_of(Reg::DIMS));
  q = base_query(false);
  q.dims = 3;
  expect_error("dims not the grid's", q, ErrorCode::DIMS_OUT_OF_RANGE, rm::offset_of(Reg::DIMS));
  q = base_query(false);
  q.samples = reinterpret_cast<const float*>(0x70000000u);
  expect_error("samples outside RAM", q, ErrorCode::ADDRESS_OUT_OF_RANGE, rm::offset_of(Reg::SAMPLES_ADDR));
  q = base_query(false);
  q.result = reinterpret_cast<void*>(0x83FFFFF0u);
  expect_error("result past the end of RAM", q, ErrorCode::ADDRESS_OUT_OF_RANGE, rm::offset_of(Reg::RESULT_ADDR));
  q = base_query(false);
  q.samples = reinterpret_cast<const float*>(reinterpret_cast<const uint8_t*>(g_samples) + 2);
  expect_error("misaligned samples", q, ErrorCode::ADDRESS_MISALIGNED, rm::offset_of(Reg::SAMPLES_ADDR));
  q = base_query(false);
  q.radius = NAN;
  expect_error("NaN radius", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::RADIUS));
  q = base_query(false);
  q.map_kind = rm::MapKind::NONE;
  expect_error("no map kind", q, ErrorCode::BAD_MAP, rm::offset_of(Reg::MAP_KIND));
  q = base_query(false);
  q.map_bytes = 10;
  expect_error("map smaller than its cells", q, ErrorCode::BAD_MAP, rm::offset_of(Reg::MAP_BYTES));
  q = base_query(false);
  q.variant = static_cast<rm::Variant>(7);
  expect_error("unknown variant", q, ErrorCode::BAD_VARIANT, rm::offset_of(Reg::VARIANT));
  // Reserved bits (outside a register's fields) are refused, never masked off.
  q = base_query(false);
  q.variant = static_cast<rm::Variant>(8);  // masked to 3 bits it would be FMT
  expect_error("variant with a reserved bit", q, ErrorCode::BAD_VARIANT, rm::offset_of(Reg::VARIANT));
  q = base_query(false);
  q.dims = 0x12;  // masked to 4 bits it would be 2
  expect_error("dims with a reserved bit", q, ErrorCode::DIMS_OUT_OF_RANGE, rm::offset_of(Reg::DIMS));
  q = base_query(false);
  q.planner_opts |= 1u << 31;
  expect_error("planner option reserved bit", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::PLANNER_OPTS));
  // The control layer's registers: each bad value is refused naming its register.
  const auto arborist_query = [] {
    accel::Query a = base_query(false);
    a.variant = rm::Variant::ARBORIST;
    a.num_trees = 2;
    return a;
  };
  q = arborist_query();
  q.beta = 0.0f;
  expect_error("beta zero", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::BETA));
  q = arborist_query();
  q.beta = NAN;
  expect_error("beta NaN", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::BETA));
  q = arborist_query();
  q.num_trees = 0;
  expect_error("no trees", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::NUM_TREES));
  q = arborist_query();
  q.num_trees = 0x101;  // masked to 8 bits it would be 1 tree
  expect_error("tree count with a reserved bit", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::NUM_TREES));
  q = arborist_query();
  q.num_trees = rm::get<rm::field::CAPS_MAX_TREES>(accel::read(Reg::CAPS)) + 1;
  expect_error("more trees than Tree Units", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::NUM_TREES));
  q = arborist_query();
  q.planner_opts = rm::set<rm::field::PLANNER_OPTS_SPLIT_HISTOGRAM>(q.planner_opts, 1u);
  q.planner_opts = rm::set<rm::field::PLANNER_OPTS_HIST_BINS_LOG2>(q.planner_opts, 15u);
  expect_error("more bins than the Split Detector", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::PLANNER_OPTS));
  q = base_query(false);
  q.lookahead = rm::get<rm::field::CAPS_MAX_LOOKAHEAD>(accel::read(Reg::CAPS)) + 1;
  expect_error("look-ahead beyond the reorder buffer", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::LOOKAHEAD));
  q = base_query(false);
  q.variant = rm::Variant::ARBORIST_EXACT;  // commits through the reorder buffers: L >= 1
  q.lookahead = 0;
  expect_error("exact mode without look-ahead", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::LOOKAHEAD));
  // The iterative variants: no iterations, a batch that cannot fit, and good queries.
  const rm::Variant kIterative[] = {rm::Variant::IAFMT, rm::Variant::IABFMT};
  for (rm::Variant v : kIterative) {
    q = base_query(false);
    q.variant = v;
    q.iterations = 0;
    expect_error(v == rm::Variant::IAFMT ? "iafmt without iterations" : "iabfmt without iterations", q,
                 ErrorCode::BAD_CONFIG, rm::offset_of(Reg::ITERATIONS));
  }
  q = base_query(false);
  q.variant = rm::Variant::IAFMT;
  q.batch_samples = accel::read(Reg::POINT_MEM_BYTES) / 8;  // with start and goal: beyond Point Memory, no spill
  expect_error("batch beyond Point Memory", q, ErrorCode::CAPACITY_POINT_MEMORY, rm::offset_of(Reg::BATCH_SAMPLES));
  q = base_query(false);
  q.variant = rm::Variant::IABFMT;
  q.batch_samples = accel::read(Reg::POINT_MEM_BYTES) / 8 - 2;  // fits Point Memory, not two state tables
  expect_error("batch beyond two state tables", q, ErrorCode::CAPACITY_STATE_TABLE, rm::offset_of(Reg::BATCH_SAMPLES));
  q = base_query(false);
  q.hqd_ctrl = rm::make<rm::field::HQD_CTRL_SETS>(8);  // the default instance has no query distributor
  expect_error("query-distributor sets without one", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::HQD_CTRL));
  for (rm::Variant v : kIterative) {
    q = base_query(false);
    q.variant = v;
    q.iterations = 3;
    q.batch_samples = 40;
    q.seed = 0x100000007ull;
    const uint32_t st = run(q);
    const uint32_t it = accel::read(Reg::PATH_ITERATION), done = accel::read(Reg::ITERATIONS_DONE);
    const bool found = rm::get<rm::field::STATUS_DONE>(st) && rm::get<rm::field::STATUS_FOUND>(st);
    const bool header = (g_result[0] & 1u) && g_result[2] == accel::read(Reg::PATH_COST) && g_result[3] == it;
    char buf[64];
    snprintf(buf, sizeof buf, "(iterations %lu, path from %lu)", static_cast<unsigned long>(done),
             static_cast<unsigned long>(it));
    expect(v == rm::Variant::IAFMT ? "iafmt iterates to a path" : "iabfmt iterates to a path",
           found && header && done >= 1 && done <= 4 && it < done, buf);
    accel::ack_irqs();
  }
  {
    q = base_query(false);
    q.variant = rm::Variant::BFMT;
    const uint32_t st = run(q);
    const bool found = rm::get<rm::field::STATUS_DONE>(st) && rm::get<rm::field::STATUS_FOUND>(st);
    expect("bfmt finds the path on two trees", found && accel::read(Reg::MAX_TREES_ACTIVE) == 2);
    accel::ack_irqs();
  }
  {
    const uint32_t st = run(arborist_query());
    expect("arborist finds the path", rm::get<rm::field::STATUS_DONE>(st) && rm::get<rm::field::STATUS_FOUND>(st) &&
                                          accel::read(Reg::MAX_TREES_ACTIVE) >= 1);
    accel::ack_irqs();
  }
  q = base_query(false);
  q.result_bytes = 4;
  expect_error("result smaller than its header", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::RESULT_BYTES));
  q = base_query(true);
  q.start[0] = 8.5f;
  expect_error("start in an obstacle", q, ErrorCode::START_INVALID);
  q = base_query(false);
  q.goal[1] = 16.5f;
  expect_error("goal outside the map", q, ErrorCode::GOAL_INVALID);
  q = base_query(false);
  g_samples[7] = NAN;
  expect_error("NaN sample", q, ErrorCode::BAD_SAMPLE, rm::offset_of(Reg::SAMPLES_ADDR));
  q = base_query(false);
  g_samples[10] = static_cast<float>(kW);  // x = W: outside [0, W)
  expect_error("sample outside the map", q, ErrorCode::BAD_SAMPLE, rm::offset_of(Reg::SAMPLES_ADDR));
  q = base_query(false);
  q.num_samples = accel::read(Reg::POINT_MEM_BYTES) / 8;  // with start and goal: two records too many, no spill region
  expect_error("points beyond Point Memory", q, ErrorCode::CAPACITY_POINT_MEMORY, rm::offset_of(Reg::POINT_SPILL_BYTES));
  q = base_query(false);
  q.result_bytes = rm::ARBORIST_RESULT_HEADER_BYTES;
  expect_error("path larger than the result", q, ErrorCode::RESULT_OVERFLOW, rm::offset_of(Reg::RESULT_BYTES));
  expect("header written on overflow", (g_result[0] & 3u) == 3u && g_result[1] > 0);
  // START while busy: refused with its code, the running query still completes.
  {
    accel::program(base_query(false));
    accel::start();
    accel::start();
    const ErrorCode during = accel::error_code();
    const uint32_t st = accel::wait();
    expect("start while busy", during == ErrorCode::START_WHILE_BUSY && rm::get<rm::field::STATUS_DONE>(st) &&
                                   rm::get<rm::field::STATUS_FOUND>(st) &&
                                   accel::cmd_error() == ErrorCode::START_WHILE_BUSY);
    accel::ack_irqs();
  }
  // ABORT: the running query ends with ABORTED (an error), the next one runs normally.
  {
    accel::program(base_query(false));
    accel::start();
    accel::abort();
    const uint32_t st = accel::wait();
    expect("abort", rm::get<rm::field::STATUS_ERROR>(st) && !rm::get<rm::field::STATUS_DONE>(st) &&
                        accel::error_code() == ErrorCode::ABORTED);
    accel::ack_irqs();
  }
  // A configuration write while BUSY is dropped.
  {
    accel::program(base_query(false));
    accel::start();
    accel::write(Reg::NUM_SAMPLES, 3);
    const uint32_t during = accel::read(Reg::NUM_SAMPLES);
    accel::wait();
    expect("config frozen while busy", during == base_query(false).num_samples);
    accel::ack_irqs();
  }
  // The host build (PLANNER_OPTS.KD_HOST_BUILD): the core builds the KD-tree, the plan is the
  // constructor's; its buffer's errors; CTRL.KD_READY out of turn; ABORT while the chip waits; a
  // tree image that is not the request's.
  const auto host_query = [](accel::Query h) {
    h.planner_opts = rm::set<rm::field::PLANNER_OPTS_KD_HOST_BUILD>(h.planner_opts, 1u);
    h.host_kd = g_kd;
    h.host_kd_bytes = sizeof g_kd;
    return h;
  };
  const auto run_host = [](const accel::Query& h) {
    accel::program(h);
    accel::start();
    return accel::wait_serving(g_kd, sizeof g_kd);
  };
  const rm::Variant kHostVariants[] = {rm::Variant::FMT, rm::Variant::BFMT, rm::Variant::IAFMT, rm::Variant::IABFMT};
  for (rm::Variant v : kHostVariants) {
    q = base_query(false);
    q.variant = v;
    q.iterations = 3;
    q.batch_samples = 40;
    const uint32_t st_chip = run(q);
    const uint32_t cost = accel::read(Reg::PATH_COST), points = accel::read(Reg::PATH_POINTS);
    const uint32_t exp = accel::read(Reg::EXPANSIONS), it = accel::read(Reg::ITERATIONS_DONE);
    const uint64_t build_chip = accel::read64(Reg::BUILD_CYCLES_LO), search_chip = accel::read64(Reg::SEARCH_CYCLES_LO);
    memcpy(g_result_chip, g_result, sizeof g_result);
    accel::ack_irqs();
    const uint32_t st = run_host(host_query(q));
    const uint64_t build = accel::read64(Reg::BUILD_CYCLES_LO), search = accel::read64(Reg::SEARCH_CYCLES_LO);
    const bool same = rm::get<rm::field::STATUS_FOUND>(st_chip) && rm::get<rm::field::STATUS_DONE>(st) &&
                      rm::get<rm::field::STATUS_FOUND>(st) && accel::read(Reg::PATH_COST) == cost &&
                      accel::read(Reg::PATH_POINTS) == points && accel::read(Reg::EXPANSIONS) == exp &&
                      accel::read(Reg::ITERATIONS_DONE) == it &&
                      memcmp(g_result, g_result_chip, 16 + 12 * points) == 0;
    char buf[96];
    snprintf(buf, sizeof buf, "(BUILD %lu cycles, on chip %lu; SEARCH %lu, %lu)", static_cast<unsigned long>(build),
             static_cast<unsigned long>(build_chip), static_cast<unsigned long>(search),
             static_cast<unsigned long>(search_chip));
    const char* names[] = {"host build: fmt as on chip", "", "host build: bfmt as on chip", "host build: iafmt as on chip",
                           "host build: iabfmt as on chip"};
    expect(names[static_cast<uint32_t>(v)], same && build > build_chip, buf);
    accel::ack_irqs();
  }
  q = host_query(base_query(false));
  q.host_kd = nullptr;
  expect_error("host build without a buffer", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::HOST_KD_ADDR));
  q = host_query(base_query(false));
  q.host_kd_bytes = 256;
  expect_error("host-build buffer too small", q, ErrorCode::BAD_CONFIG, rm::offset_of(Reg::HOST_KD_BYTES));
  q = host_query(base_query(false));
  q.host_kd = g_kd + 4;
  q.host_kd_bytes = sizeof g_kd - 16;
  expect_error("misaligned host-build buffer", q, ErrorCode::ADDRESS_MISALIGNED, rm::offset_of(Reg::HOST_KD_ADDR));
  q = host_query(base_query(false));
  q.host_kd = reinterpret_cast<void*>(0x70000000u);
  expect_error("host-build buffer outside RAM", q, ErrorCode::ADDRESS_OUT_OF_RANGE, rm::offset_of(Reg::HOST_KD_ADDR));
  // KD_READY while idle: refused in CMD_ERROR; the last query's ERROR_CODE and ERROR_REG (the
  // buffer outside RAM above) stay.
  {
    const uint32_t code_before = accel::read(Reg::ERROR_CODE), reg_before = accel::read(Reg::ERROR_REG);
    const bool clean = accel::cmd_error() == ErrorCode::NONE;
    accel::write(Reg::CTRL, rm::make<rm::field::CTRL_KD_READY>(1));
    const bool flagged = (accel::read(Reg::IRQ_STATUS) & rm::field::IRQ_STATUS_ERROR::mask) != 0;
    expect("kd ready while idle",
           accel::cmd_error() == ErrorCode::HOST_BUILD_UNEXPECTED && clean && flagged && !accel::busy() &&
               code_before == static_cast<uint32_t>(ErrorCode::ADDRESS_OUT_OF_RANGE) &&
               accel::read(Reg::ERROR_CODE) == code_before && accel::read(Reg::ERROR_REG) == reg_before);
    accel::ack_irqs();
  }
  {
    accel::program(base_query(false));
    accel::start();
    const bool cleared = accel::cmd_error() == ErrorCode::NONE;  // START clears it
    accel::write(Reg::CTRL, rm::make<rm::field::CTRL_KD_READY>(1));
    const uint32_t st = accel::wait();
    expect("kd ready while not waiting",
           rm::get<rm::field::STATUS_DONE>(st) && rm::get<rm::field::STATUS_FOUND>(st) && cleared &&
               accel::cmd_error() == ErrorCode::HOST_BUILD_UNEXPECTED &&
               accel::error_code() == ErrorCode::HOST_BUILD_UNEXPECTED &&
               rm::get<rm::field::ERROR_REG_OFFSET>(accel::read(Reg::ERROR_REG)) == rm::offset_of(Reg::CTRL));
    accel::ack_irqs();
  }
  {
    accel::program(host_query(base_query(false)));
    accel::start();
    while (!accel::host_build_pending() && accel::busy()) {
    }
    const uint32_t state = accel::read_field<rm::field::STATUS_STATE>();
    const bool header = reinterpret_cast<const uint32_t*>(g_kd)[0] == rm::kd::kRequestMagic;
    accel::abort();
    const uint32_t st = accel::wait();
    expect("abort while the chip waits", state == static_cast<uint32_t>(rm::State::HOST_BUILD) && header &&
                                             rm::get<rm::field::STATUS_ERROR>(st) &&
                                             accel::error_code() == ErrorCode::ABORTED);
    accel::ack_irqs();
  }
  {
    accel::program(host_query(base_query(false)));
    accel::start();
    while (!accel::host_build_pending() && accel::busy()) {
    }
    accel::write(Reg::IRQ_STATUS, rm::field::IRQ_STATUS_HOST_BUILD::mask);
    rm::kd::HostRequest r;
    memcpy(&r, g_kd, sizeof r);
    kd::build(g_kd, sizeof g_kd);
    g_kd[r.tree_offset + 16] ^= 1;  // TreeHeader.nodes
    accel::write(Reg::CTRL, rm::make<rm::field::CTRL_KD_READY>(1));
    const uint32_t st = accel::wait();
    const uint32_t er = accel::read(Reg::ERROR_REG);
    expect("host tree not the request's", rm::get<rm::field::STATUS_ERROR>(st) &&
                                              accel::error_code() == ErrorCode::HOST_BUILD_INVALID &&
                                              rm::get<rm::field::ERROR_REG_OFFSET>(er) == rm::offset_of(Reg::HOST_KD_ADDR));
    accel::ack_irqs();
  }
  // After all the errors, a good query still runs.
  {
    const uint32_t st = run(base_query(false));
    expect("recovers after errors", rm::get<rm::field::STATUS_DONE>(st) && rm::get<rm::field::STATUS_FOUND>(st) &&
                                        accel::error_code() == ErrorCode::NONE);
    accel::ack_irqs();
  }
  printf("accel_errors: %d of %d cases as specified\n", g_cases - g_failures, g_cases);
  return g_failures == 0 ? 0 : 1;
}
