// longrun: many queries back to back on one chip. It generates its workloads in RAM (2D grids
// of three sizes with seeded obstacles and samples, a 16^3 voxel grid, and 5-D and 7-D arms over
// a 64 x 64 map), runs kConfigs configurations of them (FMT, ARBORIST with several tree counts,
// betas, planner options, look-ahead depths and edge checks, and BFMT on chips with two Tree
// Units, FMT on the others) in an interleaved order, and checks every result
// against the first run of its configuration: found, path points, cost bits, expansions, the
// path's node ids, the accelerator cycles and the counter snapshot (a chip that kept state from
// an earlier query, warm caches, a ring position or counts carried over, would differ); the
// summary gives the largest
// cycle difference and how many runs were not exact. The result buffer alternates between two
// places and is poisoned before each query. Exit code 0 when every query matched, 1 otherwise.
//
// g_longrun_args (patched in the ELF by tests/vp/longrun/longrun_args.sh): the query count, and
// a configuration to run alone (0xFFFFFFFF: all), whose signature a fresh chip must repeat.
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "arborist/hal/accel.hpp"
#include "arborist/hal/irq.hpp"

using namespace arborist::hal;
namespace rm = arborist::regmap;
using rm::Reg;

extern "C" {
// magic, queries, only configuration (0xFFFFFFFF: all), print every query (1) or not (0).
__attribute__((used, aligned(16))) volatile uint32_t g_longrun_args[4] = {0x4C4F4E47u, 200u, 0xFFFFFFFFu, 0u};
}

namespace {

constexpr uint32_t kConfigs = 24;
constexpr uint32_t kMaxCells = 64 * 64;
constexpr uint32_t kMaxSamples = 160;
constexpr uint32_t kMaxDims = 7;
constexpr uint32_t kResultWords = 4 + (kMaxSamples + 2) * (1 + kMaxDims);

uint8_t g_map[kMaxCells];
float g_samples[kMaxSamples * kMaxDims];
uint32_t g_result[2][kResultWords] __attribute__((aligned(8)));
// The counter snapshot the DMA writes at the end of each query (COUNTERS_ADDR).
constexpr uint32_t kMaxCounters = 4096;
uint64_t g_counters[kMaxCounters];

struct Signature {
  uint32_t runs = 0;
  uint32_t status = 0;  // DONE | FOUND | ERROR bits
  uint32_t points = 0, cost_bits = 0, expansions = 0, path_hash = 0;
  uint32_t counters = 0, counter_hash = 0;  // COUNTER_COUNT and the snapshot's hash
  uint64_t cycles = 0;
};
Signature g_first[kConfigs];

uint32_t xorshift(uint32_t& s) {
  s ^= s << 13;
  s ^= s >> 17;
  s ^= s << 5;
  return s;
}

// The caps of this chip: a configuration asks for at most what it has.
uint32_t g_max_trees = 1, g_max_lookahead = 0;

// A 2D grid of side W (16, 24 or 32), ~12% blocked in 2 x 2 blocks, the corners kept free;
// N samples on a 1/64-cell lattice in free cells.
void make_grid(accel::Query& q, uint32_t w, uint32_t n, uint32_t seed) {
  uint32_t s = seed * 2654435761u + 1u;
  memset(g_map, 0, w * w);
  for (uint32_t k = 0; k < w * w / 32; ++k) {
    const uint32_t x = xorshift(s) % (w - 1), y = xorshift(s) % (w - 1);
    if ((x < 3 && y < 3) || (x + 4 > w && y + 4 > w)) continue;
    for (uint32_t dy = 0; dy < 2; ++dy)
      for (uint32_t dx = 0; dx < 2; ++dx) g_map[(y + dy) * w + x + dx] = 1;
  }
  uint32_t k = 0;
  while (k < n) {
    const uint32_t fx = xorshift(s) % (w * 64), fy = xorshift(s) % (w * 64);
    if (g_map[(fy / 64) * w + fx / 64]) continue;
    g_samples[2 * k] = (static_cast<float>(fx) + 0.5f) / 64.0f;
    g_samples[2 * k + 1] = (static_cast<float>(fy) + 0.5f) / 64.0f;
    ++k;
  }
  q.dims = 2;
  q.num_samples = n;
  q.map_kind = rm::MapKind::GRID2D;
  q.map_dim[0] = w;
  q.map_dim[1] = w;
  q.map_dim[2] = 1;
  q.map_bytes = w * w;
  q.start[0] = q.start[1] = 0.5f;
  q.goal[0] = q.goal[1] = static_cast<float>(w) - 0.5f;
  q.radius = 3.0f + static_cast<float>(w) / 16.0f;
}

// A D-link arm (D = 5: links of 5 cells; D = 7: links of 4) at the centre of a free 64 x 64 map
// with one 4 x 4 block in reach; start straight up, goal straight down; N samples of joint
// angles in [0, 6.283).
void make_arm(accel::Query& q, uint32_t dims, uint32_t n, uint32_t seed) {
  uint32_t s = seed * 2654435761u + 7u;
  memset(g_map, 0, kMaxCells);
  for (uint32_t y = 30; y < 34; ++y)
    for (uint32_t x = 44; x < 48; ++x) g_map[y * 64 + x] = 1;
  for (uint32_t k = 0; k < n * dims; ++k) g_samples[k] = static_cast<float>(xorshift(s) % 6283u) / 1000.0f;
  q.dims = dims;
  q.num_samples = n;
  q.map_kind = rm::MapKind::ARM;
  q.map_dim[0] = 64;
  q.map_dim[1] = 64;
  q.map_dim[2] = 1;
  q.map_bytes = kMaxCells;
  q.arm_link_length = dims == 7 ? 4.0f : 5.0f;
  q.arm_base[0] = 32.0f;
  q.arm_base[1] = 32.0f;
  for (uint32_t d = 0; d < dims; ++d) {
    q.start[d] = 1.5707964f;
    q.goal[d] = 4.712389f;
  }
  q.radius = dims == 7 ? 6.0f : 4.0f;
  q.edge_res = dims == 7 ? 0.05f : 0.0f;  // 7-D: a coarser joint step; 5-D: the checker's default
}

// A 16 x 16 x 16 voxel grid (unit voxels from the origin), ~6% blocked in 2 x 2 x 2 blocks,
// the corners kept free; N samples on a 1/64-voxel lattice in free voxels.
void make_voxels(accel::Query& q, uint32_t n, uint32_t seed) {
  constexpr uint32_t w = 16;
  uint32_t s = seed * 2654435761u + 3u;
  memset(g_map, 0, w * w * w);
  for (uint32_t k = 0; k < 32; ++k) {
    const uint32_t x = xorshift(s) % (w - 1), y = xorshift(s) % (w - 1), z = xorshift(s) % (w - 1);
    if ((x < 3 && y < 3 && z < 3) || (x + 4 > w && y + 4 > w && z + 4 > w)) continue;
    for (uint32_t dz = 0; dz < 2; ++dz)
      for (uint32_t dy = 0; dy < 2; ++dy)
        for (uint32_t dx = 0; dx < 2; ++dx) g_map[((z + dz) * w + y + dy) * w + x + dx] = 1;
  }
  uint32_t k = 0;
  while (k < n) {
    uint32_t f[3];
    for (uint32_t& v : f) v = xorshift(s) % (w * 64);
    if (g_map[((f[2] / 64) * w + f[1] / 64) * w + f[0] / 64]) continue;
    for (uint32_t d = 0; d < 3; ++d) g_samples[3 * k + d] = (static_cast<float>(f[d]) + 0.5f) / 64.0f;
    ++k;
  }
  q.dims = 3;
  q.num_samples = n;
  q.map_kind = rm::MapKind::VOXEL3D;
  q.map_dim[0] = q.map_dim[1] = q.map_dim[2] = w;
  q.map_bytes = w * w * w;
  q.map_res = 1.0f;
  for (uint32_t d = 0; d < 3; ++d) {
    q.map_origin[d] = 0.0f;
    q.start[d] = 0.5f;
    q.goal[d] = static_cast<float>(w) - 0.5f;
  }
  q.radius = 5.0f;
}

// The buffers every query reads and writes, and its seed (the configuration's number).
accel::Query with_buffers(accel::Query q, uint32_t c, uint32_t slot) {
  q.samples = g_samples;
  q.map = g_map;
  q.result = g_result[slot];
  q.result_bytes = sizeof g_result[slot];
  q.seed = c;
  return q;
}

// Configuration c: the workload, the planner and the chip's per-query settings.
// 0..15: FMT (even) and ARBORIST (odd) on grids and 5-D arms; 16..23: BFMT on grids, a 5-D arm
// and voxels, and FMT, ARBORIST and BFMT on voxels and 7-D arms.
accel::Query make_query(uint32_t c, uint32_t slot) {
  accel::Query q;
  if (c >= 16) {
    static const rm::Variant kVariant[8] = {rm::Variant::BFMT, rm::Variant::BFMT,     rm::Variant::BFMT,
                                            rm::Variant::FMT,  rm::Variant::ARBORIST, rm::Variant::BFMT,
                                            rm::Variant::FMT,  rm::Variant::BFMT};
    const uint32_t k = c - 16;
    if (k < 2) {
      make_grid(q, 16, 72 + 16 * k, c + 1);
      if (k == 1) {
        q.edge_mode = rm::EdgeMode::DISCRETE;
        q.edge_res = 0.25f;
      }
    } else if (k == 2) {
      make_arm(q, 5, 50, c);
    } else if (k < 6) {
      make_voxels(q, 90 + 10 * (k - 3), c);
    } else {
      make_arm(q, 7, 32, c);
    }
    q.variant = kVariant[k];
    q.num_trees = 1;
    if (q.variant == rm::Variant::ARBORIST) q.num_trees = g_max_trees < 3 ? g_max_trees : 3;
    // BFMT runs its two trees on two Tree Units: a chip with one runs FMT instead.
    if (q.variant == rm::Variant::BFMT && g_max_trees < 2) q.variant = rm::Variant::FMT;
    q.lookahead = 0;
    return with_buffers(q, c, slot);
  }
  if (c % 8 == 7) {
    make_arm(q, 5, 60 + 20 * (c / 8), c);
  } else {
    static const uint32_t kSide[3] = {16, 24, 32};
    const uint32_t w = kSide[c % 3];
    make_grid(q, w, 40 + w * 2 + (c % 2) * 16, c + 1);
    if (c % 5 == 3) {
      q.edge_mode = rm::EdgeMode::DISCRETE;
      q.edge_res = 0.25f;
    }
  }
  static const float kBeta[3] = {0.5f, 0.75f, 1.0f};
  if (c % 2 == 1) {
    q.variant = rm::Variant::ARBORIST;
    const uint32_t trees = 2 + (c / 2) % 3;
    q.num_trees = trees < g_max_trees ? trees : g_max_trees;
    q.beta = kBeta[c % 3];
    if (c % 4 == 1) {
      q.planner_opts = rm::set<rm::field::PLANNER_OPTS_SPLIT_HISTOGRAM>(q.planner_opts, 1u);
      q.planner_opts = rm::set<rm::field::PLANNER_OPTS_HIST_BINS_LOG2>(q.planner_opts, 5u);
    }
    if (c % 6 == 5) q.planner_opts = rm::set<rm::field::PLANNER_OPTS_PARENTS_ALL_TREES>(q.planner_opts, 1u);
  } else {
    q.variant = rm::Variant::FMT;
    q.num_trees = 1;
  }
  const uint32_t la = (c / 3) % 3 == 0 ? 0 : (c / 3) % 3 == 1 ? 1 : g_max_lookahead;
  q.lookahead = la < g_max_lookahead ? la : g_max_lookahead;
  return with_buffers(q, c, slot);
}

uint32_t fnv(const uint32_t* w, uint32_t n) {
  uint32_t h = 2166136261u;
  for (uint32_t i = 0; i < n; ++i) {
    h = (h ^ w[i]) * 16777619u;
  }
  return h;
}

Signature run(uint32_t c, uint32_t slot) {
  const accel::Query q = make_query(c, slot);
  memset(g_result[slot], 0xA5, sizeof g_result[slot]);
  accel::program(q);
  memset(g_counters, 0xA5, sizeof g_counters);
  accel::write(Reg::COUNTERS_ADDR, accel::address(g_counters));
  accel::write(Reg::COUNTERS_BYTES, sizeof g_counters);
  accel::start();
  // Asleep until the accelerator's interrupt: no core traffic competes with the query's.
  while (accel::busy()) irq::wfi();
  const uint32_t st = accel::wait();
  Signature s;
  s.status = st & (rm::field::STATUS_DONE::mask | rm::field::STATUS_FOUND::mask | rm::field::STATUS_ERROR::mask);
  s.points = accel::read(Reg::PATH_POINTS);
  s.cost_bits = accel::read(Reg::PATH_COST);
  s.expansions = accel::read(Reg::EXPANSIONS);
  s.cycles = accel::read64(Reg::CYCLES_LO);
  // The header and the path's node ids as the accelerator wrote them.
  const uint32_t ids = s.points <= kMaxSamples + 2 ? s.points : 0;
  s.path_hash = fnv(g_result[slot], rm::ARBORIST_RESULT_HEADER_BYTES / 4 + ids);
  s.counters = accel::read(Reg::COUNTER_COUNT);
  const uint32_t words = 2 * (s.counters < kMaxCounters ? s.counters : kMaxCounters);
  s.counter_hash = fnv(reinterpret_cast<const uint32_t*>(g_counters), words);
  accel::ack_irqs();
  return s;
}

uint64_t cycle_difference(const Signature& a, const Signature& b) {
  return a.cycles > b.cycles ? a.cycles - b.cycles : b.cycles - a.cycles;
}

bool same(const Signature& a, const Signature& b) {
  return a.status == b.status && a.points == b.points && a.cost_bits == b.cost_bits && a.expansions == b.expansions &&
         a.path_hash == b.path_hash && a.cycles == b.cycles && a.counters == b.counters &&
         a.counter_hash == b.counter_hash;
}

void print(const char* what, uint32_t c, const Signature& s) {
  printf("longrun: %s %lu: status 0x%lx points %lu cost 0x%08lx expansions %lu hash 0x%08lx cycles %lu "
         "counters %lu hash 0x%08lx\n",
         what, static_cast<unsigned long>(c), static_cast<unsigned long>(s.status),
         static_cast<unsigned long>(s.points), static_cast<unsigned long>(s.cost_bits),
         static_cast<unsigned long>(s.expansions), static_cast<unsigned long>(s.path_hash),
         static_cast<unsigned long>(s.cycles), static_cast<unsigned long>(s.counters),
         static_cast<unsigned long>(s.counter_hash));
}

}  // namespace

int main() {
  if (!accel::present()) {
    printf("longrun: no ArboristAccel\n");
    return 1;
  }
  if (g_longrun_args[0] != 0x4C4F4E47u) {
    printf("longrun: g_longrun_args has a bad magic\n");
    return 1;
  }
  accel::ack_irqs();
  accel::enable_irqs();
  irq::enable_external();  // wakes WFI with mstatus.MIE clear: no handler needed
  const uint32_t caps = accel::read(Reg::CAPS);
  g_max_trees = rm::get<rm::field::CAPS_MAX_TREES>(caps);
  g_max_lookahead = rm::get<rm::field::CAPS_MAX_LOOKAHEAD>(caps);
  const uint32_t queries = g_longrun_args[1], only = g_longrun_args[2], verbose = g_longrun_args[3];
  uint32_t mismatches = 0, found = 0, errors = 0, inexact = 0;
  uint64_t max_difference = 0;
  for (uint32_t k = 0; k < queries; ++k) {
    // Every block of kConfigs queries runs each configuration once, in an order that shifts
    // from block to block.
    const uint32_t c = only < kConfigs ? only : (7 * k + k / kConfigs) % kConfigs;
    const Signature s = run(c, 0);
    Signature& first = g_first[c];
    if (verbose) print("query", c, s);
    if (first.runs == 0) {
      first = s;
    } else {
      const uint64_t d = cycle_difference(first, s);
      inexact += d != 0 ? 1 : 0;
      max_difference = d > max_difference ? d : max_difference;
    }
    if (first.runs != 0 && !same(first, s)) {
      ++mismatches;
      printf("longrun: query %lu (configuration %lu) differs from the first run\n", static_cast<unsigned long>(k),
             static_cast<unsigned long>(c));
      print("first", c, first);
      print("now  ", c, s);
    }
    ++first.runs;
    found += (s.status & rm::field::STATUS_FOUND::mask) ? 1 : 0;
    errors += (s.status & rm::field::STATUS_ERROR::mask) ? 1 : 0;
  }
  for (uint32_t c = 0; c < kConfigs; ++c)
    if (g_first[c].runs) print("configuration", c, g_first[c]);
  printf("longrun: %lu queries, %lu paths, %lu errors, %lu mismatches; repeated runs' cycles within %lu of the "
         "first (%lu not exact); max trees %lu, max look-ahead %lu\n",
         static_cast<unsigned long>(queries), static_cast<unsigned long>(found), static_cast<unsigned long>(errors),
         static_cast<unsigned long>(mismatches), static_cast<unsigned long>(max_difference),
         static_cast<unsigned long>(inexact), static_cast<unsigned long>(g_max_trees),
         static_cast<unsigned long>(g_max_lookahead));
  return mismatches == 0 && errors == 0 ? 0 : 1;
}
