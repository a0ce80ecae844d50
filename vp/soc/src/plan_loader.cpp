#include "arborist/vp/soc/plan_loader.hpp"

#include <cmath>
#include <cstring>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/regmap/kd_image.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/map_image.hpp"
#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace rm = regmap;

namespace {
uint32_t f32_bits(double v, const std::string& what) {
  const float f = static_cast<float>(v);
  if (static_cast<double>(f) != v && std::isfinite(v))
    throw InputError(what, "value " + std::to_string(v) + " is not representable in float32, the register's format");
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
uint32_t f32_round(double v) {
  const float f = static_cast<float>(v);
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
uint64_t align(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }
}  // namespace

PlanLayout place_plan(const Workload& w, const PlanQuery& q, MultiBankSram& ram, uint64_t ram_base) {
  PlanLayout L;
  L.ram_base = ram_base;
  rm::PlanParams& p = L.params;
  const int D = w.dims();
  toolbox::MapImage img = toolbox::make_map_image(*w.validator, q.edge);
  p.magic = rm::kPlanParamsMagic;
  p.version = rm::kPlanParamsVersion;
  p.variant = q.variant;
  p.num_trees = q.num_trees;
  p.beta = f32_round(q.beta);  // the register's float32, as the golden planners' float32 mode rounds it
  p.planner_opts = q.planner_opts;
  p.iterations = q.iterations;
  p.batch_samples = q.batch_samples;
  p.seed_lo = static_cast<uint32_t>(q.seed);
  p.seed_hi = static_cast<uint32_t>(q.seed >> 32);
  p.lookahead = q.lookahead;
  p.hqd_ctrl = q.hqd_ctrl;
  p.dims = static_cast<uint32_t>(D);
  p.num_samples = static_cast<uint32_t>(q.samples.size());
  // The radius is the planner's: rounded to float32 as the golden planners' float32 mode does.
  p.radius = f32_round(q.radius);
  for (int d = 0; d < D; ++d) {
    p.start[d] = f32_bits(q.start[d], "start");
    p.goal[d] = f32_bits(q.goal[d], "goal");
  }
  p.map_kind = static_cast<uint32_t>(img.kind);
  for (int d = 0; d < 3; ++d) {
    p.map_dim[d] = img.dim[d];
    p.map_origin[d] = f32_bits(img.origin[d], "map origin");
  }
  p.map_res = f32_bits(img.res, "map resolution");
  p.arm_link_length = f32_bits(img.link_length, "arm link length");
  p.arm_base_x = f32_bits(img.base_x, "arm base x");
  p.arm_base_y = f32_bits(img.base_y, "arm base y");
  p.edge_mode = static_cast<uint32_t>(img.edge_mode);
  // The arm's default joint step (1 degree) is not a float32: the register's 0 selects it.
  const bool default_step = img.kind == rm::MapKind::ARM && img.edge_mode == rm::EdgeMode::TRAVERSAL &&
                            img.edge_res == ArmValidator::kDefaultJointStep;
  p.edge_res = default_step ? 0 : f32_bits(img.edge_res, "edge resolution");

  uint64_t at = rm::ARBORIST_DATA_BASE;
  const uint64_t end = ram_base + ram.size() - 0x100000;  // the firmware's stack stays clear
  auto place = [&](uint64_t bytes, uint64_t al, const char* what) {
    at = align(at, al);
    const uint64_t a = at;
    at += bytes;
    if (at > end) throw InputError(what, "the query does not fit in system RAM (platform.ram.size)");
    return a;
  };
  const uint64_t nodes = q.samples.size() + 2;
  // An iterative query's later node sets hold the kept samples and a batch each: at most
  // N + ITERATIONS * batch samples. The result and the spill regions are sized for that (the
  // chip's capacities may end the query first: docs/control.md).
  const bool iterative =
      q.variant == static_cast<uint32_t>(rm::Variant::IAFMT) || q.variant == static_cast<uint32_t>(rm::Variant::IABFMT);
  const uint64_t batch = q.batch_samples ? q.batch_samples : q.samples.size();
  const uint64_t most_nodes = iterative ? nodes + uint64_t(q.iterations) * batch : nodes;
  const uint64_t sample_bytes = q.samples.size() * D * 4;
  p.samples_addr = static_cast<uint32_t>(place(sample_bytes, 64, "samples"));
  std::vector<float> s(q.samples.coords.begin(), q.samples.coords.end());
  std::memcpy(ram.data() + (p.samples_addr - ram_base), s.data(), sample_bytes);
  p.map_addr = static_cast<uint32_t>(place(img.bytes.size(), 64, "map"));
  p.map_bytes = static_cast<uint32_t>(img.bytes.size());
  std::memcpy(ram.data() + (p.map_addr - ram_base), img.bytes.data(), img.bytes.size());
  p.result_bytes = static_cast<uint32_t>(rm::ARBORIST_RESULT_HEADER_BYTES + most_nodes * 4 * (D + 1));
  p.result_addr = static_cast<uint32_t>(place(p.result_bytes, 64, "result"));
  p.point_spill_bytes = static_cast<uint32_t>(most_nodes * D * 4);
  p.point_spill_addr = static_cast<uint32_t>(place(p.point_spill_bytes, 64, "point spill"));
  // One spill area per tree the query may run (the control layer shares the region out evenly);
  // an Arborist heap also holds the stale entries of nodes that moved, so each area takes two
  // entries per node. BFMT*'s two trees push a node at most once each: one entry per node each.
  const bool bfmt =
      q.variant == static_cast<uint32_t>(rm::Variant::BFMT) || q.variant == static_cast<uint32_t>(rm::Variant::IABFMT);
  const bool one_tree =
      q.variant == static_cast<uint32_t>(rm::Variant::FMT) || q.variant == static_cast<uint32_t>(rm::Variant::IAFMT);
  const uint64_t trees = one_tree ? 1 : bfmt ? 2 : q.num_trees;
  p.heap_spill_bytes = static_cast<uint32_t>(most_nodes * 8 * (bfmt ? trees : trees > 1 ? 2 * trees : 1));
  p.heap_spill_addr = static_cast<uint32_t>(place(p.heap_spill_bytes, 64, "heap spill"));
  p.counters_bytes = 64 * 1024;
  p.counters_addr = static_cast<uint32_t>(place(p.counters_bytes, 64, "counters"));
  if (q.trees) {
    p.tree_bytes = static_cast<uint32_t>(nodes * 8);
    p.tree_addr = static_cast<uint32_t>(place(p.tree_bytes, 64, "trees dump"));
  }
  if (rm::get<rm::field::PLANNER_OPTS_KD_HOST_BUILD>(q.planner_opts)) {
    const uint64_t bytes = rm::kd::host_build_bytes(most_nodes, q.kd_bucket_size, D);
    p.host_kd_bytes = static_cast<uint32_t>(bytes);
    p.host_kd_addr = static_cast<uint32_t>(place(bytes, 64, "host-build buffer"));
  }
  p.flags = q.flags;
  std::memcpy(ram.data() + (rm::ARBORIST_PLAN_PARAMS_ADDR - ram_base), &p, sizeof p);
  return L;
}

PlanReadback read_plan_result(const PlanLayout& L, const MultiBankSram& ram, size_t counters) {
  PlanReadback r;
  rm::PlanParams p;
  std::memcpy(&p, ram.data() + (rm::ARBORIST_PLAN_PARAMS_ADDR - L.ram_base), sizeof p);
  r.fw_status = p.fw_status;
  r.fw_error = p.fw_error;
  const uint8_t* res = ram.data() + (L.params.result_addr - L.ram_base);
  uint32_t h[4];
  std::memcpy(h, res, sizeof h);
  r.found = h[0] & 1u;
  r.overflow = h[0] & 2u;
  r.points = h[1];
  std::memcpy(&r.cost, &h[2], 4);
  const uint32_t D = L.params.dims;
  const uint64_t path_bytes = uint64_t(r.points) * 4 * (uint64_t(L.params.dims) + 1);
  if (r.found && !r.overflow && path_bytes <= L.params.result_bytes - rm::ARBORIST_RESULT_HEADER_BYTES) {
    r.path.resize(r.points);
    std::memcpy(r.path.data(), res + rm::ARBORIST_RESULT_HEADER_BYTES, r.points * 4);
    const uint8_t* st = res + rm::ARBORIST_RESULT_HEADER_BYTES + r.points * 4;
    for (uint32_t k = 0; k < r.points; ++k) {
      std::vector<float> v(D);
      std::memcpy(v.data(), st + k * D * 4, D * 4);
      r.states.push_back(v);
    }
  }
  const size_t n = std::min<size_t>(counters, L.params.counters_bytes / 8);
  r.counters.resize(n);
  if (n) std::memcpy(r.counters.data(), ram.data() + (L.params.counters_addr - L.ram_base), n * 8);
  if (L.params.tree_addr && r.fw_status == 0) {
    const uint32_t nodes = L.params.num_samples + 2;
    std::vector<uint32_t> t(2 * size_t(nodes));
    std::memcpy(t.data(), ram.data() + (L.params.tree_addr - L.ram_base), t.size() * 4);
    r.parent.resize(nodes);
    r.owner.resize(nodes);
    for (uint32_t i = 0; i < nodes; ++i) {
      r.parent[i] = t[2 * i] == 0xFFFFFFFFu ? -1 : static_cast<int32_t>(t[2 * i]);
      r.owner[i] = t[2 * i + 1] == 0xFFFFFFFFu ? -1 : static_cast<int64_t>(t[2 * i + 1]);
    }
  }
  return r;
}

}  // namespace arborist::vp
