// Co-verification of the Min-Connect Unit: the same seeded transaction stream (neighbour lists
// with their issue times, who may be the parent, the state words they read) through the TLM
// model and the Verilated RTL behind the same interface, each on its own copy of the state
// table (the chip's layout, with the same background traffic booked on both, so the reads meet
// the same bank conflicts); the choice must be equal bit for bit and each completion time
// exactly. The test-only TieFlip build must be caught, with the block, the transaction and the
// cycle named; the RTL's issue interval and compare stage, measured on the stream, are the TLM
// model's parameters (the chip's build and the Slow one).
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/run_in_thread.hpp"
#include "../vp/support/sram_config.hpp"

#include "arborist/rtl/min_connect_rtl.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/min_connect.hpp"

namespace {

using arborist::rtl::MinConnectRtl;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::kNodeStateBytes;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::NodeState;
using arborist::vp::accel::Slot;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using arborist::vp::toolbox::MinConnect;
using arborist::vp::toolbox::MinConnectIf;
using sc_core::sc_time;

constexpr Slot kSlots = 4096;  // the state table's entries; a slot beyond it is a bus error
constexpr float kInf = std::numeric_limits<float>::infinity();

// The chip's state table: 32 banks of 4-byte rows (a word spans 4 banks), one port each.
MultiBankSram::Config state_config(unsigned latency) {
  return arborist::vp::test::sram_config(uint64_t(kSlots) * kNodeStateBytes, 32, 4, latency);
}

// One request of a batch: the list, who may be the parent, its issue time (local).
struct Req {
  std::vector<NeighbourEntry> list;
  MinConnectIf::Eligibility who{0, false};
  sc_time issue;
};
// One transaction: a batch of requests (one wavefront step), the state words its lists read
// and the background reads booked on both tables before it.
struct Tx {
  std::vector<Req> reqs;
  std::vector<std::pair<Slot, NodeState>> states;
  std::vector<std::pair<uint64_t, sc_time>> noise;  // (address, local time) of 16-byte reads
  uint64_t base = 0;                                // the state base (a tree's table)
  const char* kind = "";
};

// Extreme NaN-free floats, infinities among them.
const float kExtreme[] = {0.0f,    -0.0f,    FLT_MIN, -FLT_MIN, std::numeric_limits<float>::denorm_min(),
                          FLT_MAX, -FLT_MAX, kInf,    -kInf,    1.0f + FLT_EPSILON,
                          1e-40f,  3e38f,    0.5f,    1.0f,     16777216.0f};

std::vector<Tx> make_stream(uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  const auto pick = [&](const float* v, size_t n) { return v[rng() % n]; };
  std::vector<Tx> out;
  for (size_t r = 0; r < count; ++r) {
    Tx x;
    const unsigned kind = rng() % 20;                           // 5% each of the corner cases 0..5
    const unsigned nreq = rng() % 4 == 0 ? 1 + rng() % 12 : 1;  // batches: the units' pool
    const bool extreme = kind == 3, ties = kind == 2 || rng() % 3 == 0;
    x.base = kind == 6 ? uint64_t(kSlots / 2) * kNodeStateBytes : 0;  // the second half as a tree's table
    const Slot slots = kind == 6 ? kSlots / 2 : kSlots;
    const auto g_of = [&](NodeSet set) {
      if (extreme) return pick(kExtreme, sizeof kExtreme / sizeof kExtreme[0]);
      if (set == NodeSet::Unvisited) return kInf;
      return ties ? 0.5f * float(rng() % 8) : std::uniform_real_distribution<float>(0.0f, 50.0f)(gen);
    };
    const auto cost_of = [&] {
      if (extreme) return pick(kExtreme, sizeof kExtreme / sizeof kExtreme[0]);
      return ties ? 0.5f * float(rng() % 4) : std::uniform_real_distribution<float>(0.0f, 8.0f)(gen);
    };
    for (unsigned q = 0; q < nreq; ++q) {
      Req rq;
      rq.issue = ns(0.5 * (rng() % 16));  // quarter cycles: mid-cycle issues too
      rq.who = {rng() % 3, rng() % 2 == 0};
      size_t n = rng() % 40;
      if (kind == 0) n = 0;                  // empty list
      if (kind == 5) n = 100 + rng() % 200;  // long list
      if (n == 0 && q == 0) x.kind = "empty list";
      for (size_t k = 0; k < n; ++k) {
        // Slots repeat within and across lists (the same word twice: a tie down to the entry).
        const Slot s = rng() % 8 == 0 && k > 0 ? rq.list[rng() % k].slot : rng() % (ties ? 64 : slots);
        rq.list.push_back({s, cost_of()});
      }
      if (kind == 4 && n > 0) rq.list[rng() % n].slot = slots + rng() % 100;  // a bus error
      x.reqs.push_back(std::move(rq));
    }
    // The words those lists read: every set; ids distinct (or equal, for ties down to the entry).
    for (const Req& rq : x.reqs)
      for (const NeighbourEntry& e : rq.list) {
        if (e.slot >= slots) continue;
        auto set = static_cast<NodeSet>(rng() % 4);
        if (kind == 1) set = rng() % 2 ? NodeSet::Closed : NodeSet::Unvisited;  // no open neighbour
        const uint32_t id = kind == 2 && rng() % 2 ? 7u : rng() % (ties ? 16u : 1000000u);
        x.states.push_back({e.slot, NodeState{g_of(set), 0u, id, NodeState::make_flags(set, rng() % 3)}});
      }
    // Background traffic on the table (other blocks' reads): bank conflicts, words out of order.
    const unsigned busy = rng() % 3 == 0 ? rng() % 60 : 0;
    for (unsigned k = 0; k < busy; ++k)
      x.noise.push_back({uint64_t(rng() % kSlots) * kNodeStateBytes, ns(2.0 * (rng() % 50))});
    if (!*x.kind)
      x.kind = kind == 1   ? "no open neighbour"
               : kind == 2 ? "ties"
               : kind == 3 ? "extreme floats"
               : kind == 4 ? "bus error"
               : kind == 5 ? "long list"
               : kind == 6 ? "second table"
                           : "random";
    out.push_back(std::move(x));
  }
  return out;
}

// The two sides, each on its own copy of the state table.
struct Bench : sc_core::sc_module {
  MultiBankSram mem_t, mem_r, points;
  arborist::vp::accel::MemPort noise_t, noise_r;
  MinConnect tlm;
  MinConnectRtl rtl;
  Bench(sc_core::sc_module_name name, const MinConnect::Config& cfg, unsigned latency, MinConnectRtl::Variant v)
      : sc_module(name),
        mem_t("mem_t", state_config(latency)),
        mem_r("mem_r", state_config(latency)),
        points("points", MultiBankSram::Config{}),
        noise_t("noise_t"),
        noise_r("noise_r"),
        tlm("tlm", cfg),
        rtl("rtl", cfg, state_config(latency), v) {
    tlm.state_port.socket.bind(mem_t.socket);
    tlm.point_port.socket.bind(points.socket);
    rtl.state_port.socket.bind(mem_r.socket);
    noise_t.socket.bind(mem_t.socket);
    noise_r.socket.bind(mem_r.socket);
  }
};

std::string show(const MinConnectIf::Choice& c) {
  std::ostringstream o;
  uint32_t b;
  std::memcpy(&b, &c.cost, 4);
  o << "{parent " << c.parent << ", cost " << c.cost << " (0x" << std::hex << b << std::dec << "), parent_id "
    << c.parent_id << ", ok " << c.ok << "}";
  return o.str();
}

bool same(const MinConnectIf::Choice& a, const MinConnectIf::Choice& b) {
  return a.parent == b.parent && std::memcmp(&a.cost, &b.cost, 4) == 0 && a.parent_id == b.parent_id && a.ok == b.ok;
}

struct Seen {
  uint64_t requests = 0, entries = 0, empty = 0, ties = 0, not_found = 0, errors = 0, batches = 0;
};

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction (and its request) and the cycle the request was issued at. `each`
// sees the RTL after every request (in issue order).
std::string coverify(Bench& b, const MinConnect::Config& cfg, const std::vector<Tx>& stream, Seen* seen,
                     const std::function<void(const Req&)>& each = nullptr) {
  std::vector<MinConnectIf::Request> in;
  std::vector<MinConnectIf::Response> ot, orr;
  const float x0[8] = {};
  for (size_t r = 0; r < stream.size(); ++r) {
    const Tx& x = stream[r];
    for (const auto& [s, st] : x.states) {
      std::memcpy(b.mem_t.data() + x.base + uint64_t(s) * kNodeStateBytes, &st, 16);
      std::memcpy(b.mem_r.data() + x.base + uint64_t(s) * kNodeStateBytes, &st, 16);
    }
    NodeState scratch;
    for (const auto& [a, at] : x.noise) {
      sc_time t1 = at, t2 = at;
      b.noise_t.read(a, &scratch, 16, t1);
      b.noise_r.read(a, &scratch, 16, t2);
    }
    b.tlm.set_state_base(x.base);
    b.rtl.set_state_base(x.base);
    in.clear();
    for (const Req& q : x.reqs) in.push_back({&q.list, x0, q.who, q.issue});
    sc_time end = sc_core::SC_ZERO_TIME;
    if (in.size() == 1 && !each) {  // the single call too
      sc_time tt = in[0].issue, tr = in[0].issue;
      ot.resize(1);
      orr.resize(1);
      ot[0].choice = b.tlm.find(x.reqs[0].list, x0, tt, x.reqs[0].who);
      orr[0].choice = b.rtl.find(x.reqs[0].list, x0, tr, x.reqs[0].who);
      ot[0].done = tt;
      orr[0].done = tr;
    } else if (each) {  // one at a time, to look at the RTL after each
      ot.resize(in.size());
      orr.resize(in.size());
      for (size_t k = 0; k < in.size(); ++k) {
        sc_time tt = in[k].issue, tr = in[k].issue;
        ot[k].choice = b.tlm.find(x.reqs[k].list, x0, tt, x.reqs[k].who);
        orr[k].choice = b.rtl.find(x.reqs[k].list, x0, tr, x.reqs[k].who);
        ot[k].done = tt;
        orr[k].done = tr;
        each(x.reqs[k]);
      }
    } else {
      b.tlm.find_batch(in, ot);
      b.rtl.find_batch(in, orr);
      ++seen->batches;
    }
    for (size_t k = 0; k < in.size(); ++k) {
      const uint64_t cycle = cfg.clock.cycle_of(cfg.clock.edge(sc_core::sc_time_stamp() + in[k].issue));
      std::ostringstream where;
      where << "min_connect: transaction " << r << " (" << x.kind << "), request " << k << " ("
            << x.reqs[k].list.size() << " entries) issued at cycle " << cycle << ": ";
      if (ot[k].done != orr[k].done)
        return where.str() + "completion at cycle " +
               std::to_string(cfg.clock.cycle_of(sc_core::sc_time_stamp() + orr[k].done)) + " in RTL, " +
               std::to_string(cfg.clock.cycle_of(sc_core::sc_time_stamp() + ot[k].done)) + " in the TLM model";
      if (!same(ot[k].choice, orr[k].choice))
        return where.str() + "choice " + show(orr[k].choice) + " in RTL, " + show(ot[k].choice) + " in the TLM model";
      ++seen->requests;
      seen->entries += x.reqs[k].list.size();
      seen->empty += x.reqs[k].list.empty();
      seen->not_found += ot[k].choice.parent == arborist::vp::accel::kNoSlot;
      seen->errors += !ot[k].choice.ok;
      end = std::max(end, ot[k].done);
    }
    seen->ties += std::string(x.kind) == "ties";
    sc_core::wait(end + ns(2.0 * (r % 3)));  // the next transaction after this one, in simulated time
  }
  return "";
}

const char* const kCounters[] = {"x.requests",    "x.entries",          "x.open_candidates", "x.parents_found",
                                 "x.point_reads", "x.costs_recomputed", "x.busy_cycles",     "x.stall_cycles"};

void equal_on_stream(unsigned latency, uint32_t seed) {
  const MinConnect::Config cfg;
  Bench b("bench", cfg, latency, MinConnectRtl::Variant::Chip);
  const auto stream = make_stream(seed, 10000);
  std::string diff;
  Seen seen;
  run_in_thread([&] { diff = coverify(b, cfg, stream, &seen); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(stream.size(), 10000u);
  EXPECT_GT(seen.empty, 100u);
  EXPECT_GT(seen.ties, 100u);
  EXPECT_GT(seen.not_found, 100u);
  EXPECT_GT(seen.errors, 100u);
  EXPECT_GT(seen.batches, 500u);
  std::cout << "[ min-connect RTL, read latency " << latency << " ] " << stream.size() << " transactions, "
            << seen.requests << " requests (" << seen.batches << " batches), " << seen.entries << " entries, "
            << seen.empty << " empty, " << seen.not_found << " without a parent, " << seen.errors << " bus errors\n";
  CounterList a, c;
  b.tlm.add_counters(a, "x");
  b.rtl.add_counters(c, "x");
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), c.find(n).value_or(2)) << n;
  EXPECT_GT(a.find("x.stall_cycles").value_or(0), 0u);
  // The background traffic made the reads meet conflicts.
  EXPECT_GT(b.mem_r.total().conflicts, 0u);
}

TEST(MinConnectRtl, EqualsTheTlmModelOnASeededStream) { equal_on_stream(1, 2026); }

TEST(MinConnectRtl, EqualsTheTlmModelWithAThreeCycleStateTable) { equal_on_stream(3, 77); }

TEST(MinConnectRtl, TheTieFlipBuildIsCaughtWithBlockTransactionAndCycle) {
  const MinConnect::Config cfg;
  Bench b("bench", cfg, 1, MinConnectRtl::Variant::TieFlip);
  const auto stream = make_stream(2026, 10000);
  std::string diff;
  Seen seen;
  run_in_thread([&] { diff = coverify(b, cfg, stream, &seen); });
  ASSERT_NE(diff, "");
  std::cout << "[ min-connect RTL, tie flipped ] " << diff << "\n";
  EXPECT_NE(diff.find("min_connect: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
  EXPECT_NE(diff.find("choice "), std::string::npos) << diff;
}

// The RTL's issue interval (cycles between two state reads of a search) and compare stage
// (cycles from the search's last word, or the end of its issue, to done), measured from what
// it did on the stream, are the TLM model's ii and compare_cycles; and the two agree on it.
void calibrate(MinConnectRtl::Variant v) {
  MinConnect::Config cfg;
  cfg.ii = MinConnectRtl::ii(v);
  cfg.compare_cycles = MinConnectRtl::compare_cycles(v);
  Bench b("bench", cfg, 1, v);
  const auto stream = make_stream(9, 2000);
  std::string diff;
  Seen seen;
  std::vector<uint64_t> iis, ccs;
  uint64_t out_of_order = 0, together = 0;  // words after a later-issued one; cycles with several words
  run_in_thread([&] {
    diff = coverify(b, cfg, stream, &seen, [&](const Req&) {
      const MinConnectRtl::Observed& o = b.rtl.last();
      for (size_t k = 1; k < o.issued.size(); ++k) iis.push_back(o.issued[k] - o.issued[k - 1]);
      for (size_t k = 1; k < o.arrived.size(); ++k) {
        out_of_order += o.arrived[k] < o.arrived[k - 1];
        together += o.arrived[k] == o.arrived[k - 1];
      }
      // The issue ends a slot after the last read, the slot measured on this search (at 0
      // without entries); the last word may come later. A search of one entry (no slot to
      // measure) or with a refused read (a bus error) does not measure the stage.
      if (o.issued.size() != o.arrived.size() || o.issued.size() == 1) return;
      uint64_t ready = o.issued.empty() ? 0 : o.issued.back() + (o.issued[1] - o.issued[0]);
      for (uint64_t a : o.arrived) ready = std::max(ready, a);
      ccs.push_back(o.done - ready);
    });
  });
  EXPECT_EQ(diff, "");
  ASSERT_FALSE(iis.empty());
  ASSERT_FALSE(ccs.empty());
  EXPECT_GT(out_of_order, 0u);
  EXPECT_GT(together, 0u);
  for (uint64_t x : iis) ASSERT_EQ(x, cfg.ii) << "issue interval";
  for (uint64_t x : ccs) ASSERT_EQ(x, cfg.compare_cycles) << "compare stage";
  std::cout << "[ min-connect RTL calibration ] ii " << cfg.ii << " (" << iis.size() << " intervals), compare_cycles "
            << cfg.compare_cycles << " (" << ccs.size() << " searches); " << out_of_order
            << " words in after a later-issued one, " << together << " in the same cycle as the one before\n";
}

TEST(MinConnectRtl, IssueIntervalAndCompareStageAreTheTlmParameters) { calibrate(MinConnectRtl::Variant::Chip); }

TEST(MinConnectRtl, TheSlowBuildsIntervalAndStageAreItsTlmParameters) { calibrate(MinConnectRtl::Variant::Slow); }

TEST(MinConnectRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  const MultiBankSram::Config mem = state_config(1);
  MinConnect::Config c;
  EXPECT_EQ(MinConnectRtl::config_error(c, mem, "accel.min_connect"), "");
  c.ii = 2;
  EXPECT_NE(MinConnectRtl::config_error(c, mem, "accel.min_connect").find("accel.min_connect.ii=2"),
            std::string::npos);
  EXPECT_THROW(MinConnectRtl("bad", c, mem), std::invalid_argument);
  c.ii = 1;
  c.compare_cycles = 0;
  EXPECT_NE(MinConnectRtl::config_error(c, mem, "accel.min_connect").find("accel.min_connect.compare_cycles=0"),
            std::string::npos);
  c.compare_cycles = 1;
  c.costs_in_list = false;
  EXPECT_NE(MinConnectRtl::config_error(c, mem, "accel.min_connect").find("accel.pqr.ncache.enabled=false"),
            std::string::npos);
  c.costs_in_list = true;
  MultiBankSram::Config wide = mem;
  wide.banks = 64;
  EXPECT_NE(MinConnectRtl::config_error(c, wide, "accel.min_connect").find("accel.state_mem.banks=64"),
            std::string::npos);
  wide.banks = 16;
  wide.ports_per_bank = 4;
  EXPECT_NE(MinConnectRtl::config_error(c, wide, "accel.min_connect").find("accel.state_mem.ports=4"),
            std::string::npos);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
