// The Arborist Manager alone, on hand-built tree states served by a fake of its reads (the
// Tree Units' heaps and state tables, Point Memory): the selection of a round's active trees,
// lazy deletion of stale tops, goal detection, Step 3 reactivation and the wake of the lowest
// hibernating wavefront, the arbitration of an override, the split grants, a split's front
// and its migration (writes, pushes, the Split Detector's tracking), the wavefront counts, and
// the Step 4 cross-tree optimality check against g(goal) with the l2 heuristic. Each expected outcome is the golden
// Arborist's rule (host/src/arborist.cpp: wavefront_tops, reactivate, wake_any,
// expand_and_commit, prune, live_trees) applied by hand to the state built here.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/toolbox/arborist_manager.hpp"
#include "arborist/workloads/space.hpp"

namespace {

using arborist::Metric;
using arborist::Space;
using arborist::vp::CounterList;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::NodeState;
using arborist::vp::accel::Slot;
using arborist::vp::toolbox::ArboristManager;
using arborist::vp::toolbox::ManagerCheck;
using arborist::vp::toolbox::ManagerFault;
using arborist::vp::toolbox::ManagerFront;
using arborist::vp::toolbox::ManagerMigration;
using arborist::vp::toolbox::ManagerQuery;
using arborist::vp::toolbox::ManagerReadIf;
using arborist::vp::toolbox::ManagerSelection;
using arborist::vp::toolbox::ManagerSplit;
using arborist::vp::toolbox::ManagerWriteIf;
using arborist::vp::toolbox::SplitDecision;
using arborist::vp::toolbox::SplitDetectorIf;
using arborist::vp::toolbox::SramHeap;
using arborist::vp::toolbox::TrackUpdate;
using Life = arborist::vp::toolbox::ArboristManagerIf::Lifecycle;
using sc_core::SC_NS;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

constexpr float kInf = std::numeric_limits<float>::infinity();

// The trees' Tree Units as the Manager reads and writes them: per unit a heap whose front is its top
// (the test pushes entries in heap order), one state table, 2-D points. Reads take no time,
// so the time the Manager adds is its own (table_cycles, round_cycles).
struct FakeUnits : ManagerReadIf, ManagerWriteIf {
  std::vector<std::deque<SramHeap::Entry>> heaps;
  std::map<Slot, NodeState> state;
  std::map<Slot, std::array<float, 2>> points;
  unsigned pops = 0, scans = 0, state_reads = 0, point_reads = 0;
  bool fail_point = false;
  int fail_unit = -2;  // state reads on this unit get an error response (-1: on every unit)
  // The writes: a flags write or a heap push takes one 2 ns cycle; pushes fail past heap_cap.
  unsigned writes = 0, heap_begins = 0;
  size_t heap_cap = 1000;
  bool fail_write = false;

  explicit FakeUnits(unsigned units) : heaps(units) {}
  // Node s open in `tree` at g, with its point.
  void open(Slot s, uint32_t tree, float g, float x = 0.0f, float y = 0.0f) {
    state[s] = NodeState{g, arborist::vp::accel::kNoSlot, s, NodeState::make_flags(NodeSet::Open, tree)};
    points[s] = {x, y};
  }
  void close(Slot s) { state[s].flags = NodeState::make_flags(NodeSet::Closed, state[s].tree()); }
  void push(int unit, Slot s, float g) { heaps[unit].push_back({g, s}); }

  bool heap_empty(int unit) const override { return heaps[unit].empty(); }
  SramHeap::Entry heap_top(int unit, sc_time&) override { return heaps[unit].front(); }
  bool heap_pop(int unit, sc_time&) override {
    ++pops;
    heaps[unit].pop_front();
    return true;
  }
  bool heap_scan(int unit, std::vector<SramHeap::Entry>& out, sc_time&) override {
    ++scans;
    out.assign(heaps[unit].begin(), heaps[unit].end());
    return true;
  }
  bool read_state(int unit, Slot s, NodeState& st, sc_time&) override {
    ++state_reads;
    st = state.at(s);
    return !(fail_unit == -1 || fail_unit == unit);
  }
  bool read_point(Slot s, float* p, sc_time&) override {
    ++point_reads;
    p[0] = points.at(s)[0];
    p[1] = points.at(s)[1];
    return !fail_point;
  }
  bool write_flags(int, Slot s, uint32_t flags, sc_time& t) override {
    ++writes;
    t += sc_time(2, SC_NS);
    if (fail_write) return false;
    state[s].flags = flags;
    return true;
  }
  void heap_begin(int unit) override {
    ++heap_begins;
    heaps[unit].clear();
  }
  Push heap_push(int unit, float g, Slot s, sc_time& t) override {
    t += sc_time(2, SC_NS);
    if (heaps[unit].size() >= heap_cap) return Push::HeapFull;
    heaps[unit].push_back({g, s});
    return Push::Ok;
  }
};

// The Split Detector's tracking as the Manager drives it: every update, batched or not, in
// order; updates on slot fail_slot get an error response.
struct FakeTracker : SplitDetectorIf {
  std::vector<TrackUpdate> updates;
  std::vector<size_t> batches;  // the size of each track_batch
  std::vector<unsigned> cleared;
  Slot fail_slot = arborist::vp::accel::kNoSlot;
  SplitDecision detect(const arborist::vp::toolbox::SplitRequest&, sc_time&, bool& ok) override {
    ok = true;
    return {};
  }
  void track_begin(unsigned, const arborist::vp::toolbox::SplitRequest&) override {}
  bool track(unsigned unit, Slot s, int delta, const sc_time& t) override {
    updates.push_back({unit, s, delta, t});
    return s != fail_slot;
  }
  bool track_batch(const std::vector<TrackUpdate>& in) override {
    batches.push_back(in.size());
    bool ok = true;
    for (const TrackUpdate& u : in) ok = track(u.unit, u.slot, u.delta, u.issue) && ok;
    return ok;
  }
  void track_clear(unsigned unit) override { cleared.push_back(unit); }
  uint64_t tracked(unsigned) const override { return 0; }
  SplitDecision decide_tracked(unsigned, float, float, sc_time&) override { return {}; }
};

// A Manager on `units` Tree Units, the goal at slot 99 (point (0, 0)), the l2 metric in 2-D.
struct Bench {
  ArboristManager::Config cfg;
  ArboristManager m;
  FakeUnits f;
  ManagerQuery q;
  explicit Bench(unsigned units = 4, uint32_t max_trees = 4, bool heuristic = true)
      : cfg(config()), m(name().c_str(), cfg), f(units) {
    Space s;
    s.dims = 2;
    s.lo = {0.0, 0.0};
    s.hi = {100.0, 100.0};
    s.wrap = {false, false};
    q.units = units;
    q.max_trees = max_trees;
    q.goal = 99;
    q.heuristic = heuristic;
    q.metric = Metric<float>(s);
    q.goal_point = {0.0f, 0.0f};
    q.reads = &f;
    q.writes = &f;
    m.begin(q);
  }
  static std::string name() {
    static int n = 0;
    return "manager" + std::to_string(n++);
  }
  static ArboristManager::Config config() {
    ArboristManager::Config c;
    c.table_cycles = 3;
    c.round_cycles = 5;
    return c;
  }
  // Trees 0..n-1: the root, then splits of the root (every tree on unit = id), each with one
  // open node (slot 10 + k at cost 1 + k) so that it counts as live.
  void trees(unsigned n) {
    sc_time t = SC_ZERO_TIME;
    ASSERT_EQ(m.create_root(t), 0);
    for (unsigned k = 0; k < n; ++k) {
      f.open(10 + k, k, 1.0f + float(k));
      f.push(int(k), 10 + k, 1.0f + float(k));
    }
    for (unsigned k = 1; k < n; ++k) {
      ASSERT_TRUE(m.begin_splits(t));
      ASSERT_TRUE(m.may_split(0));
      const ManagerSplit s = m.split(0, t);
      ASSERT_EQ(s.status, ManagerSplit::Status::Ok);
      ASSERT_EQ(s.tree, k);
      ASSERT_EQ(s.unit, int(k));
    }
  }
  std::vector<uint32_t> selected() {
    ManagerSelection sel;
    sc_time t = SC_ZERO_TIME;
    m.select(sel, t);
    EXPECT_TRUE(sel.ok);
    std::vector<uint32_t> ids;
    for (const auto& z : sel.tops) ids.push_back(z.tree);
    return ids;
  }
  uint64_t counter(const std::string& name) const {
    CounterList l;
    m.add_counters(l, "m");
    const auto v = l.find("m." + name);
    EXPECT_TRUE(v.has_value()) << name;
    return v.value_or(0);
  }
};

sc_time cycles(unsigned n) { return sc_time(2.0 * n, SC_NS); }

TEST(ArboristManager, SelectsEveryActiveTreeInIdOrderAndDetectsTheGoal) {
  Bench b;
  b.trees(3);
  // Tree 1 hibernates (tree 2 took one of its nodes): wavefront_tops skips it.
  sc_time t = SC_ZERO_TIME;
  EXPECT_TRUE(b.m.override_claim(2, 1, t));
  ManagerSelection sel;
  t = SC_ZERO_TIME;
  b.m.select(sel, t);
  ASSERT_TRUE(sel.ok);
  ASSERT_EQ(sel.tops.size(), 2u);
  EXPECT_EQ(sel.tops[0].tree, 0u);
  EXPECT_EQ(sel.tops[0].z, 10u);
  EXPECT_EQ(sel.tops[0].g, 1.0f);
  EXPECT_EQ(sel.tops[1].tree, 2u);
  EXPECT_EQ(sel.tops[1].z, 12u);
  EXPECT_EQ(sel.tops[1].g, 3.0f);
  EXPECT_FALSE(sel.goal);
  EXPECT_FALSE(b.m.reached());
  EXPECT_EQ(t, cycles(5));  // one round_cycles, reads take no time here
  EXPECT_EQ(b.m.tree(2).wavefront, 3.0f);
  // The goal becomes tree 2's top: reached, and it stays reached.
  b.f.open(99, 2, 2.5f);
  b.f.heaps[2].push_front({2.5f, 99});
  b.m.select(sel, t);
  EXPECT_TRUE(sel.goal);
  EXPECT_TRUE(b.m.reached());
  b.f.close(99);
  b.f.heaps[2].pop_front();
  b.m.select(sel, t);
  EXPECT_FALSE(sel.goal);
  EXPECT_TRUE(b.m.reached());
}

TEST(ArboristManager, StaleTopsArePoppedAndAnEmptiedWavefrontFreesItsUnit) {
  Bench b;
  b.trees(3);
  // Tree 0's heap: slot 20 now owned by tree 1 (overridden), slot 21 open in tree 0 at another
  // cost (re-claimed), then the valid top 10. clean_top pops the two stale entries.
  b.f.open(20, 1, 0.25f);
  b.f.open(21, 0, 0.75f);
  b.f.heaps[0].push_front({0.5f, 21});
  b.f.heaps[0].push_front({0.25f, 20});
  // Tree 1's only entry closes: its wavefront empties.
  b.f.close(11);
  const std::vector<uint32_t> ids = b.selected();
  EXPECT_EQ(ids, (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(b.f.pops, 3u);  // 20, 21 of tree 0 and 11 of tree 1
  EXPECT_EQ(b.m.tree(0).wavefront, 1.0f);
  EXPECT_EQ(b.m.tree(1).unit, -1);
  EXPECT_EQ(b.m.tree(1).wavefront, kInf);
  EXPECT_EQ(b.m.holders(), (std::vector<uint32_t>{0, 2}));
  sc_time t = SC_ZERO_TIME;
  bool ok = false;
  EXPECT_EQ(b.m.live(t, ok), 2u);
  EXPECT_TRUE(ok);
  // The freed unit 1 serves the next split (the lowest free unit).
  ASSERT_TRUE(b.m.begin_splits(t));
  const ManagerSplit s = b.m.split(2, t);
  EXPECT_EQ(s.status, ManagerSplit::Status::Ok);
  EXPECT_EQ(s.tree, 3u);
  EXPECT_EQ(s.unit, 1);
  EXPECT_EQ(b.m.tree(3).born_from, 2u);
  EXPECT_EQ(b.counter("tree2.splits"), 1u);
  EXPECT_EQ(b.counter("splits"), 3u);
}

TEST(ArboristManager, OverrideHibernatesAnActiveVictimOnlyAndKeepsTheFirstOverrider) {
  Bench b;
  b.trees(3);
  sc_time t = SC_ZERO_TIME;
  EXPECT_TRUE(b.m.override_claim(1, 0, t));
  EXPECT_EQ(t, cycles(3));
  EXPECT_EQ(b.m.tree(0).state, Life::Hibernating);
  EXPECT_EQ(b.m.tree(0).overrider, 1);
  // A second override of a hibernating tree: counted, no new hibernation, overrider kept.
  EXPECT_FALSE(b.m.override_claim(2, 0, t));
  EXPECT_EQ(t, cycles(6));
  EXPECT_EQ(b.m.tree(0).overrider, 1);
  EXPECT_EQ(b.counter("overrides"), 2u);
  EXPECT_EQ(b.counter("hibernations"), 1u);
  EXPECT_EQ(b.counter("tree0.overridden"), 2u);
  EXPECT_EQ(b.counter("tree0.hibernations"), 1u);
  EXPECT_EQ(b.counter("tree1.overrides"), 1u);
  EXPECT_EQ(b.counter("tree2.overrides"), 1u);
}

TEST(ArboristManager, ReactivatesOnlyBelowTheOverridersWavefrontCost) {
  Bench b;
  b.trees(4);
  sc_time t = SC_ZERO_TIME;
  b.m.override_claim(1, 3, t);  // tree 3 (cost 4) hibernated by tree 1 (cost 2)
  b.m.override_claim(2, 1, t);  // tree 1 (cost 2) hibernated by tree 2 (cost 3)
  // Equal costs: not below, tree 1 sleeps on. Tree 3 (4) is not below tree 1 (2) either.
  b.f.open(11, 1, 3.0f);
  b.f.heaps[1].front().g = 3.0f;
  t = SC_ZERO_TIME;
  EXPECT_TRUE(b.m.reactivate(t));
  EXPECT_EQ(t, cycles(6));  // a table access per hibernating tree
  EXPECT_EQ(b.m.tree(1).state, Life::Hibernating);
  EXPECT_EQ(b.m.tree(3).state, Life::Hibernating);
  // Tree 1's wavefront cost drops below tree 2's: it wakes; tree 3 stays (4 is not below 2.5).
  b.f.open(11, 1, 2.5f);
  b.f.heaps[1].front().g = 2.5f;
  EXPECT_TRUE(b.m.reactivate(t));
  EXPECT_EQ(b.m.tree(1).state, Life::Active);
  EXPECT_EQ(b.m.tree(3).state, Life::Hibernating);
  EXPECT_EQ(b.m.tree(1).wavefront, 2.5f);
  // Tree 3's overrider, tree 1, empties: +inf, so tree 3 wakes.
  b.f.close(11);
  EXPECT_TRUE(b.m.reactivate(t));
  EXPECT_EQ(b.m.tree(3).state, Life::Active);
  EXPECT_EQ(b.counter("reactivations"), 2u);
  EXPECT_EQ(b.counter("tree1.reactivations"), 1u);
  EXPECT_EQ(b.counter("tree3.reactivations"), 1u);
  EXPECT_EQ(b.selected(), (std::vector<uint32_t>{0, 2, 3}));
}

TEST(ArboristManager, AnEmptyHibernatingTreeStaysAsleep) {
  Bench b;
  b.trees(2);
  sc_time t = SC_ZERO_TIME;
  b.m.override_claim(0, 1, t);
  b.f.close(11);  // tree 1 empties: +inf is not below anything
  b.f.close(10);  // and so does its overrider: +inf is not below +inf
  EXPECT_TRUE(b.m.reactivate(t));
  EXPECT_EQ(b.m.tree(1).state, Life::Hibernating);
  EXPECT_EQ(b.m.tree(1).unit, -1);
  bool ok = false;
  EXPECT_EQ(b.m.wake(t, ok), -1);  // no hibernating tree with a wavefront: the search ends
  EXPECT_TRUE(ok);
}

TEST(ArboristManager, WakeTakesTheLowestHibernatingWavefrontTiesToTheLowerId) {
  Bench b;
  b.trees(4);
  sc_time t = SC_ZERO_TIME;
  b.m.override_claim(0, 1, t);
  b.m.override_claim(0, 2, t);
  b.m.override_claim(0, 3, t);
  b.f.close(10);  // the only active tree empties: no top to expand
  ManagerSelection sel;
  b.m.select(sel, t);
  EXPECT_TRUE(sel.tops.empty());
  // Trees 2 and 3 at 1.5, tree 1 at 2: the first strictly lowest, tree 2, wakes.
  b.f.open(12, 2, 1.5f);
  b.f.heaps[2].front().g = 1.5f;
  b.f.open(13, 3, 1.5f);
  b.f.heaps[3].front().g = 1.5f;
  const sc_time before = t;
  bool ok = false;
  EXPECT_EQ(b.m.wake(t, ok), 2);
  EXPECT_TRUE(ok);
  EXPECT_EQ(t, before);  // the wake charges no table cycles (the golden's wake_any is free too)
  EXPECT_EQ(b.m.tree(2).state, Life::Active);
  EXPECT_EQ(b.m.tree(3).state, Life::Hibernating);
  EXPECT_EQ(b.selected(), (std::vector<uint32_t>{2}));
  EXPECT_EQ(b.counter("reactivations"), 1u);
}

// Step 4 with g(goal) = 10 and h = l2 to the goal at (0, 0):
//   tree 0: top 4 at (3, 4): 4 + 5 = 9 < 10, kept on its top alone (no scan);
//   tree 1: top 6 at (3, 4): 11, but its entry 7 at (0, 2) gives 9: kept after the scan;
//   tree 2: top 8 at (0, 2): exactly 10, its valid entries >= 10: pruned (the bound must be
//           below); its stale entries at 8.5 on (0, 0) (one closed, one now tree 1's) are no
//           bound: they would keep it;
//   tree 3: hibernating, top 9.25 at (0, 0.5): 9.75 < 10, kept (the check covers every tree).
struct CheckBench : Bench {
  explicit CheckBench(bool heuristic) : Bench(4, 4, heuristic) {
    trees(4);
    sc_time t = SC_ZERO_TIME;
    override_claim_ok(t);
    for (int u = 0; u < 4; ++u) f.heaps[u].clear();
    f.open(10, 0, 4.0f, 3.0f, 4.0f);
    f.push(0, 10, 4.0f);
    f.open(11, 1, 6.0f, 3.0f, 4.0f);
    f.open(30, 1, 7.0f, 0.0f, 2.0f);
    f.push(1, 11, 6.0f);
    f.push(1, 30, 7.0f);
    f.open(12, 2, 8.0f, 0.0f, 2.0f);
    f.open(33, 2, 8.5f, 0.0f, 0.0f);
    f.close(33);
    f.open(34, 1, 8.5f, 0.0f, 0.0f);
    f.open(32, 2, 9.0f, 0.0f, 1.0f);
    f.push(2, 12, 8.0f);
    f.push(2, 33, 8.5f);
    f.push(2, 34, 8.5f);
    f.push(2, 32, 9.0f);
    f.open(13, 3, 9.25f, 0.0f, 0.5f);
    f.push(3, 13, 9.25f);
  }
  void override_claim_ok(sc_time& t) { EXPECT_TRUE(m.override_claim(0, 3, t)); }
  // Step 4 with g(goal) = g in the state table (the goal is closed in tree 0).
  ManagerCheck check(float g, sc_time& t) {
    f.state[99] = NodeState{g, arborist::vp::accel::kNoSlot, 99, NodeState::make_flags(NodeSet::Closed, 0)};
    const ManagerCheck c = m.check(t);
    if (c.fault == ManagerFault::None) {
      EXPECT_EQ(c.g_goal, g);
    }
    return c;
  }
};

TEST(ArboristManager, CrossTreeCheckPrunesTreesThatCannotBeatTheGoalWithTheL2Heuristic) {
  CheckBench b(true);
  sc_time t = SC_ZERO_TIME;
  const ManagerCheck c = b.check(10.0f, t);
  EXPECT_EQ(c.fault, ManagerFault::None);
  EXPECT_EQ(c.pruned, 1u);
  EXPECT_EQ(b.m.tree(0).state, Life::Active);
  EXPECT_EQ(b.m.tree(1).state, Life::Active);
  EXPECT_EQ(b.m.tree(2).state, Life::Pruned);
  EXPECT_EQ(b.m.tree(3).state, Life::Hibernating);
  EXPECT_EQ(b.m.tree(2).unit, -1);
  EXPECT_EQ(b.m.tree(2).wavefront, kInf);
  EXPECT_EQ(b.f.scans, 2u);     // trees 1 and 2: their tops alone do not beat g(goal)
  EXPECT_EQ(t, cycles(4 * 3));  // one table access per tree checked
  EXPECT_EQ(b.counter("trees_pruned"), 1u);
  EXPECT_EQ(b.counter("tree2.pruned"), 1u);
  bool ok = false;
  EXPECT_EQ(b.m.live(t, ok), 3u);
  // A pruned tree is not checked again, and g(goal) = 9 prunes every tree left but tree 0
  // (9 is not below 9) and tree 3 (9.75): all four are gone: the search stops.
  const unsigned scans = b.f.scans;
  EXPECT_EQ(b.check(9.0f, t).pruned, 3u);
  EXPECT_EQ(b.f.scans, scans + 3u);
  EXPECT_EQ(b.m.live(t, ok), 0u);
  EXPECT_TRUE(ok);
  EXPECT_EQ(b.counter("trees_pruned"), 4u);
}

TEST(ArboristManager, CrossTreeCheckWithoutTheHeuristicBoundsByGAlone) {
  CheckBench b(false);
  sc_time t = SC_ZERO_TIME;
  // Bounds 4, 6, 8, 9.25: all below 10, nothing pruned, no scan, no point read.
  EXPECT_EQ(b.check(10.0f, t).pruned, 0u);
  EXPECT_EQ(b.f.scans, 0u);
  EXPECT_EQ(b.f.point_reads, 0u);
  // g(goal) = 8: tree 2 (top 8, the rest 8.5 stale and 9) and tree 3 (9.25) go; tree 1's top 6
  // keeps it.
  EXPECT_EQ(b.check(8.0f, t).pruned, 2u);
  EXPECT_EQ(b.m.tree(1).state, Life::Active);
  EXPECT_EQ(b.m.tree(2).state, Life::Pruned);
  EXPECT_EQ(b.m.tree(3).state, Life::Pruned);
}

TEST(ArboristManager, ReadErrorsAreReportedWithTheirBlock) {
  CheckBench b(true);
  sc_time t = SC_ZERO_TIME;
  b.f.fail_point = true;
  EXPECT_EQ(b.check(10.0f, t).fault, ManagerFault::PointMemory);
  b.f.fail_point = false;
  b.f.fail_unit = -1;
  EXPECT_EQ(b.check(10.0f, t).fault, ManagerFault::TreeUnit);
  ManagerSelection sel;
  b.m.select(sel, t);
  EXPECT_FALSE(sel.ok);
  EXPECT_FALSE(b.m.begin_splits(t));
  // Tree 1 hibernates too and only its unit fails: tree 3 (9.25) would wake, but on an error
  // nothing wakes.
  b.f.fail_unit = -2;
  EXPECT_TRUE(b.m.override_claim(0, 1, t));
  b.f.fail_unit = 1;
  EXPECT_FALSE(b.m.reactivate(t));
  bool ok = true;
  EXPECT_EQ(b.m.wake(t, ok), -1);
  EXPECT_FALSE(ok);
  EXPECT_EQ(b.m.tree(3).state, Life::Hibernating);
  b.f.fail_unit = -2;
  EXPECT_EQ(b.m.wake(t, ok), 1);  // tree 1 (6) is below tree 3 (9.25)
  EXPECT_TRUE(ok);
}

TEST(ArboristManager, SplitsOnlyWhileFewerThanMaxTreesLive) {
  Bench b(4, 2);
  b.trees(2);
  sc_time t = SC_ZERO_TIME;
  ASSERT_TRUE(b.m.begin_splits(t));
  EXPECT_FALSE(b.m.may_split(0));  // two trees live, NUM_TREES = 2
  b.f.close(11);                   // tree 1 empties: one tree lives
  ASSERT_TRUE(b.m.begin_splits(t));
  EXPECT_TRUE(b.m.may_split(0));
  EXPECT_FALSE(b.m.may_split(1));  // its wavefront emptied: nothing to split
  EXPECT_EQ(b.m.split(0, t).status, ManagerSplit::Status::Ok);
  EXPECT_FALSE(b.m.may_split(0));  // the split counts: two live again
  EXPECT_EQ(b.counter("trees_created"), 3u);
  // With every unit held a split finds none free.
  Bench full(2, 8);
  full.trees(2);
  ASSERT_TRUE(full.m.begin_splits(t));
  EXPECT_TRUE(full.m.may_split(0));
  EXPECT_EQ(full.m.split(0, t).status, ManagerSplit::Status::NoFreeUnit);
}

// A split's migration: tree 0's front (heap order 40, 41, 42, 43, 44 at x = 1..5; a stale
// entry 45 closed, 46 now tree 2's) is read, tree 0 splits into tree 1 on unit 1, and the
// nodes beyond the cut x > 2.5 (42, 43, 44) move: open in tree 1, pushed on unit 1's fresh
// heap at their g, their tracking updates one batch per node (leave unit 0, enter unit 1)
// issued after the node's rewrite and before its push; the wavefront counts follow.
struct MigrationBench : Bench {
  FakeTracker tr;
  explicit MigrationBench(bool tracking) : Bench(4, 4) {
    if (tracking) {
      q.tracker = &tr;
      m.begin(q);
    }
    sc_time t = SC_ZERO_TIME;
    EXPECT_EQ(m.create_root(t), 0);
    m.create_root(t);  // tree 1 on unit 1 (tree 2 on unit 2 owns 46); trees 1 and 2 then
    m.create_root(t);  // stand for the split's new trees in the counts
    for (Slot s = 40; s < 47; ++s) {
      f.open(s, 0, float(s) / 10, float(s - 39), 0.0f);
      f.push(0, s, float(s) / 10);
      EXPECT_TRUE(m.track(0, s, +1, t));
    }
    f.close(45);
    EXPECT_TRUE(m.track(0, 45, -1, t));
    f.open(46, 2, 4.6f, 7.0f, 0.0f);
    EXPECT_TRUE(m.track(0, 46, -1, t));
    EXPECT_TRUE(m.track(2, 46, +1, t));
    f.heaps[1].push_back({9.0f, 77});  // the unit's previous tree's leftovers
  }
  static ManagerSplit grant() {  // tree 1 on unit 1
    ManagerSplit g;
    g.tree = 1;
    g.unit = 1;
    return g;
  }
  static SplitDecision cut() {  // x > 2.5
    SplitDecision c;
    c.split = true;
    c.dim = 0;
    c.cut = 2.5f;
    return c;
  }
};

TEST(ArboristManager, TheFrontIsTheTreesValidOpenHeapEntries) {
  MigrationBench b(false);
  sc_time t = SC_ZERO_TIME;
  ManagerFront fr;
  ASSERT_TRUE(b.m.front(0, fr, t));
  EXPECT_EQ(fr.slots, (std::vector<Slot>{40, 41, 42, 43, 44}));
  EXPECT_EQ(fr.g, (std::vector<float>{4.0f, 4.1f, 4.2f, 4.3f, 4.4f}));
  EXPECT_EQ(b.m.tree(0).open, 5u);
  EXPECT_EQ(b.m.tree(2).open, 1u);
  b.f.fail_unit = 0;
  EXPECT_FALSE(b.m.front(0, fr, t));
}

TEST(ArboristManager, MigrationMovesTheNodesBeyondTheCutToTheNewTree) {
  MigrationBench b(true);
  sc_time t = SC_ZERO_TIME;
  ManagerFront fr;
  ASSERT_TRUE(b.m.front(0, fr, t));
  b.tr.updates.clear();
  const ManagerSplit grant = MigrationBench::grant();
  const SplitDecision cut = MigrationBench::cut();
  t = sc_time(10, SC_NS);
  const ManagerMigration mig = b.m.migrate(0, grant, fr, cut, t);
  EXPECT_EQ(mig.fault, ManagerFault::None);
  EXPECT_TRUE(mig.tracked);
  EXPECT_EQ(mig.moved, 3u);
  EXPECT_EQ(t, sc_time(10 + 3 * 4, SC_NS));  // a write and a push per moved node
  EXPECT_EQ(b.f.point_reads, 5u);            // every front node's point
  EXPECT_EQ(b.f.heap_begins, 1u);
  ASSERT_EQ(b.f.heaps[1].size(), 3u);  // the leftover 77 is gone
  for (size_t k = 0; k < 3; ++k) {
    const Slot s = Slot(42 + k);
    EXPECT_EQ(b.f.heaps[1][k].slot, s);
    EXPECT_EQ(b.f.heaps[1][k].g, fr.g[2 + k]);
    EXPECT_EQ(b.f.state[s].tree(), 1u);
    EXPECT_EQ(b.f.state[s].set(), NodeSet::Open);
    EXPECT_EQ(b.f.state[s].g, fr.g[2 + k]);  // the flags alone are written
  }
  EXPECT_EQ(b.f.state[41].tree(), 0u);
  EXPECT_EQ(b.f.heaps[0].size(), 7u);  // the parent's heap keeps its (now stale) entries
  EXPECT_EQ(b.m.tree(0).open, 2u);
  EXPECT_EQ(b.m.tree(1).open, 3u);
  EXPECT_EQ(b.tr.cleared, (std::vector<unsigned>{1}));
  EXPECT_EQ(b.tr.batches, (std::vector<size_t>{2, 2, 2}));
  ASSERT_EQ(b.tr.updates.size(), 6u);
  for (size_t k = 0; k < 3; ++k) {
    const sc_time issue(10 + 4 * double(k) + 2, SC_NS);  // after the node's rewrite
    const TrackUpdate& leave = b.tr.updates[2 * k];
    const TrackUpdate& enter = b.tr.updates[2 * k + 1];
    EXPECT_EQ(leave.unit, 0u);
    EXPECT_EQ(leave.slot, Slot(42 + k));
    EXPECT_EQ(leave.delta, -1);
    EXPECT_EQ(leave.issue, issue);
    EXPECT_EQ(enter.unit, 1u);
    EXPECT_EQ(enter.slot, Slot(42 + k));
    EXPECT_EQ(enter.delta, +1);
    EXPECT_EQ(enter.issue, issue);
  }
}

TEST(ArboristManager, MigrationStopsAtItsFaultsAndReportsATrackingError) {
  const ManagerSplit grant = MigrationBench::grant();
  const SplitDecision cut = MigrationBench::cut();
  ManagerFront fr;
  sc_time t = SC_ZERO_TIME;
  {
    MigrationBench b(true);  // a tracking read error: the moves go on
    ASSERT_TRUE(b.m.front(0, fr, t));
    b.tr.fail_slot = 43;
    const ManagerMigration mig = b.m.migrate(0, grant, fr, cut, t);
    EXPECT_EQ(mig.fault, ManagerFault::None);
    EXPECT_FALSE(mig.tracked);
    EXPECT_EQ(mig.moved, 3u);
  }
  {
    MigrationBench b(true);  // the new heap holds one entry
    ASSERT_TRUE(b.m.front(0, fr, t));
    b.f.heap_cap = 1;
    const ManagerMigration mig = b.m.migrate(0, grant, fr, cut, t);
    EXPECT_EQ(mig.fault, ManagerFault::HeapFull);
    EXPECT_EQ(mig.moved, 1u);
  }
  {
    MigrationBench b(false);
    ASSERT_TRUE(b.m.front(0, fr, t));
    b.f.fail_write = true;
    EXPECT_EQ(b.m.migrate(0, grant, fr, cut, t).fault, ManagerFault::TreeUnit);
    b.f.fail_write = false;
    b.f.fail_point = true;
    const ManagerMigration mig = b.m.migrate(0, grant, fr, cut, t);
    EXPECT_EQ(mig.fault, ManagerFault::PointMemory);
    EXPECT_EQ(mig.moved, 0u);
  }
}

TEST(ArboristManager, GoalCostIsTheStateTablesG) {
  Bench b;
  sc_time t = SC_ZERO_TIME;
  float g = 0.0f;
  b.f.state[99] = NodeState{kInf, arborist::vp::accel::kNoSlot, 99, 0};
  ASSERT_TRUE(b.m.goal_cost(g, t));
  EXPECT_EQ(g, kInf);
  b.f.open(99, 0, 7.5f);
  ASSERT_TRUE(b.m.goal_cost(g, t));
  EXPECT_EQ(g, 7.5f);
  b.f.fail_unit = 0;  // the state table is read through unit 0
  EXPECT_FALSE(b.m.goal_cost(g, t));
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
