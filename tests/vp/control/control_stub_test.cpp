// The control layer on its own: a ControlUnit whose blocks are stubs behind the blocks'
// interfaces (a brute-force KD search, a scripted collision detector, a heap in a std::multiset
// per Tree Unit, ...), sharing one state table and the points of a hand-made roadmap. The
// register block, the memories the control unit reads itself, the Manager and the Commit
// Arbiter are the real ones. Each TEST runs in its own process (SystemC cannot be reset).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <systemc>

#include "../support/run_in_thread.hpp"

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/vp/control/accel_reg_block.hpp"
#include "arborist/vp/control/control_unit.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/arborist_manager.hpp"
#include "arborist/vp/toolbox/commit_arbiter.hpp"

namespace {

using namespace arborist;
using namespace arborist::vp;
namespace rm = arborist::regmap;
using accel::NeighbourEntry;
using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using rm::Reg;
using sc_core::sc_time;

constexpr uint64_t kRam = 0x80000000u, kSamples = 0x80001000u, kMap = 0x80002000u, kResult = 0x80003000u;
const accel::Clock kClock{};
const sc_time kCycle = kClock.cycles(1);

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

// What the stubs share: the roadmap's points by slot (the stub KD build keeps slot = id), the
// state table, and where an error response is to come from.
struct World {
  int dims = 2;
  std::vector<float> pts;  // slot-major
  std::vector<NodeState> states;
  std::vector<uint8_t> ram = std::vector<uint8_t>(0x10000, 0);  // system RAM from kRam
  const float* point(Slot s) const { return pts.data() + size_t(s) * dims; }
  uint32_t n() const { return uint32_t(pts.size() / dims); }
  std::string fail;  // the block that answers an error ("kd", "cd")
};

struct StubDma : DmaIf {
  World& w;
  explicit StubDma(World& world) : w(world) {}
  bool copy_in(uint64_t src, accel::MemPort& dst, uint64_t dst_addr, uint64_t bytes, sc_time& t) override {
    if (bytes == 0) return true;
    return dst.write(dst_addr, w.ram.data() + (src - kRam), uint32_t(bytes), t) == tlm::TLM_OK_RESPONSE;
  }
  std::vector<uint64_t> writes;  // every write_out's destination
  bool write_out(uint64_t dst, const void* data, uint64_t bytes, sc_time& t) override {
    writes.push_back(dst);
    if (dst < kRam || dst - kRam + bytes > w.ram.size()) return false;
    std::memcpy(w.ram.data() + (dst - kRam), data, bytes);
    t += kCycle;
    return true;
  }
  void transfer_batch(const std::vector<DmaRequest>& in, std::vector<DmaResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) out[i] = transfer(in[i]);
  }
};

struct StubPoints : PointMemoryIf {
  uint64_t capacity() const override { return 64 * 1024; }
  void set_dims(unsigned) override {}
  void set_spill(uint64_t, uint64_t) override {}
};

// Every point within the radius, by brute force; one cycle per query.
struct StubKd : kdtree::KdIf {
  World& w;
  Metric<float> metric;
  float radius = 0;
  explicit StubKd(World& world) : w(world) {}
  kdtree::BuildStatus build(uint32_t n, int, kdtree::BuildResult& r, sc_time& t, accel::Waiter*) override {
    r = kdtree::BuildResult{};
    r.nodes = 1;
    r.start_slot = 0;
    r.goal_slot = n - 1;
    t += kCycle;
    return kdtree::BuildStatus::Ok;
  }
  kdtree::BuildStatus rebuild(uint32_t n, int d, kdtree::BuildResult& r, sc_time& t, accel::Waiter* wt) override {
    return build(n, d, r, t, wt);
  }
  void adopt(uint32_t, uint32_t, int) override {}
  bool configure(int, const Metric<float>& m, float r) override {
    metric = m;
    radius = r;
    return true;
  }
  kdtree::HqdCaps hqd_caps() const override { return {64, 0}; }  // no query distributor
  uint64_t queries_filtered() const override { return 0; }
  bool configure_hqd(unsigned sets, bool) override { return sets == 0; }
  bool radius_search(const float* q, Slot exclude, std::vector<NeighbourEntry>& out, sc_time& t,
                     std::vector<sc_time>* at) override {
    t += kCycle;
    for (Slot s = 0; s < w.n(); ++s) {
      const float d = metric.dist(q, w.point(s));
      if (s != exclude && d <= radius) out.push_back({s, d});
    }
    if (at) at->assign(out.size(), t);
    return w.fail != "kd";
  }
  void radius_search_batch(const std::vector<kdtree::NearRequest>& in,
                           std::vector<kdtree::NearResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].list.clear();
      out[i].done = in[i].issue;
      out[i].ok = radius_search(in[i].q, in[i].exclude, out[i].list, out[i].done, &out[i].at);
    }
  }
};

struct StubCache : pqr::NeighbourCacheIf {  // disabled: every Near() is a query
  bool enabled() const override { return false; }
  bool lookup(Slot, sc_time&) override { return false; }
  void read_list(Slot, std::vector<NeighbourEntry>& out, std::vector<sc_time>& at, sc_time&) override {
    out.clear();
    at.clear();
  }
  bool write_list(Slot, const std::vector<NeighbourEntry>&, const std::vector<sc_time>& at,
                  std::vector<sc_time>& written, sc_time&) override {
    written = at;
    return false;
  }
  void lookup_read_batch(const std::vector<pqr::ListReadRequest>& in,
                         std::vector<pqr::ListReadResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].hit = false;
      out[i].list.clear();
      out[i].at.clear();
      out[i].done = in[i].issue;
    }
  }
  void write_list_batch(const std::vector<pqr::ListWriteRequest>& in,
                        std::vector<pqr::ListWriteResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].done = in[i].issue;
      out[i].cached = write_list(in[i].owner, *in[i].list, *in[i].at, out[i].written, out[i].done);
    }
  }
  void release(Slot) override {}
  bool pin(Slot) override { return false; }
  void unpin(Slot) override {}
  uint64_t pinned_entries() const override { return 0; }
  uint64_t capacity_entries() const override { return 0; }
  void invalidate_all() override {}
};

struct StubFifo : pqr::BalanceFifoIf {  // pass-through
  void set_dims(unsigned) override {}
  void balance(const std::vector<NeighbourEntry>& in, const std::vector<sc_time>& in_at, const sc_time& end,
               std::vector<NeighbourEntry>& out, std::vector<sc_time>& out_at, sc_time& t) override {
    out = in;
    out_at = in_at;
    t = std::max(t, end);
  }
  void balance_batch(const std::vector<pqr::BalanceRequest>& in, std::vector<pqr::BalanceResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].done = in[i].issue;
      balance(*in[i].list, *in[i].at, in[i].end, out[i].list, out[i].at, out[i].done);
    }
  }
};

// PropagatingPoints from the shared state table; one cycle after the last entry arrives.
struct StubQid : pqr::QueryIdentifierIf {
  World& w;
  explicit StubQid(World& world) : w(world) {}
  bool run(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at, const pqr::Origin* z,
           std::vector<pqr::ValidQuery>& out, sc_time& t) {
    for (size_t i = 0; i < list.size(); ++i) t = std::max(t, at[i]);
    t += kCycle;
    for (const NeighbourEntry& e : list) {
      const NodeState& st = w.states[e.slot];
      const bool ok = st.set() == NodeSet::Unvisited || (z && z->overriding && st.tree() != z->tree && st.g > z->g);
      if (!ok) continue;
      pqr::ValidQuery v{e.slot, e.cost, {}, st, t};
      std::memcpy(v.point.data(), w.point(e.slot), sizeof(float) * w.dims);
      out.push_back(v);
    }
    return true;
  }
  bool identify(const std::vector<NeighbourEntry>& l, const std::vector<sc_time>& at, int,
                std::vector<pqr::ValidQuery>& out, sc_time& t) override {
    return run(l, at, nullptr, out, t);
  }
  bool identify(const std::vector<NeighbourEntry>& l, const std::vector<sc_time>& at, int, const pqr::Origin& z,
                std::vector<pqr::ValidQuery>& out, sc_time& t) override {
    return run(l, at, &z, out, t);
  }
  void identify_batch(const std::vector<pqr::IdentifyRequest>& in, int,
                      std::vector<pqr::IdentifyResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].valid.clear();
      out[i].done = in[i].issue;
      out[i].ok = run(*in[i].list, *in[i].at, in[i].origin, out[i].valid, out[i].done);
    }
  }
  void set_state_base(uint64_t) override {}
};

// The open neighbour with the lowest g + c, ties to the lower id.
struct StubMinConnect : MinConnectIf {
  World& w;
  explicit StubMinConnect(World& world) : w(world) {}
  void begin() override {}
  void configure(int, const Metric<float>&) override {}
  void set_state_base(uint64_t) override {}
  Choice find(const std::vector<NeighbourEntry>& near_x, const float*, sc_time& t, const Eligibility& who) override {
    t += kCycle;
    Choice c;
    for (const NeighbourEntry& e : near_x) {
      const NodeState& st = w.states[e.slot];
      if (st.set() != NodeSet::Open || (who.own_tree_only && st.tree() != who.tree)) continue;
      const float cost = st.g + e.cost;
      if (cost < c.cost || (cost == c.cost && st.id < c.parent_id)) c = Choice{e.slot, cost, st.id, true};
    }
    return c;
  }
  void find_batch(const std::vector<Request>& in, std::vector<Response>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].done = in[i].issue;
      out[i].choice = find(*in[i].near_x, in[i].x, out[i].done, in[i].who);
    }
  }
};

// The answer is a script: blocked(a, b) says which edges collide.
struct StubCollision : toolbox::CollisionIf {
  World& w;
  std::function<bool(const float*, const float*)> blocked = [](const float*, const float*) { return false; };
  uint64_t edges = 0;
  explicit StubCollision(World& world) : w(world) {}
  void configure(const toolbox::MapGeometry&) override {}
  bool inside_space(const float*) const override { return true; }
  bool state_valid(const float*, sc_time& t) override {
    t += kCycle;
    return true;
  }
  bool edge_valid(const float* a, const float* b, sc_time& t) override {
    ++edges;
    t += kCycle;
    return !blocked(a, b) && !blocked(b, a);
  }
  void edge_valid_batch(const std::vector<toolbox::EdgeRequest>& in,
                        std::vector<toolbox::EdgeResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].done = in[i].issue;
      out[i].valid = edge_valid(in[i].a, in[i].b, out[i].done);
      out[i].error = read_error();
    }
  }
  bool read_error() const override { return w.fail == "cd"; }
};

// A heap of (g, id, slot) and the shared state table.
struct StubTree : TreeUnitIf {
  World& w;
  std::multiset<std::tuple<float, uint32_t, Slot>> heap;
  explicit StubTree(World& world) : w(world) {}
  void set_state_base(uint64_t) override {}
  uint64_t state_base() const override { return 0; }
  Status begin(uint32_t n, uint64_t, uint64_t, sc_time& t) override {
    w.states.assign(n, NodeState{});
    for (Slot s = 0; s < n; ++s) w.states[s] = NodeState{std::numeric_limits<float>::infinity(), accel::kNoSlot, s, 0};
    heap.clear();
    t += kCycle;
    return Status::Ok;
  }
  void begin_heap(uint64_t, uint64_t) override { heap.clear(); }
  bool empty() const override { return heap.empty(); }
  uint32_t size() const override { return static_cast<uint32_t>(heap.size()); }
  Slot top(sc_time& t) override { return top_entry(t).slot; }
  SramHeap::Entry top_entry(sc_time&) override { return {std::get<0>(*heap.begin()), std::get<2>(*heap.begin())}; }
  Status scan(std::vector<SramHeap::Entry>& out, sc_time& t) override {
    out.clear();
    for (const auto& e : heap) out.push_back({std::get<0>(e), std::get<2>(e)});
    t += kCycle;
    return Status::Ok;
  }
  Status push(float g, Slot s, sc_time& t) override {
    heap.insert({g, w.states[s].id, s});
    t += kCycle;
    return Status::Ok;
  }
  Status pop(sc_time& t) override {
    heap.erase(heap.begin());
    t += kCycle;
    return Status::Ok;
  }
  Status read_state(Slot s, NodeState& st, sc_time& t) override {
    st = w.states[s];
    t += kCycle;
    return Status::Ok;
  }
  void read_state_batch(const std::vector<ReadRequest>& in, std::vector<ReadResponse>& out) override {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      out[i].done = in[i].issue;
      out[i].status = read_state(in[i].slot, out[i].state, out[i].done);
    }
  }
  Status write_fields(Slot s, const NodeState& st, unsigned f, sc_time& t) override {
    NodeState& e = w.states[s];
    if (f & kG) e.g = st.g;
    if (f & kParent) e.parent = st.parent;
    if (f & kId) e.id = st.id;
    if (f & kFlags) e.flags = st.flags;
    t += kCycle;
    return Status::Ok;
  }
};

// The largest gap between a front's projections, per axis; a split at its middle when it is at
// least beta * radius wide.
struct StubSplit : toolbox::SplitDetectorIf {
  World& w;
  uint64_t requests = 0;
  explicit StubSplit(World& world) : w(world) {}
  toolbox::SplitDecision detect(const toolbox::SplitRequest& req, sc_time& t, bool& ok) override {
    ++requests;
    ok = true;
    t += kCycle;
    toolbox::SplitDecision best;
    for (int d = 0; d < req.dims; ++d) {
      std::vector<float> p;
      for (Slot s : *req.front) p.push_back(w.point(s)[d]);
      std::sort(p.begin(), p.end());
      for (size_t i = 1; i < p.size(); ++i) {
        const float gap = p[i] - p[i - 1];
        if (gap >= req.beta * req.radius && gap > best.width) best = {true, d, p[i - 1] + gap / 2, gap, 0};
      }
    }
    return best;
  }
  void track_begin(unsigned, const toolbox::SplitRequest&) override {}
  bool track(unsigned, Slot, int, const sc_time&) override { return true; }
  bool track_batch(const std::vector<toolbox::TrackUpdate>&) override { return true; }
  void track_clear(unsigned) override {}
  uint64_t tracked(unsigned) const override { return 0; }
  toolbox::SplitDecision decide_tracked(unsigned, float, float, sc_time&) override { return {}; }
};

MultiBankSram::Config sram_config(uint64_t bytes) {
  MultiBankSram::Config c;
  c.size_bytes = bytes;
  c.banks = 4;
  c.bank_width_bytes = 4;
  c.read_latency_cycles = 1;
  c.write_latency_cycles = 1;
  c.clock_period = kClock.period;
  return c;
}

// The control unit and its stub blocks, on a roadmap of start, samples and goal (slot = id).
struct Bench : sc_core::sc_module {
  World w;
  StubDma dma{w};
  StubPoints points;
  StubKd kd{w};
  StubCache ncache;
  StubFifo bfifo;
  StubQid qid{w};
  StubMinConnect min_connect{w};
  StubCollision collision{w};
  std::vector<StubTree> trees;
  sc_core::sc_vector<lpe::ReorderBuffer> robs;
  toolbox::ArboristManager manager{"manager", toolbox::ArboristManager::Config{}};
  StubSplit split{w};
  toolbox::CommitArbiter arbiter{"arbiter", toolbox::CommitArbiter::Config{}};
  AccelRegBlock regs{"regs", kCycle};
  sc_core::sc_signal<bool> irq{"irq"};
  accel::MemPort cpu{"cpu"};  // the register block's bus side (the test sets registers directly)
  MultiBankSram point_sram{"point_sram", sram_config(64 * 1024)};
  MultiBankSram state_sram{"state_sram", sram_config(64 * 1024)};
  MultiBankSram map_sram{"map_sram", sram_config(4096)};
  std::unique_ptr<ControlUnit> cu;

  Bench(const std::vector<float>& roadmap, unsigned units)
      : sc_module("bench"), trees(units, StubTree(w)), robs("rob", units, [](const char* n, size_t) {
          lpe::ReorderBuffer::Config rc;
          rc.clock = kClock;
          return new lpe::ReorderBuffer(n, rc);
        }) {
    w.pts = roadmap;
    regs.irq.bind(irq);
    cpu.socket.bind(regs.socket);
    ControlUnit::Config c;
    c.clock = kClock;
    c.ram_base = kRam;
    c.ram_size = w.ram.size();
    c.state_mem_bytes = state_sram.size();
    c.map_mem_bytes = map_sram.size();
    c.max_trees = units;
    c.variants_mask =
        1u << unsigned(rm::Variant::FMT) | 1u << unsigned(rm::Variant::ARBORIST) | 1u << unsigned(rm::Variant::BFMT);
    ControlUnit::Blocks b{&regs, &dma,         &points,    nullptr,  &kd,    &ncache,  &bfifo,  &qid,
                          {},    &min_connect, &collision, &manager, &split, &arbiter, nullptr, {}};
    for (StubTree& t : trees) b.trees.push_back(&t);
    for (lpe::ReorderBuffer& r : robs) b.robs.push_back(&r);
    cu = std::make_unique<ControlUnit>("control", c, b);
    cu->point_port.socket.bind(point_sram.socket);
    cu->pointw_port.socket.bind(point_sram.socket);
    cu->state_port.socket.bind(state_sram.socket);
    cu->map_port.socket.bind(map_sram.socket);
    cu->kd_index_port.socket.bind(state_sram.socket);  // the host build's ports (unused here)
    cu->kd_tree_port.socket.bind(state_sram.socket);
    // The query: start and goal inline, the samples in RAM, an empty 8 x 8 grid map.
    const uint32_t n = w.n() - 2;
    std::memcpy(w.ram.data() + (kSamples - kRam), roadmap.data() + 2, size_t(n) * 2 * 4);
    set(Reg::VARIANT, uint32_t(rm::Variant::FMT));
    set(Reg::DIMS, 2);
    set(Reg::NUM_SAMPLES, n);
    set(Reg::RADIUS, bits(1.5f));
    set(Reg::START0, bits(roadmap[0]));
    set(Reg::START1, bits(roadmap[1]));
    set(Reg::GOAL0, bits(roadmap[size_t(w.n() - 1) * 2]));
    set(Reg::GOAL1, bits(roadmap[size_t(w.n() - 1) * 2 + 1]));
    set(Reg::SAMPLES_ADDR, uint32_t(kSamples));
    set(Reg::MAP_ADDR, uint32_t(kMap));
    set(Reg::MAP_BYTES, 64);
    set(Reg::MAP_KIND, uint32_t(rm::MapKind::GRID2D));
    set(Reg::MAP_DIM0, 8);
    set(Reg::MAP_DIM1, 8);
    set(Reg::MAP_DIM2, 1);
    set(Reg::RESULT_ADDR, uint32_t(kResult));
    set(Reg::RESULT_BYTES, 4096);
  }
  void set(Reg r, uint32_t v) { regs.set_hw(r, v); }
  // Runs one query to its end.
  const ControlUnit::Summary& run() {
    test::run_in_thread([this] { cu->command(Reg::CTRL, rm::field::CTRL_START::mask, sc_core::SC_ZERO_TIME); });
    return cu->summary();
  }
};

// S(0,0), 1 (1,0), 2 (2,0), 3 (3,0), 4 (2,1), G (4,0); radius 1.5. FMT* by hand: S, 1, 2 (via 1),
// 4 (via 1), 3 (via 2), G (via 3); five expansions (S, 1, 2, 4, 3) before G is the top.
const std::vector<float> kLine = {0, 0, 1, 0, 2, 0, 3, 0, 2, 1, 4, 0};

bool on(const float* p, float x, float y) { return p[0] == x && p[1] == y; }

TEST(ControlStubs, FmtFindsTheShortestPath) {
  Bench b(kLine, 1);
  const ControlUnit::Summary& s = b.run();
  ASSERT_TRUE(s.done) << s.message;
  EXPECT_TRUE(s.found);
  EXPECT_EQ(s.path_ids, (std::vector<uint32_t>{0, 1, 2, 3, 5}));
  EXPECT_EQ(s.path_cost, 4.0f);
  EXPECT_EQ(s.expansions, 5u);
  EXPECT_EQ(b.collision.edges, 5u);  // one chosen edge per connected x
}

TEST(ControlStubs, FmtGoesAroundABlockedEdge) {
  // Edge 1-2 collides: 2 is not connected from 1 (FMT* tries only the best parent), then joins
  // through 4; the path runs S, 1, 4, 3, G.
  Bench b(kLine, 1);
  b.collision.blocked = [](const float* a, const float* c) { return on(a, 1, 0) && on(c, 2, 0); };
  const ControlUnit::Summary& s = b.run();
  ASSERT_TRUE(s.done) << s.message;
  EXPECT_TRUE(s.found);
  EXPECT_EQ(s.path_ids, (std::vector<uint32_t>{0, 1, 4, 3, 5}));
  const float d = std::sqrt(2.0f);
  EXPECT_EQ(s.path_cost, ((1.0f + d) + d) + 1.0f);
  EXPECT_EQ(s.expansions, 5u);
}

TEST(ControlStubs, KdErrorEndsTheQueryWithBusErrorNamingIt) {
  Bench b(kLine, 1);
  b.w.fail = "kd";
  const ControlUnit::Summary& s = b.run();
  EXPECT_FALSE(s.done);
  EXPECT_EQ(s.error, uint32_t(rm::ErrorCode::BUS_ERROR));
  EXPECT_NE(s.message.find("the KD-tree search got an error response"), std::string::npos) << s.message;
  EXPECT_EQ(b.regs.value(Reg::ERROR_CODE), uint32_t(rm::ErrorCode::BUS_ERROR));
}

TEST(ControlStubs, CollisionErrorEndsTheQueryWithBusErrorNamingIt) {
  Bench b(kLine, 1);
  b.w.fail = "cd";
  const ControlUnit::Summary& s = b.run();
  EXPECT_EQ(s.error, uint32_t(rm::ErrorCode::BUS_ERROR));
  EXPECT_NE(s.message.find("the collision detector got an error response"), std::string::npos) << s.message;
}

// A configuration the decoder refuses names no window the DMA may write: not even the counter
// snapshot's, whose address was never checked (here outside system RAM).
TEST(ControlStubs, RefusedConfigurationWritesNothing) {
  Bench b(kLine, 1);
  b.set(Reg::MAP_KIND, uint32_t(rm::MapKind::NONE));
  b.set(Reg::COUNTERS_ADDR, 0x1000);
  b.set(Reg::COUNTERS_BYTES, 64);
  const ControlUnit::Summary& s = b.run();
  EXPECT_EQ(s.error, uint32_t(rm::ErrorCode::BAD_MAP));
  EXPECT_TRUE(b.dma.writes.empty()) << "a write at 0x" << std::hex << b.dma.writes.front();
}

// Two clusters: from S(0,0) an upper chain 1..3 at y = 1 and a lower chain 4..6 at y = -1, both
// reaching G(4,0). S's wavefront {1, 4} has a gap of 2 >= beta * r = 0.75 on y: one split, the
// upper chain to tree 1; afterwards every wavefront is a single node. The chains tie at G and
// the Commit Arbiter keeps tree 0's claim: the path is S, 4, 5, 6, G.
TEST(ControlStubs, ArboristSplitsATwoClusterRoadmapOnce) {
  Bench b({0, 0, 1, 1, 2, 1, 3, 1, 1, -1, 2, -1, 3, -1, 4, 0}, 2);
  b.set(Reg::VARIANT, uint32_t(rm::Variant::ARBORIST));
  b.set(Reg::NUM_TREES, 2);
  b.set(Reg::BETA, bits(0.5f));
  b.set(Reg::PLANNER_OPTS,
        rm::make<rm::field::PLANNER_OPTS_OVERRIDING>(1) | rm::make<rm::field::PLANNER_OPTS_TERMINATION_CHECK>(1));
  const ControlUnit::Summary& s = b.run();
  ASSERT_TRUE(s.done) << s.message;
  EXPECT_TRUE(s.found);
  EXPECT_EQ(b.manager.counters().splits, 1u);
  EXPECT_EQ(s.path_ids, (std::vector<uint32_t>{0, 4, 5, 6, 7}));
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
