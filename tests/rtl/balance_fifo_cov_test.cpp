// Co-verification of the Balance FIFO: the same seeded transaction stream (neighbour lists with
// per-entry arrival times, an end time, a dims) through the TLM model and the Verilated RTL
// behind the same interface; the output order, each entry's leave time and each list's end
// must be equal exactly. The test-only Reversed build of the RTL must be caught, with the
// block, the transaction and the cycle named.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/run_in_thread.hpp"

#include "arborist/rtl/balance_fifo_rtl.hpp"
#include "arborist/vp/pqr/balance_fifo.hpp"

namespace {

using arborist::rtl::BalanceFifoRtl;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::pqr::BalanceFifo;
using arborist::vp::pqr::BalanceFifoIf;
using arborist::vp::pqr::BalanceRequest;
using arborist::vp::pqr::BalanceResponse;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using sc_core::sc_time;

// One transaction: a list streamed in from `issue` (local time), its end, the query's dims.
struct Tx {
  unsigned dims = 2;
  sc_time issue;
  std::vector<NeighbourEntry> list;
  std::vector<sc_time> at;
  sc_time end;
  const char* kind = "";
};

std::string show(const NeighbourEntry& e) {
  std::ostringstream o;
  o << "{slot " << e.slot << ", cost " << e.cost << "}";
  return o.str();
}

bool same(const NeighbourEntry& a, const NeighbourEntry& b) {
  return a.slot == b.slot && std::memcmp(&a.cost, &b.cost, 4) == 0;
}

const unsigned kDims[] = {1, 2, 3, 4, 5, 6, 7, 8, 16, 32, 64, 3, 2};

// The stream: transactions of kinds chosen at random, corner cases among them. Times are on a
// quarter of the 2 ns clock, so arrivals fall mid-cycle too.
std::vector<Tx> make_stream(uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  const auto q = [](uint32_t quarters) { return ns(0.5 * quarters); };
  std::vector<Tx> out;
  const unsigned lanes = BalanceFifoRtl::lanes(), depth = BalanceFifoRtl::threshold();
  for (size_t r = 0; r < count; ++r) {
    Tx x;
    x.dims = kDims[rng() % (sizeof kDims / sizeof kDims[0])];
    x.issue = q(rng() % 8);
    const unsigned kind = rng() % 20;  // 5% each of the corner cases 0..5
    size_t n = 0;
    // The arrival pattern: all at issue, or bursts with gaps (in quarter cycles).
    const bool bursts = rng() % 2;
    const auto cost = [&] { return rng() % 4 == 0 ? -0.0f : 0.125f * float(rng() % 64); };
    if (kind == 0) {
      x.kind = "empty list";
    } else if (kind == 1) {
      x.kind = "single entry";
      x.list.push_back({rng() % 100000, cost()});
    } else if (kind == 2) {  // every entry in lane 0: it fills, the input stalls, pressure rounds
      x.kind = "one lane";
      n = depth + 1 + rng() % (4 * depth);
      for (size_t i = 0; i < n; ++i) x.list.push_back({uint32_t(lanes * (rng() % 4096)), cost()});
    } else if (kind == 3) {  // dims odd, slots cover every lane each round: complete rounds
      x.kind = "complete rounds";
      x.dims = 1 + 2 * (rng() % 4);
      n = lanes * (1 + rng() % 6);
      for (size_t i = 0; i < n; ++i) x.list.push_back({uint32_t(i), cost()});
    } else if (kind == 4) {  // few lanes, deep: stalls mixed with complete rounds at dims 32
      x.kind = "few lanes";
      n = 1 + rng() % 200;
      for (size_t i = 0; i < n; ++i) x.list.push_back({uint32_t(rng() % 5 * lanes + rng() % 3), cost()});
    } else if (kind == 5) {  // slots beyond the 24-bit entry (counted, still balanced)
      x.kind = "wide slots";
      n = 1 + rng() % 40;
      for (size_t i = 0; i < n; ++i) x.list.push_back({rng() | 0x1000000u, cost()});
    } else {
      x.kind = "random";
      n = 1 + rng() % (rng() % 4 == 0 ? 600 : 64);
      for (size_t i = 0; i < n; ++i) x.list.push_back({rng() % 50000, cost()});
    }
    sc_time a = x.issue;
    for (size_t i = 0; i < x.list.size(); ++i) {
      if (bursts && rng() % 4 == 0) a += q(rng() % (rng() % 8 == 0 ? 400 : 12));  // a gap, long at times
      x.at.push_back(a);
    }
    // The end: at the last arrival, or later.
    x.end = a + (rng() % 2 ? sc_core::SC_ZERO_TIME : q(rng() % 40));
    out.push_back(std::move(x));
  }
  return out;
}

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction and the cycle (of the chip's clock) the difference is seen in.
std::string coverify(BalanceFifoIf& tlm, BalanceFifoIf& rtl, const BalanceFifo::Config& cfg,
                     const std::vector<Tx>& txs, uint64_t* entries_seen) {
  std::vector<NeighbourEntry> ot, orr;
  std::vector<sc_time> at_t, at_r;
  const sc_time period = cfg.clock.period;
  for (size_t r = 0; r < txs.size(); ++r) {
    const Tx& x = txs[r];
    tlm.set_dims(x.dims);
    rtl.set_dims(x.dims);
    sc_time tt = x.issue, tr = x.issue;
    tlm.balance(x.list, x.at, x.end, ot, at_t, tt);
    rtl.balance(x.list, x.at, x.end, orr, at_r, tr);
    *entries_seen += x.list.size();
    const sc_time now = sc_core::sc_time_stamp();
    const auto cycle = [&](const sc_time& local) { return (now + local).value() / period.value(); };
    std::ostringstream where;
    where << "balance_fifo: transaction " << r << " (" << x.kind << ", " << x.list.size() << " entries, dims "
          << x.dims << ") ";
    const auto at_cycle = [&](const sc_time& local) {
      return where.str() + "at cycle " + std::to_string(cycle(local)) + ": ";
    };
    if (ot.size() != orr.size())
      return at_cycle(tt) + std::to_string(orr.size()) + " entries out of the RTL, " + std::to_string(ot.size()) +
             " out of the TLM model";
    for (size_t k = 0; k < ot.size(); ++k) {
      if (!same(ot[k], orr[k]))
        return at_cycle(at_t[k]) + "entry " + std::to_string(k) + " is " + show(orr[k]) + " in RTL, " + show(ot[k]) +
               " in the TLM model";
      if (at_t[k] != at_r[k])
        return at_cycle(at_t[k]) + "entry " + std::to_string(k) + " leaves at " + at_r[k].to_string() + " in RTL, " +
               at_t[k].to_string() + " in the TLM model";
    }
    if (tt != tr)
      return at_cycle(tt) + "the list ends at " + tr.to_string() + " in RTL, " + tt.to_string() + " in TLM";
    sc_core::wait(std::max(tt, x.end));  // the next list starts after this one, in simulated time
  }
  return "";
}

const char* const kCounters[] = {"x.entries",          "x.rounds",           "x.full_rounds",
                                 "x.pressure_rounds",  "x.full_lane_stalls", "x.peak_lane_occupancy",
                                 "x.cycles",           "x.wide_addresses",   "x.lane_entries_max",
                                 "x.lane_entries_min", "x.storage_bytes",    "x.side_bytes"};

void expect_same_counters(const BalanceFifo& tlm, const BalanceFifoRtl& rtl) {
  arborist::vp::CounterList a, b;
  tlm.add_counters(a, "x");
  rtl.add_counters(b, "x");
  EXPECT_EQ(a.entries().size(), b.entries().size());
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), b.find(n).value_or(2)) << n;
}

TEST(BalanceFifoRtl, EqualsTheTlmModelOnASeededStream) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);  // wide slots
  const BalanceFifo::Config cfg;
  BalanceFifo tlm("tlm", cfg);
  BalanceFifoRtl rtl("rtl", cfg);
  const auto txs = make_stream(2026, 10000);
  std::string diff;
  uint64_t entries = 0;
  run_in_thread([&] { diff = coverify(tlm, rtl, cfg, txs, &entries); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(txs.size(), 10000u);
  std::cout << "[ balance fifo RTL ] " << txs.size() << " transactions, " << entries << " entries, "
            << tlm.counters().rounds << " rounds (" << tlm.counters().full_rounds << " complete, "
            << tlm.counters().pressure_rounds << " pressure), " << tlm.counters().full_lane_stalls << " stalls\n";
  // Every corner the stream is meant to reach, reached.
  EXPECT_GT(tlm.counters().full_rounds, 0u);
  EXPECT_GT(tlm.counters().pressure_rounds, 0u);
  EXPECT_GT(tlm.counters().full_lane_stalls, 0u);
  EXPECT_GT(tlm.counters().wide_addresses, 0u);
  EXPECT_EQ(tlm.counters().peak_lane_occupancy, cfg.threshold);
  expect_same_counters(tlm, rtl);
}

TEST(BalanceFifoRtl, CornerCasesOneByOne) {
  const BalanceFifo::Config cfg;
  BalanceFifo tlm("tlm", cfg);
  BalanceFifoRtl rtl("rtl", cfg);
  const unsigned L = BalanceFifoRtl::lanes(), D = BalanceFifoRtl::threshold();
  std::vector<Tx> txs;
  const auto add = [&](const char* kind, unsigned dims, std::vector<uint32_t> slots, double gap_ns, double end_after) {
    Tx x;
    x.kind = kind;
    x.dims = dims;
    for (size_t i = 0; i < slots.size(); ++i) {
      x.list.push_back({slots[i], float(i)});
      x.at.push_back(ns(gap_ns * double(i)));
    }
    x.end = (x.at.empty() ? sc_core::SC_ZERO_TIME : x.at.back()) + ns(end_after);
    txs.push_back(std::move(x));
  };
  add("empty list", 2, {}, 0, 0);
  add("empty list, end later", 2, {}, 0, 40);
  add("single entry", 3, {5}, 0, 0);
  add("single entry, end later", 3, {5}, 0, 17);
  std::vector<uint32_t> one_lane, all_lanes, gaps;
  for (unsigned i = 0; i < 3 * D + 1; ++i) one_lane.push_back(i * L);
  for (unsigned i = 0; i < 4 * L; ++i) all_lanes.push_back(i);
  for (unsigned i = 0; i < 50; ++i) gaps.push_back(i * 7);
  add("one lane: fills and stalls", 1, one_lane, 0, 0);
  add("one lane, arrivals 1 a cycle", 1, one_lane, 2, 0);
  add("every lane: complete rounds", 1, all_lanes, 0, 0);
  add("every even lane at dims 2: complete rounds", 2, all_lanes, 0, 0);
  add("one reachable lane at dims 32", 32, all_lanes, 0, 0);
  add("arrivals with gaps", 3, gaps, 13.5, 0);
  add("end long after the last arrival", 3, gaps, 0.5, 1000);
  std::string diff;
  uint64_t entries = 0;
  run_in_thread([&] { diff = coverify(tlm, rtl, cfg, txs, &entries); });
  EXPECT_EQ(diff, "");
  expect_same_counters(tlm, rtl);
}

TEST(BalanceFifoRtl, BatchesAndTheDisabledFifoAreTheTlmModels) {
  BalanceFifo::Config cfg;
  const auto txs = make_stream(7, 64);
  for (bool enabled : {true, false}) {
    cfg.enabled = enabled;
    BalanceFifo tlm(enabled ? "tlm_on" : "tlm_off", cfg);
    BalanceFifoRtl rtl(enabled ? "rtl_on" : "rtl_off", cfg);
    std::vector<BalanceRequest> req;
    for (const Tx& x : txs) req.push_back({&x.list, &x.at, x.end, x.issue});
    std::vector<BalanceResponse> a, b;
    tlm.set_dims(3);
    rtl.set_dims(3);
    tlm.balance_batch(req, a);
    rtl.balance_batch(req, b);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].list.size(), b[i].list.size()) << i;
      for (size_t k = 0; k < a[i].list.size(); ++k) EXPECT_TRUE(same(a[i].list[k], b[i].list[k])) << i << " " << k;
      EXPECT_EQ(a[i].at, b[i].at) << i;
      EXPECT_EQ(a[i].done, b[i].done) << i;
    }
    expect_same_counters(tlm, rtl);
    tlm.reset_counters();
    rtl.reset_counters();
    expect_same_counters(tlm, rtl);
  }
}

TEST(BalanceFifoRtl, TheReversedBuildIsCaughtWithBlockTransactionAndCycle) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
  const BalanceFifo::Config cfg;
  BalanceFifo tlm("tlm", cfg);
  BalanceFifoRtl broken("rtl", cfg, BalanceFifoRtl::Variant::Reversed);
  const auto txs = make_stream(2026, 10000);
  std::string diff;
  uint64_t entries = 0;
  run_in_thread([&] { diff = coverify(tlm, broken, cfg, txs, &entries); });
  ASSERT_NE(diff, "");
  std::cout << "[ balance fifo RTL, lane order reversed ] " << diff << "\n";
  EXPECT_NE(diff.find("balance_fifo: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
  EXPECT_NE(diff.find("entry "), std::string::npos) << diff;
}

TEST(BalanceFifoRtl, TraceWritesTheSignals) {
  const BalanceFifo::Config cfg;
  BalanceFifoRtl rtl("rtl", cfg);
  const std::string path = testing::TempDir() + "bfifo_rtl_trace.fst";
  rtl.trace(path);
  run_in_thread([&] {
    std::vector<NeighbourEntry> in, out;
    std::vector<sc_time> at, out_at;
    for (uint32_t i = 0; i < 40; ++i) {
      in.push_back({i, 1.0f});
      at.push_back(sc_core::SC_ZERO_TIME);
    }
    sc_time t = sc_core::SC_ZERO_TIME;
    rtl.balance(in, at, t, out, out_at, t);
    EXPECT_EQ(out.size(), in.size());
  });
  rtl.trace("");
  FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr);
  std::fseek(f, 0, SEEK_END);
  EXPECT_GT(std::ftell(f), 100);
  std::fclose(f);
  std::remove(path.c_str());
}

TEST(BalanceFifoRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  const std::string p = "accel.pqr.bfifo";
  BalanceFifo::Config c;
  EXPECT_EQ(BalanceFifoRtl::config_error(c, p), "");
  const auto named = [&](const BalanceFifo::Config& bad, const std::string& what) {
    const std::string e = BalanceFifoRtl::config_error(bad, p);
    EXPECT_NE(e.find(what), std::string::npos) << e;
    EXPECT_THROW(BalanceFifoRtl("bad", bad), std::invalid_argument);
  };
  BalanceFifo::Config t = c;
  t.threshold = 4;
  t.storage_bytes = uint64_t(t.banks) * t.threshold * t.entry_bytes;
  named(t, "accel.pqr.bfifo.threshold=4");
  t = c;
  t.in_per_cycle = 2;
  named(t, "accel.pqr.bfifo.in_per_cycle=2");
  t = c;
  t.min_round_lanes = 16;
  named(t, "accel.pqr.bfifo.min_round_lanes=16");
  t = c;
  t.banks = 16;
  t.storage_bytes = uint64_t(t.banks) * t.threshold * t.entry_bytes;
  named(t, "accel.point_mem.banks=16");
  t = c;
  t.bank_width_bytes = 8;
  named(t, "accel.point_mem.bank_width=8");
  // The disabled FIFO is a pass-through without the RTL: any layout goes.
  t.enabled = false;
  EXPECT_EQ(BalanceFifoRtl::config_error(t, p), "");
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
