// The collision detector against the golden validators: on the embedded workloads (2D city
// and maze grids, the 3D voxel scene, the 5- and 7-link arms), thousands of random edges in
// both edge modes give exactly StateValidator::edge_valid's answer, and states valid()'s.
// Timing parameters change cycles, never answers; a map larger than the map memory is an
// error status, not a crash. Each test case builds its own hierarchy and runs in its own
// process (gtest_discover_tests), as SystemC elaborates once per process.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/collision_detector.hpp"
#include "arborist/vp/toolbox/map_image.hpp"
#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/voxel_map.hpp"
#include "arborist/workloads/workload.hpp"

namespace {

using arborist::EdgeMode;
using arborist::StateValidator;
using arborist::Workload;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::toolbox::CollisionDetector;
using arborist::vp::toolbox::make_map_image;
using arborist::vp::toolbox::MapImage;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_ZERO_TIME;

MultiBankSram::Config map_memory_config(uint64_t bytes = 4u << 20) {
  MultiBankSram::Config c;
  c.size_bytes = bytes;
  c.banks = 8;
  c.bank_width_bytes = 8;
  c.interleave = MultiBankSram::Config::Word;
  c.read_latency_cycles = 1;
  c.write_latency_cycles = 1;
  c.ports_per_bank = 1;
  c.clock_period = sc_time(2, SC_NS);
  return c;
}

// One detector on its own map memory.
struct Bench {
  std::unique_ptr<MultiBankSram> mem;
  std::unique_ptr<CollisionDetector> cd;
  Bench(const std::string& name, const CollisionDetector::Config& cfg,
        const MultiBankSram::Config& mc = map_memory_config()) {
    mem = std::make_unique<MultiBankSram>((name + "_mem").c_str(), mc);
    cd = std::make_unique<CollisionDetector>((name + "_cd").c_str(), cfg);
    cd->map_port.socket.bind(mem->socket);
  }
  // As the DMA would: the bytes into the map memory (backdoor; those that fit), then the registers.
  void load(const MapImage& img) {
    std::memset(mem->data(), 0, mem->size());
    std::memcpy(mem->data(), img.bytes.data(), std::min<uint64_t>(img.bytes.size(), mem->size()));
    cd->configure(img);
  }
};

void elaborate() { sc_core::sc_start(SC_ZERO_TIME); }

// ---- Random float32 states and edges ------------------------------------------------------

struct Sampler {
  const StateValidator& v;
  std::mt19937_64 rng;
  Sampler(const StateValidator& v_, uint64_t seed) : v(v_), rng(seed) {}

  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  // A float32 value in the space's box on axis d (periodic axes wrapped first).
  float fit(int d, double x) {
    const auto& s = v.space();
    if (s.wrap[d]) {
      const double p = s.extent(d);
      x = std::fmod(x - s.lo[d], p);
      if (x < 0) x += p;
      x += s.lo[d];
    }
    float f = static_cast<float>(x);
    // Mostly inside; now and then slightly out (outside states are invalid, also for the chip).
    if (!s.wrap[d] && std::uniform_int_distribution<int>(0, 49)(rng) != 0) {
      if (f < s.lo[d]) f = static_cast<float>(s.lo[d]);
      if (f >= s.hi[d]) f = std::nextafter(static_cast<float>(s.hi[d]), -INFINITY);
    }
    return f;
  }
  std::vector<float> random_state() {
    const auto& s = v.space();
    std::vector<float> q(s.dims);
    for (int d = 0; d < s.dims; ++d) q[d] = fit(d, uni(s.lo[d], s.hi[d]));
    return q;
  }
  std::vector<float> valid_state() {
    for (int i = 0; i < 2000; ++i) {
      auto q = random_state();
      if (v.valid(as_double(q).data())) return q;
    }
    return random_state();
  }
  // Near `a`: a step of random direction and length up to `scale` per axis.
  std::vector<float> near(const std::vector<float>& a, double scale) {
    std::vector<float> b(a.size());
    for (size_t d = 0; d < a.size(); ++d) b[d] = fit(static_cast<int>(d), a[d] + uni(-scale, scale));
    return b;
  }
  // Snapped to multiples of `g` (cell corners and edges: the traversal's tie cases).
  std::vector<float> snapped(std::vector<float> q, double g) {
    for (size_t d = 0; d < q.size(); ++d) q[d] = fit(static_cast<int>(d), std::round(q[d] / g) * g);
    return q;
  }
  static std::vector<double> as_double(const std::vector<float>& q) { return std::vector<double>(q.begin(), q.end()); }
};

struct Edge {
  std::vector<float> a, b;
};

// A mix: long random edges, short and medium ones from valid states, tie-heavy snapped ones.
std::vector<Edge> random_edges(const StateValidator& v, size_t n, double cell, uint64_t seed) {
  Sampler s(v, seed);
  std::vector<Edge> edges;
  edges.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    Edge e;
    switch (i % 6) {
      case 0: e = {s.random_state(), s.random_state()}; break;
      case 1: e.a = s.valid_state(); e.b = s.valid_state(); break;
      case 2: e.a = s.valid_state(); e.b = s.near(e.a, 0.5 * cell); break;
      case 3: e.a = s.valid_state(); e.b = s.near(e.a, 4 * cell); break;
      case 4: e.a = s.valid_state(); e.b = s.near(e.a, 20 * cell); break;
      default:
        e.a = s.snapped(s.valid_state(), 0.5 * cell);
        e.b = s.snapped(s.near(e.a, 6 * cell), 0.5 * cell);
        break;
    }
    edges.push_back(std::move(e));
  }
  return edges;
}

// Every edge's answer equals the golden one; both answers occur; states too.
void expect_golden(const Workload& w, const EdgeMode& mode, size_t n_edges, double cell, uint64_t seed,
                   bool register_default_step = false) {
  const StateValidator& v = *w.validator;
  Bench bench("b", CollisionDetector::Config{});
  elaborate();
  MapImage img = make_map_image(v, mode);
  if (register_default_step) img.edge_res = 0.0;  // EDGE_RES = 0: the arm's default joint step
  bench.load(img);
  CollisionDetector& cd = *bench.cd;
  const auto edges = random_edges(v, n_edges, cell, seed);
  size_t valid = 0, mismatches = 0;
  sc_time t = SC_ZERO_TIME;
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto da = Sampler::as_double(edges[i].a), db = Sampler::as_double(edges[i].b);
    const bool golden = v.edge_valid(da.data(), db.data(), mode);
    sc_time ti = t;  // eight at a time, issued together
    const bool chip = cd.edge_valid(edges[i].a.data(), edges[i].b.data(), ti);
    if (i % 8 == 7) t = ti;
    valid += golden;
    if (chip != golden && ++mismatches <= 5)
      ADD_FAILURE() << w.spec.name << " " << mode.str() << " edge " << i << ": golden " << golden << ", chip " << chip;
    const bool sg = v.valid(da.data());
    sc_time ts = t;
    if (cd.state_valid(edges[i].a.data(), ts) != sg && ++mismatches <= 5)
      ADD_FAILURE() << w.spec.name << " state " << i << ": golden " << sg;
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(cd.status(), CollisionDetector::Status::Ok);
  // The mix exercises both answers.
  EXPECT_GT(valid, edges.size() / 10) << w.spec.name << " " << mode.str();
  EXPECT_LT(valid, edges.size() * 9 / 10) << w.spec.name << " " << mode.str();
  EXPECT_EQ(cd.counters().edge_checks, edges.size());
  EXPECT_GT(cd.counters().map_reads, 0u);
  EXPECT_EQ(cd.counters().map_read_errors, 0u);
  EXPECT_EQ(cd.counters().cells_read, cd.counters().map_reads + cd.counters().line_hits);
  EXPECT_EQ(bench.mem->total().reads, cd.counters().map_reads);  // one row per read (8-byte rows)
  std::printf("%s %s: %zu edges, %zu valid, %llu cells read, %llu map reads, %llu busy cycles, %s\n",
              w.spec.name.c_str(), mode.str().c_str(), edges.size(), valid,
              static_cast<unsigned long long>(cd.counters().cells_read),
              static_cast<unsigned long long>(cd.counters().map_reads),
              static_cast<unsigned long long>(cd.counters().busy_cycles), t.to_string().c_str());
}

Workload load(const std::string& name) { return arborist::load_workload(name, {}); }

EdgeMode discrete(double res) { return EdgeMode{EdgeMode::Kind::Discrete, res}; }

}  // namespace

// ---- Equivalence with the golden validators ------------------------------------------------

TEST(CollisionDetectorGolden, City2dTraversal) { expect_golden(load("2d-city"), EdgeMode{}, 4000, 1.0, 11); }
TEST(CollisionDetectorGolden, City2dDiscrete) { expect_golden(load("2d-city"), discrete(0.5), 4000, 1.0, 12); }
TEST(CollisionDetectorGolden, Maze2dTraversal) { expect_golden(load("2d-maze"), EdgeMode{}, 4000, 1.0, 13); }
TEST(CollisionDetectorGolden, Maze2dDiscrete) { expect_golden(load("2d-maze"), discrete(0.37), 3000, 1.0, 14); }
TEST(CollisionDetectorGolden, Drone3dTraversal) { expect_golden(load("3d-drone"), EdgeMode{}, 4000, 1.0, 15); }
TEST(CollisionDetectorGolden, Drone3dDiscrete) { expect_golden(load("3d-drone"), discrete(0.25), 3000, 1.0, 16); }
TEST(CollisionDetectorGolden, Arm5dTraversal) {
  const Workload w = load("5d-arm");
  expect_golden(w, w.edge, 3000, 0.05, 17);
}
TEST(CollisionDetectorGolden, Arm5dTraversalDefaultStep) { expect_golden(load("5d-arm"), EdgeMode{}, 2000, 0.05, 18); }
TEST(CollisionDetectorGolden, Arm5dTraversalEdgeResZeroIsTheDefaultStep) {
  expect_golden(load("5d-arm"), EdgeMode{}, 1500, 0.05, 23, true);
}
TEST(CollisionDetectorGolden, Arm5dDiscrete) { expect_golden(load("5d-arm"), discrete(0.05), 2000, 0.05, 19); }
TEST(CollisionDetectorGolden, Arm7dTraversal) {
  const Workload w = load("7d-arm");
  expect_golden(w, w.edge, 3000, 0.05, 20);
}
TEST(CollisionDetectorGolden, Arm7dDiscrete) { expect_golden(load("7d-arm"), discrete(0.04), 2000, 0.05, 21); }

// A voxel map with a non-trivial origin and resolution (float32-exact), on a hand-made scene.
TEST(CollisionDetectorGolden, VoxelOriginAndResolution) {
  arborist::VoxelMap m(20, 14, 9, {{-3.5, 2.25, -1.0}}, 0.5);
  std::mt19937_64 rng(5);
  for (auto& b : m.blocked) b = std::uniform_int_distribution<int>(0, 6)(rng) == 0;
  const arborist::VoxelValidator v(m);
  Workload w;
  w.spec.name = "voxel-origin";
  w.validator = std::make_shared<arborist::VoxelValidator>(v);
  expect_golden(w, EdgeMode{}, 3000, 0.5, 22);
}

// ---- Timing: parameters change cycles, never answers --------------------------------------

TEST(CollisionDetectorTiming, UnitsAndLatenciesChangeCyclesNotAnswers) {
  const Workload w = load("2d-city");
  CollisionDetector::Config one;
  one.units = 1;
  CollisionDetector::Config eight;  // defaults
  CollisionDetector::Config slow;
  slow.cell_step_cycles = 3;
  slow.traversal_setup_cycles = 9;
  slow.line_bytes = 0;  // no line buffer: one read per cell
  MultiBankSram::Config slow_mem = map_memory_config();
  slow_mem.read_latency_cycles = 4;
  Bench b1("one", one), b8("eight", eight), bs("slow", slow, slow_mem);
  elaborate();
  const MapImage img = make_map_image(*w.validator, EdgeMode{});
  for (Bench* b : {&b1, &b8, &bs}) b->load(img);
  const auto edges = random_edges(*w.validator, 800, 1.0, 7);
  sc_time end1, end8, ends;
  for (size_t i = 0; i < edges.size(); i += 8) {
    // Eight requests issued together (the same issue time), as the datapath does.
    sc_time t1 = end1, t8 = end8, ts = ends;
    sc_time m1 = t1, m8 = t8, ms = ts;
    for (size_t k = i; k < std::min(edges.size(), i + 8); ++k) {
      sc_time a = t1, b = t8, c = ts;
      const bool r1 = b1.cd->edge_valid(edges[k].a.data(), edges[k].b.data(), a);
      const bool r8 = b8.cd->edge_valid(edges[k].a.data(), edges[k].b.data(), b);
      const bool rs = bs.cd->edge_valid(edges[k].a.data(), edges[k].b.data(), c);
      ASSERT_EQ(r1, r8) << k;
      ASSERT_EQ(r1, rs) << k;
      m1 = std::max(m1, a), m8 = std::max(m8, b), ms = std::max(ms, c);
    }
    end1 = m1, end8 = m8, ends = ms;
  }
  // One unit serialises: it stalls and finishes later; eight overlap.
  EXPECT_GT(b1.cd->counters().stall_cycles, 0u);
  EXPECT_LT(b8.cd->counters().stall_cycles, b1.cd->counters().stall_cycles);
  EXPECT_GT(end1, end8);
  // Slower steps, no line buffer and slower memory: more reads, more busy cycles.
  EXPECT_GT(bs.cd->counters().map_reads, b8.cd->counters().map_reads);
  EXPECT_EQ(bs.cd->counters().line_hits, 0u);
  EXPECT_GT(bs.cd->counters().busy_cycles, b8.cd->counters().busy_cycles);
  EXPECT_GT(ends, end8);
  // Same cells inspected everywhere (the semantics does not depend on timing).
  EXPECT_EQ(b1.cd->counters().cells_read, b8.cd->counters().cells_read);
  EXPECT_EQ(bs.cd->counters().cells_read, b8.cd->counters().cells_read);
  // Every unit got work with eight.
  CounterList list;
  b8.cd->add_counters(list, "accel.collision");
  for (int u = 0; u < 8; ++u) EXPECT_GT(*list.find("accel.collision.unit" + std::to_string(u) + ".checks"), 0u) << u;
  EXPECT_EQ(*list.find("accel.collision.checks"), edges.size());
}

// A single request's latency from the configured costs: a grid state in a free cell.
TEST(CollisionDetectorTiming, SingleStateLatencyIsTheSumOfItsSteps) {
  arborist::GridMap m(16, 16);
  m.set(3, 4, true);
  const arborist::GridValidator v(m);
  CollisionDetector::Config c;
  c.request_cycles = 2, c.state_check_cycles = 3, c.cell_step_cycles = 5, c.response_cycles = 7;
  Bench b("lat", c);
  elaborate();
  b.load(make_map_image(v, EdgeMode{}));
  const float free_q[2] = {1.5f, 1.5f}, blocked_q[2] = {3.25f, 4.75f}, outside_q[2] = {-0.5f, 1.0f};
  sc_time t = SC_ZERO_TIME;
  EXPECT_TRUE(b.cd->state_valid(free_q, t));
  // 2 + 3 + 5 cycles, then one map read (1 cycle at the next memory edge), then 7.
  EXPECT_EQ(t, sc_time(2 * (2 + 3 + 5 + 1 + 7), SC_NS));
  sc_time t2 = SC_ZERO_TIME;  // a second unit takes it at once
  EXPECT_FALSE(b.cd->state_valid(blocked_q, t2));
  EXPECT_EQ(t2, t);
  sc_time t3 = SC_ZERO_TIME;  // outside: no read
  EXPECT_FALSE(b.cd->state_valid(outside_q, t3));
  EXPECT_EQ(t3, sc_time(2 * (2 + 3 + 7), SC_NS));
  EXPECT_EQ(b.cd->counters().map_reads, 2u);
  EXPECT_EQ(b.cd->counters().stall_cycles, 0u);
}

// The answer comes from the map memory's bytes, not from the image handed to configure().
TEST(CollisionDetectorMap, AnswersFollowTheMapMemory) {
  arborist::GridMap m(32, 32);
  const arborist::GridValidator v(m);
  Bench b("mem", CollisionDetector::Config{});
  elaborate();
  const MapImage img = make_map_image(v, EdgeMode{});
  b.load(img);
  const float a[2] = {2.5f, 2.5f}, c[2] = {20.5f, 2.5f};
  sc_time t = SC_ZERO_TIME;
  EXPECT_TRUE(b.cd->edge_valid(a, c, t));
  b.mem->data()[2 * 32 + 11] = 1;  // an obstacle on the segment, written behind the detector's back
  b.cd->configure(img);            // a new query: the line buffers are emptied
  t = SC_ZERO_TIME;
  EXPECT_FALSE(b.cd->edge_valid(a, c, t));
  const float d[2] = {11.5f, 2.5f};
  t = SC_ZERO_TIME;
  EXPECT_FALSE(b.cd->state_valid(d, t));
}

// ---- Errors -------------------------------------------------------------------------------

TEST(CollisionDetectorErrors, MapLargerThanTheMapMemoryIsAnErrorStatus) {
  sc_core::sc_report_handler::set_actions(CollisionDetector::kMsgType, sc_core::SC_WARNING, sc_core::SC_LOG);
  arborist::GridMap m(100, 100);  // 10000 bytes into a 4 KiB map memory
  const arborist::GridValidator v(m);
  Bench b("small", CollisionDetector::Config{}, map_memory_config(4096));
  elaborate();
  b.load(make_map_image(v, EdgeMode{}));
  sc_time t = SC_ZERO_TIME;
  const float lo_a[2] = {1.5f, 1.5f}, lo_b[2] = {30.5f, 2.5f};
  EXPECT_TRUE(b.cd->edge_valid(lo_a, lo_b, t));  // rows 1..2: inside the memory
  EXPECT_EQ(b.cd->status(), CollisionDetector::Status::Ok);
  const float hi_a[2] = {10.5f, 90.5f}, hi_b[2] = {12.5f, 95.5f};
  t = SC_ZERO_TIME;
  EXPECT_FALSE(b.cd->edge_valid(hi_a, hi_b, t));
  EXPECT_EQ(b.cd->status(), CollisionDetector::Status::MapReadError);
  EXPECT_GE(b.cd->error_address(), 4096u);
  EXPECT_EQ(b.cd->counters().map_read_errors, 1u);
  // Sticky until the next configure().
  t = SC_ZERO_TIME;
  EXPECT_FALSE(b.cd->edge_valid(lo_a, lo_b, t));
  b.cd->configure(make_map_image(v, EdgeMode{}));
  t = SC_ZERO_TIME;
  EXPECT_TRUE(b.cd->edge_valid(lo_a, lo_b, t));
}

TEST(CollisionDetectorErrors, BadGeometryAnswersInvalid) {
  sc_core::sc_report_handler::set_actions(CollisionDetector::kMsgType, sc_core::SC_WARNING, sc_core::SC_LOG);
  Bench b("bad", CollisionDetector::Config{});
  elaborate();
  arborist::vp::toolbox::MapGeometry g;  // MapKind NONE
  g.dim = {4, 4, 1};
  b.cd->configure(g);
  EXPECT_EQ(b.cd->status(), CollisionDetector::Status::BadMap);
  const float q[2] = {1.5f, 1.5f};
  sc_time t = SC_ZERO_TIME;
  EXPECT_FALSE(b.cd->state_valid(q, t));
  EXPECT_EQ(b.cd->counters().map_reads, 0u);
}

// ---- Map images ---------------------------------------------------------------------------

TEST(MapImage, GridVoxelAndArmLayouts) {
  arborist::GridMap g(5, 3);
  g.set(4, 2, true);
  const MapImage gi = make_map_image(arborist::GridValidator(g), EdgeMode{});
  EXPECT_EQ(gi.kind, arborist::regmap::MapKind::GRID2D);
  EXPECT_EQ(gi.dims, 2);
  ASSERT_EQ(gi.bytes.size(), 15u);
  EXPECT_EQ(gi.bytes[2 * 5 + 4], 1);
  arborist::VoxelMap vm(4, 3, 2, {{1.0, 2.0, 3.0}}, 0.5);
  vm.set(3, 2, 1, true);
  const MapImage vi = make_map_image(arborist::VoxelValidator(vm), discrete(0.1));
  EXPECT_EQ(vi.kind, arborist::regmap::MapKind::VOXEL3D);
  EXPECT_EQ(vi.edge_mode, arborist::regmap::EdgeMode::DISCRETE);
  EXPECT_EQ(vi.edge_res, 0.1);
  EXPECT_EQ(vi.res, 0.5);
  EXPECT_EQ(vi.origin[2], 3.0);
  ASSERT_EQ(vi.bytes.size(), 24u);
  EXPECT_EQ(vi.bytes[(1 * 3 + 2) * 4 + 3], 1);
  const arborist::ArmValidator av(arborist::ArmModel(5, 10.0, arborist::GridMap(50, 50)));
  const MapImage ai = make_map_image(av, EdgeMode{});
  EXPECT_EQ(ai.kind, arborist::regmap::MapKind::ARM);
  EXPECT_EQ(ai.dims, 5);
  EXPECT_EQ(ai.base_x, 25.0);
  EXPECT_EQ(ai.edge_res, av.joint_step());
  EXPECT_EQ(make_map_image(av, EdgeMode{EdgeMode::Kind::Traversal, 0.02}).edge_res, 0.02);
  struct Other : arborist::GridValidator {
    using GridValidator::GridValidator;
  };
  // A subclass of a known validator is that validator; an unknown one is refused.
  EXPECT_NO_THROW(make_map_image(Other(g), EdgeMode{}));
  struct Unknown : StateValidator {
    arborist::Space s;
    const arborist::Space& space() const override { return s; }
    bool valid(const double*) const override { return true; }
    double fine_resolution() const override { return 1; }
    bool traversal_valid(const double*, const double*) const override { return true; }
  };
  EXPECT_THROW(make_map_image(Unknown(), EdgeMode{}), arborist::InputError);
}

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
