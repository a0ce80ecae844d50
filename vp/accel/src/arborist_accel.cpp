#include "arborist/vp/accel/arborist_accel.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/rtl/balance_fifo_rtl.hpp"
#include "arborist/rtl/bucket_datapath_rtl.hpp"
#include "arborist/rtl/collision_rtl.hpp"
#include "arborist/rtl/commit_arbiter_rtl.hpp"
#include "arborist/rtl/min_connect_rtl.hpp"
#include "arborist/rtl/query_filter_rtl.hpp"
#include "arborist/rtl/query_identifier_rtl.hpp"
#include "arborist/rtl/reorder_buffer_rtl.hpp"
#include "arborist/rtl/split_detector_rtl.hpp"
#include "arborist/rtl/tree_unit_rtl.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace rm = regmap;

namespace {
ControlUnit::Config control_config(const ArboristAccel::Config& c) {
  ControlUnit::Config k = c.control;
  k.clock = c.clock;
  k.ram_base = c.ram_base;
  k.ram_size = c.ram_size;
  k.state_mem_bytes = c.state_mem.size_bytes;
  k.map_mem_bytes = c.map_mem.size_bytes;
  k.kd_index_bytes = c.kd.index_memory.size_bytes;
  k.kd_tree_bytes = c.kd.tree_memory.size_bytes;
  k.kd_bucket_size = c.kd.constructor.bucket_size;
  k.max_trees = c.tree_units;
  k.max_hist_bins = c.split.max_bins;
  k.variants_mask =
      1u << static_cast<unsigned>(rm::Variant::FMT) | 1u << static_cast<unsigned>(rm::Variant::ARBORIST) |
      1u << static_cast<unsigned>(rm::Variant::BFMT) | 1u << static_cast<unsigned>(rm::Variant::IAFMT) |
      1u << static_cast<unsigned>(rm::Variant::IABFMT) | 1u << static_cast<unsigned>(rm::Variant::ARBORIST_EXACT);
  return k;
}
MultiBankSram::Config point_sram_config(const ArboristAccel::Config& c) {
  MultiBankSram::Config s = c.point_mem;
  if (c.point_record_rows) s.size_bytes = PointMemory::record_sram_bytes(s.size_bytes, s.bank_width_bytes);
  return s;
}
constexpr const char* kTlm = "tlm";
constexpr const char* kRtl = "rtl";

bool has_rtl(const std::string& block) {
  const auto& r = ArboristAccel::rtl_blocks();
  return std::find(r.begin(), r.end(), block) != r.end();
}
std::string known_models(const std::string& block) { return has_rtl(block) ? "tlm, rtl" : "tlm"; }
bool is_rtl(const ArboristAccel::Config& c, const std::string& block) {
  const auto it = c.models.find(block);
  return it != c.models.end() && it->second == kRtl;
}
}  // namespace

const std::vector<std::string>& ArboristAccel::model_blocks() {
  static const std::vector<std::string> b = {"kd",        "kd.search.bucket_datapath",
                                             "kd.hqd.qf", "pqr.ncache",
                                             "pqr.bfifo", "pqr.qid",
                                             "tree",      "min_connect",
                                             "collision", "split",
                                             "arbiter",   "manager",
                                             "dma",       "sampler",
                                             "lpe.rob"};
  return b;
}

const std::vector<std::string>& ArboristAccel::rtl_blocks() {
  static const std::vector<std::string> b = {
      "pqr.bfifo",   "split",   "arbiter",   "tree",      "pqr.qid",
      "min_connect", "lpe.rob", "kd.hqd.qf", "collision", "kd.search.bucket_datapath"};
  return b;
}

std::map<std::string, std::string> ArboristAccel::read_models(
    const std::function<std::string(const std::string&)>& get) {
  std::map<std::string, std::string> m;
  for (const std::string& b : model_blocks()) {
    const std::string name = "accel." + b + ".model", v = get(name);
    if (v != kTlm && !(v == kRtl && has_rtl(b)))
      throw InputError(name + "=" + v, "unknown block model (known: " + known_models(b) + ")");
    m[b] = v;
  }
  return m;
}

std::vector<ArboristAccel::ActiveRtl> ArboristAccel::rtl_blocks_active() const {
  std::vector<ActiveRtl> v;
  if (arbiter_rtl) v.push_back({"arbiter", arbiter_rtl.get()});
  if (bfifo_rtl) v.push_back({"pqr.bfifo", bfifo_rtl.get()});
  if (split_rtl) v.push_back({"split", split_rtl.get()});
  if (!trees_rtl.empty()) v.push_back({"tree", trees_rtl[0]});  // --wave: unit 0
  if (qid_rtl) v.push_back({"pqr.qid", qid_rtl.get()});
  if (min_connect_rtl) v.push_back({"min_connect", min_connect_rtl.get()});
  if (!robs_rtl.empty()) v.push_back({"lpe.rob", robs_rtl[0]});  // --wave: unit 0
  if (qf_rtl) v.push_back({"kd.hqd.qf", qf_rtl.get()});
  if (bu_rtl) v.push_back({"kd.search.bucket_datapath", bu_rtl.get()});
  if (collision_rtl) v.push_back({"collision", collision_rtl.get()});
  return v;
}

ControlUnit::Blocks ArboristAccel::make_blocks(const Config& cfg) {
  for (const auto& [block, model] : cfg.models)
    if (model != kTlm && !(model == kRtl && has_rtl(block)))
      throw std::invalid_argument("accel." + block + ".model=" + model +
                                  ": unknown block model (known: " + known_models(block) + ")");
  toolbox::CommitArbiterIf* arb = &arbiter;
  if (arbiter_rtl) arb = arbiter_rtl.get();
  pqr::BalanceFifoIf* bf = &bfifo;
  if (bfifo_rtl) bf = bfifo_rtl.get();
  toolbox::SplitDetectorIf* sd = &split;
  if (split_rtl) sd = split_rtl.get();
  toolbox::MinConnectIf* mc = &min_connect;
  if (min_connect_rtl) mc = min_connect_rtl.get();
  toolbox::CollisionIf* cd = &collision;
  if (collision_rtl) cd = collision_rtl.get();
  pqr::QueryIdentifierIf* qi = &qid;
  if (qid_rtl) qi = qid_rtl.get();
  kdtree::QueryFilterIf* qf = &kd.hqd.qf;
  if (qf_rtl) qf = qf_rtl.get();
  kd.hqd.use_filter(*qf);
  kdtree::BucketDatapathIf* bd = &kd.search.bucket_datapath;
  if (bu_rtl) bd = bu_rtl.get();
  kd.search.set_bucket_datapath(bd);
  std::vector<TreeUnitIf*> units;
  for (TreeUnitBase& u : trees) units.push_back(&u);
  std::vector<lpe::ReorderBufferIf*> rbs;
  for (lpe::ReorderBufferBase& r : robs) rbs.push_back(&r);
  return ControlUnit::Blocks{&regs, &dma, &points, &point_sram, &kd, &ncache, bf,       qi,
                             units, mc,   cd,      &manager,    sd,  arb,     &sampler, rbs};
}

ArboristAccel::ArboristAccel(sc_core::sc_module_name name, const Config& cfg)
    : sc_module(name),
      point_sram("point_sram", point_sram_config(cfg)),
      state_mem("state_mem", cfg.state_mem),
      map_mem("map_mem", cfg.map_mem),
      heap_mems("heap_mem", cfg.tree_units,
                [&cfg](const char* n, size_t) { return new MultiBankSram(n, cfg.heap_mem); }),
      points("points", cfg.point_mem.size_bytes, cfg.point_record_rows ? cfg.point_mem.bank_width_bytes : 0),
      regs("regs", cfg.reg_access_latency),
      dma("dma", cfg.dma),
      kd("kd", cfg.kd),
      qf_rtl(is_rtl(cfg, "kd.hqd.qf") ? std::make_unique<rtl::QueryFilterRtl>("qf_rtl", cfg.kd.hqd.filter())
                                      : nullptr),
      bu_rtl(is_rtl(cfg, "kd.search.bucket_datapath")
                 ? std::make_unique<rtl::BucketDatapathRtl>("bu_rtl", kdtree::KdSearch::datapath_config(cfg.kd.search))
                 : nullptr),
      sampler("sampler", cfg.sampler),
      ncache("ncache", cfg.ncache),
      bfifo("bfifo", cfg.bfifo),
      bfifo_rtl(is_rtl(cfg, "pqr.bfifo") ? std::make_unique<rtl::BalanceFifoRtl>("bfifo_rtl", cfg.bfifo) : nullptr),
      qid("qid", cfg.qid),
      qid_rtl(is_rtl(cfg, "pqr.qid") ? std::make_unique<rtl::QueryIdentifierRtl>("qid_rtl", cfg.qid) : nullptr),
      trees("tree", cfg.tree_units,
            [this, &cfg](const char* n, size_t) -> TreeUnitBase* {
              if (!is_rtl(cfg, "tree")) return new TreeUnit(n, cfg.tree);
              trees_rtl.push_back(new rtl::TreeUnitRtl(n, cfg.tree));
              return trees_rtl.back();
            }),
      robs("rob", std::max(1u, cfg.tree_units),
           [this, &cfg](const char* n, size_t) -> lpe::ReorderBufferBase* {
             lpe::ReorderBufferBase::Config rc = cfg.control.lpe;
             rc.clock = cfg.clock;
             if (!is_rtl(cfg, "lpe.rob")) return new lpe::ReorderBuffer(n, rc);
             robs_rtl.push_back(new rtl::ReorderBufferRtl(n, rc));
             return robs_rtl.back();
           }),
      manager("manager", cfg.manager),
      split("split", cfg.split),
      split_rtl(is_rtl(cfg, "split") ? std::make_unique<rtl::SplitDetectorRtl>("split_rtl", cfg.split, cfg.tree_units)
                                     : nullptr),
      arbiter("arbiter", cfg.arbiter),
      arbiter_rtl(is_rtl(cfg, "arbiter") ? std::make_unique<rtl::CommitArbiterRtl>("arbiter_rtl", cfg.arbiter)
                                         : nullptr),
      min_connect("min_connect", cfg.min_connect),
      min_connect_rtl(is_rtl(cfg, "min_connect")
                          ? std::make_unique<rtl::MinConnectRtl>("min_connect_rtl", cfg.min_connect, cfg.state_mem)
                          : nullptr),
      collision("collision", cfg.collision),
      collision_rtl(is_rtl(cfg, "collision")
                        ? std::make_unique<rtl::CollisionRtl>("collision_rtl", cfg.collision, collision)
                        : nullptr),
      control("control", control_config(cfg), make_blocks(cfg)),
      bus("bus"),
      cfg_(cfg) {
  // Memories read by several blocks: each block binds its own port to the memory.
  // Point Memory: every reader has its own port into the front, which splits on-chip / spill.
  points.sram.bind(point_sram.socket);
  points.spill.bind(bus.socket);
  kd.bind_point_memory(points);
  sampler.point_port.socket.bind(points.socket);
  sampler.index_port.socket.bind(kd.index_memory.socket);
  qid.points.socket.bind(points.socket);
  control.point_port.socket.bind(points.socket);
  control.pointw_port.socket.bind(points.socket);
  control.kd_index_port.socket.bind(kd.index_memory.socket);
  control.kd_tree_port.socket.bind(kd.tree_memory.socket);
  // State table: the tree unit writes, the query identifier and min-connect read.
  for (size_t u = 0; u < trees.size(); ++u) {
    trees[u].state_port.socket.bind(state_mem.socket);
    trees[u].heap_port.socket.bind(heap_mems[u].socket);
    trees[u].spill_port.socket.bind(bus.socket);
    trees[u].index_port.socket.bind(kd.index_memory.socket);
  }
  split.point_port.socket.bind(points.socket);
  if (split_rtl) split_rtl->point_port.socket.bind(points.socket);
  qid.states.socket.bind(state_mem.socket);
  if (qid_rtl) {
    qid_rtl->points.socket.bind(points.socket);
    qid_rtl->states.socket.bind(state_mem.socket);
  }
  min_connect.state_port.socket.bind(state_mem.socket);
  min_connect.point_port.socket.bind(points.socket);
  if (min_connect_rtl) min_connect_rtl->state_port.socket.bind(state_mem.socket);
  control.state_port.socket.bind(state_mem.socket);
  // Map memory: the DMA writes it (through the control unit's port), the collision units read.
  control.map_port.socket.bind(map_mem.socket);
  collision.map_port.socket.bind(map_mem.socket);
  if (collision_rtl) collision_rtl->map_port.socket.bind(map_mem.socket);
  dma.bus.socket.bind(bus.socket);

  regs.set_hw(rm::Reg::POINT_MEM_BYTES, static_cast<uint32_t>(cfg.point_mem.size_bytes));
  regs.set_hw(rm::Reg::MAP_MEM_BYTES, static_cast<uint32_t>(cfg.map_mem.size_bytes));
  regs.set_hw(rm::Reg::CAPS, rm::make<rm::field::CAPS_MAX_TREES>(cfg.tree_units) |
                                 rm::make<rm::field::CAPS_MAX_DIMS>(rm::ARBORIST_MAX_DIMS) |
                                 rm::make<rm::field::CAPS_MAX_LOOKAHEAD>(control.decoder_limits().max_lookahead));
  regs.on_command([this](rm::Reg r, uint32_t bits, const sc_core::sc_time& d) { control.command(r, bits, d); });
  regs.on_write([this](rm::Reg r, uint32_t v) { on_write(r, v); });
  // Configuration registers (VARIANT .. HOST_KD_BYTES) are frozen while a query runs.
  regs.on_accept([this](rm::Reg r) {
    const uint32_t o = rm::offset_of(r);
    const bool config = o >= rm::offset_of(rm::Reg::VARIANT) && o <= rm::offset_of(rm::Reg::HOST_KD_BYTES);
    if (config && control.busy()) {
      SC_REPORT_WARNING("arborist/vp/control/regs", "configuration register written while BUSY: the write is dropped");
      return false;
    }
    return true;
  });
  control.on_collect([this](CounterList& l) { add_counters(l); });
  control.on_reset_counters([this] { reset_counters(); });
  regs.sync_when([this] { return control.busy(); });
}

ArboristAccel::~ArboristAccel() = default;

void ArboristAccel::on_write(rm::Reg r, uint32_t v) {
  if (r != rm::Reg::COUNTER_SELECT) return;
  const auto& e = control.counters().entries();
  const uint64_t value = v < e.size() ? e[v].second : 0;
  regs.set_hw(rm::Reg::COUNTER_VALUE_LO, static_cast<uint32_t>(value));
  regs.set_hw(rm::Reg::COUNTER_VALUE_HI, static_cast<uint32_t>(value >> 32));
}

void ArboristAccel::add_counters(CounterList& l) const {
  const ControlUnit::Summary& s = control.summary();
  l.add("accel.cycles", s.cycles);
  l.add("accel.build_cycles", s.build_cycles);
  l.add("accel.search_cycles", s.search_cycles);
  l.add("accel.dma_cycles", s.dma_cycles);
  control.collect_counters(l);
  if (control.iterative()) {
    control.collect_informed_counters(l);
    sampler.add_counters(l, "accel.sampler");
  }
  if (control.host_build_mode()) control.collect_host_build_counters(l);
  dma.add_counters(l, "accel.dma");
  kd.add_counters(l, "accel.kd", s.cycles);
  ncache.add_counters(l, "accel.pqr.ncache");
  if (bfifo_rtl)
    bfifo_rtl->add_counters(l, "accel.pqr.bfifo");
  else
    bfifo.add_counters(l, "accel.pqr.bfifo");
  if (qid_rtl)
    qid_rtl->add_counters(l, "accel.pqr.qid");
  else
    qid.add_counters(l, "accel.pqr.qid");
  std::vector<const TreeUnitBase*> units;
  for (const TreeUnitBase& u : trees) units.push_back(&u);
  TreeUnit::add_total_counters(l, "accel.tree", units);
  // Utilisation: busy cycles per million cycles of the query (CYCLES), rounded down; the total
  // is the units' mean.
  uint64_t busy = 0;
  for (const TreeUnitBase& u : trees) busy += u.busy_cycles();
  const auto ppm = [&s](uint64_t b, uint64_t n) { return s.cycles && n ? b * 1000000 / (s.cycles * n) : 0; };
  l.add("accel.tree.utilisation_ppm", ppm(busy, trees.size()));
  if (trees.size() > 1)
    for (size_t u = 0; u < trees.size(); ++u) {
      trees[u].add_counters(l, "accel.tree.unit" + std::to_string(u));
      l.add("accel.tree.unit" + std::to_string(u) + ".utilisation_ppm", ppm(trees[u].busy_cycles(), 1));
    }
  manager.add_counters(l, "accel.manager");
  if (split_rtl)
    split_rtl->add_counters(l, "accel.split");
  else
    split.add_counters(l, "accel.split");
  if (arbiter_rtl)
    arbiter_rtl->add_counters(l, "accel.arbiter");
  else
    arbiter.add_counters(l, "accel.arbiter");
  if (min_connect_rtl)
    min_connect_rtl->add_counters(l, "accel.min_connect");
  else
    min_connect.add_counters(l, "accel.min_connect");
  if (collision_rtl)
    collision_rtl->add_counters(l, "accel.collision");
  else
    collision.add_counters(l, "accel.collision");
  // Each memory's counters under its parameters' prefix; Tree Unit u > 0's heap SRAM under .unit<u>.
  l.add("accel.point_mem.spilled_accesses", points.spilled_accesses());
  vp::add_counters(l, "accel.point_mem", point_sram);
  vp::add_counters(l, "accel.state_mem", state_mem);
  for (size_t u = 0; u < heap_mems.size(); ++u)
    vp::add_counters(l, u == 0 ? std::string("accel.heap_mem") : "accel.heap_mem.unit" + std::to_string(u),
                     heap_mems[u]);
  vp::add_counters(l, "accel.map_mem", map_mem);
  kd.add_memory_counters(l, "accel.kd");
}

void ArboristAccel::set_timeline(Timeline* tl) {
  control.set_timeline(tl);
  dma.set_timeline(tl);
  kd.constructor.set_timeline(tl);
  kd.search.set_timeline(tl);
  for (size_t u = 0; u < trees.size(); ++u) trees[u].set_timeline(tl, u);
  min_connect.set_timeline(tl);
  collision.set_timeline(tl);
  split.set_timeline(tl);
  arbiter.set_timeline(tl);
}

void ArboristAccel::reset_counters() {
  sampler.reset_counters();
  dma.reset_counters();
  kd.reset_counters();
  ncache.reset_counters();
  bfifo.reset_counters();
  if (bfifo_rtl) bfifo_rtl->reset_counters();
  qid.reset_counters();
  if (qid_rtl) qid_rtl->reset_counters();
  for (TreeUnitBase& u : trees) u.reset_counters();
  manager.reset_counters();
  split.reset_counters();
  if (split_rtl) split_rtl->reset_counters();
  arbiter.reset_counters();
  if (arbiter_rtl) arbiter_rtl->reset_counters();
  min_connect.reset_counters();
  if (min_connect_rtl) min_connect_rtl->reset_counters();
  collision.reset_counters();
  if (collision_rtl) collision_rtl->reset_counters();
  points.reset_counters();
  point_sram.reset_counters();
  state_mem.reset_counters();
  for (MultiBankSram& m : heap_mems) m.reset_counters();
  map_mem.reset_counters();
}

}  // namespace arborist::vp
