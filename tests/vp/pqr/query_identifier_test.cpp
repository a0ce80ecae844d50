// The Query Identifier: exactly the Unvisited entries (multi-tree: also another tree's nodes
// of higher cost) come out, in input order, with their exact points; bank conflicts come from
// the address stream; the baseline (one entry at a time) gives the same output, slower.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/pqr/balance_fifo.hpp"
#include "arborist/vp/pqr/neighbour_cache.hpp"
#include "arborist/vp/pqr/query_identifier.hpp"
#include "pqr_bench.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::NodeState;
using arborist::vp::accel::Slot;
using arborist::vp::pqr::BalanceFifo;
using arborist::vp::pqr::NeighbourCache;
using arborist::vp::pqr::QueryIdentifier;
using arborist::vp::pqr::ValidQuery;
using namespace arborist::vp::pqr::test;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

// A bench with random points of `dims` and random node sets.
struct World {
  int dims;
  Slot slots;
  std::vector<std::vector<float>> pts;
  std::vector<NodeState> st;
  World(int d, Slot n, unsigned seed) : dims(d), slots(n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    for (Slot s = 0; s < n; ++s) {
      std::vector<float> p(d);
      for (auto& x : p) x = u(rng);
      pts.push_back(p);
      st.push_back(state_in(NodeSet(rng() % 4), rng() % 3, u(rng)));
    }
  }
  void load(MemoryBench& mb) const {
    for (Slot s = 0; s < slots; ++s) {
      mb.set_point(s, dims, pts[s].data());
      mb.set_state(s, st[s]);
    }
  }
  std::vector<NeighbourEntry> list(size_t n, unsigned seed) const {
    std::mt19937 rng(seed);
    std::vector<NeighbourEntry> v;
    for (size_t i = 0; i < n; ++i) v.push_back({Slot(rng() % slots), float(rng() % 1000) * 0.01f});
    return v;
  }
  void expect_exact(const std::vector<NeighbourEntry>& in, const std::vector<ValidQuery>& out,
                    const QueryIdentifier::Origin* z) const {
    std::vector<NeighbourEntry> want;
    for (const auto& e : in)
      if (QueryIdentifier::propagates(st[e.slot], z)) want.push_back(e);
    ASSERT_EQ(out.size(), want.size());
    for (size_t i = 0; i < out.size(); ++i) {
      EXPECT_EQ(out[i].slot, want[i].slot) << i;
      EXPECT_EQ(std::memcmp(&out[i].cost, &want[i].cost, 4), 0) << i;
      EXPECT_EQ(std::memcmp(out[i].point.data(), pts[out[i].slot].data(), dims * 4), 0) << i;
      for (int k = dims; k < 7; ++k) EXPECT_EQ(out[i].point[k], 0.0f);
    }
  }
};

struct Unit {
  MemoryBench mb;
  QueryIdentifier qi;
  Unit(const std::string& name, Slot slots, QueryIdentifier::Config cfg = QueryIdentifier::Config())
      : mb(name, slots), qi((name + "_qi").c_str(), cfg) {
    qi.points.socket.bind(mb.points.socket);
    qi.states.socket.bind(mb.state_sram.socket);
  }
};

TEST(QueryIdentifier, MarksExactlyTheUnvisitedEntriesValidWithTheirExactPoints) {
  World w(7, 2000, 1);
  Unit u("u", w.slots);
  w.load(u.mb);
  const auto in = w.list(300, 2);
  std::vector<ValidQuery> out;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    u.qi.identify(in, w.dims, out, t);
    EXPECT_GT(t, SC_ZERO_TIME);
  });
  w.expect_exact(in, out, nullptr);
  size_t unvisited = 0;
  for (const auto& e : in) unvisited += w.st[e.slot].set() == NodeSet::Unvisited;
  EXPECT_EQ(out.size(), unvisited);
  EXPECT_GT(unvisited, 0u);
  const auto& c = u.qi.counters();
  EXPECT_EQ(c.entries, 300u);
  EXPECT_EQ(c.valid, unvisited);
  EXPECT_EQ(c.point_reads, 300u);
  EXPECT_EQ(c.state_reads, 300u);
  EXPECT_EQ(c.groups, (300u + 31u) / 32u);
  EXPECT_EQ(c.errors, 0u);
  CounterList list;
  u.qi.add_counters(list, "pqr.qi");
  EXPECT_EQ(list.find("pqr.qi.valid"), unvisited);
  EXPECT_EQ(list.find("pqr.qi.busy_cycles"), c.busy_cycles);
}

TEST(QueryIdentifier, MultiTreeRuleTakesOtherTreesCostlierNodes) {
  World w(2, 64, 3);
  Unit u("u", w.slots);
  w.st[0] = state_in(NodeSet::Unvisited);
  w.st[1] = state_in(NodeSet::Open, 1, 5.0f);    // other tree, g(n) > g(z): valid
  w.st[2] = state_in(NodeSet::Open, 1, 3.0f);    // other tree, cheaper: not
  w.st[3] = state_in(NodeSet::Closed, 2, 9.0f);  // z's own tree: not
  w.st[4] = state_in(NodeSet::New, 0, 9.0f);     // other tree (0), costlier: valid
  w.load(u.mb);
  const std::vector<NeighbourEntry> in = {{4, 1.f}, {3, 1.f}, {2, 1.f}, {1, 1.f}, {0, 1.f}};
  const QueryIdentifier::Origin z{2, 4.0f};
  std::vector<ValidQuery> single, multi;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    u.qi.identify(in, 2, single, t);
    u.qi.identify(in, 2, z, multi, t);
  });
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0].slot, 0u);
  ASSERT_EQ(multi.size(), 3u);
  EXPECT_EQ(multi[0].slot, 4u);
  EXPECT_EQ(multi[1].slot, 1u);
  EXPECT_EQ(multi[2].slot, 0u);
  w.expect_exact(in, multi, &z);
}

TEST(QueryIdentifier, OneGroupOnDistinctBanksTakesOneCycle) {
  World w(1, 64, 4);
  Unit u("u", w.slots);
  w.load(u.mb);
  std::vector<NeighbourEntry> in;
  for (Slot s = 0; s < 32; ++s) in.push_back({s, 1.0f});  // dims 1: slot s in bank s
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    std::vector<ValidQuery> out;
    u.qi.identify(in, 1, out, t);
    EXPECT_EQ(t, ns(2 + 2));  // the reads' cycle + the compare
    w.expect_exact(in, out, nullptr);
  });
  EXPECT_EQ(u.mb.point_sram.total().conflicts, 0u);
  EXPECT_EQ(u.qi.counters().stall_cycles, 0u);
  EXPECT_EQ(u.qi.counters().busy_cycles, 2u);
}

TEST(QueryIdentifier, StreamingDispatchesEachValidQueryWhenItsGroupIsChecked) {
  World w(1, 64, 4);
  for (auto& s : w.st) s = state_in(NodeSet::Unvisited);
  Unit u("u", w.slots);
  w.load(u.mb);
  std::vector<NeighbourEntry> in;
  std::vector<sc_time> at;
  for (Slot s = 0; s < 12; ++s) {
    in.push_back({s, 1.0f});
    at.push_back(s < 8 ? SC_ZERO_TIME : ns(100));  // 8 entries now, the rest from a later bucket
  }
  std::vector<ValidQuery> out;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    u.qi.identify(in, at, 1, out, t);
    EXPECT_EQ(t, ns(100 + 2 + 2));
  });
  w.expect_exact(in, out, nullptr);
  ASSERT_EQ(out.size(), 12u);
  // The first group leaves when it is checked, not after the whole list.
  for (size_t i = 0; i < 8; ++i) EXPECT_EQ(out[i].at, ns(2 + 2)) << i;
  for (size_t i = 8; i < 12; ++i) EXPECT_EQ(out[i].at, ns(100 + 2 + 2)) << i;
  EXPECT_EQ(u.qi.counters().groups, 2u);
}

TEST(QueryIdentifier, FullListStorageStallsTheProducerAndKeepsTheQueries) {
  // The serial baseline reads one entry per group; 64 entries all ready at 0. Unbounded they
  // wait in the list storage for free; with 4 entries of it, entry k enters when entry k - 4's
  // group issues, so the producer stalls, and the valid queries are the same, in the same order.
  World w(3, 512, 9);
  auto unb = QueryIdentifier::Config();
  unb.enabled = false;
  auto four = unb;
  four.list_entries = 4;
  Unit a("a", w.slots, unb), b("b", w.slots, four);
  w.load(a.mb);
  w.load(b.mb);
  const auto in = w.list(64, 3);
  const std::vector<sc_time> at(in.size(), SC_ZERO_TIME);
  std::vector<ValidQuery> qa, qb;
  sc_time ta = SC_ZERO_TIME, tb = SC_ZERO_TIME;
  run_in_thread([&] {
    a.qi.identify(in, at, w.dims, qa, ta);
    b.qi.identify(in, at, w.dims, qb, tb);
  });
  w.expect_exact(in, qa, nullptr);
  w.expect_exact(in, qb, nullptr);
  ASSERT_EQ(qa.size(), qb.size());
  for (size_t i = 0; i < qa.size(); ++i) {
    EXPECT_EQ(qa[i].slot, qb[i].slot) << i;
    EXPECT_EQ(qa[i].at, qb[i].at) << i;  // the consumer is the bottleneck: its times stay
  }
  EXPECT_EQ(ta, tb);
  EXPECT_EQ(a.qi.counters().list_stall_cycles, 0u);
  // Entry 4 takes entry 0's slot as entry 0's group issues (at 0); every later one waits.
  EXPECT_EQ(b.qi.counters().list_stalled, 59u);
  EXPECT_GE(b.qi.counters().list_stall_cycles, 59u);
}

TEST(QueryIdentifier, SameBankReadsSerializeFromTheAddressStream) {
  World w(1, 32 * 32, 5);
  Unit u("u", w.slots);
  w.load(u.mb);
  std::vector<NeighbourEntry> in;
  for (Slot k = 0; k < 32; ++k) in.push_back({k * 32, 1.0f});  // every record in bank 0
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    std::vector<ValidQuery> out;
    u.qi.identify(in, 1, out, t);
    EXPECT_EQ(t, ns(2 * 32 + 2));
    w.expect_exact(in, out, nullptr);
  });
  EXPECT_EQ(u.mb.point_sram.conflicts(0), 31u);
  EXPECT_EQ(u.qi.counters().stall_cycles, 31u);
}

TEST(QueryIdentifier, BaselineGivesTheSameQueriesInMoreCycles) {
  World w(3, 3000, 6);
  auto base = QueryIdentifier::Config();
  base.enabled = false;
  Unit fast("fast", w.slots), slow("slow", w.slots, base);
  w.load(fast.mb);
  w.load(slow.mb);
  const auto in = w.list(500, 7);
  std::vector<ValidQuery> a, b;
  sc_time ta = SC_ZERO_TIME, tb = SC_ZERO_TIME;
  run_in_thread([&] {
    fast.qi.identify(in, w.dims, a, ta);
    slow.qi.identify(in, w.dims, b, tb);
  });
  w.expect_exact(in, a, nullptr);
  w.expect_exact(in, b, nullptr);
  EXPECT_GT(tb, ta * 4.0);
  EXPECT_EQ(slow.qi.counters().groups, 500u);
  EXPECT_EQ(slow.mb.point_sram.total().conflicts, 0u);
}

// The whole path, Balance FIFO -> Neighbour Cache -> Query Identifier, with every block on and
// with every block off (the baseline: the list streams straight to a one-at-a-time
// identifier): the same valid queries, in different cycles.
TEST(PqrPath, DisabledBlocksGiveTheSameQueriesInDifferentCycles) {
  World w(2, 4000, 8);
  auto bf_off = BalanceFifo::Config();
  bf_off.enabled = false;
  auto nc_off = NeighbourCache::Config();
  nc_off.enabled = false;
  auto qi_off = QueryIdentifier::Config();
  qi_off.enabled = false;
  BalanceFifo bf_on("bf_on"), bf_base("bf_base", bf_off);
  NeighbourCache nc_on("nc_on"), nc_base("nc_base", nc_off);
  Unit on("on", w.slots), off("off", w.slots, qi_off);
  w.load(on.mb);
  w.load(off.mb);
  std::vector<std::vector<NeighbourEntry>> lists;
  for (unsigned k = 0; k < 12; ++k) lists.push_back(w.list(20 + 17 * k, 100 + k));
  std::vector<std::vector<ValidQuery>> got_on, got_off;
  sc_time t_on = SC_ZERO_TIME, t_off = SC_ZERO_TIME;
  auto path = [&](BalanceFifo& bf, NeighbourCache& nc, QueryIdentifier& qi, sc_time& t,
                  std::vector<std::vector<ValidQuery>>& got) {
    // Two passes over the same owners: the second hits in the cache when it is on.
    for (int pass = 0; pass < 2; ++pass)
      for (Slot owner = 0; owner < lists.size(); ++owner) {
        std::vector<NeighbourEntry> l;
        if (nc.lookup(owner, t)) {
          nc.read_list(owner, l, t);
        } else {
          bf.balance(lists[owner], l, t);
          nc.write_list(owner, l, t);
        }
        std::vector<ValidQuery> v;
        qi.identify(l, w.dims, v, t);
        got.push_back(v);
      }
  };
  run_in_thread([&] {
    path(bf_on, nc_on, on.qi, t_on, got_on);
    path(bf_base, nc_base, off.qi, t_off, got_off);
  });
  ASSERT_EQ(got_on.size(), got_off.size());
  for (size_t i = 0; i < got_on.size(); ++i) {
    auto key = [](const std::vector<ValidQuery>& v) {
      std::vector<std::pair<Slot, float>> k;
      for (const auto& q : v) k.push_back({q.slot, q.cost});
      std::sort(k.begin(), k.end());
      return k;
    };
    EXPECT_EQ(key(got_on[i]), key(got_off[i])) << "list " << i;
    w.expect_exact(lists[i % lists.size()], got_off[i], nullptr);
  }
  EXPECT_NE(t_on, t_off);
  EXPECT_LT(t_on, t_off);
  EXPECT_EQ(nc_on.counters().hits, lists.size());
  EXPECT_EQ(nc_base.counters().hits, 0u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
