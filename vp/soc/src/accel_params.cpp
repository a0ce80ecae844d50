#include "arborist/vp/soc/accel_params.hpp"

#include <algorithm>

#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/pqr/bounded_fifo.hpp"
#include "arborist/workloads/error.hpp"

// The accelerator's parameters composed from its blocks: each block declares and reads its own
// (declare_params / read_params beside its Config); this file gives each its prefix under
// accel.*, sizes the memories of this chip, and checks the rules that span blocks.
namespace arborist::vp {

namespace {

// The shape of one of this chip's memories (one port per bank).
MultiBankSram::Config sram_shape(uint64_t size, unsigned banks, unsigned width, unsigned rlat, unsigned wlat) {
  MultiBankSram::Config c;
  c.size_bytes = size;
  c.banks = banks;
  c.bank_width_bytes = width;
  c.read_latency_cycles = rlat;
  c.write_latency_cycles = wlat;
  return c;
}

}  // namespace

void declare_accel_params(ParamSet& p) {
  const auto& rtl = ArboristAccel::rtl_blocks();
  for (const std::string& b : ArboristAccel::model_blocks())
    p.declare("accel." + b + ".model", "tlm", "text",
              std::find(rtl.begin(), rtl.end(), b) != rtl.end()
                  ? "the model behind the block's interface (tlm: the TLM model, rtl: its Verilated RTL)"
                  : "the model behind the block's interface (tlm: the TLM model)");
  p.declare("accel.clock_hz", "500000000", "Hz", "accelerator clock (the paper's 500 MHz)",
            ParamSet::Range::real(1e6, 1e10));
  MultiBankSram::declare_params(p, "accel.point_mem", "multi-bank Point Memory", sram_shape(256 * 1024, 32, 4, 1, 1));
  p.declare("accel.point_mem.record_rows", "false", "bool",
            "Point Memory holds one point record per bank row (bank_width >= the record): one record per access");
  MultiBankSram::declare_params(p, "accel.state_mem", "node state table (16 B per node)",
                                sram_shape(512 * 1024, 32, 4, 1, 1));
  MultiBankSram::declare_params(p, "accel.heap_mem", "tree unit heap SRAM (8 B entries)", sram_shape(2048, 2, 8, 1, 1));
  MultiBankSram::declare_params(p, "accel.map_mem", "map memory the collision units read",
                                sram_shape(4 * 1024 * 1024, 8, 8, 1, 1));
  kdtree::KdSubsystem::declare_params(p, "accel.kd");
  NeighbourCache::declare_params(p, "accel.pqr.ncache");
  BalanceFifo::declare_params(p, "accel.pqr.bfifo");
  QueryIdentifier::declare_params(p, "accel.pqr.qid");
  pqr::BoundedFifo::declare_params(p, "accel.pqr.list_fifo", 64,
                              "neighbour-list FIFO without the neighbour cache (one entry per Bucket Unit; with the "
                              "cache the ring is the list storage)");
  pqr::BoundedFifo::declare_params(p, "accel.pqr.valid_fifo", 32,
                              "valid-query buffer: x's from the query identifier until their step completes (one "
                              "identifier group)");
  p.declare("accel.tree.units", std::to_string(ArboristAccel::Config{}.tree_units), "count",
            "Tree Units, each with its heap SRAM (CAPS.MAX_TREES: the most trees at once)", ParamSet::Range::integer(1, 255));
  TreeUnit::declare_params(p, "accel.tree");
  toolbox::SplitDetector::declare_params(p, "accel.split");
  toolbox::CommitArbiter::declare_params(p, "accel.arbiter");
  toolbox::ArboristManager::declare_params(p, "accel.manager");
  MinConnect::declare_params(p, "accel.min_connect");
  CollisionDetector::declare_params(p, "accel.collision");
  Dma::declare_params(p, "accel.dma");
  ControlUnit::declare_params(p, "accel.control");
  lpe::ReorderBuffer::declare_params(p, "accel.lpe");
  kdtree::BatchSampler::declare_params(p, "accel.sampler");
}

ArboristAccel::Config accel_config(const ParamSet& p, uint64_t ram_base, uint64_t ram_size) {
  ArboristAccel::Config c;
  const double hz = p.get_double("accel.clock_hz");
  if (!(hz >= 1e6 && hz <= 1e10)) throw InputError("accel.clock_hz=" + p.get("accel.clock_hz"), "must be between 1 MHz and 10 GHz");
  c.clock.period = sc_core::sc_time(1.0 / hz, sc_core::SC_SEC);
  const sc_core::sc_time T = c.clock.period;
  c.reg_access_latency = T;
  c.ram_base = ram_base;
  c.ram_size = ram_size;
  c.point_mem = MultiBankSram::read_params(p, "accel.point_mem", T);
  c.point_record_rows = p.get_bool("accel.point_mem.record_rows");
  if (c.point_record_rows && c.point_mem.bank_width_bytes < unsigned(4 * kMaxDims))
    throw InputError("accel.point_mem.bank_width=" + p.get("accel.point_mem.bank_width"),
                     "with record_rows a row must hold the largest record (" + std::to_string(4 * kMaxDims) + " bytes)");
  c.state_mem = MultiBankSram::read_params(p, "accel.state_mem", T);
  c.heap_mem = MultiBankSram::read_params(p, "accel.heap_mem", T);
  c.map_mem = MultiBankSram::read_params(p, "accel.map_mem", T);
  c.kd = kdtree::KdSubsystem::read_params(p, "accel.kd", c.clock);
  c.ncache = NeighbourCache::read_params(p, "accel.pqr.ncache", c.clock);
  // The Balance FIFO's lanes are Point Memory's banks.
  c.bfifo = BalanceFifo::read_params(p, "accel.pqr.bfifo", c.clock);
  c.bfifo.banks = c.point_mem.banks;
  c.bfifo.bank_width_bytes = c.point_mem.bank_width_bytes;
  c.bfifo.point_memory_bytes = c.point_mem.size_bytes;
  c.bfifo.storage_bytes = uint64_t(c.bfifo.banks) * c.bfifo.threshold * c.bfifo.entry_bytes;
  const std::string bfifo_err = BalanceFifo::config_error(c.bfifo);
  if (!bfifo_err.empty()) throw InputError("accel.pqr.bfifo.*", bfifo_err);
  c.qid = QueryIdentifier::read_params(p, "accel.pqr.qid", c.clock);
  // Each Tree Unit's heap is one heap SRAM; CAPS.MAX_TREES holds the count in 8 bits.
  c.tree = TreeUnit::read_params(p, "accel.tree", c.clock);
  c.tree.heap_bytes = static_cast<uint32_t>(c.heap_mem.size_bytes);
  c.tree_units = p.get_unsigned("accel.tree.units");
  if (c.tree_units > 255) throw InputError("accel.tree.units=" + p.get("accel.tree.units"), "at most 255 (CAPS.MAX_TREES is 8 bits)");
  c.split = toolbox::SplitDetector::read_params(p, "accel.split", c.clock);
  c.arbiter = toolbox::CommitArbiter::read_params(p, "accel.arbiter", c.clock);
  c.manager = toolbox::ArboristManager::read_params(p, "accel.manager", c.clock);
  c.min_connect = MinConnect::read_params(p, "accel.min_connect", c.clock);
  // Without the neighbour cache a list is addresses only: the units recompute the edge costs,
  // on the KD search's datapath width.
  c.min_connect.costs_in_list = c.ncache.enabled;
  c.min_connect.dims_per_cycle = c.kd.search.dims_per_cycle;
  c.collision = CollisionDetector::read_params(p, "accel.collision", c.clock);
  c.dma = Dma::read_params(p, "accel.dma", c.clock);
  c.models = ArboristAccel::read_models([&p](const std::string& n) { return p.get(n); });
  c.control = ControlUnit::read_params(p, "accel.control", c.clock);
  c.control.lpe = lpe::ReorderBuffer::read_params(p, "accel.lpe");
  // The storage a neighbour list in flight has: the ring with the neighbour cache, else the
  // list FIFO; the query identifier and the min-connect path are bounded by it.
  const pqr::BoundedFifo::Config list_fifo = pqr::BoundedFifo::read_params(p, "accel.pqr.list_fifo", c.clock);
  const uint32_t list_entries =
      c.ncache.enabled ? static_cast<uint32_t>(c.ncache.capacity_bytes / sizeof(accel::NeighbourEntry))
                       : list_fifo.entries;
  c.qid.list_entries = list_entries;
  c.control.list_entries = list_entries;
  c.control.valid_entries = pqr::BoundedFifo::read_params(p, "accel.pqr.valid_fifo", c.clock).entries;
  c.sampler = kdtree::BatchSampler::read_params(p, "accel.sampler", c.clock);
  return c;
}

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"asic-tigris", "FMT*, Tigris-style KD-tree (64 TTUs, 64 BUs), PQR off: no neighbour cache, no Balance FIFO, a serial query identifier, a Point Memory without PQR's banking (one port, one point record per access); one Tree Unit",
       {{"accel.pqr.ncache.enabled", "false"}, {"accel.pqr.bfifo.enabled", "false"}, {"accel.pqr.qid.enabled", "false"},
        {"accel.point_mem.banks", "1"}, {"accel.point_mem.bank_width", "32"}, {"accel.point_mem.record_rows", "true"},
        {"accel.tree.units", "1"}}},
      {"asic-tigris+pqr", "FMT*, Tigris-style KD-tree plus Parallel-Query Retrieval (neighbour cache, Balance FIFO, parallel query identifier); one Tree Unit",
       {{"accel.pqr.ncache.enabled", "true"}, {"accel.pqr.bfifo.enabled", "true"}, {"accel.pqr.qid.enabled", "true"},
        {"accel.tree.units", "1"}}},
      {"asic-tigris+pqr+toolbox", "Arborist on Tigris + PQR with the Arborist Toolbox: eight Tree Units, the Manager, the Split Detector and the Commit Arbiter",
       {{"accel.pqr.ncache.enabled", "true"}, {"accel.pqr.bfifo.enabled", "true"}, {"accel.pqr.qid.enabled", "true"},
        {"accel.tree.units", "8"}}},
      {"arborist-accel", "ArboristAccel as the paper configures it: Arborist on Tigris + PQR, the Arborist Toolbox (eight Tree Units), the Look-ahead Planning Engine (a 128 B reorder buffer per Tree Unit) and the Hierarchical Query Distributor with Query Filter (8 sets of 8 TTUs, 64 history entries); L defaults to the workload's",
       {{"accel.pqr.ncache.enabled", "true"}, {"accel.pqr.bfifo.enabled", "true"}, {"accel.pqr.qid.enabled", "true"},
        {"accel.tree.units", "8"}, {"accel.lpe.enabled", "true"}, {"accel.kd.hqd.enabled", "true"}}},
  };
  return list;
}

void apply_preset(ParamSet& p, const std::string& name) {
  for (const Preset& pr : presets())
    if (pr.name == name) {
      for (const auto& [k, v] : pr.settings) p.set(k, v, "--preset " + name);
      return;
    }
  std::string names;
  for (const Preset& pr : presets()) names += (names.empty() ? "" : ", ") + pr.name;
  throw InputError("--preset " + name, "unknown preset (known: " + names + ")");
}

}  // namespace arborist::vp
