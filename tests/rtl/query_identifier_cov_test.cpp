// Co-verification of the Query Identifier: the same seeded transaction stream (neighbour lists
// with per-entry arrival times, a dims, a PropagatingPoints rule and a state table) through the
// TLM model and the Verilated RTL behind the same interface, each on its own copy of the same
// Point Memory and state memory (so each sees the bank conflicts of its own reads); the valid
// queries (slot, cost, point, state, leave time), each list's end and its ok flag must be
// equal exactly, and the counters. The test-only TreeFlip build of the RTL must be caught, with
// the block, the transaction and the cycle named. The TLM model's width and check_cycles are
// what the RTL does on the stream.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/pqr/pqr_bench.hpp"

#include "arborist/rtl/query_identifier_rtl.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/pqr/query_identifier.hpp"

namespace {

using arborist::rtl::QueryIdentifierRtl;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::NodeSet;
using arborist::vp::accel::NodeState;
using arborist::vp::accel::Slot;
using arborist::vp::pqr::IdentifyRequest;
using arborist::vp::pqr::IdentifyResponse;
using arborist::vp::pqr::Origin;
using arborist::vp::pqr::QueryIdentifier;
using arborist::vp::pqr::QueryIdentifierIf;
using arborist::vp::pqr::ValidQuery;
using arborist::vp::pqr::test::MemoryBench;
using arborist::vp::pqr::test::ns;
using arborist::vp::pqr::test::run_in_thread;
using sc_core::sc_time;

constexpr Slot kSlots = 40000;             // one state table's entries; two tables (state_base 0, kSlots * 16)
constexpr uint64_t kSpillBytes = 4096;     // the spill region past the 256 KiB on chip
constexpr uint32_t kGarbageFlags = 0xFCu;  // flags bits 7:2, not the compare's

// The g values states and origins take: ties, both zeros, extremes, a subnormal, +inf; no NaN.
const float kG[] = {
    0.0f, -0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 7.25f, 1e-45f, 3.4e38f, -1.0f, std::numeric_limits<float>::infinity()};
constexpr size_t kNG = sizeof kG / sizeof kG[0];

// The two memories' contents (the same in every bench) and the host's copy of the states.
struct World {
  std::vector<uint8_t> points, spill;
  std::vector<NodeState> st;                   // both tables, slot + table * kSlots
  std::vector<Slot> unvisited[2], visited[2];  // per table
  explicit World(uint32_t seed) {
    std::mt19937 gen(seed);
    points.resize(MemoryBench::kPointBytes);
    spill.resize(kSpillBytes);
    for (auto* v : {&points, &spill})
      for (size_t i = 0; i < v->size(); i += 4) {
        const float f = float(int(gen() % 20001) - 10000) * 0.001f;
        std::memcpy(v->data() + i, &f, 4);
      }
    st.resize(2 * size_t(kSlots));
    for (size_t i = 0; i < st.size(); ++i) {
      NodeState& s = st[i];
      s.g = kG[gen() % kNG];
      s.parent = gen();
      s.id = gen();
      s.flags = NodeState::make_flags(NodeSet(gen() % 4), gen() % 4) | (gen() % 2 ? kGarbageFlags : 0u);
      const size_t table = i / kSlots;
      (s.set() == NodeSet::Unvisited ? unvisited : visited)[table].push_back(Slot(i % kSlots));
    }
  }
  void load(MemoryBench& mb) const {
    std::memcpy(mb.point_sram.data(), points.data(), points.size());
    std::memcpy(mb.sysram.data(), spill.data(), spill.size());
    std::memcpy(mb.state_sram.data(), st.data(), st.size() * sizeof(NodeState));
  }
};

// The TLM model and the RTL, each on its own memories with the same contents.
struct Pair {
  MemoryBench tmb, rmb;
  QueryIdentifier tlm;
  QueryIdentifierRtl rtl;
  Pair(const World& w, const QueryIdentifier::Config& cfg,
       QueryIdentifierRtl::Variant v = QueryIdentifierRtl::Variant::Chip, const std::string& n = "")
      : tmb((n + "t").c_str(), 2 * uint64_t(kSlots)),
        rmb((n + "r").c_str(), 2 * uint64_t(kSlots)),
        tlm((n + "tlm").c_str(), cfg),
        rtl((n + "rtl").c_str(), cfg, v) {
    for (MemoryBench* mb : {&tmb, &rmb}) {
      mb->points.set_spill(0, kSpillBytes);
      w.load(*mb);
    }
    tlm.points.socket.bind(tmb.points.socket);
    tlm.states.socket.bind(tmb.state_sram.socket);
    rtl.points.socket.bind(rmb.points.socket);
    rtl.states.socket.bind(rmb.state_sram.socket);
  }
};

enum class Rule { Single, Overriding, OwnOnly };
const char* rule_name(Rule r) {
  return r == Rule::Single ? "single tree" : r == Rule::Overriding ? "multi-tree" : "multi-tree, not overriding";
}

// One transaction: a list streamed in from `issue` (local time) at `at`, under a rule.
struct Tx {
  int dims = 2;
  sc_time issue;
  std::vector<NeighbourEntry> list;
  std::vector<sc_time> at;
  Rule rule = Rule::Single;
  Origin z{};
  unsigned table = 0;
  const char* kind = "";
};

// The stream: transactions of kinds chosen at random, corner cases among them. Times are on a
// quarter of the 2 ns clock, so arrivals fall mid-cycle too.
std::vector<Tx> make_stream(const World& w, uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  const auto q = [](uint32_t quarters) { return ns(0.5 * quarters); };
  std::vector<Tx> out;
  for (size_t r = 0; r < count; ++r) {
    Tx x;
    x.dims = int(1 + rng() % 7);
    x.issue = q(rng() % 8);
    x.rule = Rule(rng() % 3);
    // z's tree: one of the states' four, at times one no 24-bit owner field can hold.
    x.z = Origin{rng() % 50 == 0 ? (1u << 24) + rng() % 4 : rng() % 4, kG[rng() % kNG], x.rule != Rule::OwnOnly};
    x.table = rng() % 2;
    const Slot on_chip = Slot(std::min<uint64_t>(kSlots, MemoryBench::kPointBytes / (4u * x.dims)));
    const auto cost = [&] { return rng() % 4 == 0 ? -0.0f : 0.125f * float(rng() % 64); };
    const auto pick = [&](const std::vector<Slot>& from) {
      Slot s;
      do s = from[rng() % from.size()];
      while (s >= on_chip);
      return s;
    };
    const unsigned kind = rng() % 20;  // 5% each of the corner cases 0..8
    size_t n = 0;
    if (kind == 0) {
      x.kind = "empty list";
    } else if (kind == 1) {
      x.kind = "single entry";
      x.list.push_back({rng() % on_chip, cost()});
    } else if (kind == 2) {
      x.kind = "all visited";
      n = 1 + rng() % 100;
      for (size_t i = 0; i < n; ++i) x.list.push_back({pick(w.visited[x.table]), cost()});
    } else if (kind == 3) {
      x.kind = "none visited";
      n = 1 + rng() % 100;
      for (size_t i = 0; i < n; ++i) x.list.push_back({pick(w.unvisited[x.table]), cost()});
    } else if (kind == 4) {
      x.kind = "long list";
      n = 300 + rng() % 900;
      for (size_t i = 0; i < n; ++i) x.list.push_back({rng() % on_chip, cost()});
    } else if (kind == 5) {  // every record starting in bank 0: the group's reads serialize
      x.kind = "one bank";
      n = 1 + rng() % 80;
      for (size_t i = 0; i < n; ++i) x.list.push_back({32 * (rng() % (on_chip / 32)), cost()});
    } else if (kind == 6) {  // records in the spill region (the system RAM's latency), some on chip
      x.kind = "spilled records";
      n = 1 + rng() % 40;
      const Slot first = Slot((MemoryBench::kPointBytes + 4u * x.dims - 1) / (4u * x.dims));
      const Slot spilled = Slot(kSpillBytes / (4u * x.dims));
      for (size_t i = 0; i < n; ++i) x.list.push_back({rng() % 3 ? first + rng() % spilled : rng() % on_chip, cost()});
    } else if (kind == 7) {  // reads past both memories: errors (the entry is left out)
      x.kind = "read errors";
      n = 1 + rng() % 40;
      for (size_t i = 0; i < n; ++i)
        x.list.push_back({rng() % 4 ? rng() % on_chip : 2 * kSlots + rng() % 1000, cost()});
    } else if (kind == 8) {  // states of z's g: ties (g == g(z), +0 against -0) are not valid
      x.kind = "ties";
      x.rule = Rule::Overriding;
      x.z.overriding = true;
      n = 1 + rng() % 64;
      for (size_t i = 0; i < n; ++i) x.list.push_back({pick(w.visited[x.table]), cost()});
    } else {
      x.kind = "random";
      n = 1 + rng() % (rng() % 4 == 0 ? 300 : 64);
      for (size_t i = 0; i < n; ++i) x.list.push_back({rng() % on_chip, cost()});
    }
    // The arrival pattern: all at issue, or bursts with gaps (in quarter cycles).
    const bool bursts = rng() % 2;
    sc_time a = x.issue;
    for (size_t i = 0; i < x.list.size(); ++i) {
      if (bursts && rng() % 6 == 0) a += q(rng() % (rng() % 8 == 0 ? 400 : 12));
      x.at.push_back(a);
    }
    out.push_back(std::move(x));
  }
  return out;
}

std::string show(const ValidQuery& v) {
  std::ostringstream o;
  o << "{slot " << v.slot << ", cost " << v.cost << ", g " << v.state.g << ", flags 0x" << std::hex << v.state.flags
    << std::dec << ", at " << v.at << "}";
  return o.str();
}

bool same(const ValidQuery& a, const ValidQuery& b) {
  return a.slot == b.slot && std::memcmp(&a.cost, &b.cost, 4) == 0 &&
         std::memcmp(a.point.data(), b.point.data(), sizeof a.point) == 0 &&
         std::memcmp(&a.state, &b.state, sizeof a.state) == 0 && a.at == b.at;
}

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction and the cycle (of the chip's clock) the difference is seen in.
std::string coverify(QueryIdentifierIf& tlm, QueryIdentifierIf& rtl, const QueryIdentifier::Config& cfg,
                     const std::vector<Tx>& txs) {
  std::vector<ValidQuery> ot, orr;
  const sc_time period = cfg.clock.period;
  for (size_t r = 0; r < txs.size(); ++r) {
    const Tx& x = txs[r];
    const uint64_t base = uint64_t(x.table) * kSlots * sizeof(NodeState);
    tlm.set_state_base(base);
    rtl.set_state_base(base);
    sc_time tt = x.issue, tr = x.issue;
    bool okt, okr;
    if (x.rule == Rule::Single) {
      okt = tlm.identify(x.list, x.at, x.dims, ot, tt);
      okr = rtl.identify(x.list, x.at, x.dims, orr, tr);
    } else {
      okt = tlm.identify(x.list, x.at, x.dims, x.z, ot, tt);
      okr = rtl.identify(x.list, x.at, x.dims, x.z, orr, tr);
    }
    const sc_time now = sc_core::sc_time_stamp();
    const auto cycle = [&](const sc_time& local) { return (now + local).value() / period.value(); };
    std::ostringstream where;
    where << "query_identifier: transaction " << r << " (" << x.kind << ", " << x.list.size() << " entries, dims "
          << x.dims << ", " << rule_name(x.rule) << ") ";
    const auto at_cycle = [&](const sc_time& local) {
      return where.str() + "at cycle " + std::to_string(cycle(local)) + ": ";
    };
    if (ot.size() != orr.size())
      return at_cycle(tt) + std::to_string(orr.size()) + " valid queries out of the RTL, " +
             std::to_string(ot.size()) + " out of the TLM model";
    for (size_t k = 0; k < ot.size(); ++k)
      if (!same(ot[k], orr[k]))
        return at_cycle(std::min(ot[k].at, orr[k].at)) + "valid query " + std::to_string(k) + " is " + show(orr[k]) +
               " in RTL, " + show(ot[k]) + " in the TLM model";
    if (tt != tr)
      return at_cycle(tt) + "the list ends at " + tr.to_string() + " in RTL, " + tt.to_string() + " in TLM";
    if (okt != okr)
      return at_cycle(tt) + "ok is " + std::to_string(okr) + " in RTL, " + std::to_string(okt) + " in TLM";
    sc_core::wait(std::max(tt, x.at.empty() ? x.issue : x.at.back()));  // the next list starts after this one
  }
  return "";
}

const char* const kCounters[] = {
    "x.entries",     "x.valid",        "x.point_reads", "x.state_reads",  "x.groups",
    "x.busy_cycles", "x.stall_cycles", "x.errors",      "x.list_stalled", "x.list_stall_cycles"};

void expect_same_counters(const QueryIdentifier& tlm, const QueryIdentifierRtl& rtl) {
  arborist::vp::CounterList a, b;
  tlm.add_counters(a, "x");
  rtl.add_counters(b, "x");
  EXPECT_EQ(a.entries().size(), b.entries().size());
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), b.find(n).value_or(2)) << n;
}

// What the stream's entries are, by what the model distinguishes: unvisited; visited of
// another tree with g above / at / below g(z); visited of z's tree; per rule.
struct Classes {
  uint64_t unvisited = 0, above = 0, tie = 0, below = 0, own = 0, own_only_above = 0, single_visited = 0;
};
Classes classify(const World& w, const std::vector<Tx>& txs) {
  Classes c;
  for (const Tx& x : txs)
    for (const NeighbourEntry& e : x.list) {
      if (e.slot >= kSlots) continue;  // a read error
      const NodeState& s = w.st[e.slot + x.table * size_t(kSlots)];
      if (s.set() == NodeSet::Unvisited) {
        ++c.unvisited;
      } else if (x.rule == Rule::Single) {
        ++c.single_visited;
      } else if (s.tree() == x.z.tree) {
        ++c.own;
      } else if (x.rule == Rule::OwnOnly) {
        c.own_only_above += s.g > x.z.g;
      } else {
        (s.g > x.z.g ? c.above : s.g == x.z.g ? c.tie : c.below)++;
      }
    }
  return c;
}

QueryIdentifier::Config chip_config(uint32_t list_entries) {
  QueryIdentifier::Config c;
  c.list_entries = list_entries;
  return c;
}

TEST(QueryIdentifierRtl, EqualsTheTlmModelOnASeededStream) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);  // read errors
  const World w(12);
  const auto cfg = chip_config(2048);  // the chip's: the neighbour cache's 16 KiB ring of 8-byte entries
  Pair p(w, cfg);
  const auto txs = make_stream(w, 2026, 10000);
  std::string diff;
  run_in_thread([&] { diff = coverify(p.tlm, p.rtl, cfg, txs); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(txs.size(), 10000u);
  const auto& c = p.tlm.counters();
  const Classes k = classify(w, txs);
  std::cout << "[ query identifier RTL ] " << txs.size() << " transactions, " << c.entries << " entries, " << c.valid
            << " valid, " << c.groups << " groups, " << c.stall_cycles << " stall cycles, " << c.errors
            << " read errors; unvisited " << k.unvisited << ", other tree above/tie/below " << k.above << "/" << k.tie
            << "/" << k.below << ", own tree " << k.own << ", not overriding above " << k.own_only_above << "\n";
  // Every state and corner the stream is meant to reach, reached.
  for (uint64_t n : {k.unvisited, k.above, k.tie, k.below, k.own, k.own_only_above, k.single_visited})
    EXPECT_GT(n, 0u);
  EXPECT_GT(c.errors, 0u);
  EXPECT_GT(c.stall_cycles, 0u);
  EXPECT_GT(p.tmb.points.spilled_accesses(), 0u);
  expect_same_counters(p.tlm, p.rtl);
  // The memories saw the same accesses, conflicts included.
  EXPECT_EQ(p.tmb.point_sram.total().conflicts, p.rmb.point_sram.total().conflicts);
  EXPECT_EQ(p.tmb.state_sram.total().conflicts, p.rmb.state_sram.total().conflicts);
}

TEST(QueryIdentifierRtl, BoundedListStorageAndTheBaselineAreTheTlmModels) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
  const World w(5);
  const auto txs = make_stream(w, 77, 1500);
  // Every hierarchy is built before the simulation starts.
  const std::pair<bool, uint32_t> configs[] = {{true, 0u}, {true, 5u}, {true, 40u}, {false, 0u}, {false, 3u}};
  std::vector<QueryIdentifier::Config> cfgs;
  std::vector<std::unique_ptr<Pair>> pairs;
  for (const auto& [enabled, entries] : configs) {
    cfgs.push_back(chip_config(entries));
    cfgs.back().enabled = enabled;
    pairs.push_back(std::make_unique<Pair>(w, cfgs.back(), QueryIdentifierRtl::Variant::Chip,
                                           "c" + std::to_string(pairs.size()) + "_"));
  }
  std::vector<std::string> diffs(pairs.size());
  run_in_thread([&] {
    for (size_t i = 0; i < pairs.size(); ++i) diffs[i] = coverify(pairs[i]->tlm, pairs[i]->rtl, cfgs[i], txs);
  });
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& [enabled, entries] = configs[i];
    EXPECT_EQ(diffs[i], "") << "enabled " << enabled << ", list_entries " << entries;
    expect_same_counters(pairs[i]->tlm, pairs[i]->rtl);
    if (entries != 0) {
      EXPECT_GT(pairs[i]->tlm.counters().list_stalled, 0u) << entries;
    }
  }
}

TEST(QueryIdentifierRtl, BatchesAreTheTlmModels) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
  const World w(9);
  const auto cfg = chip_config(2048);
  Pair p(w, cfg);
  const auto txs = make_stream(w, 31, 200);
  run_in_thread([&] {
    // Steps of up to 12 lists each, issued out of order, overlapping in time, one dims a step.
    for (size_t s = 0; s < txs.size(); s += 12) {
      std::vector<IdentifyRequest> req;
      for (size_t i = s; i < std::min(txs.size(), s + 12); ++i)
        req.push_back({&txs[i].list, &txs[i].at, txs[i].rule == Rule::Single ? nullptr : &txs[i].z, txs[i].issue});
      std::vector<IdentifyResponse> a, b;
      const int dims = txs[s].dims;
      p.tlm.identify_batch(req, dims, a);
      p.rtl.identify_batch(req, dims, b);
      ASSERT_EQ(a.size(), b.size());
      sc_time end = sc_core::SC_ZERO_TIME;
      for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].valid.size(), b[i].valid.size()) << s + i;
        for (size_t k = 0; k < a[i].valid.size(); ++k)
          EXPECT_TRUE(same(a[i].valid[k], b[i].valid[k])) << s + i << " " << k;
        EXPECT_EQ(a[i].done, b[i].done) << s + i;
        EXPECT_EQ(a[i].ok, b[i].ok) << s + i;
        end = std::max({end, a[i].done, txs[s + i].at.empty() ? end : txs[s + i].at.back()});
      }
      sc_core::wait(end);
    }
  });
  expect_same_counters(p.tlm, p.rtl);
}

// Timing calibration: on lists whose entries are all there at issue, the RTL takes `width`
// entries a group, issues the next group in the cycle the previous group's data is back, and
// outputs each group check_cycles after its data: the TLM model's parameters.
TEST(QueryIdentifierRtl, WidthAndCheckCyclesAreWhatTheRtlDoes) {
  const World w(3);
  const auto cfg = chip_config(2048);
  Pair p(w, cfg);
  auto txs = make_stream(w, 4, 400);
  uint64_t groups = 0, full = 0;
  run_in_thread([&] {
    for (Tx& x : txs) {
      if (x.list.empty()) continue;
      std::fill(x.at.begin(), x.at.end(), x.issue);
      std::vector<ValidQuery> out;
      sc_time t = x.issue;
      p.rtl.identify(x.list, x.at, x.dims, out, t);
      const auto& g = p.rtl.last_groups();
      ASSERT_FALSE(g.empty());
      for (size_t i = 0; i < g.size(); ++i) {
        ++groups;
        EXPECT_EQ(g[i].leave - g[i].back, cfg.check_cycles) << "group " << i;
        EXPECT_GT(g[i].back, g[i].issue) << "group " << i;
        if (i + 1 < g.size()) {
          EXPECT_EQ(g[i].entries, cfg.width) << "group " << i;
          EXPECT_EQ(g[i + 1].issue, g[i].back) << "group " << i + 1;  // one group per data back
          ++full;
        } else {
          EXPECT_EQ(g[i].entries, x.list.size() - cfg.width * (g.size() - 1));
        }
      }
      EXPECT_EQ(p.rtl.last_cycles(), g.back().leave);
      sc_core::wait(t);
    }
  });
  std::cout << "[ query identifier RTL timing ] " << groups << " groups, " << full << " of width " << cfg.width
            << ", each out " << cfg.check_cycles << " cycle(s) after its data\n";
  EXPECT_GT(full, 100u);
  EXPECT_EQ(QueryIdentifierRtl::width(), cfg.width);
  EXPECT_EQ(QueryIdentifierRtl::check_cycles(), cfg.check_cycles);
}

TEST(QueryIdentifierRtl, TheTreeFlipBuildIsCaughtWithBlockTransactionAndCycle) {
  sc_core::sc_report_handler::set_actions(sc_core::SC_WARNING, sc_core::SC_DO_NOTHING);
  const World w(12);
  const auto cfg = chip_config(2048);
  Pair p(w, cfg, QueryIdentifierRtl::Variant::TreeFlip);
  const auto txs = make_stream(w, 2026, 10000);
  std::string diff;
  run_in_thread([&] { diff = coverify(p.tlm, p.rtl, cfg, txs); });
  ASSERT_NE(diff, "");
  std::cout << "[ query identifier RTL, tree test flipped ] " << diff << "\n";
  EXPECT_NE(diff.find("query_identifier: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
}

TEST(QueryIdentifierRtl, TraceWritesTheSignals) {
  const World w(1);
  const auto cfg = chip_config(0);
  Pair p(w, cfg);
  const std::string path = testing::TempDir() + "qid_rtl_trace.fst";
  p.rtl.trace(path);
  run_in_thread([&] {
    std::vector<NeighbourEntry> in;
    for (uint32_t i = 0; i < 40; ++i) in.push_back({w.unvisited[0][i], 1.0f});
    const std::vector<sc_time> at(in.size(), sc_core::SC_ZERO_TIME);
    std::vector<ValidQuery> out;
    sc_time t = sc_core::SC_ZERO_TIME;
    p.rtl.identify(in, at, 2, out, t);
    EXPECT_EQ(out.size(), in.size());
  });
  p.rtl.trace("");
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
}

TEST(QueryIdentifierRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  const std::string p = "accel.pqr.qid";
  QueryIdentifier::Config c;
  EXPECT_EQ(QueryIdentifierRtl::config_error(c, p), "");
  const auto named = [&](const QueryIdentifier::Config& bad, const std::string& what) {
    const std::string e = QueryIdentifierRtl::config_error(bad, p);
    EXPECT_NE(e.find(what), std::string::npos) << e;
    EXPECT_THROW(QueryIdentifierRtl("bad", bad), std::invalid_argument);
  };
  QueryIdentifier::Config t = c;
  t.width = 16;
  named(t, "accel.pqr.qid.width=16");
  t = c;
  t.check_cycles = QueryIdentifierRtl::check_cycles() + 1;
  named(t, "accel.pqr.qid.check_cycles=" + std::to_string(t.check_cycles));
  t = c;
  t.check_cycles = 0;
  named(t, "accel.pqr.qid.check_cycles=0");
  // The baseline is the RTL offered one entry a group: its width does not matter.
  t = c;
  t.enabled = false;
  t.width = 16;
  EXPECT_EQ(QueryIdentifierRtl::config_error(t, p), "");
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
