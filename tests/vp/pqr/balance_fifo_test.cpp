// The Balance FIFO: a permutation of its input that evens the per-bank load of consecutive
// groups of 32 entries, and, read in its output order by the Query Identifier, fewer Point
// Memory bank conflicts. Disabled: pass-through at no cost. The step batch gives what the
// calls per list give.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/pqr/balance_fifo.hpp"
#include "arborist/vp/pqr/query_identifier.hpp"
#include "pqr_bench.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::Slot;
using arborist::vp::pqr::BalanceFifo;
using arborist::vp::pqr::BalanceRequest;
using arborist::vp::pqr::BalanceResponse;
using arborist::vp::pqr::QueryIdentifier;
using arborist::vp::pqr::ValidQuery;
using namespace arborist::vp::pqr::test;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

constexpr unsigned kDims = 3;           // odd: records start in every bank
constexpr Slot kSlots = 4096;           // 48 KiB of points

// A locally skewed list, as a neighbourhood in bucket order can be: runs of `run` entries
// whose records all start in the same bank, the runs' banks drawn at random.
std::vector<NeighbourEntry> clustered(size_t runs, unsigned seed, int run = 8) {
  std::mt19937 rng(seed);
  std::vector<NeighbourEntry> v;
  std::vector<std::vector<Slot>> by_bank(32);
  for (Slot s = 0; s < kSlots; ++s) by_bank[(s * kDims) % 32].push_back(s);
  std::vector<size_t> next(32, 0);
  for (size_t r = 0; r < runs; ++r) {
    const unsigned b = rng() % 32;
    for (int k = 0; k < run; ++k) {
      const Slot s = by_bank[b][next[b]++ % by_bank[b].size()];
      v.push_back({s, float(s) * 0.125f});
    }
  }
  return v;
}

std::vector<NeighbourEntry> uniform(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<NeighbourEntry> v;
  for (size_t i = 0; i < n; ++i) {
    const Slot s = rng() % kSlots;
    v.push_back({s, float(i)});
  }
  return v;
}

// Max over groups of 32 consecutive entries of the largest per-bank count in the group, and its mean.
struct GroupLoad {
  unsigned max = 0;
  double mean = 0;
};
GroupLoad group_load(const BalanceFifo& bf, const std::vector<NeighbourEntry>& v) {
  GroupLoad g;
  size_t groups = 0;
  for (size_t i = 0; i < v.size(); i += 32) {
    std::map<unsigned, unsigned> n;
    unsigned m = 0;
    for (size_t k = i; k < std::min(v.size(), i + 32); ++k) m = std::max(m, ++n[bf.lane_of(v[k].slot)]);
    g.max = std::max(g.max, m);
    g.mean += m;
    ++groups;
  }
  g.mean /= double(groups);
  return g;
}

void expect_permutation(const BalanceFifo& bf, const std::vector<NeighbourEntry>& in,
                        const std::vector<NeighbourEntry>& out) {
  ASSERT_EQ(in.size(), out.size());
  // Every (slot, cost) pair exactly once, and each lane's entries in their input order.
  std::map<unsigned, std::vector<std::pair<Slot, float>>> a, b;
  for (const auto& e : in) a[bf.lane_of(e.slot)].push_back({e.slot, e.cost});
  for (const auto& e : out) b[bf.lane_of(e.slot)].push_back({e.slot, e.cost});
  EXPECT_EQ(a, b);
}

BalanceFifo::Config odd_dims() {
  BalanceFifo::Config c;
  c.dims = kDims;
  return c;
}

TEST(BalanceFifo, DefaultStorageIsThePapers768Bytes) {
  BalanceFifo::Config c;
  EXPECT_EQ(c.banks * c.threshold * c.entry_bytes, 768u);
  EXPECT_EQ(c.storage_bytes, 768u);
  EXPECT_TRUE(BalanceFifo::config_error(c).empty());
  c.entry_bytes = 8;  // address + cost would need 2 KiB
  EXPECT_FALSE(BalanceFifo::config_error(c).empty());
  EXPECT_THROW(BalanceFifo("bad", c), std::invalid_argument);
}

BalanceFifo::Config one_dim() {
  BalanceFifo::Config c;
  c.dims = 1;  // slot s starts in bank s % 32: every lane reachable
  return c;
}

TEST(BalanceFifo, StreamingEmitsACompleteRoundBeforeTheListEnds) {
  BalanceFifo bf("bf", one_dim());
  std::vector<NeighbourEntry> in, out;
  std::vector<sc_time> at, out_at;
  for (Slot s = 0; s < 32; ++s) {
    in.push_back({s, 1.0f});
    at.push_back(ns(10));
  }
  in.push_back({40, 2.0f});  // a later bucket's entry
  at.push_back(ns(60));
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    bf.balance(in, at, ns(80), out, out_at, t);
    // 8 entries a cycle from 10 ns: the round of 32 is complete in the cycle at 16 ns and
    // leaves at its end; the last entry waits for the end of the list at 80 ns (the flush).
    ASSERT_EQ(out_at.size(), 33u);
    for (size_t i = 0; i < 32; ++i) EXPECT_EQ(out_at[i], ns(18)) << i;
    EXPECT_EQ(out_at[32], ns(82));
    EXPECT_EQ(t, ns(82));
  });
  expect_permutation(bf, in, out);
  EXPECT_EQ(bf.counters().full_rounds, 1u);
}

TEST(BalanceFifo, StreamingHoldsAnIncompleteRoundUntilTheEndOfTheList) {
  BalanceFifo bf("bf", one_dim());
  const std::vector<NeighbourEntry> in = {{0, 1.0f}, {1, 1.0f}, {33, 1.0f}};  // lanes 0, 1, 1
  const std::vector<sc_time> at = {ns(20), ns(20), ns(30)};
  std::vector<NeighbourEntry> out;
  std::vector<sc_time> out_at;
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    bf.balance(in, at, ns(50), out, out_at, t);
    // Two flush rounds from 50 ns: lanes 0 and 1, then lane 1's second entry.
    ASSERT_EQ(out.size(), 3u);
    EXPECT_EQ(out_at[0], ns(52));
    EXPECT_EQ(out_at[1], ns(52));
    EXPECT_EQ(out[2].slot, 33u);
    EXPECT_EQ(out_at[2], ns(54));
    EXPECT_EQ(t, ns(54));
  });
  EXPECT_EQ(bf.counters().cycles, 27u);  // from 0 ns: waiting for input included
}

TEST(BalanceFifo, KeepsEveryEntryExactlyOnce) {
  BalanceFifo bf("bf", odd_dims());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    for (unsigned seed = 1; seed <= 5; ++seed) {
      for (const auto& in : {clustered(40 + seed, seed), uniform(37 * seed, seed), uniform(1, seed),
                             std::vector<NeighbourEntry>{}}) {
        std::vector<NeighbourEntry> out;
        bf.balance(in, out, t);
        expect_permutation(bf, in, out);
      }
    }
    // Every entry in one lane: rounds of one, the input stalls on the full lane.
    std::vector<NeighbourEntry> one_bank, out;
    for (Slot s = 0; s < 100; ++s) one_bank.push_back({s * 32, 1.0f});
    const uint64_t stalls = bf.counters().full_lane_stalls;
    bf.balance(one_bank, out, t);
    expect_permutation(bf, one_bank, out);
    EXPECT_GT(bf.counters().full_lane_stalls, stalls);
  });
  EXPECT_EQ(bf.counters().peak_lane_occupancy, 8u);
}

TEST(BalanceFifo, EvensBankLoadOfSkewedLists) {
  BalanceFifo bf("bf", odd_dims());
  auto off = odd_dims();
  off.enabled = false;
  BalanceFifo pass("pass", off);
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    for (int run : {8, 4, 2}) {
      for (unsigned seed = 1; seed <= 4; ++seed) {
        const auto in = clustered(512 / run, seed, run);  // 512 entries
        std::vector<NeighbourEntry> out, same;
        bf.balance(in, out, t);
        const sc_time before = t;
        pass.balance(in, same, t);
        EXPECT_EQ(t, before);
        ASSERT_EQ(same.size(), in.size());
        for (size_t i = 0; i < in.size(); ++i) EXPECT_EQ(same[i].slot, in[i].slot);
        const GroupLoad b = group_load(bf, out), p = group_load(bf, same);
        std::cout << "[ pqr ] runs of " << run << ", seed " << seed << ": max per bank per 32, pass-through "
                  << p.max << " (mean " << p.mean << "), balanced " << b.max << " (mean " << b.mean << ")\n";
        // The mean per group always drops; the worst group is often the flush at the list's end
        // (a deep lane's last entries come out in the last, small rounds), so it is only
        // required to drop for the strongly skewed lists.
        EXPECT_LT(b.mean, p.mean * 0.7) << "seed " << seed;
        if (run >= 4) {
          EXPECT_LT(b.max, p.max) << "seed " << seed;
        }
      }
    }
  });
  CounterList list;
  bf.add_counters(list, "pqr.bf");
  EXPECT_EQ(list.find("pqr.bf.entries"), 12u * 512u);
  EXPECT_GT(*list.find("pqr.bf.rounds"), 0u);
  EXPECT_GT(*list.find("pqr.bf.cycles"), 12u * 512u / 8u - 1u);
  EXPECT_EQ(list.find("pqr.bf.storage_bytes"), 768u);
  EXPECT_GE(*list.find("pqr.bf.lane_entries_max"), *list.find("pqr.bf.lane_entries_min"));
  EXPECT_EQ(pass.counters().cycles, 0u);
}

TEST(BalanceFifo, EvenDimsUseTheEvenBanks) {
  BalanceFifo bf("bf");  // dims 2: records start in even banks only
  EXPECT_EQ(bf.lane_of(0), 0u);
  EXPECT_EQ(bf.lane_of(1), 2u);
  EXPECT_EQ(bf.lane_of(16), 0u);
  bf.set_dims(7);
  EXPECT_EQ(bf.lane_of(1), 7u);
  EXPECT_EQ(bf.lane_of(5), 3u);
}

// The Query Identifier reading the balanced order meets fewer Point Memory bank conflicts and
// finishes sooner, with the same valid queries.
TEST(BalanceFifo, ReducesPointMemoryBankConflictsOfTheQueryIdentifier) {
  BalanceFifo bf("bf", odd_dims());
  MemoryBench mb_pass("pass", kSlots), mb_bal("bal", kSlots);
  QueryIdentifier qi_pass("qi_pass"), qi_bal("qi_bal");
  qi_pass.points.socket.bind(mb_pass.points.socket);
  qi_pass.states.socket.bind(mb_pass.state_sram.socket);
  qi_bal.points.socket.bind(mb_bal.points.socket);
  qi_bal.states.socket.bind(mb_bal.state_sram.socket);
  for (Slot s = 0; s < kSlots; ++s) {
    const float p[3] = {float(s), float(s) + 0.5f, -float(s)};
    for (MemoryBench* mb : {&mb_pass, &mb_bal}) {
      mb->set_point(s, kDims, p);
      mb->set_state(s, state_in(s % 3 ? NodeSet::Unvisited : NodeSet::Closed));
    }
  }
  const auto in = clustered(64, 9);
  sc_time t_pass, t_bal;
  std::vector<ValidQuery> v_pass, v_bal;
  run_in_thread([&] {
    std::vector<NeighbourEntry> balanced;
    sc_time tb = SC_ZERO_TIME;
    bf.balance(in, balanced, tb);
    t_pass = SC_ZERO_TIME;
    qi_pass.identify(in, kDims, v_pass, t_pass);
    t_bal = SC_ZERO_TIME;
    qi_bal.identify(balanced, kDims, v_bal, t_bal);
  });
  // dims 3: a group of 32 records makes 96 word reads on 32 banks, so even a perfect group
  // has 2 conflicts per bank; the stall cycles show the difference.
  const uint64_t c_pass = mb_pass.point_sram.total().conflicts, c_bal = mb_bal.point_sram.total().conflicts;
  const uint64_t s_pass = mb_pass.point_sram.total().conflict_stall_cycles,
                 s_bal = mb_bal.point_sram.total().conflict_stall_cycles;
  EXPECT_LT(c_bal, c_pass);
  EXPECT_LT(s_bal, s_pass * 0.8) << s_bal << " vs " << s_pass;
  EXPECT_LT(t_bal, t_pass);
  EXPECT_LT(qi_bal.counters().stall_cycles, qi_pass.counters().stall_cycles);
  auto key = [](std::vector<ValidQuery> v) {
    std::vector<std::pair<Slot, float>> k;
    for (const auto& q : v) k.push_back({q.slot, q.cost + q.point[0] + q.point[1] + q.point[2]});
    std::sort(k.begin(), k.end());
    return k;
  };
  EXPECT_EQ(key(v_pass), key(v_bal));
  std::cout << "[ pqr ] point memory conflicts (stall cycles): pass-through " << c_pass << " (" << s_pass
            << "), balanced " << c_bal << " (" << s_bal << "); identify: " << t_pass << " vs " << t_bal << "\n";
}

std::vector<CounterList::Entry> counters_of(const BalanceFifo& bf) {
  CounterList l;
  bf.add_counters(l, "bf");
  return l.entries();
}

// Random steps of lists with scattered issue times: balance_batch on one FIFO gives exactly
// what balance, called per list in the same order, gives on another (lists, times, counters),
// with shallow lanes (pressure rounds) and disabled.
TEST(BalanceFifo, BatchEqualsTheSequentialCallsInIndexOrder) {
  BalanceFifo::Config shallow = odd_dims();
  shallow.threshold = 2;
  shallow.storage_bytes = shallow.banks * shallow.threshold * shallow.entry_bytes;
  shallow.in_per_cycle = 3;
  BalanceFifo::Config off = odd_dims();
  off.enabled = false;
  // A pair of FIFOs per configuration, built before the simulation runs.
  const std::vector<BalanceFifo::Config> cfgs{odd_dims(), shallow, off};
  std::vector<std::unique_ptr<BalanceFifo>> seqs, bats;
  for (size_t c = 0; c < cfgs.size(); ++c) {
    seqs.push_back(std::make_unique<BalanceFifo>(("seq" + std::to_string(c)).c_str(), cfgs[c]));
    bats.push_back(std::make_unique<BalanceFifo>(("bat" + std::to_string(c)).c_str(), cfgs[c]));
  }
  run_in_thread([&] {
    for (size_t c = 0; c < cfgs.size(); ++c) {
      BalanceFifo &seq = *seqs[c], &bat = *bats[c];
      std::mt19937 rng(7 + unsigned(c));
      const auto time = [&](unsigned max_ns) { return sc_time(double(rng() % max_ns), sc_core::SC_NS); };
      sc_time base = SC_ZERO_TIME;
      std::vector<BalanceRequest> in;
      std::vector<BalanceResponse> out;
      std::vector<std::vector<NeighbourEntry>> lists;
      std::vector<std::vector<sc_time>> ats;
      for (int step = 0; step < 100; ++step) {
        base += time(200);
        const size_t m = rng() % 6;
        lists.assign(m, {});
        ats.assign(m, {});
        in.clear();
        for (size_t i = 0; i < m; ++i) {
          const sc_time issue = base + time(50);
          const unsigned len = rng() % 120, seed = rng();
          lists[i] = rng() % 2 ? clustered(len / 8, seed) : uniform(len, seed);
          sc_time a = issue;
          for (size_t k = 0; k < lists[i].size(); ++k) ats[i].push_back(a += time(3));
          in.push_back({&lists[i], &ats[i], a + time(20), issue});
        }
        bat.balance_batch(in, out);
        ASSERT_EQ(out.size(), m);
        for (size_t i = 0; i < m; ++i) {
          sc_time t = in[i].issue;
          std::vector<NeighbourEntry> list;
          std::vector<sc_time> at;
          seq.balance(lists[i], ats[i], in[i].end, list, at, t);
          ASSERT_EQ(out[i].list.size(), list.size()) << "step " << step << " list " << i;
          for (size_t k = 0; k < list.size(); ++k) {
            EXPECT_EQ(out[i].list[k].slot, list[k].slot) << "step " << step << " list " << i << " entry " << k;
            EXPECT_EQ(out[i].list[k].cost, list[k].cost) << "step " << step << " list " << i << " entry " << k;
          }
          EXPECT_EQ(out[i].at, at) << "step " << step << " list " << i;
          EXPECT_EQ(out[i].done, t) << "step " << step << " list " << i;
        }
      }
    }
  });
  for (size_t c = 0; c < cfgs.size(); ++c) {
    EXPECT_GT(seqs[c]->counters().entries, 0u);
    if (cfgs[c].threshold == 2) {
      EXPECT_GT(seqs[c]->counters().pressure_rounds, 0u);
    }
    EXPECT_EQ(counters_of(*bats[c]), counters_of(*seqs[c])) << "config " << c;
    EXPECT_EQ(bats[c]->lane_entries(), seqs[c]->lane_entries()) << "config " << c;
  }
}

TEST(BalanceFifo, EmptyBatchAnswersNothingAndCostsNothing) {
  BalanceFifo bf("bf", odd_dims());
  std::vector<BalanceResponse> out(2);
  run_in_thread([&] { bf.balance_batch({}, out); });
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(bf.counters().entries, 0u);
  EXPECT_EQ(bf.counters().cycles, 0u);
  EXPECT_EQ(bf.counters().rounds, 0u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
