// The Min-Connect Units: the open neighbour with the lowest g(y) + c(y, x) in float32, ties to
// the lower id, against a brute-force reference; and the timing of 1 against 8 units.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <systemc>

#include "../support/sram_config.hpp"

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/min_connect.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::kNodeStateBytes;
using arborist::vp::accel::kNoSlot;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::NodeState;
using arborist::vp::accel::Slot;
using arborist::vp::toolbox::MinConnect;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;

constexpr Slot kSlots = 2048;

// A state memory laid out as the accelerator's (32 banks of 16 bytes, NodeState at slot * 16)
// and the min-connect units reading it.
struct McBench {
  MultiBankSram state_sram;
  MultiBankSram point_sram;  // bound but unused: the lists carry their costs here
  MinConnect mc;

  static MinConnect::Config mc_config(unsigned units) {
    MinConnect::Config c;
    c.units = units;
    return c;
  }
  McBench(const std::string& p, unsigned units, uint64_t slots = kSlots)
      : state_sram((p + "_state").c_str(), arborist::vp::test::state_table_config(slots)),
        point_sram((p + "_points").c_str(), MultiBankSram::Config{}),
        mc((p + "_mc").c_str(), mc_config(units)) {
    mc.state_port.socket.bind(state_sram.socket);
    mc.point_port.socket.bind(point_sram.socket);
    state_sram.set_dmi_enabled(false);
  }
  void set_state(Slot s, const NodeState& st) { std::memcpy(state_sram.data() + uint64_t(s) * kNodeStateBytes, &st, 16); }
  uint64_t counter(const std::string& name) const {
    CounterList l;
    mc.add_counters(l, "mc");
    const auto v = l.find("mc." + name);
    EXPECT_TRUE(v.has_value()) << name;
    return v.value_or(0);
  }
};

NodeState make_state(NodeSet set, float g, uint32_t id, uint32_t tree = 0) {
  return NodeState{g, kNoSlot, id, NodeState::make_flags(set, tree)};
}

// Random states: every set, g from a small grid (exact ties are common), ids a shuffled,
// gapped numbering (not in slot order).
std::vector<NodeState> random_states(uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> ids(kSlots);
  for (Slot s = 0; s < kSlots; ++s) ids[s] = 5 * s + 2;
  std::shuffle(ids.begin(), ids.end(), rng);
  std::vector<NodeState> st(kSlots);
  for (Slot s = 0; s < kSlots; ++s) {
    const auto set = static_cast<NodeSet>(rng() % 4);
    const float g = set == NodeSet::Unvisited ? std::numeric_limits<float>::infinity() : 0.5f * float(rng() % 16);
    st[s] = make_state(set, g, ids[s], rng() % 2);
  }
  return st;
}

std::vector<NeighbourEntry> random_list(std::mt19937& rng, size_t max_len) {
  std::vector<NeighbourEntry> v(rng() % (max_len + 1));
  for (auto& e : v) {
    e.slot = rng() % kSlots;
    // Mostly grid costs (ties in g + c), some arbitrary ones (float32 rounding of the sum).
    e.cost = rng() % 3 == 0 ? std::uniform_real_distribution<float>(0.0f, 8.0f)(rng) : 0.5f * float(rng() % 8);
  }
  return v;
}

MinConnect::Choice reference(const std::vector<NeighbourEntry>& list, const std::vector<NodeState>& st) {
  MinConnect::Choice best;
  for (const NeighbourEntry& e : list) {
    const NodeState& s = st[e.slot];
    if (s.set() != NodeSet::Open) continue;
    const float c = s.g + e.cost;
    if (best.parent == kNoSlot || c < best.cost || (c == best.cost && s.id < best.parent_id)) {
      best.parent = e.slot;
      best.cost = c;
      best.parent_id = s.id;
    }
  }
  return best;
}

TEST(MinConnect, MatchesBruteForceOnRandomLists) {
  McBench b("b", 8);
  const auto states = random_states(3);
  for (Slot s = 0; s < kSlots; ++s) b.set_state(s, states[s]);
  std::mt19937 rng(17);
  std::vector<std::vector<NeighbourEntry>> lists;
  for (int i = 0; i < 2000; ++i) lists.push_back(random_list(rng, 48));
  size_t found = 0, ties = 0, none = 0, mismatches = 0;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    for (const auto& list : lists) {
      const MinConnect::Choice want = reference(list, states);
      sc_time tc = t;
      const MinConnect::Choice got = b.mc.find(list, nullptr, tc);
      EXPECT_TRUE(got.ok);
      EXPECT_GE(tc, t);
      if (got.parent != want.parent || got.parent_id != want.parent_id ||
          !(got.cost == want.cost || (std::isinf(got.cost) && std::isinf(want.cost)))) {
        if (++mismatches <= 5)
          ADD_FAILURE() << "list of " << list.size() << ": parent " << got.parent << " (id " << got.parent_id << ", cost "
                        << got.cost << "), want " << want.parent << " (id " << want.parent_id << ", cost " << want.cost
                        << ")";
      }
      if (want.parent == kNoSlot) {
        ++none;
        EXPECT_TRUE(std::isinf(got.cost));
      } else {
        ++found;
        size_t n_min = 0;
        for (const auto& e : list)
          if (states[e.slot].set() == NodeSet::Open && states[e.slot].g + e.cost == want.cost &&
              states[e.slot].id != want.parent_id)
            ++n_min;
        ties += n_min > 0;
      }
      t += ns(2);  // one list per cycle: the units overlap, and stall when all are busy
    }
  });
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(found, 1000u);
  EXPECT_GT(ties, 100u) << "too few exact ties to test the id rule";
  EXPECT_GT(none, 20u);
  EXPECT_EQ(b.counter("requests"), lists.size());
  EXPECT_EQ(b.counter("parents_found"), found);
  std::cout << "[ min-connect ] " << lists.size() << " lists: " << found << " parents (" << ties
            << " decided by id), " << none << " without an open neighbour\n";
}

TEST(MinConnect, ExactCostTiesGoToTheLowerId) {
  McBench b("b", 2);
  // g + c == 3.0 exactly for slots 10, 11, 12 (ids 30, 7, 19), 4.0 for slot 13 (id 1).
  b.set_state(10, make_state(NodeSet::Open, 1.0f, 30));
  b.set_state(11, make_state(NodeSet::Open, 2.0f, 7));
  b.set_state(12, make_state(NodeSet::Open, 0.5f, 19));
  b.set_state(13, make_state(NodeSet::Open, 2.0f, 1));
  b.set_state(14, make_state(NodeSet::Closed, 0.0f, 0));  // cheaper but not open
  b.set_state(15, make_state(NodeSet::New, 0.0f, 0));
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    const std::vector<NeighbourEntry> a{{14, 0.5f}, {10, 2.0f}, {11, 1.0f}, {15, 0.1f}, {12, 2.5f}, {13, 2.0f}};
    auto c = b.mc.find(a, nullptr, t);
    EXPECT_TRUE(c.ok);
    EXPECT_EQ(c.parent, 11u);
    EXPECT_EQ(c.parent_id, 7u);
    EXPECT_EQ(c.cost, 3.0f);
    // The lower id first: it stays.
    const std::vector<NeighbourEntry> b2{{11, 1.0f}, {12, 2.5f}, {10, 2.0f}};
    c = b.mc.find(b2, nullptr, t);
    EXPECT_EQ(c.parent, 11u);
    // Without 11: 12 (id 19) beats 10 (id 30) in either order.
    c = b.mc.find({{10, 2.0f}, {12, 2.5f}}, nullptr, t);
    EXPECT_EQ(c.parent, 12u);
    c = b.mc.find({{12, 2.5f}, {10, 2.0f}}, nullptr, t);
    EXPECT_EQ(c.parent, 12u);
    // A strictly lower cost wins over a lower id.
    c = b.mc.find({{13, 2.0f}, {10, 1.5f}}, nullptr, t);
    EXPECT_EQ(c.parent, 10u);
    EXPECT_EQ(c.cost, 2.5f);
  });
}

TEST(MinConnect, NoOpenNeighbourGivesNoParent) {
  McBench b("b", 8);
  b.set_state(1, make_state(NodeSet::Unvisited, std::numeric_limits<float>::infinity(), 1));
  b.set_state(2, make_state(NodeSet::New, 1.0f, 2));
  b.set_state(3, make_state(NodeSet::Closed, 0.0f, 3));
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    auto c = b.mc.find({{1, 1.0f}, {2, 1.0f}, {3, 1.0f}}, nullptr, t);
    EXPECT_TRUE(c.ok);
    EXPECT_EQ(c.parent, kNoSlot);
    EXPECT_TRUE(std::isinf(c.cost));
    const sc_time t0 = t;
    c = b.mc.find({}, nullptr, t);
    EXPECT_TRUE(c.ok);
    EXPECT_EQ(c.parent, kNoSlot);
    EXPECT_GE(t, t0);
    // A slot beyond the state memory: a bus error, reported in ok.
    c = b.mc.find({{2, 1.0f}, {Slot(kSlots + 100), 0.0f}}, nullptr, t);
    EXPECT_FALSE(c.ok);
    c = b.mc.find({{kNoSlot, 0.0f}}, nullptr, t);
    EXPECT_FALSE(c.ok);
  });
  EXPECT_EQ(b.counter("parents_found"), 0u);
}

// Eight finds issued at the same local time: with 8 units they overlap, with 1 they serialise;
// the choices are the same.
TEST(MinConnect, OneUnitSerialisesEightUnitsOverlap) {
  McBench one("one", 1), eight("eight", 8);
  const auto states = random_states(8);
  for (Slot s = 0; s < kSlots; ++s) {
    one.set_state(s, states[s]);
    eight.set_state(s, states[s]);
  }
  std::mt19937 rng(99);
  constexpr int kFinds = 8;
  constexpr size_t kLen = 32;
  std::vector<std::vector<NeighbourEntry>> lists;
  for (int i = 0; i < 3 * kFinds; ++i) {
    std::vector<NeighbourEntry> l;
    while (l.size() < kLen) l.push_back({Slot(rng() % kSlots), 0.5f * float(rng() % 8)});
    lists.push_back(l);
  }
  std::vector<MinConnect::Choice> c1, c8;
  std::vector<sc_time> d1, d8;
  run_in_thread([&] {
    // Three rounds, the simulation time advancing between them (free times are absolute).
    for (int round = 0; round < 3; ++round) {
      for (int i = 0; i < kFinds; ++i) {
        const auto& l = lists[round * kFinds + i];
        sc_time t1 = ns(4), t8 = ns(4);
        c1.push_back(one.mc.find(l, nullptr, t1));
        c8.push_back(eight.mc.find(l, nullptr, t8));
        d1.push_back(t1);
        d8.push_back(t8);
      }
      sc_core::wait(std::max(*std::max_element(d1.end() - kFinds, d1.end()), *std::max_element(d8.end() - kFinds, d8.end())) +
                    ns(10));
    }
  });
  ASSERT_EQ(c1.size(), size_t(3 * kFinds));
  for (size_t i = 0; i < c1.size(); ++i) {
    const auto want = reference(lists[i], states);
    EXPECT_EQ(c1[i].parent, want.parent) << i;
    EXPECT_EQ(c8[i].parent, want.parent) << i;
    EXPECT_EQ(c1[i].parent_id, c8[i].parent_id) << i;
    EXPECT_TRUE(c1[i].ok && c8[i].ok);
  }
  const sc_time per_list = ns(2) * double(kLen);  // one read per cycle per unit
  for (int round = 0; round < 3; ++round) {
    const auto b1 = d1.begin() + round * kFinds, b8 = d8.begin() + round * kFinds;
    // One unit: each find starts when the previous one is out.
    for (int i = 1; i < kFinds; ++i) EXPECT_GE(b1[i], b1[i - 1] + per_list) << "round " << round << " find " << i;
    const sc_time last1 = *std::max_element(b1, b1 + kFinds), last8 = *std::max_element(b8, b8 + kFinds);
    EXPECT_GE(last1, per_list * double(kFinds));
    // Eight units: all in flight at once (bank conflicts on the shared state memory aside).
    EXPECT_LT(last8 * 3.0, last1) << "round " << round;
    EXPECT_LT(last8, per_list * 3.0);
    // The first find of a round costs the same on both.
    EXPECT_EQ(b1[0], b8[0]);
    if (round == 0) std::cout << "[ min-connect ] 8 finds of " << kLen << ": 1 unit done at " << last1 << ", 8 units at "
                              << last8 << "\n";
  }
  EXPECT_GT(one.counter("stall_cycles"), 3u * (kFinds - 1) * kLen);
  EXPECT_EQ(eight.counter("stall_cycles"), 0u);
  EXPECT_EQ(one.counter("requests"), eight.counter("requests"));
  EXPECT_EQ(one.counter("parents_found"), eight.counter("parents_found"));
}

// A ninth find at the same time on 8 busy units waits for the first one free.
TEST(MinConnect, NinthFindWaitsForAUnit) {
  McBench b("b", 8);
  for (Slot s = 0; s < 64; ++s) b.set_state(s, make_state(NodeSet::Open, float(s), s));
  std::vector<NeighbourEntry> l;
  for (Slot s = 0; s < 16; ++s) l.push_back({s * 3 % 64, 1.0f});
  std::vector<sc_time> done;
  run_in_thread([&] {
    for (int i = 0; i < 9; ++i) {
      sc_time t = SC_ZERO_TIME;
      const auto c = b.mc.find(l, nullptr, t);
      EXPECT_EQ(c.parent, 0u);
      done.push_back(t);
    }
  });
  const sc_time first = *std::min_element(done.begin(), done.begin() + 8);
  for (int i = 0; i < 8; ++i) EXPECT_LT(done[i], first * 2.0) << i;
  EXPECT_GE(done[8], first + ns(2) * 16.0);
  EXPECT_GT(b.counter("stall_cycles"), 0u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
