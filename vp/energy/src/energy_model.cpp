#include "arborist/vp/energy/energy_model.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

// The formulas of docs/energy.md, over the constants of energy_table.hpp.
namespace arborist::vp::energy {

namespace {

constexpr double kBalanceFifoEntryBytes = 3;  // BalanceFifo::Config::entry_bytes: a 24-bit address
constexpr double kNcacheTagBytes = 8;         // a tag: node id, ring offset, length
constexpr double kCacheTagBytes = 4;          // a KD cache line's tag and valid bit
constexpr double kAddressBytes = 4;           // a neighbour address through a FIFO
constexpr double kValidFifoEntryBytes = 4;    // a valid query's node id
constexpr double kHqdHistoryEntryBytes = 8;   // a Query History entry: the node id, the list in flight
constexpr double kHqdFifoEntryBytes = 4;      // a Query FIFO entry: the query's node id
constexpr double kListFifoEntryBytes = 8;     // a neighbour entry (accel::NeighbourEntry)

double bank_kib(const Sram& s) { return double(s.bytes) / s.banks / 1024.0; }

}  // namespace

// Energy of one access to one bank: width x sqrt(bank capacity), CACTI-like.
double sram_read_pj(const Sram& s, const Table& t) {
  const double kib = std::max(bank_kib(s), t.sram_min_bank_kib);
  return 8.0 * s.bank_width * t.sram_read_pj_per_bit_8k * std::sqrt(kib / t.sram_ref_bank_kib);
}

namespace {

struct Counts {
  std::unordered_map<std::string, uint64_t> m;
  double operator()(const std::string& n) const {
    const auto it = m.find(n);
    return it == m.end() ? 0.0 : double(it->second);
  }
};

// A block in the table's units: area in um^2, leakage in uW, peak in pJ per cycle, dynamic in pJ.
struct Raw {
  std::string name;
  Group group;
  bool backing;
  double um2, leak_uw, peak_pj_per_cycle, dyn_pj;
};

std::vector<Raw> raw_blocks(const Design& d, const Counts* c, const Table& t) {
  std::vector<Raw> out;
  const auto n = [&](const std::string& name) { return c ? (*c)(name) : 0.0; };
  const auto logic = [&](const std::string& name, Group g, double kge, double peak_pj, double dyn_pj) {
    out.push_back({name, g, false, kge * t.logic_um2_per_kge, kge * t.logic_leak_uw_per_kge, peak_pj, dyn_pj});
  };
  const auto regs = [&](const std::string& name, Group g, double bytes, double peak_pj, double dyn_pj) {
    const double kge = bytes * 8 * 6 / 1000.0;  // 6 gate-equivalents a bit (energy_table.hpp)
    out.push_back({name, g, false, bytes * t.reg_um2_per_byte, kge * t.logic_leak_uw_per_kge, peak_pj, dyn_pj});
  };
  for (const Sram& s : d.srams) {
    const double r = sram_read_pj(s, t), w = r * t.sram_write_over_read, kib = s.bytes / 1024.0;
    double dyn = 0;
    for (const std::string& p : s.counters) dyn += n(p + ".reads") * r + n(p + ".writes") * w;
    const double macros = double(s.banks) * s.instances;
    out.push_back({s.name, s.group, s.backing, s.instances * kib * t.sram_um2_per_kib + macros * t.sram_um2_per_macro,
                   s.instances * kib * t.sram_leak_uw_per_kib + macros * t.sram_leak_uw_per_macro,
                   macros * s.ports * r, dyn});
  }
  const Group B = Group::Base, A = Group::Arborist;
  logic("ttu", B, d.ttus * t.ttu_kge, d.ttus * t.ttu_pj_per_node,
        n("accel.kd.search.nodes_visited") * t.ttu_pj_per_node);
  const double bu_pj = d.bu_lanes * t.bu_pj_per_lane;
  logic("bu", B, d.bus * d.bu_lanes * t.bu_kge_per_lane, d.bus * bu_pj, n("accel.kd.search.points_tested") * bu_pj);
  logic("min_connect", B, d.min_connect * t.mc_kge, d.min_connect * t.mc_pj_per_entry,
        n("accel.min_connect.entries") * t.mc_pj_per_entry);
  logic("collision", B, d.collision * t.cd_kge, d.collision * t.cd_pj_per_cell,
        n("accel.collision.cells_read") * t.cd_pj_per_cell + n("accel.collision.checks") * t.cd_pj_per_check);
  // Tree Units: unit 0 is ASIC w/ Tigris's one heap; the toolbox adds the others.
  const double heap_ops = n("accel.tree.pushes") + n("accel.tree.pops");
  const double unit0_ops = d.tree_units > 1 ? n("accel.tree.unit0.pushes") + n("accel.tree.unit0.pops") : heap_ops;
  logic("tree_unit", B, t.tu_kge, t.tu_pj_per_heap_op, unit0_ops * t.tu_pj_per_heap_op);
  if (d.tree_units > 1)
    logic("tree_unit.toolbox", A, (d.tree_units - 1) * t.tu_kge, (d.tree_units - 1) * t.tu_pj_per_heap_op,
          (heap_ops - unit0_ops) * t.tu_pj_per_heap_op);
  // The query identifier: one lane in ASIC w/ Tigris (serial), PQR's parallel lanes beside it.
  const double qid_dyn = n("accel.pqr.qid.entries") * t.qid_pj_per_entry;
  logic("qid", B, t.qid_kge_per_lane, t.qid_pj_per_entry, d.qid_lanes > 1 ? qid_dyn / d.qid_lanes : qid_dyn);
  if (d.qid_lanes > 1)
    logic("qid.pqr", A, (d.qid_lanes - 1) * t.qid_kge_per_lane, (d.qid_lanes - 1) * t.qid_pj_per_entry,
          qid_dyn * (d.qid_lanes - 1) / d.qid_lanes);
  if (d.toolbox) {
    logic("manager", A, t.manager_kge, t.manager_pj_per_round, n("accel.manager.rounds") * t.manager_pj_per_round);
    logic("split", A, t.split_kge, t.split_pj_per_update,
          n("accel.split.tracked_updates") * t.split_pj_per_update + n("accel.split.passes") * t.split_pj_per_pass);
    logic("arbiter", A, t.arbiter_kge, t.arbiter_pj_per_claim, n("accel.arbiter.claims") * t.arbiter_pj_per_claim);
  }
  logic("constructor", B, t.constructor_kge, t.constructor_pj_per_op,
        (n("accel.kd.constructor.compares") + n("accel.kd.constructor.swaps")) * t.constructor_pj_per_op);
  logic("dma", B, t.dma_kge, 8 * t.dma_pj_per_byte,
        (n("accel.dma.bytes_in") + n("accel.dma.bytes_out")) * t.dma_pj_per_byte);
  logic("control", B, t.control_kge, t.control_pj_per_step, n("accel.control.expansions") * t.control_pj_per_step);
  // Flop storage: FIFOs and tags. Base: the valid-query FIFO, the list FIFO, the KD caches' tags.
  const double fifo_op = kAddressBytes * t.reg_pj_per_byte_op;
  regs("fifos", B, double(d.fifo_bytes_base), 2 * fifo_op + 2 * t.tag_pj_per_lookup,
       (n("accel.pqr.valid_fifo.entries") * kValidFifoEntryBytes / kAddressBytes) * fifo_op +
           (n("accel.kd.search.top_cache.hits") + n("accel.kd.search.top_cache.misses") +
            n("accel.kd.search.bucket_cache.hits") + n("accel.kd.search.bucket_cache.misses")) *
               t.tag_pj_per_lookup);
  // Arborist: the Balance FIFO, the neighbour cache's tags, the LPE's reorder buffer.
  if (d.fifo_bytes_arborist > 0)
    regs("fifos.arborist", A, double(d.fifo_bytes_arborist),
         d.bfifo_in_per_cycle * fifo_op + (d.ncache ? t.tag_pj_per_lookup : 0.0),
         n("accel.pqr.bfifo.entries") * fifo_op + n("accel.pqr.ncache.lookups") * t.tag_pj_per_lookup);
  return out;
}

std::vector<Block> in_units(const std::vector<Raw>& raw, double hz) {
  std::vector<Block> out;
  for (const Raw& r : raw) {
    Block b;
    b.name = r.name;
    b.group = r.group;
    b.backing = r.backing;
    b.area_mm2 = r.um2 * 1e-6;
    b.static_mw = r.leak_uw * 1e-3;
    b.peak_mw = r.peak_pj_per_cycle * 1e-12 * hz * 1e3;
    b.dynamic_uj = r.dyn_pj * 1e-6;
    out.push_back(b);
  }
  return out;
}

}  // namespace

Design design_from_params(const ParamReader& p) {
  Design d;
  d.clock_hz = p.real("accel.clock_hz");
  const auto sram = [&](const std::string& name, const std::string& param, std::vector<std::string> counters, Group g,
                        bool backing) {
    Sram s;
    s.name = name;
    s.counters = std::move(counters);
    s.bytes = p.u64(param + ".size");
    s.banks = unsigned(p.u64(param + ".banks"));
    s.bank_width = unsigned(p.u64(param + ".bank_width"));
    s.ports = unsigned(p.u64(param + ".ports"));
    s.group = g;
    s.backing = backing;
    d.srams.push_back(s);
    return &d.srams.back();
  };
  const Group B = Group::Base, A = Group::Arborist;
  sram("point_mem", "accel.point_mem", {"accel.point_mem"}, B, false);
  d.tree_units = unsigned(p.u64("accel.tree.units"));
  sram("heap", "accel.heap_mem", {"accel.heap_mem"}, B, false);
  if (d.tree_units > 1) {
    std::vector<std::string> units;
    for (unsigned k = 1; k < d.tree_units; ++k) units.push_back("accel.heap_mem.unit" + std::to_string(k));
    sram("heap.toolbox", "accel.heap_mem", units, A, false)->instances = d.tree_units - 1;
  }
  sram("top_cache", "accel.kd.search.top_cache", {"accel.kd.search.top_cache.sram"}, B, false);
  sram("bucket_cache", "accel.kd.search.bucket_cache", {"accel.kd.search.bucket_cache.sram"}, B, false);
  d.ncache = p.flag("accel.pqr.ncache.enabled");
  if (d.ncache) {
    Sram s;
    s.name = "ncache";
    s.counters = {"accel.pqr.ncache.ring"};
    s.bytes = p.u64("accel.pqr.ncache.size");
    s.banks = unsigned(p.u64("accel.pqr.ncache.burst_entries"));
    s.bank_width = unsigned(kListFifoEntryBytes);
    s.group = A;
    d.srams.push_back(s);
  }
  // Memories the VP models on chip that the paper's Hardware Configuration does not list.
  sram("state_mem", "accel.state_mem", {"accel.state_mem"}, B, true);
  sram("map_mem", "accel.map_mem", {"accel.map_mem"}, B, true);
  sram("kd.index_mem", "accel.kd.index_mem", {"accel.kd.index_mem"}, B, true);
  sram("kd.tree_mem", "accel.kd.tree_mem", {"accel.kd.tree_mem"}, B, true);

  d.ttus = unsigned(p.u64("accel.kd.search.top_tree_units"));
  d.bus = unsigned(p.u64("accel.kd.search.bucket_units"));
  d.bu_lanes = unsigned(p.u64("accel.kd.search.dims_per_cycle"));
  d.min_connect = unsigned(p.u64("accel.min_connect.units"));
  d.collision = unsigned(p.u64("accel.collision.units"));
  d.qid_lanes = p.flag("accel.pqr.qid.enabled") ? unsigned(p.u64("accel.pqr.qid.width")) : 1;
  d.toolbox = d.tree_units > 1;
  const uint64_t top_lines = p.u64("accel.kd.search.top_cache.size") / p.u64("accel.kd.search.top_cache.line");
  const uint64_t bucket_lines =
      p.u64("accel.kd.search.bucket_cache.size") / p.u64("accel.kd.search.bucket_cache.line");
  d.fifo_bytes_base = uint64_t(p.u64("accel.pqr.valid_fifo.entries") * kValidFifoEntryBytes +
                               (top_lines + bucket_lines) * kCacheTagBytes +
                               (d.ncache ? 0 : p.u64("accel.pqr.list_fifo.entries") * kListFifoEntryBytes));
  if (p.flag("accel.pqr.bfifo.enabled")) {
    d.bfifo_in_per_cycle = unsigned(p.u64("accel.pqr.bfifo.in_per_cycle"));
    d.fifo_bytes_arborist +=
        uint64_t(p.u64("accel.point_mem.banks") * p.u64("accel.pqr.bfifo.threshold") * kBalanceFifoEntryBytes);
  }
  if (d.ncache) d.fifo_bytes_arborist += uint64_t(p.u64("accel.pqr.ncache.tags") * kNcacheTagBytes);
  // The LPE's reorder buffers (one per Tree Unit) and the HQD's Query History and Query FIFOs:
  // registers, as the FIFOs are.
  if (p.flag("accel.lpe.enabled")) d = with_lpe(d, p.u64("accel.lpe.rob_bytes") * d.tree_units);
  if (p.flag("accel.kd.hqd.enabled"))
    d.fifo_bytes_arborist +=
        uint64_t(p.u64("accel.kd.hqd.history_entries") * kHqdHistoryEntryBytes +
                 p.u64("accel.kd.hqd.sets") * p.u64("accel.kd.hqd.fifo_entries") * kHqdFifoEntryBytes);
  return d;
}

Design with_lpe(Design d, uint64_t rob_bytes) {
  d.fifo_bytes_arborist += rob_bytes;
  return d;
}

std::vector<Block> blocks(const Design& d, const Table& t) {
  return in_units(raw_blocks(d, nullptr, t), d.clock_hz);
}

Totals totals(const std::vector<Block>& bs, const Table& t) {
  Totals s;
  double peak = 0;
  for (const Block& b : bs) {
    if (b.backing) {
      s.backing_area_mm2 += b.area_mm2;
      continue;
    }
    s.area_mm2 += b.area_mm2;
    s.static_mw += b.static_mw;
    peak += b.peak_mw;
  }
  s.design_power_mw = s.static_mw + t.design_activity * peak;
  return s;
}

RunEnergy run_energy(const Design& d, const Counters& c, uint64_t cycles, const Table& t) {
  Counts cs;
  for (const auto& [k, v] : c) cs.m.emplace(k, v);
  RunEnergy r;
  r.blocks = in_units(raw_blocks(d, &cs, t), d.clock_hz);
  r.design = totals(r.blocks, t);
  r.seconds = double(cycles) / d.clock_hz;
  for (const Block& b : r.blocks) (b.backing ? r.backing_dynamic_uj : r.dynamic_uj) += b.dynamic_uj;
  r.static_uj = r.design.static_mw * 1e-3 * r.seconds * 1e6;
  r.energy_uj = r.dynamic_uj + r.static_uj;
  r.average_power_mw = r.seconds > 0 ? r.energy_uj * 1e-6 / r.seconds * 1e3 : 0.0;
  return r;
}

Efficiency efficiency(double latency_s, double power_mw, double area_mm2, double base_latency_s, double base_power_mw,
                      double base_area_mm2) {
  Efficiency e;
  e.speedup = base_latency_s / latency_s;
  e.power = e.speedup * base_power_mw / power_mw;
  e.area = e.speedup * base_area_mm2 / area_mm2;
  return e;
}

}  // namespace arborist::vp::energy
