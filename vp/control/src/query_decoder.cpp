#include "arborist/vp/control/query_decoder.hpp"

#include "arborist/regmap/kd_image.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

namespace arborist::vp {

namespace rm = regmap;
using rm::ErrorCode;
using rm::Reg;

namespace {

float f32(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

int off(Reg r) { return static_cast<int>(rm::offset_of(r)); }

Reg at(Reg base, uint32_t word) { return static_cast<Reg>(rm::offset_of(base) + 4 * word); }

bool uses_trees(rm::Variant v) { return v == rm::Variant::ARBORIST; }
bool iterative(rm::Variant v) { return v == rm::Variant::IAFMT || v == rm::Variant::IABFMT; }
// BFMT* (and IABFMT*'s searches) run two trees, each on its own Tree Unit with its own node
// state table.
bool two_tables(rm::Variant v) { return v == rm::Variant::BFMT || v == rm::Variant::IABFMT; }

}  // namespace

std::string register_name(Reg r) {
  for (const auto& ri : rm::kRegisters)
    if (ri.offset == rm::offset_of(r)) return ri.name;
  return "?";
}

DecodeResult decode_query(const RegisterRead& reg, const DecoderLimits& lim) {
  DecodeResult res;
  QueryConfig& q = res.q;
  const auto fail = [&res](ErrorCode code, const std::string& what, int reg_offset = -1) {
    res.code = code;
    res.message = what;
    res.reg_offset = reg_offset;
    return res;
  };
  q.variant = rm::get<rm::field::VARIANT_VARIANT>(reg(Reg::VARIANT));
  q.num_trees = rm::get<rm::field::NUM_TREES_COUNT>(reg(Reg::NUM_TREES));
  q.beta = f32(reg(Reg::BETA));
  q.lookahead = rm::get<rm::field::LOOKAHEAD_DEPTH>(reg(Reg::LOOKAHEAD));
  const uint32_t opts = reg(Reg::PLANNER_OPTS);
  q.overriding = rm::get<rm::field::PLANNER_OPTS_OVERRIDING>(opts);
  q.termination_check = rm::get<rm::field::PLANNER_OPTS_TERMINATION_CHECK>(opts);
  q.heuristic = rm::get<rm::field::PLANNER_OPTS_HEURISTIC>(opts);
  q.parents_all_trees = rm::get<rm::field::PLANNER_OPTS_PARENTS_ALL_TREES>(opts);
  q.split_histogram = rm::get<rm::field::PLANNER_OPTS_SPLIT_HISTOGRAM>(opts);
  q.kd_host_build = rm::get<rm::field::PLANNER_OPTS_KD_HOST_BUILD>(opts);
  const uint32_t bins_log2 = rm::get<rm::field::PLANNER_OPTS_HIST_BINS_LOG2>(opts);
  q.hist_bins = 1u << bins_log2;
  q.iterations = reg(Reg::ITERATIONS);
  q.batch_samples = reg(Reg::BATCH_SAMPLES);
  q.seed = uint64_t(reg(Reg::SEED_HI)) << 32 | reg(Reg::SEED_LO);
  q.dims = rm::get<rm::field::DIMS_COUNT>(reg(Reg::DIMS));
  q.num_samples = reg(Reg::NUM_SAMPLES);
  q.radius = f32(reg(Reg::RADIUS));
  for (uint32_t d = 0; d < 7; ++d) {
    q.start[d] = f32(reg(at(Reg::START0, d)));
    q.goal[d] = f32(reg(at(Reg::GOAL0, d)));
  }
  q.samples_addr = reg(Reg::SAMPLES_ADDR);
  q.map_addr = reg(Reg::MAP_ADDR);
  q.map_bytes = reg(Reg::MAP_BYTES);
  q.map_kind = rm::get<rm::field::MAP_KIND_KIND>(reg(Reg::MAP_KIND));
  for (uint32_t d = 0; d < 3; ++d) {
    q.map_dim[d] = reg(at(Reg::MAP_DIM0, d));
    q.map_origin[d] = f32(reg(at(Reg::MAP_ORIGIN0, d)));
  }
  q.map_res = f32(reg(Reg::MAP_RES));
  q.arm_link_length = f32(reg(Reg::ARM_LINK_LENGTH));
  q.arm_base_x = f32(reg(Reg::ARM_BASE_X));
  q.arm_base_y = f32(reg(Reg::ARM_BASE_Y));
  q.edge_mode = rm::get<rm::field::EDGE_MODE_MODE>(reg(Reg::EDGE_MODE));
  q.edge_res = f32(reg(Reg::EDGE_RES));
  q.result_addr = reg(Reg::RESULT_ADDR);
  q.result_bytes = reg(Reg::RESULT_BYTES);
  q.point_spill_addr = reg(Reg::POINT_SPILL_ADDR);
  q.point_spill_bytes = reg(Reg::POINT_SPILL_BYTES);
  q.heap_spill_addr = reg(Reg::HEAP_SPILL_ADDR);
  q.heap_spill_bytes = reg(Reg::HEAP_SPILL_BYTES);
  q.counters_addr = reg(Reg::COUNTERS_ADDR);
  q.counters_bytes = reg(Reg::COUNTERS_BYTES);
  q.tree_addr = reg(Reg::TREE_ADDR);
  q.tree_bytes = reg(Reg::TREE_BYTES);
  q.host_kd_addr = reg(Reg::HOST_KD_ADDR);
  q.host_kd_bytes = reg(Reg::HOST_KD_BYTES);
  const uint32_t hqd = reg(Reg::HQD_CTRL);
  q.hqd_sets = rm::get<rm::field::HQD_CTRL_SETS>(hqd);
  q.hqd_discard = rm::get<rm::field::HQD_CTRL_DISCARD>(hqd);

  // Reserved bits: a configuration register's bits outside its fields must be 0, so no value is
  // read masked. The error is the one its field gives for a bad value.
  for (const auto& ri : rm::kRegisters) {
    if (ri.access != rm::Access::RW || ri.offset < rm::offset_of(Reg::VARIANT) ||
        ri.offset > rm::offset_of(Reg::HOST_KD_BYTES))
      continue;
    const Reg r = static_cast<Reg>(ri.offset);
    const uint32_t reserved = reg(r) & ~rm::defined_bits(ri.offset);
    if (reserved == 0) continue;
    const ErrorCode code = r == Reg::VARIANT  ? ErrorCode::BAD_VARIANT
                           : r == Reg::DIMS   ? ErrorCode::DIMS_OUT_OF_RANGE
                           : r == Reg::MAP_KIND ? ErrorCode::BAD_MAP
                                                : ErrorCode::BAD_CONFIG;
    std::ostringstream m;
    m << ri.name << " 0x" << std::hex << reg(r) << " sets reserved bits 0x" << reserved
      << " (bits outside its fields must be 0)";
    return fail(code, m.str(), off(r));
  }

  // The control layer: which planner, and its switches.
  if (q.variant > static_cast<uint32_t>(rm::Variant::ARBORIST_EXACT))
    return fail(ErrorCode::BAD_VARIANT, "VARIANT " + std::to_string(q.variant) + " is not a Variant", off(Reg::VARIANT));
  const auto variant = static_cast<rm::Variant>(q.variant);
  if (!(lim.variants_mask >> q.variant & 1u))
    return fail(ErrorCode::BAD_VARIANT,
                std::string("VARIANT ") + rm::to_string(variant) + " is not implemented by this version of the control layer",
                off(Reg::VARIANT));
  if (uses_trees(variant) && (q.num_trees == 0 || q.num_trees > lim.max_trees))
    return fail(ErrorCode::BAD_CONFIG,
                "NUM_TREES " + std::to_string(q.num_trees) + " is outside 1.." + std::to_string(lim.max_trees) +
                    " (CAPS.MAX_TREES, the Tree Units)",
                off(Reg::NUM_TREES));
  // BFMT* does not read NUM_TREES (it always runs two trees): a chip with one Tree Unit cannot
  // run the variant at all, so the error names VARIANT.
  if (two_tables(variant) && lim.max_trees < 2)
    return fail(ErrorCode::BAD_CONFIG,
                std::string("VARIANT ") + rm::to_string(variant) +
                    " runs two trees and needs 2 Tree Units, CAPS.MAX_TREES is " + std::to_string(lim.max_trees),
                off(Reg::VARIANT));
  if (uses_trees(variant) && !(std::isfinite(q.beta) && q.beta > 0.0f))
    return fail(ErrorCode::BAD_CONFIG, "BETA must be a finite float32 > 0", off(Reg::BETA));
  if (q.lookahead > lim.max_lookahead)
    return fail(ErrorCode::BAD_CONFIG,
                "LOOKAHEAD " + std::to_string(q.lookahead) + " exceeds CAPS.MAX_LOOKAHEAD " + std::to_string(lim.max_lookahead),
                off(Reg::LOOKAHEAD));
  if (variant == rm::Variant::ARBORIST_EXACT && (q.num_trees == 0 || q.num_trees > lim.max_trees))
    return fail(ErrorCode::BAD_CONFIG,
                "NUM_TREES " + std::to_string(q.num_trees) + " is outside 1.." + std::to_string(lim.max_trees) +
                    " (CAPS.MAX_TREES, the Tree Units)",
                off(Reg::NUM_TREES));
  if (variant == rm::Variant::ARBORIST_EXACT && q.lookahead == 0)
    return fail(ErrorCode::BAD_CONFIG,
                "LOOKAHEAD 0: ARBORIST_EXACT commits through the reorder buffers and needs LOOKAHEAD >= 1",
                off(Reg::LOOKAHEAD));
  if (q.lookahead > 0 && !(lim.lookahead_variants_mask >> static_cast<uint32_t>(variant) & 1u))
    return fail(ErrorCode::BAD_CONFIG,
                std::string("LOOKAHEAD ") + std::to_string(q.lookahead) + ": the Look-ahead Planning Engine does not run " +
                    rm::to_string(variant) + " (LOOKAHEAD must be 0)",
                off(Reg::LOOKAHEAD));
  if (uses_trees(variant) && q.split_histogram && (bins_log2 == 0 || q.hist_bins > lim.max_hist_bins))
    return fail(ErrorCode::BAD_CONFIG,
                "PLANNER_OPTS.HIST_BINS_LOG2 " + std::to_string(bins_log2) + " gives " + std::to_string(q.hist_bins) +
                    " bins, outside 2.." + std::to_string(lim.max_hist_bins) + " (the Split Detector's bins)",
                off(Reg::PLANNER_OPTS));
  if (iterative(variant) && q.iterations == 0)
    return fail(ErrorCode::BAD_CONFIG, std::string("ITERATIONS is 0 for the iterative variant ") + rm::to_string(variant),
                off(Reg::ITERATIONS));

  // The query distributor's sets: 0 is the instance's; else a partition of the TTUs.
  if (q.hqd_sets != 0 && lim.hqd_sets == 0)
    return fail(ErrorCode::BAD_CONFIG,
                "HQD_CTRL.SETS " + std::to_string(q.hqd_sets) +
                    " with no query distributor (accel.kd.hqd.enabled is false): SETS must be 0",
                off(Reg::HQD_CTRL));
  if (q.hqd_sets != 0 && (q.hqd_sets > lim.kd_ttus || lim.kd_ttus % q.hqd_sets != 0))
    return fail(ErrorCode::BAD_CONFIG,
                "HQD_CTRL.SETS " + std::to_string(q.hqd_sets) + " is not a divisor of the " + std::to_string(lim.kd_ttus) +
                    " Top-Tree Units (0 selects accel.kd.hqd.sets)",
                off(Reg::HQD_CTRL));

  // The problem.
  if (q.num_samples == 0) return fail(ErrorCode::ZERO_SAMPLES, "NUM_SAMPLES is 0", off(Reg::NUM_SAMPLES));
  if (q.dims < rm::ARBORIST_MIN_DIMS || q.dims > rm::ARBORIST_MAX_DIMS)
    return fail(ErrorCode::DIMS_OUT_OF_RANGE, "DIMS " + std::to_string(q.dims) + " is outside 2..7", off(Reg::DIMS));
  const auto kind = static_cast<rm::MapKind>(q.map_kind);
  if (kind != rm::MapKind::GRID2D && kind != rm::MapKind::VOXEL3D && kind != rm::MapKind::ARM)
    return fail(ErrorCode::BAD_MAP, "MAP_KIND " + std::to_string(q.map_kind) + " names no map", off(Reg::MAP_KIND));
  if ((kind == rm::MapKind::GRID2D && q.dims != 2) || (kind == rm::MapKind::VOXEL3D && q.dims != 3))
    return fail(ErrorCode::DIMS_OUT_OF_RANGE, "DIMS " + std::to_string(q.dims) + " does not match MAP_KIND " + rm::to_string(kind),
                off(Reg::DIMS));
  if (!(std::isfinite(q.radius) && q.radius > 0.0f))
    return fail(ErrorCode::BAD_CONFIG, "RADIUS must be a finite float32 > 0", off(Reg::RADIUS));
  for (uint32_t d = 0; d < 3; ++d)
    if (q.map_dim[d] == 0)
      return fail(ErrorCode::BAD_MAP, "MAP_DIM" + std::to_string(d) + " is 0", off(Reg::MAP_DIM0) + 4 * int(d));
  const uint64_t cells = uint64_t(q.map_dim[0]) * q.map_dim[1] * q.map_dim[2];
  if (q.map_bytes < cells)
    return fail(ErrorCode::BAD_MAP,
                "MAP_BYTES " + std::to_string(q.map_bytes) + " is smaller than the map's " + std::to_string(cells) + " cells",
                off(Reg::MAP_BYTES));
  if (kind == rm::MapKind::VOXEL3D && !(std::isfinite(q.map_res) && q.map_res > 0.0f))
    return fail(ErrorCode::BAD_CONFIG, "MAP_RES must be a finite float32 > 0", off(Reg::MAP_RES));
  if (q.map_bytes > lim.map_mem_bytes)
    return fail(ErrorCode::CAPACITY_MAP_MEMORY,
                "MAP_BYTES " + std::to_string(q.map_bytes) + " exceed the " + std::to_string(lim.map_mem_bytes) +
                    " bytes of map memory",
                off(Reg::MAP_BYTES));
  if (q.result_bytes < rm::ARBORIST_RESULT_HEADER_BYTES)
    return fail(ErrorCode::BAD_CONFIG, "RESULT_BYTES is smaller than the result header", off(Reg::RESULT_BYTES));
  const uint64_t sample_bytes = uint64_t(q.num_samples) * q.dims * 4;
  struct Range {
    Reg reg;
    uint64_t addr, bytes;
    unsigned align;
    bool optional;
  };
  const Range ranges[] = {
      {Reg::SAMPLES_ADDR, q.samples_addr, sample_bytes, 4, false},
      {Reg::MAP_ADDR, q.map_addr, q.map_bytes, 1, false},
      {Reg::RESULT_ADDR, q.result_addr, q.result_bytes, 4, false},
      {Reg::POINT_SPILL_ADDR, q.point_spill_addr, q.point_spill_bytes, 4, true},
      {Reg::HEAP_SPILL_ADDR, q.heap_spill_addr, q.heap_spill_bytes, 8, true},
      {Reg::COUNTERS_ADDR, q.counters_addr, q.counters_bytes, 8, true},
      {Reg::TREE_ADDR, q.tree_addr, q.tree_bytes, 4, true},
      {Reg::HOST_KD_ADDR, q.host_kd_addr, q.host_kd_bytes, rm::kd::kHostBufferAlign, !q.kd_host_build},
  };
  const auto in_ram = [&lim](uint64_t addr, uint64_t bytes) {
    return addr >= lim.ram_base && bytes <= lim.ram_size && addr - lim.ram_base <= lim.ram_size - bytes;
  };
  // The host build needs its buffer: none programmed is an error, not "no build".
  if (q.kd_host_build && q.host_kd_addr == 0)
    return fail(ErrorCode::BAD_CONFIG, "HOST_KD_ADDR is 0 with PLANNER_OPTS.KD_HOST_BUILD set", off(Reg::HOST_KD_ADDR));
  if (q.kd_host_build) {
    const uint64_t need = rm::kd::host_build_bytes(q.nodes(), lim.kd_bucket_size, int(q.dims));
    if (q.host_kd_bytes < need)
      return fail(ErrorCode::BAD_CONFIG,
                  "HOST_KD_BYTES " + std::to_string(q.host_kd_bytes) + " is smaller than the " + std::to_string(need) +
                      " bytes the host build of " + std::to_string(q.nodes()) + " points needs",
                  off(Reg::HOST_KD_BYTES));
  }
  for (const Range& x : ranges) {
    if (x.optional && (x.addr == 0 || x.bytes == 0)) continue;
    if (!in_ram(x.addr, x.bytes)) {
      std::ostringstream m;
      m << register_name(x.reg) << " 0x" << std::hex << x.addr << " + " << std::dec << x.bytes << " bytes leaves system RAM";
      return fail(ErrorCode::ADDRESS_OUT_OF_RANGE, m.str(), off(x.reg));
    }
    if (x.addr % x.align != 0)
      return fail(ErrorCode::ADDRESS_MISALIGNED, register_name(x.reg) + " is not " + std::to_string(x.align) + "-aligned",
                  off(x.reg));
  }
  if (q.tree_addr && q.tree_bytes < uint64_t(q.nodes()) * 8)
    return fail(ErrorCode::BAD_CONFIG,
                "TREE_BYTES " + std::to_string(q.tree_bytes) + " is smaller than the " + std::to_string(uint64_t(q.nodes()) * 8) +
                    " bytes of the trees dump",
                off(Reg::TREE_BYTES));
  const uint64_t point_bytes = uint64_t(q.nodes()) * q.dims * 4;
  const uint64_t spill = q.point_spill_addr ? q.point_spill_bytes : 0;
  if (point_bytes > lim.point_mem_bytes + spill)
    return fail(ErrorCode::CAPACITY_POINT_MEMORY,
                "POINT_SPILL_BYTES: " + std::to_string(point_bytes) + " bytes of points exceed Point Memory (" + std::to_string(lim.point_mem_bytes) +
                    ") plus the spill region (" + std::to_string(spill) + ")",
                off(Reg::POINT_SPILL_BYTES));
  if (uint64_t(q.nodes()) * 16 > lim.state_mem_bytes)
    return fail(ErrorCode::CAPACITY_STATE_TABLE,
                "NUM_SAMPLES: " + std::to_string(q.nodes()) + " nodes exceed the node state table (" + std::to_string(lim.state_mem_bytes / 16) +
                    " entries)",
                off(Reg::NUM_SAMPLES));
  if (two_tables(variant) && uint64_t(q.nodes()) * 16 * 2 > lim.state_mem_bytes)
    return fail(ErrorCode::CAPACITY_STATE_TABLE,
                std::to_string(q.nodes()) + " nodes in two state tables (" + rm::to_string(variant) +
                    ": one per tree) exceed the state memory (" + std::to_string(lim.state_mem_bytes / 16) +
                    " entries)",
                off(Reg::NUM_SAMPLES));
  // An iterative query's batches: BATCH_SAMPLES new samples (0: NUM_SAMPLES, checked above)
  // plus the start and the goal must fit, or no batch could ever be planned. (Whether the kept
  // samples fit beside them is known only at each iteration: the same codes then, docs/control.md.)
  if (iterative(variant) && q.batch_samples > q.num_samples) {
    const uint64_t nodes = uint64_t(q.batch_samples) + 2;
    const uint64_t tables = two_tables(variant) ? 2 : 1;
    if (nodes * q.dims * 4 > lim.point_mem_bytes + spill)
      return fail(ErrorCode::CAPACITY_POINT_MEMORY,
                  "BATCH_SAMPLES " + std::to_string(q.batch_samples) + ": " + std::to_string(nodes * q.dims * 4) +
                      " bytes of points exceed Point Memory (" + std::to_string(lim.point_mem_bytes) +
                      ") plus the spill region (" + std::to_string(spill) + ")",
                  off(Reg::BATCH_SAMPLES));
    if (nodes * 16 * tables > lim.state_mem_bytes)
      return fail(ErrorCode::CAPACITY_STATE_TABLE,
                  "BATCH_SAMPLES " + std::to_string(q.batch_samples) + ": " + std::to_string(nodes) + " nodes in " +
                      std::to_string(tables) + " state table(s) exceed the state memory (" +
                      std::to_string(lim.state_mem_bytes / 16) + " entries)",
                  off(Reg::BATCH_SAMPLES));
  }
  return res;
}

}  // namespace arborist::vp
