#include "arborist/vp/soc/accel_params.hpp"

#include "arborist/vp/common/limits.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace {

using kdtree::KdConstructor;
using kdtree::KdSearch;
using kdtree::LineCache;

// Bounds of the memories' shapes: banks x ports is at most 16384 calendar columns, a row at
// most 4 KiB, a memory at most 1 GiB (and a cache or the neighbour cache ring 16 MiB).
constexpr uint64_t kMaxBanks = 1024, kMaxPorts = 16, kMaxRowBytes = 4096;
constexpr uint64_t kMaxMemoryBytes = uint64_t{1} << 30, kMaxCacheBytes = uint64_t{16} << 20;

struct SramDefaults {
  uint64_t size;
  unsigned banks, width, rlat, wlat;
};

using Range = ParamSet::Range;

void declare_sram(ParamSet& p, const std::string& n, const std::string& what, SramDefaults d) {
  p.declare(n + ".size", std::to_string(d.size), "bytes", what + ": capacity", Range::integer(1, kMaxMemoryBytes));
  p.declare(n + ".banks", std::to_string(d.banks), "count", what + ": banks", Range::integer(1, kMaxBanks));
  p.declare(n + ".bank_width", std::to_string(d.width), "bytes", what + ": bytes per bank row",
            Range::integer(1, kMaxRowBytes));
  p.declare(n + ".read_latency", std::to_string(d.rlat), "cycles", what + ": read latency", Range::integer(1, 65536));
  p.declare(n + ".write_latency", std::to_string(d.wlat), "cycles", what + ": write latency", Range::integer(1, 65536));
  p.declare(n + ".ports", "1", "count", what + ": ports per bank", Range::integer(1, kMaxPorts));
}

MultiBankSram::Config sram(const ParamSet& p, const std::string& n, const sc_core::sc_time& period) {
  MultiBankSram::Config c;
  c.size_bytes = p.get_u64(n + ".size");
  c.banks = static_cast<unsigned>(p.get_u64(n + ".banks"));
  c.bank_width_bytes = static_cast<unsigned>(p.get_u64(n + ".bank_width"));
  c.read_latency_cycles = static_cast<unsigned>(p.get_u64(n + ".read_latency"));
  c.write_latency_cycles = static_cast<unsigned>(p.get_u64(n + ".write_latency"));
  c.ports_per_bank = static_cast<unsigned>(p.get_u64(n + ".ports"));
  c.interleave = MultiBankSram::Config::Word;
  c.clock_period = period;
  const std::string err = MultiBankSram::config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

unsigned u(const ParamSet& p, const std::string& n, unsigned lo = 1) {
  const uint64_t v = p.get_u64(n);
  if (v < lo || v > 1u << 24)
    throw InputError(n + "=" + p.get(n), "out of range (" + std::to_string(lo) + ".." + std::to_string(1u << 24) + ")");
  return static_cast<unsigned>(v);
}

template <class T>
std::string dflt(T v) { return std::to_string(v); }

// The line caches' data arrays and tag stage: the defaults are LineCache's.
void declare_cache(ParamSet& p, const std::string& n, const std::string& what, uint32_t size) {
  const LineCache::Config d;
  p.declare(n + ".size", dflt(size), "bytes", what, Range::integer(1, kMaxCacheBytes));
  p.declare(n + ".line", dflt(d.line_bytes), "bytes", what + " line", Range::integer(1, kMaxRowBytes));
  p.declare(n + ".ways", dflt(d.ways), "count", what + " associativity");
  p.declare(n + ".banks", dflt(d.banks), "count", what + ": data-array banks", Range::integer(1, kMaxBanks));
  p.declare(n + ".bank_width", dflt(d.bank_width_bytes), "bytes", what + ": data-array bytes per bank row",
            Range::integer(1, kMaxRowBytes));
  p.declare(n + ".read_latency", dflt(d.read_latency_cycles), "cycles", what + ": data-array read latency", Range::integer(1, 65536));
  p.declare(n + ".write_latency", dflt(d.write_latency_cycles), "cycles", what + ": data-array write (fill) latency", Range::integer(1, 65536));
  p.declare(n + ".ports", dflt(d.ports_per_bank), "count", what + ": data-array ports per bank",
            Range::integer(1, kMaxPorts));
  p.declare(n + ".tag_cycles", dflt(d.tag_cycles), "cycles", what + ": tag lookup before the data access");
}

LineCache::Config cache(const ParamSet& p, const std::string& n, const sc_core::sc_time& period) {
  LineCache::Config c;
  c.size_bytes = u(p, n + ".size");
  c.line_bytes = u(p, n + ".line");
  c.ways = u(p, n + ".ways");
  c.banks = u(p, n + ".banks");
  c.bank_width_bytes = u(p, n + ".bank_width");
  c.read_latency_cycles = u(p, n + ".read_latency");
  c.write_latency_cycles = u(p, n + ".write_latency");
  c.ports_per_bank = u(p, n + ".ports");
  c.tag_cycles = u(p, n + ".tag_cycles", 0);
  c.clock_period = period;
  const std::string err = LineCache::config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

}  // namespace

void declare_accel_params(ParamSet& p) {
  for (const std::string& b : ArboristAccel::model_blocks())
    p.declare("accel." + b + ".model", "tlm", "text", "the model behind the block's interface (tlm: the TLM model)");
  p.declare("accel.clock_hz", "500000000", "Hz", "accelerator clock (the paper's 500 MHz)", Range::real(1e6, 1e10));
  declare_sram(p, "accel.point_mem", "multi-bank Point Memory", {256 * 1024, 32, 4, 1, 1});
  p.declare("accel.point_mem.record_rows", "false", "bool",
            "Point Memory holds one point record per bank row (bank_width >= the record): one record per access");
  declare_sram(p, "accel.state_mem", "node state table (16 B per node)", {512 * 1024, 32, 4, 1, 1});
  declare_sram(p, "accel.heap_mem", "tree unit heap SRAM (8 B entries)", {2048, 2, 8, 1, 1});
  declare_sram(p, "accel.map_mem", "map memory the collision units read", {4 * 1024 * 1024, 8, 8, 1, 1});
  declare_sram(p, "accel.kd.index_mem", "KD index memory (slot -> id, 4 B per point)", {128 * 1024, 8, 16, 2, 2});
  declare_sram(p, "accel.kd.tree_mem", "KD top-tree memory", {128 * 1024, 8, 16, 2, 2});
  p.declare("accel.kd.bucket_size", "32", "points", "KD-tree leaf bucket size", Range::integer(1, 65536));
  p.declare("accel.kd.build.burst_bytes", "128", "bytes", "constructor streaming burst", Range::integer(4, kMaxRowBytes));
  p.declare("accel.kd.build.compare_ii", "1", "cycles", "constructor: cycles per key comparison", Range::integer(1, 65536));
  p.declare("accel.kd.build.pivot_cycles", "4", "cycles", "constructor: median-of-three per pass");
  p.declare("accel.kd.build.issue_interval", dflt(KdConstructor::Config{}.issue_interval), "cycles",
            "constructor: cycles between two bursts it issues", Range::integer(1, 65536));
  p.declare("accel.kd.build.max_outstanding", dflt(KdConstructor::Config{}.max_outstanding), "count",
            "constructor: bursts in flight per stream", Range::integer(1, KdConstructor::kMaxOutstanding));
  p.declare("accel.kd.top_tree_units", "64", "count", "Top-Tree Units");
  p.declare("accel.kd.bucket_units", "64", "count", "Bucket Units");
  p.declare("accel.kd.dims_per_cycle", "4", "count", "distance datapath width (time-multiplexed above)");
  p.declare("accel.kd.bucket_unit_point_ii", "1", "cycles", "BU cycles per datapath beat", Range::integer(1, 65536));
  p.declare("accel.kd.top_tree_unit_node_cycles", "1", "cycles", "TTU cycles per top-tree node", Range::integer(1, 65536));
  const KdSearch::Config ks;
  p.declare("accel.kd.bucket_unit_pipeline_cycles", dflt(ks.bu_pipeline_cycles), "cycles", "BU pipeline depth: last point in -> last neighbour out");
  p.declare("accel.kd.dispatch_cycles", dflt(ks.dispatch_cycles), "cycles", "TTU -> BU hand-over of a bucket");
  p.declare("accel.kd.line_issue_interval", dflt(ks.line_issue_interval), "cycles", "cycles between a BU's bucket-cache line requests", Range::integer(1, 65536));
  declare_cache(p, "accel.kd.top_cache", "top-tree cache", ks.top_cache.size_bytes);
  declare_cache(p, "accel.kd.bucket_cache", "bucket cache", ks.bucket_cache.size_bytes);
  p.declare("accel.pqr.ncache.enabled", "true", "bool", "PQR neighbour cache (off: every neighbourhood is a new radius query)");
  p.declare("accel.pqr.ncache.size", "16384", "bytes", "neighbour cache ring (8 B entries)",
            Range::integer(8, kMaxCacheBytes));
  p.declare("accel.pqr.ncache.tags", "64", "count", "neighbour cache tag store entries", Range::integer(1, 65536));
  const NeighbourCache::Config nc;
  p.declare("accel.pqr.ncache.burst_entries", dflt(nc.burst_entries), "entries", "neighbour cache: entries per ring access (= ring SRAM banks)",
            Range::integer(1, kMaxBanks));
  p.declare("accel.pqr.ncache.read_latency", dflt(nc.read_latency_cycles), "cycles", "neighbour cache: ring row read latency", Range::integer(1, 65536));
  p.declare("accel.pqr.ncache.write_latency", dflt(nc.write_latency_cycles), "cycles", "neighbour cache: ring row write latency", Range::integer(1, 65536));
  p.declare("accel.pqr.ncache.tag_cycles", dflt(nc.tag_lookup_cycles), "cycles", "neighbour cache: tag store match per lookup");
  p.declare("accel.pqr.bfifo.enabled", "true", "bool", "PQR Balance FIFO (off: addresses enter the cache in search order)");
  p.declare("accel.pqr.bfifo.threshold", "8", "entries", "Balance FIFO lane depth", Range::integer(1, 65536));
  const BalanceFifo::Config bf;
  p.declare("accel.pqr.bfifo.in_per_cycle", dflt(bf.in_per_cycle), "entries", "Balance FIFO: entries accepted per cycle", Range::integer(1, 65536));
  p.declare("accel.pqr.bfifo.min_round_lanes", dflt(bf.min_round_lanes), "count", "Balance FIFO: a drain round goes once this many lanes hold entries (0: every reachable lane)",
            Range::integer(0, 1024));
  p.declare("accel.pqr.qid.enabled", "true", "bool", "PQR parallel query identifier (off: one neighbour at a time)");
  p.declare("accel.pqr.qid.width", "32", "count", "query identifier reads issued per cycle");
  p.declare("accel.pqr.qid.check_cycles", dflt(QueryIdentifier::Config{}.check_cycles), "cycles",
            "query identifier: PropagatingPoints compare and output stage");
  p.declare("accel.tree.units", "8", "count", "Tree Units, each with its heap SRAM (CAPS.MAX_TREES: the most trees at once)", Range::integer(1, 255));
  p.declare("accel.tree.scan_burst", dflt(TreeUnit::Config{}.scan_burst), "entries",
            "heap entries a wavefront scan reads per access (split, cross-tree check)", Range::integer(1, 65536));
  p.declare("accel.tree.compare_cycles", "1", "cycles", "heap comparator");
  p.declare("accel.tree.init_burst_entries", dflt(TreeUnit::Config{}.init_burst_entries), "entries",
            "state entries written per access when the table is initialised", Range::integer(1, 65536));
  const toolbox::SplitDetector::Config sd;
  p.declare("accel.split.max_bins", dflt(sd.max_bins), "count", "Split Detector: histogram bins per axis pipeline", Range::integer(2, 1024));
  p.declare("accel.split.axis_pipelines", dflt(sd.axis_pipelines), "count", "Split Detector: axes histogrammed at once");
  p.declare("accel.split.points_per_cycle", dflt(sd.points_per_cycle), "count", "Split Detector: points binned per cycle");
  p.declare("accel.split.lzr_bits_per_cycle", dflt(sd.lzr_bits_per_cycle), "bits",
            "Split Detector: occupancy bits the zero-run scanner reads per cycle", Range::integer(1, 1u << 24));
  p.declare("accel.split.sort_cycles_per_point", dflt(sd.sort_cycles_per_point), "cycles",
            "Split Detector, gap mode: the sorter's cycles per point per log2 level");
  const toolbox::CommitArbiter::Config ca;
  p.declare("accel.arbiter.claims_per_cycle", dflt(ca.claims_per_cycle), "count", "Commit Arbiter: claims accepted per cycle");
  p.declare("accel.arbiter.compare_cycles", dflt(ca.compare_cycles), "cycles", "Commit Arbiter: the min-compare stage");
  const toolbox::ArboristManager::Config am;
  p.declare("accel.manager.table_cycles", dflt(am.table_cycles), "cycles", "Arborist Manager: one tree-table update");
  p.declare("accel.manager.round_cycles", dflt(am.round_cycles), "cycles", "Arborist Manager: selecting a round's active trees");
  const MinConnect::Config mc;
  p.declare("accel.min_connect.units", "8", "count", "Min-Connect Units");
  p.declare("accel.min_connect.ii", dflt(mc.ii), "cycles", "min-connect: cycles between two state reads of one unit", Range::integer(1, 65536));
  p.declare("accel.min_connect.compare_cycles", dflt(mc.compare_cycles), "cycles", "min-connect: add-compare stage after the last read");
  p.declare("accel.min_connect.distance_cycles", dflt(mc.distance_cycles), "cycles",
            "min-connect: distance pipeline (sqrt) after the last beat, when costs are recomputed (no neighbour cache)");
  const CollisionDetector::Config cd;
  p.declare("accel.collision.units", "8", "count", "Collision Detection Units");
  p.declare("accel.collision.request_cycles", dflt(cd.request_cycles), "cycles", "collision unit: take a request (endpoints in)");
  p.declare("accel.collision.response_cycles", dflt(cd.response_cycles), "cycles", "collision unit: the valid bit out");
  p.declare("accel.collision.state_check_cycles", dflt(cd.state_check_cycles), "cycles", "collision unit: one state's bounds compare and cell index");
  p.declare("accel.collision.traversal_setup_cycles", dflt(cd.traversal_setup_cycles), "cycles", "collision unit: traversal start (deltas, t_max per axis)");
  p.declare("accel.collision.cell_step_cycles", "1", "cycles", "collision unit: one cell step", Range::integer(1, 65536));
  p.declare("accel.collision.edge_setup_cycles", dflt(cd.edge_setup_cycles), "cycles", "collision unit: discrete / joint-step count (sqrt, divide)");
  p.declare("accel.collision.interpolate_cycles", dflt(cd.interpolate_cycles), "cycles", "collision unit: one interpolated state");
  p.declare("accel.collision.sincos_cycles", dflt(cd.sincos_cycles), "cycles", "collision unit: cos and sin of one joint angle");
  p.declare("accel.collision.fk_link_cycles", dflt(cd.fk_link_cycles), "cycles", "collision unit: one link's forward kinematics and raster set-up");
  p.declare("accel.collision.line_bytes", "8", "bytes", "collision unit line buffer (0: none)", Range::integer(0, kMaxRowBytes));
  p.declare("accel.dma.burst_bytes", "64", "bytes", "DMA burst", Range::integer(4, kMaxRowBytes));
  p.declare("accel.dma.setup_cycles", dflt(Dma::Config{}.setup_cycles), "cycles", "DMA descriptor set-up per transfer");
  const ControlUnit::Config cu;
  p.declare("accel.control.issue_cycles", dflt(cu.issue_cycles), "cycles", "control unit: dispatch of one wavefront step");
  p.declare("accel.control.commit_cycles", dflt(cu.commit_cycles), "cycles", "control unit: per committed node (state write, heap hand-off)");
  p.declare("accel.control.sync_ns", dflt(static_cast<uint64_t>(cu.sync_period.to_seconds() * 1e9 + 0.5)), "ns",
            "control thread: synchronises with the kernel after this much run-ahead (ABORT is seen at the next one; 0: every step)",
            Range::integer(0, 1u << 24));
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
  c.point_mem = sram(p, "accel.point_mem", T);
  c.point_record_rows = p.get_bool("accel.point_mem.record_rows");
  if (c.point_record_rows && c.point_mem.bank_width_bytes < unsigned(4 * kMaxDims))
    throw InputError("accel.point_mem.bank_width=" + p.get("accel.point_mem.bank_width"),
                     "with record_rows a row must hold the largest record (" + std::to_string(4 * kMaxDims) + " bytes)");
  c.state_mem = sram(p, "accel.state_mem", T);
  c.heap_mem = sram(p, "accel.heap_mem", T);
  c.map_mem = sram(p, "accel.map_mem", T);
  c.kd.index_memory = sram(p, "accel.kd.index_mem", T);
  c.kd.tree_memory = sram(p, "accel.kd.tree_mem", T);
  c.kd.constructor.bucket_size = u(p, "accel.kd.bucket_size");
  c.kd.constructor.burst_bytes = u(p, "accel.kd.build.burst_bytes", 4);
  if (c.kd.constructor.burst_bytes % 4 != 0)
    throw InputError("accel.kd.build.burst_bytes=" + p.get("accel.kd.build.burst_bytes"), "must be a multiple of 4");
  c.kd.constructor.issue_interval = u(p, "accel.kd.build.issue_interval");
  c.kd.constructor.max_outstanding = u(p, "accel.kd.build.max_outstanding");
  if (c.kd.constructor.max_outstanding > KdConstructor::kMaxOutstanding)
    throw InputError("accel.kd.build.max_outstanding=" + p.get("accel.kd.build.max_outstanding"),
                     "out of range (1.." + std::to_string(KdConstructor::kMaxOutstanding) + ")");
  c.kd.constructor.compare_ii = u(p, "accel.kd.build.compare_ii");
  c.kd.constructor.pivot_cycles = u(p, "accel.kd.build.pivot_cycles", 0);
  c.kd.constructor.clock = c.clock;
  c.kd.search.ttus = u(p, "accel.kd.top_tree_units");
  c.kd.search.bus = u(p, "accel.kd.bucket_units");
  c.kd.search.dims_per_cycle = u(p, "accel.kd.dims_per_cycle");
  c.kd.search.bu_point_ii = u(p, "accel.kd.bucket_unit_point_ii");
  c.kd.search.ttu_node_cycles = u(p, "accel.kd.top_tree_unit_node_cycles");
  c.kd.search.bu_pipeline_cycles = u(p, "accel.kd.bucket_unit_pipeline_cycles", 0);
  c.kd.search.dispatch_cycles = u(p, "accel.kd.dispatch_cycles", 0);
  c.kd.search.line_issue_interval = u(p, "accel.kd.line_issue_interval");
  c.kd.search.top_cache = cache(p, "accel.kd.top_cache", T);
  c.kd.search.bucket_cache = cache(p, "accel.kd.bucket_cache", T);
  c.kd.search.clock = c.clock;
  c.ncache.enabled = p.get_bool("accel.pqr.ncache.enabled");
  c.ncache.capacity_bytes = u(p, "accel.pqr.ncache.size", 8);
  c.ncache.tag_entries = u(p, "accel.pqr.ncache.tags");
  c.ncache.burst_entries = u(p, "accel.pqr.ncache.burst_entries");
  c.ncache.read_latency_cycles = u(p, "accel.pqr.ncache.read_latency");
  c.ncache.write_latency_cycles = u(p, "accel.pqr.ncache.write_latency");
  c.ncache.tag_lookup_cycles = u(p, "accel.pqr.ncache.tag_cycles", 0);
  c.ncache.clock = c.clock;
  c.bfifo.enabled = p.get_bool("accel.pqr.bfifo.enabled");
  c.bfifo.threshold = u(p, "accel.pqr.bfifo.threshold");
  c.bfifo.in_per_cycle = u(p, "accel.pqr.bfifo.in_per_cycle");
  c.bfifo.min_round_lanes = u(p, "accel.pqr.bfifo.min_round_lanes", 0);
  c.bfifo.banks = c.point_mem.banks;
  c.bfifo.bank_width_bytes = c.point_mem.bank_width_bytes;
  c.bfifo.point_memory_bytes = c.point_mem.size_bytes;
  c.bfifo.storage_bytes = uint64_t(c.bfifo.banks) * c.bfifo.threshold * c.bfifo.entry_bytes;
  c.bfifo.clock = c.clock;
  c.qid.enabled = p.get_bool("accel.pqr.qid.enabled");
  c.qid.width = u(p, "accel.pqr.qid.width");
  c.qid.check_cycles = u(p, "accel.pqr.qid.check_cycles", 0);
  c.qid.clock = c.clock;
  c.tree.heap_bytes = static_cast<uint32_t>(c.heap_mem.size_bytes);
  c.tree.compare_cycles = u(p, "accel.tree.compare_cycles", 0);
  c.tree.init_burst_entries = u(p, "accel.tree.init_burst_entries");
  c.tree.scan_burst = u(p, "accel.tree.scan_burst");
  c.tree.clock = c.clock;
  c.tree_units = u(p, "accel.tree.units");
  if (c.tree_units > 255) throw InputError("accel.tree.units=" + p.get("accel.tree.units"), "at most 255 (CAPS.MAX_TREES is 8 bits)");
  c.split.max_bins = u(p, "accel.split.max_bins", 2);
  c.split.axis_pipelines = u(p, "accel.split.axis_pipelines");
  c.split.points_per_cycle = u(p, "accel.split.points_per_cycle");
  c.split.lzr_bits_per_cycle = u(p, "accel.split.lzr_bits_per_cycle");
  c.split.sort_cycles_per_point = u(p, "accel.split.sort_cycles_per_point", 0);
  c.split.clock = c.clock;
  c.arbiter.claims_per_cycle = u(p, "accel.arbiter.claims_per_cycle");
  c.arbiter.compare_cycles = u(p, "accel.arbiter.compare_cycles", 0);
  c.arbiter.clock = c.clock;
  c.manager.table_cycles = u(p, "accel.manager.table_cycles", 0);
  c.manager.round_cycles = u(p, "accel.manager.round_cycles", 0);
  c.manager.clock = c.clock;
  c.minconn.units = u(p, "accel.min_connect.units");
  c.minconn.ii = u(p, "accel.min_connect.ii");
  c.minconn.compare_cycles = u(p, "accel.min_connect.compare_cycles", 0);
  c.minconn.distance_cycles = u(p, "accel.min_connect.distance_cycles", 0);
  // Without the neighbour cache a list is addresses only: the units recompute the edge costs.
  c.minconn.costs_in_list = c.ncache.enabled;
  c.minconn.dims_per_cycle = c.kd.search.dims_per_cycle;
  c.minconn.clock = c.clock;
  c.collision.units = u(p, "accel.collision.units");
  c.collision.cell_step_cycles = u(p, "accel.collision.cell_step_cycles");
  c.collision.request_cycles = u(p, "accel.collision.request_cycles", 0);
  c.collision.response_cycles = u(p, "accel.collision.response_cycles", 0);
  c.collision.state_check_cycles = u(p, "accel.collision.state_check_cycles", 0);
  c.collision.traversal_setup_cycles = u(p, "accel.collision.traversal_setup_cycles", 0);
  c.collision.edge_setup_cycles = u(p, "accel.collision.edge_setup_cycles", 0);
  c.collision.interpolate_cycles = u(p, "accel.collision.interpolate_cycles", 0);
  c.collision.sincos_cycles = u(p, "accel.collision.sincos_cycles", 0);
  c.collision.fk_link_cycles = u(p, "accel.collision.fk_link_cycles", 0);
  c.collision.line_bytes = u(p, "accel.collision.line_bytes", 0);
  c.collision.clock = c.clock;
  c.dma.burst_bytes = u(p, "accel.dma.burst_bytes", 4);
  c.dma.setup_cycles = u(p, "accel.dma.setup_cycles", 0);
  c.dma.clock = c.clock;
  // The blocks' own consistency rules, reported against the parameters that set them.
  const std::pair<const char*, std::string> checks[] = {
      {"accel.pqr.ncache.*", NeighbourCache::config_error(c.ncache)},
      {"accel.pqr.bfifo.*", BalanceFifo::config_error(c.bfifo)},
      {"accel.pqr.qid.*", QueryIdentifier::config_error(c.qid)},
      {"accel.split.*", toolbox::SplitDetector::config_error(c.split)},
  };
  for (const auto& [name, err] : checks)
    if (!err.empty()) throw InputError(name, err);
  c.models = ArboristAccel::read_models([&p](const std::string& n) { return p.get(n); });
  c.control.clock = c.clock;
  c.control.issue_cycles = u(p, "accel.control.issue_cycles", 0);
  c.control.commit_cycles = u(p, "accel.control.commit_cycles", 0);
  c.control.sync_period = sc_core::sc_time(static_cast<double>(u(p, "accel.control.sync_ns", 0)), sc_core::SC_NS);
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
