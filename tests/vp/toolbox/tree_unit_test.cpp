// The Tree Unit: its open-set heap (an SramHeap in the heap SRAM plus a spill level in system
// RAM) against a reference ordered set on (g, id), and its node state table.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <systemc>

#include "../support/sram_config.hpp"

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/tree_unit.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::kNodeStateBytes;
using arborist::vp::accel::kNoSlot;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::NodeState;
using arborist::vp::accel::Slot;
using arborist::vp::toolbox::TreeUnit;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;
using Status = TreeUnit::Status;

using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;

using arborist::vp::test::sram_config;
using arborist::vp::test::state_table_config;

// A tree unit with its four memories: heap SRAM, system RAM (spill), state and index memory.
struct TreeBench {
  static constexpr uint64_t kSpillBase = 0x1000;
  MultiBankSram heap_sram, sys_sram, state_sram, index_sram;
  TreeUnit tu;
  std::vector<uint32_t> ids;

  static TreeUnit::Config unit_config(uint32_t heap_bytes) {
    TreeUnit::Config c;
    c.heap_bytes = heap_bytes;
    return c;
  }
  // heap_sram_bytes: the heap SRAM's size (0: heap_bytes); state_slots: the state memory's size in entries.
  TreeBench(const std::string& p, uint32_t slots, uint32_t heap_bytes, uint64_t sys_bytes, unsigned sys_latency,
            uint32_t state_slots = 0, uint64_t heap_sram_bytes = 0, uint32_t seed = 1)
      : heap_sram((p + "_heap").c_str(), sram_config(heap_sram_bytes ? heap_sram_bytes : heap_bytes, 2, 8)),
        sys_sram((p + "_sys").c_str(), sram_config(sys_bytes, 1, 8, sys_latency)),
        state_sram((p + "_state").c_str(), state_table_config(state_slots ? state_slots : slots)),
        index_sram((p + "_index").c_str(), sram_config(uint64_t(slots) * 4, 8, 4)),
        tu((p + "_tu").c_str(), unit_config(heap_bytes)) {
    tu.heap_port.socket.bind(heap_sram.socket);
    tu.spill_port.socket.bind(sys_sram.socket);
    tu.state_port.socket.bind(state_sram.socket);
    tu.index_port.socket.bind(index_sram.socket);
    for (MultiBankSram* m : {&heap_sram, &sys_sram, &state_sram, &index_sram}) m->set_dmi_enabled(false);
    // Ids not in slot order: a shuffled, gapped numbering.
    ids.resize(slots);
    for (uint32_t s = 0; s < slots; ++s) ids[s] = 3 * s + 1;
    std::mt19937 rng(seed);
    std::shuffle(ids.begin(), ids.end(), rng);
    std::memcpy(index_sram.data(), ids.data(), ids.size() * 4);
  }
  uint64_t counter(const std::string& name) const {
    CounterList l;
    tu.add_counters(l, "tu");
    const auto v = l.find("tu." + name);
    EXPECT_TRUE(v.has_value()) << name;
    return v.value_or(0);
  }
  NodeState state(Slot s) const {
    NodeState st;
    std::memcpy(&st, state_sram.data() + uint64_t(s) * kNodeStateBytes, sizeof st);
    return st;
  }
};

// A random sequence of operations: pushes (a slot not currently in the heap, a g from a small
// set so that exact ties are common, or a random one) and pops.
struct Op {
  bool push;
  float g;
  Slot slot;
};

std::vector<Op> random_ops(uint32_t slots, size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<Slot> free_slots(slots);
  std::iota(free_slots.begin(), free_slots.end(), 0u);
  std::shuffle(free_slots.begin(), free_slots.end(), rng);
  std::vector<Op> ops;
  size_t in_heap = 0;
  std::uniform_real_distribution<float> uni(0.0f, 100.0f);
  // Each slot is pushed at most once (the generator only counts the heap's size).
  size_t next = 0;
  for (size_t i = 0; i < n; ++i) {
    // Bias towards pushes in the first half, pops in the second, so the heap grows large then drains.
    const double p_push = i < n / 2 ? 0.7 : 0.3;
    const bool push = (in_heap == 0 || std::bernoulli_distribution(p_push)(rng)) && next < free_slots.size();
    if (push) {
      const float g = rng() % 4 == 0 ? uni(rng) : 0.25f * float(rng() % 24);
      ops.push_back({true, g, free_slots[next++]});
      ++in_heap;
    } else if (in_heap > 0) {
      ops.push_back({false, 0.0f, kNoSlot});
      --in_heap;
    }
  }
  while (in_heap-- > 0) ops.push_back({false, 0.0f, kNoSlot});
  return ops;
}

// Runs `ops` on the bench's tree unit; checks each top against the reference; returns the pop order.
std::vector<Slot> run_ops(TreeBench& b, const std::vector<Op>& ops, sc_time& t, size_t* max_size = nullptr) {
  std::set<std::tuple<float, uint32_t, Slot>> ref;
  std::vector<Slot> order;
  size_t mismatches = 0;
  for (const Op& op : ops) {
    if (op.push) {
      EXPECT_EQ(b.tu.push(op.g, op.slot, t), Status::Ok);
      ref.insert({op.g, b.ids[op.slot], op.slot});
      if (max_size) *max_size = std::max(*max_size, ref.size());
    } else {
      EXPECT_FALSE(b.tu.empty());
      const Slot top = b.tu.top(t);
      const Slot want = std::get<2>(*ref.begin());
      if (top != want && ++mismatches <= 5)
        ADD_FAILURE() << "pop " << order.size() << ": top slot " << top << " (id " << b.ids[top] << "), want slot "
                      << want << " (g " << std::get<0>(*ref.begin()) << ", id " << std::get<1>(*ref.begin()) << ")";
      order.push_back(top);
      ref.erase(ref.begin());
      EXPECT_EQ(b.tu.pop(t), Status::Ok);
    }
  }
  EXPECT_TRUE(ref.empty());
  EXPECT_TRUE(b.tu.empty());
  EXPECT_EQ(mismatches, 0u);
  return order;
}

constexpr uint32_t kSlots = 4096;

TEST(TreeUnit, HeapMatchesReferenceWithAndWithoutSpill) {
  const auto ops = random_ops(kSlots, 6000, 7);
  size_t pushes = 0;
  for (const Op& op : ops) pushes += op.push;
  ASSERT_GT(pushes, 2500u);
  // Big: the whole open set fits in the heap SRAM. Small: 8 entries in SRAM, the rest spills.
  TreeBench big("big", kSlots, kSlots * 8, 64 * 1024, 1, 0, 0, 3);
  TreeBench small("small", kSlots, 64, 64 * 1024, 1, 0, 0, 3);
  ASSERT_EQ(big.ids, small.ids);
  std::vector<Slot> order_big, order_small;
  size_t max_size = 0;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    ASSERT_EQ(big.tu.begin(kSlots, TreeBench::kSpillBase, 0, t), Status::Ok);
    order_big = run_ops(big, ops, t, &max_size);
    t = SC_ZERO_TIME;
    ASSERT_EQ(small.tu.begin(kSlots, TreeBench::kSpillBase, 32 * 1024, t), Status::Ok);
    order_small = run_ops(small, ops, t);
  });
  EXPECT_GT(max_size, 500u);
  EXPECT_EQ(order_big.size(), pushes);
  EXPECT_EQ(order_big, order_small);
  // Ties: many pops had an equal-g neighbour in the order, decided by id.
  EXPECT_GT(big.counter("tie_id_reads"), 1000u);
  EXPECT_EQ(big.counter("spill_pushes"), 0u);
  EXPECT_EQ(big.counter("spill_pops"), 0u);
  EXPECT_EQ(big.counter("spill_reads") + big.counter("spill_writes"), 0u);
  EXPECT_EQ(big.sys_sram.total().reads + big.sys_sram.total().writes, 0u);
  EXPECT_EQ(big.counter("pushes"), pushes);
  EXPECT_EQ(big.counter("max_open"), max_size);
  // Most entries went through the spill level.
  EXPECT_GT(small.counter("spill_pushes"), pushes / 2);
  EXPECT_GT(small.counter("spill_pops"), pushes / 2);
  EXPECT_LE(small.counter("spill_pops"), small.counter("spill_pushes"));
  EXPECT_GT(small.counter("spill_writes"), small.counter("spill_pushes"));
  EXPECT_GT(small.sys_sram.total().writes, 0u);
  // The spill region starts at its base: nothing below it was touched.
  for (uint64_t a = 0; a < TreeBench::kSpillBase; ++a) ASSERT_EQ(small.sys_sram.data()[a], 0) << a;
  EXPECT_EQ(small.counter("max_open"), max_size);
  std::cout << "[ tree ] " << pushes << " pushes; spill pushes " << small.counter("spill_pushes") << ", tie id reads "
            << big.counter("tie_id_reads") << " / " << small.counter("tie_id_reads") << "\n";
}

// Exact ties only: every g equal, so the order is the id order (not the slot order).
TEST(TreeUnit, AllEqualGPopInIdOrder) {
  constexpr uint32_t n = 300;
  TreeBench small("s", n, 64, 16 * 1024, 1, 0, 0, 11);
  std::vector<Slot> order;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    ASSERT_EQ(small.tu.begin(n, TreeBench::kSpillBase, 8 * 1024, t), Status::Ok);
    std::vector<Slot> push_order(n);
    std::iota(push_order.begin(), push_order.end(), 0u);
    std::shuffle(push_order.begin(), push_order.end(), std::mt19937(5));
    for (Slot s : push_order) ASSERT_EQ(small.tu.push(2.5f, s, t), Status::Ok);
    while (!small.tu.empty()) {
      order.push_back(small.tu.top(t));
      ASSERT_EQ(small.tu.pop(t), Status::Ok);
    }
  });
  ASSERT_EQ(order.size(), n);
  std::vector<Slot> want(n);
  std::iota(want.begin(), want.end(), 0u);
  std::sort(want.begin(), want.end(), [&](Slot a, Slot b) { return small.ids[a] < small.ids[b]; });
  EXPECT_EQ(order, want);
  std::vector<Slot> by_slot(n);
  std::iota(by_slot.begin(), by_slot.end(), 0u);
  EXPECT_NE(order, by_slot);  // the ids really are not in slot order
  EXPECT_GT(small.counter("spill_pushes"), 250u);
}

TEST(TreeUnit, HeapFullWithoutSpillAndWhenSpillIsFull) {
  TreeBench a("a", 64, 64, 8192, 1);  // 8 entries in SRAM
  TreeBench b("b", 64, 64, 8192, 1);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    // No spill region: the 9th push is HeapFull; a pop makes room again.
    ASSERT_EQ(a.tu.begin(64, TreeBench::kSpillBase, 0, t), Status::Ok);
    for (Slot s = 0; s < 8; ++s) ASSERT_EQ(a.tu.push(float(s), s, t), Status::Ok) << s;
    EXPECT_EQ(a.tu.push(0.5f, 8, t), Status::HeapFull);
    EXPECT_EQ(a.tu.push(100.0f, 9, t), Status::HeapFull);
    EXPECT_EQ(a.tu.top(t), 0u);  // the failed pushes left the heap as it was
    ASSERT_EQ(a.tu.pop(t), Status::Ok);
    EXPECT_EQ(a.tu.push(0.5f, 8, t), Status::Ok);
    EXPECT_EQ(a.tu.top(t), 8u);
    EXPECT_EQ(a.tu.push(0.5f, 9, t), Status::HeapFull);
    std::vector<Slot> order;
    while (!a.tu.empty()) {
      order.push_back(a.tu.top(t));
      ASSERT_EQ(a.tu.pop(t), Status::Ok);
    }
    EXPECT_EQ(order, (std::vector<Slot>{8, 1, 2, 3, 4, 5, 6, 7}));
    // A 3-entry spill region (and a few odd bytes): 8 + 3 entries, then HeapFull.
    ASSERT_EQ(b.tu.begin(64, TreeBench::kSpillBase, 3 * 8 + 5, t), Status::Ok);
    for (Slot s = 0; s < 11; ++s) ASSERT_EQ(b.tu.push(float(20 - s), s, t), Status::Ok) << s;
    EXPECT_EQ(b.tu.push(1.0f, 11, t), Status::HeapFull);
    EXPECT_EQ(b.tu.top(t), 10u);  // the smallest g is in the spill level
    order.clear();
    while (!b.tu.empty()) {
      order.push_back(b.tu.top(t));
      ASSERT_EQ(b.tu.pop(t), Status::Ok);
    }
    EXPECT_EQ(order, (std::vector<Slot>{10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0}));
  });
  EXPECT_EQ(a.counter("spill_pushes"), 0u);
  EXPECT_EQ(b.counter("spill_pushes"), 3u);
  EXPECT_EQ(b.counter("spill_pops"), 3u);
}

// The same operations cost more cycles with a small heap SRAM (spilling to system RAM), and more
// still when the system RAM is slow.
TEST(TreeUnit, SpillCostsCycles) {
  constexpr uint32_t n = 2048;
  const auto ops = random_ops(n, 3000, 21);
  TreeBench big("big", n, n * 8, 32 * 1024, 1, 0, 0, 4);
  TreeBench fast("fast", n, 64, 32 * 1024, 1, 0, 0, 4);
  TreeBench slow("slow", n, 64, 32 * 1024, 12, 0, 0, 4);
  sc_time t_big, t_fast, t_slow;
  std::vector<Slot> o_big, o_fast, o_slow;
  run_in_thread([&] {
    auto run = [&](TreeBench& b, sc_time& elapsed, std::vector<Slot>& order) {
      sc_time t = SC_ZERO_TIME;
      ASSERT_EQ(b.tu.begin(n, TreeBench::kSpillBase, 16 * 1024, t), Status::Ok);
      const sc_time t0 = t;
      order = run_ops(b, ops, t);
      elapsed = t - t0;
    };
    run(big, t_big, o_big);
    run(fast, t_fast, o_fast);
    run(slow, t_slow, o_slow);
  });
  EXPECT_EQ(o_big, o_fast);
  EXPECT_EQ(o_big, o_slow);
  const uint64_t c_big = big.counter("busy_cycles"), c_fast = fast.counter("busy_cycles"),
                 c_slow = slow.counter("busy_cycles");
  std::cout << "[ tree ] heap ops: big " << t_big << ", small/fast spill " << t_fast << ", small/slow spill " << t_slow
            << "; busy cycles " << c_big << " / " << c_fast << " / " << c_slow << "\n";
  EXPECT_GT(t_slow, t_big * 2.0);
  EXPECT_GT(t_slow, t_fast * 1.5);
  EXPECT_GT(t_fast, t_big);
  EXPECT_GT(c_slow, c_big);
  EXPECT_GT(c_slow, c_fast);
}

TEST(TreeUnit, BeginInitialisesTheStateTable) {
  constexpr uint32_t n = 101;  // not a multiple of the initialisation burst
  TreeBench b("b", 128, 2048, 4096, 1);
  std::memset(b.state_sram.data(), 0xAB, b.state_sram.size());
  const NodeState garbage = b.state(n);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    ASSERT_EQ(b.tu.begin(n, 0, 0, t), Status::Ok);
    EXPECT_GT(t, SC_ZERO_TIME);
    EXPECT_TRUE(b.tu.empty());
    for (Slot s = 0; s < n; ++s) {
      NodeState st{};
      ASSERT_EQ(b.tu.read_state(s, st, t), Status::Ok);
      EXPECT_TRUE(std::isinf(st.g) && st.g > 0) << s;
      EXPECT_EQ(st.parent, kNoSlot) << s;
      EXPECT_EQ(st.id, b.ids[s]) << s;
      EXPECT_EQ(st.flags, 0u) << s;
      EXPECT_EQ(st.set(), NodeSet::Unvisited) << s;
    }
    // Round trip through write_state / read_state, and into the memory at slot * 16.
    const NodeState w{1.75f, 42, 777, NodeState::make_flags(NodeSet::Open, 3)};
    const sc_time tw = t;
    ASSERT_EQ(b.tu.write_state(17, w, t), Status::Ok);
    EXPECT_GT(t, tw);
    NodeState r{};
    ASSERT_EQ(b.tu.read_state(17, r, t), Status::Ok);
    EXPECT_EQ(std::memcmp(&r, &w, sizeof r), 0);
    EXPECT_EQ(r.set(), NodeSet::Open);
    const NodeState m = b.state(17);
    EXPECT_EQ(std::memcmp(&m, &w, sizeof m), 0);
    NodeState r16{};
    ASSERT_EQ(b.tu.read_state(16, r16, t), Status::Ok);
    EXPECT_EQ(r16.id, b.ids[16]);  // the neighbours are untouched
    ASSERT_EQ(b.tu.read_state(18, r16, t), Status::Ok);
    EXPECT_EQ(r16.id, b.ids[18]);
  });
  // Beyond n: untouched.
  const NodeState after = b.state(n);
  EXPECT_EQ(std::memcmp(&after, &garbage, sizeof after), 0);
  EXPECT_EQ(b.counter("state_writes"), n + 1);
}

TEST(TreeUnit, WriteFieldsChangesOnlyTheEnabledFieldsInOneAccess) {
  TreeBench b("b", 64, 2048, 4096, 1);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    ASSERT_EQ(b.tu.begin(64, 0, 0, t), Status::Ok);
    const uint64_t writes = b.counter("state_writes");
    const auto sram_reads = [&] {
      CounterList l;
      arborist::vp::add_counters(l, "s", b.state_sram);
      return *l.find("s.reads");
    };
    const uint64_t reads = sram_reads();
    // g, parent and flags of slot 9 (a commit as New): the id stays.
    ASSERT_EQ(b.tu.write_fields(9, NodeState{2.5f, 3, 0xDEAD, static_cast<uint32_t>(NodeSet::New)},
                                TreeUnit::kG | TreeUnit::kParent | TreeUnit::kFlags, t),
              Status::Ok);
    NodeState s = b.state(9);
    EXPECT_EQ(s.g, 2.5f);
    EXPECT_EQ(s.parent, 3u);
    EXPECT_EQ(s.id, b.ids[9]);
    EXPECT_EQ(s.set(), NodeSet::New);
    // Flags alone: g and parent stay.
    ASSERT_EQ(b.tu.write_fields(9, NodeState{0.0f, kNoSlot, 0, static_cast<uint32_t>(NodeSet::Open)}, TreeUnit::kFlags, t),
              Status::Ok);
    s = b.state(9);
    EXPECT_EQ(s.g, 2.5f);
    EXPECT_EQ(s.parent, 3u);
    EXPECT_EQ(s.id, b.ids[9]);
    EXPECT_EQ(s.set(), NodeSet::Open);
    EXPECT_EQ(b.counter("state_writes"), writes + 2);  // one access each, no read
    EXPECT_EQ(sram_reads(), reads);
    EXPECT_EQ(b.tu.write_fields(kNoSlot, s, TreeUnit::kFlags, t), Status::BusError);
  });
}

TEST(TreeUnit, BusErrorsAreReportedNotFatal) {
  // State memory of 32 entries (512 bytes), 100 nodes.
  TreeBench st("st", 100, 2048, 4096, 1, 32);
  // Index memory of 100 entries, 200 nodes in a big state memory.
  TreeBench ix("ix", 100, 2048, 4096, 1, 256);
  // A heap SRAM smaller than the heap the unit is configured for: pushes past its end fail.
  TreeBench hp("hp", 64, 2048, 4096, 1, 0, 64);
  // A spill region beyond the end of system RAM.
  TreeBench sp("sp", 64, 64, 4096, 1);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    EXPECT_EQ(st.tu.begin(100, 0, 0, t), Status::BusError);
    EXPECT_EQ(st.tu.begin(32, 0, 0, t), Status::Ok);
    NodeState s{};
    EXPECT_EQ(st.tu.read_state(31, s, t), Status::Ok);
    EXPECT_EQ(st.tu.read_state(32, s, t), Status::BusError);
    EXPECT_EQ(st.tu.write_state(32, s, t), Status::BusError);
    EXPECT_EQ(st.tu.read_state(kNoSlot, s, t), Status::BusError);
    EXPECT_EQ(st.tu.write_state(kNoSlot, s, t), Status::BusError);

    EXPECT_EQ(ix.tu.begin(200, 0, 0, t), Status::BusError);
    EXPECT_EQ(ix.tu.begin(100, 0, 0, t), Status::Ok);

    ASSERT_EQ(hp.tu.begin(64, 0, 0, t), Status::Ok);
    Status last = Status::Ok;
    int ok = 0;
    for (Slot k = 0; k < 20 && last == Status::Ok; ++k) {
      last = hp.tu.push(float(k), k, t);  // increasing g: each new entry is written at the end
      ok += last == Status::Ok;
    }
    EXPECT_EQ(last, Status::BusError);
    EXPECT_EQ(ok, 8);

    ASSERT_EQ(sp.tu.begin(64, 4096, 1024, t), Status::Ok);
    for (Slot k = 0; k < 8; ++k) ASSERT_EQ(sp.tu.push(float(k), k, t), Status::Ok);
    EXPECT_EQ(sp.tu.push(10.0f, 8, t), Status::BusError);
  });
}

// An exact tie needs the ids: a state read that fails on the way is a bus error of the push or
// pop, not a silent id 0.
TEST(TreeUnit, BusErrorOnATieIdReadIsReported) {
  TreeBench a("a", 64, 2048, 4096, 1, 32);  // state memories of 32 entries
  TreeBench b("b", 64, 2048, 4096, 1, 32);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    // Push: slot 41 ties with slot 5 at the root.
    ASSERT_EQ(a.tu.begin(32, 0, 0, t), Status::Ok);
    ASSERT_EQ(a.tu.push(1.0f, 5, t), Status::Ok);
    ASSERT_EQ(a.tu.push(2.0f, 40, t), Status::Ok);  // no tie: no id read, no error
    EXPECT_EQ(a.tu.push(1.0f, 41, t), Status::BusError);
    // Pop: heap [5, 41, 6]; the last entry (6, g 2) sifts down against 41 (g 2).
    ASSERT_EQ(b.tu.begin(32, 0, 0, t), Status::Ok);
    ASSERT_EQ(b.tu.push(1.0f, 5, t), Status::Ok);
    ASSERT_EQ(b.tu.push(2.0f, 41, t), Status::Ok);
    ASSERT_EQ(b.tu.push(2.0f, 6, t), Status::Ok);
    EXPECT_EQ(b.tu.pop(t), Status::BusError);
  });
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
