// Co-verification of the Query Filter (the Hierarchical Query Distributor's Query History): the
// same seeded transaction stream through the TLM model and the Verilated RTL behind the same
// interface. A transaction is a lookup (hit, entry and cycles compared), a record (the entry
// written compared), a clear or a repartition; a query is a lookup followed, on a miss, by its
// record, as the distributor does. The stream holds the corner cases: an empty and a full
// filter, duplicates back to back and far apart, eviction when full, clears, id 0 and the
// largest ids, all-duplicate and no-duplicate runs, every partition from one set to more sets
// than entries. The test-only EvictFlip build must be caught, naming the block, the transaction
// and the cycle; the TLM model's filter_cycles is what the RTL takes.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/query_filter_rtl.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/kdtree/query_filter.hpp"

namespace {

using arborist::rtl::QueryFilterRtl;
using arborist::vp::accel::Slot;
using arborist::vp::kdtree::QueryFilter;
using arborist::vp::kdtree::QueryFilterIf;
using sc_core::sc_time;

sc_time ns(double v) { return sc_time(v, sc_core::SC_NS); }

struct Pair {
  QueryFilter tlm;
  QueryFilterRtl rtl;
  Pair(const QueryFilter::Config& cfg, QueryFilterRtl::Variant v = QueryFilterRtl::Variant::Chip,
       const std::string& n = "")
      : tlm((n + "tlm").c_str(), cfg), rtl((n + "rtl").c_str(), cfg, v) {}
};

enum class Op { Query, QueryLossy, Lookup, Record, Clear, Configure };
const char* op_name(Op o) {
  switch (o) {
    case Op::Query:
      return "query";
    case Op::QueryLossy:
      return "query, not recorded";
    case Op::Lookup:
      return "lookup";
    case Op::Record:
      return "record";
    case Op::Clear:
      return "clear";
    default:
      return "configure";
  }
}

struct Tx {
  Op op = Op::Query;
  unsigned set = 0;  // the set, or the sets to configure
  Slot key = 0;
  sc_time at;  // absolute
  const char* kind = "";
};

const unsigned kSetChoices[] = {1, 2, 4, 8, 16, 32, 64, 128};

// The stream: runs of corner cases chosen at random, for a filter of `entries` in all. Keys go
// to set key mod sets, as the distributor maps them; times on a quarter of the 2 ns clock.
std::vector<Tx> make_stream(unsigned entries, uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  std::vector<Tx> out;
  sc_time t = ns(0);
  unsigned sets = 1;
  Slot fresh = 1000;  // keys never used before (past the small pools)
  const auto push = [&](Op op, unsigned set, Slot key, const char* kind) {
    t += ns(0.5 * (rng() % 4 == 0 ? rng() % 40 : rng() % 6));
    out.push_back({op, set, key, t, kind});
  };
  const auto query = [&](Slot key, const char* kind) { push(Op::Query, key % sets, key, kind); };
  // A key of set s not used before.
  const auto fresh_in = [&](unsigned s) {
    while (fresh % sets != s) ++fresh;
    return fresh++;
  };
  while (out.size() < count) {
    const unsigned per_set = entries / sets;
    const unsigned s = rng() % sets;
    switch (rng() % 13) {
      case 0: {  // a new partition (more sets than entries too); every id forgotten
        sets = kSetChoices[rng() % 8];
        push(Op::Configure, sets, 0, "repartition");
        break;
      }
      case 1: {  // clear, then the keys just recorded come back: each misses once
        std::vector<Slot> keys;
        for (unsigned i = 0; i < 1 + rng() % 8; ++i) keys.push_back(fresh_in(rng() % sets));
        for (Slot k : keys) query(k, "before a clear");
        push(Op::Clear, 0, 0, "clear");
        for (Slot k : keys) query(k, "after a clear");
        break;
      }
      case 2: {  // empty filter: lookups with nothing recorded
        push(Op::Clear, 0, 0, "clear");
        for (unsigned i = 0; i < 1 + rng() % 6; ++i) push(Op::Lookup, rng() % sets, rng() % 64, "empty filter");
        break;
      }
      case 3: {  // a full set: every entry recorded, each looked up, and one that is not there
        std::vector<Slot> keys;
        for (unsigned i = 0; i < per_set; ++i) keys.push_back(fresh_in(s));
        for (Slot k : keys) push(Op::Record, s, k, "filling a set");
        for (size_t i = keys.size(); i-- > 0;) push(Op::Lookup, s, keys[i], "full filter");
        push(Op::Lookup, s, fresh_in(s), "full filter, absent id");
        break;
      }
      case 4: {  // duplicates back to back (the same cycle or the next)
        const Slot k = rng() % 3 ? fresh_in(s) : rng() % 64;
        for (unsigned i = 0; i < 2 + rng() % 3; ++i) {
          out.push_back({Op::Query, k % sets, k, t, "duplicate back to back"});
          t += ns(rng() % 2 ? 0 : 2);
        }
        break;
      }
      case 5: {  // far apart: gap other ids of the set between (per_set - 1: kept, per_set: evicted)
        const Slot k = fresh_in(s);
        query(k, "duplicate far apart, first");
        const unsigned gap = per_set == 0 ? rng() % 3 : per_set - 1 + rng() % 3;
        for (unsigned i = 0; i < gap; ++i) query(fresh_in(s), "duplicate far apart, between");
        query(k, "duplicate far apart, again");
        break;
      }
      case 6: {  // eviction when full: per_set + e records, then the oldest e (gone) and the rest
        const unsigned e = 1 + rng() % 4;
        std::vector<Slot> keys;
        for (unsigned i = 0; i < per_set + e; ++i) keys.push_back(fresh_in(s));
        for (Slot k : keys) push(Op::Record, s, k, "eviction when full");
        for (Slot k : keys) push(Op::Lookup, s, k, "after eviction");
        break;
      }
      case 7: {  // id 0 and the largest ids, in their sets and back
        const Slot ext[] = {0u, 0xFFFFFFFEu, 0xFFFFFFFFu, 1u, 0x80000000u, 0x7FFFFFFFu};
        for (unsigned i = 0; i < 4 + rng() % 6; ++i) query(ext[rng() % 6], "extreme id");
        break;
      }
      case 8: {  // all duplicates
        const Slot k = rng() % 2 ? 0u : rng();
        for (unsigned i = 0; i < 10 + rng() % 40; ++i) query(k, "all duplicates");
        break;
      }
      case 9: {  // no duplicates
        for (unsigned i = 0; i < 10 + rng() % 80; ++i) query(fresh_in(rng() % sets), "no duplicates");
        break;
      }
      case 10: {  // lossy lists: a miss not recorded, then the same query
        const Slot k = fresh_in(s);
        push(Op::QueryLossy, s, k, "lossy list");
        query(k, "after a lossy list");
        query(k, "after a lossy list");
        break;
      }
      default: {  // random queries from a pool: small pools repeat often
        const unsigned pool = rng() % 2 ? 8 + rng() % 24 : 64 + rng() % 400;
        for (unsigned i = 0; i < 20 + rng() % 100; ++i) query(rng() % pool, "random");
        break;
      }
    }
  }
  return out;
}

// What the stream reached, as the TLM model answered it.
struct Seen {
  uint64_t hits = 0, misses = 0, full_hits = 0, empty_lookups = 0, evictions = 0, no_entry_sets = 0;
  uint64_t extreme_hits = 0, back_to_back_hits = 0, far_hits = 0, far_misses = 0, clears = 0, transactions = 0;
};

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction and the cycle (of the chip's clock) it is seen in.
std::string coverify(QueryFilterIf& tlm, QueryFilterIf& rtl, const std::vector<Tx>& txs, Seen* seen = nullptr) {
  const arborist::vp::accel::Clock clock;
  Seen z;
  Seen& c = seen ? *seen : z;
  unsigned sets = 1;
  for (size_t r = 0; r < txs.size(); ++r) {
    const Tx& x = txs[r];
    std::ostringstream where;
    where << "query_filter: transaction " << r << " (" << x.kind << ", " << op_name(x.op) << ", set " << x.set
          << ", id " << x.key << ") at cycle " << clock.cycle_of(x.at) << ": ";
    ++c.transactions;
    if (x.op == Op::Configure) {
      sets = x.set;
      tlm.configure(sets);
      rtl.configure(sets);
      c.no_entry_sets += tlm.entries() / sets == 0;
      continue;
    }
    if (x.op == Op::Clear) {
      tlm.clear();
      rtl.clear();
      ++c.clears;
      continue;
    }
    const unsigned per_set = tlm.entries() / sets;
    if (x.op == Op::Record) {
      if (per_set == 0) continue;  // the distributor records only where there are entries
      const unsigned a = tlm.record(x.set, x.key, x.at), b = rtl.record(x.set, x.key, x.at);
      if (a != b)
        return where.str() + "records at entry " + std::to_string(b) + " in RTL, " + std::to_string(a) + " in TLM";
      continue;
    }
    const QueryFilterIf::Lookup a = tlm.lookup(x.set, x.key, x.at), b = rtl.lookup(x.set, x.key, x.at);
    if (a.hit != b.hit || (a.hit && a.entry != b.entry))
      return where.str() + (b.hit ? "hit at entry " + std::to_string(b.entry) : std::string("miss")) + " in RTL, " +
             (a.hit ? "hit at entry " + std::to_string(a.entry) : std::string("miss")) + " in TLM";
    if (a.cycles != b.cycles)
      return where.str() + "the lookup takes " + std::to_string(b.cycles) + " cycles in RTL, " +
             std::to_string(a.cycles) + " in TLM";
    (a.hit ? c.hits : c.misses)++;
    const std::string kind = x.kind;
    if (a.hit && kind == "full filter") ++c.full_hits;
    if (kind == "empty filter") ++c.empty_lookups;
    if (a.hit && kind == "extreme id") ++c.extreme_hits;
    if (a.hit && kind == "duplicate back to back") ++c.back_to_back_hits;
    if (kind == "duplicate far apart, again") (a.hit ? c.far_hits : c.far_misses)++;
    if (x.op == Op::Query && !a.hit && per_set > 0) {
      ++c.transactions;
      const unsigned ea = tlm.record(x.set, x.key, x.at), eb = rtl.record(x.set, x.key, x.at);
      if (ea != eb)
        return where.str() + "its record is at entry " + std::to_string(eb) + " in RTL, " + std::to_string(ea) +
               " in TLM";
    }
  }
  return "";
}

const char* const kCounters[] = {"x.lookups", "x.hits", "x.records", "x.evictions", "x.clears"};

void expect_same_counters(const QueryFilterIf& tlm, const QueryFilterIf& rtl) {
  arborist::vp::CounterList a, b;
  tlm.add_counters(a, "x");
  rtl.add_counters(b, "x");
  EXPECT_EQ(a.entries().size(), b.entries().size());
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), b.find(n).value_or(2)) << n;
}

QueryFilter::Config chip_config(unsigned entries = 64) {
  QueryFilter::Config c;
  c.entries = entries;
  return c;
}

TEST(QueryFilterRtl, EqualsTheTlmModelOnASeededStream) {
  const auto cfg = chip_config();
  Pair p(cfg);
  const auto txs = make_stream(cfg.entries, 2026, 12000);
  Seen s;
  EXPECT_EQ(coverify(p.tlm, p.rtl, txs, &s), "");
  EXPECT_GE(s.transactions, 10000u);
  const auto& c = p.tlm.counters();
  std::cout << "[ query filter RTL ] " << s.transactions << " transactions: " << c.lookups << " lookups, " << c.hits
            << " hits, " << c.records << " records, " << c.evictions << " evictions, " << c.clears
            << " clears; full-set hits " << s.full_hits << ", empty-filter lookups " << s.empty_lookups
            << ", extreme-id hits " << s.extreme_hits << ", back-to-back hits " << s.back_to_back_hits
            << ", far apart hit/miss " << s.far_hits << "/" << s.far_misses << ", partitions with no entries "
            << s.no_entry_sets << "\n";
  // Every corner the stream is meant to reach, reached.
  for (uint64_t n : {s.hits, s.misses, s.full_hits, s.empty_lookups, s.extreme_hits, s.back_to_back_hits, s.far_hits,
                     s.far_misses, s.no_entry_sets, s.clears, c.evictions})
    EXPECT_GT(n, 0u);
  expect_same_counters(p.tlm, p.rtl);
}

// Histories smaller than the RTL's (the run-time per_set): 16, 2, 1 and no entries at all.
TEST(QueryFilterRtl, SmallerHistoriesAreTheTlmModels) {
  const unsigned sizes[] = {16, 2, 1, 0, 63};
  std::vector<std::unique_ptr<Pair>> pairs;
  for (unsigned e : sizes)
    pairs.push_back(std::make_unique<Pair>(chip_config(e), QueryFilterRtl::Variant::Chip, "e" + std::to_string(e)));
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto txs = make_stream(sizes[i], 77 + uint32_t(i), 3000);
    EXPECT_EQ(coverify(pairs[i]->tlm, pairs[i]->rtl, txs), "") << sizes[i] << " entries";
    expect_same_counters(pairs[i]->tlm, pairs[i]->rtl);
    if (sizes[i] > 0) {
      EXPECT_GT(pairs[i]->tlm.counters().hits, 0u);
    }
  }
}

// Timing calibration: each lookup of a stream takes the cycles of the RTL's ports (lk_valid to
// lk_done), which are the TLM model's filter_cycles.
TEST(QueryFilterRtl, FilterCyclesAreWhatTheRtlDoes) {
  const auto cfg = chip_config();
  Pair p(cfg);
  const auto txs = make_stream(cfg.entries, 4, 3000);
  uint64_t lookups = 0;
  for (const Tx& x : txs) {
    if (x.op == Op::Configure) p.rtl.configure(x.set);
    if (x.op == Op::Record) p.rtl.record(x.set, x.key, x.at);
    if (x.op != Op::Query && x.op != Op::Lookup) continue;
    ++lookups;
    EXPECT_EQ(p.rtl.lookup(x.set, x.key, x.at).cycles, cfg.cycles);
  }
  std::cout << "[ query filter RTL timing ] " << lookups << " lookups, each " << cfg.cycles << " cycle(s)\n";
  EXPECT_GT(lookups, 1000u);
  EXPECT_EQ(QueryFilterRtl::cycles(), cfg.cycles);
  EXPECT_EQ(QueryFilterRtl::max_entries(), cfg.entries);
}

TEST(QueryFilterRtl, TheEvictFlipBuildIsCaughtWithBlockTransactionAndCycle) {
  const auto cfg = chip_config();
  Pair p(cfg, QueryFilterRtl::Variant::EvictFlip);
  const auto txs = make_stream(cfg.entries, 2026, 12000);
  const std::string diff = coverify(p.tlm, p.rtl, txs);
  ASSERT_NE(diff, "");
  std::cout << "[ query filter RTL, eviction flipped ] " << diff << "\n";
  EXPECT_NE(diff.find("query_filter: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
}

TEST(QueryFilterRtl, TraceWritesTheSignals) {
  Pair p(chip_config());
  const std::string path = testing::TempDir() + "qf_rtl_trace.fst";
  p.rtl.trace(path);
  p.rtl.configure(8);
  for (Slot k = 0; k < 40; ++k) {
    if (!p.rtl.lookup(k % 8, k % 12, ns(4.0 * k)).hit) p.rtl.record(k % 8, k % 12, ns(4.0 * k + 2));
  }
  EXPECT_GT(p.rtl.counters().hits, 0u);
  p.rtl.trace("");
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
}

TEST(QueryFilterRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  const std::string p = "accel.kd.hqd";
  QueryFilter::Config c = chip_config();
  EXPECT_EQ(QueryFilterRtl::config_error(c, p), "");
  const auto named = [&](const QueryFilter::Config& bad, const std::string& what) {
    const std::string e = QueryFilterRtl::config_error(bad, p);
    EXPECT_NE(e.find(what), std::string::npos) << e;
    EXPECT_THROW(QueryFilterRtl("bad", bad), std::invalid_argument);
  };
  QueryFilter::Config t = c;
  t.entries = QueryFilterRtl::max_entries() + 1;
  named(t, "accel.kd.hqd.history_entries=" + std::to_string(t.entries));
  t = c;
  t.cycles = 0;
  named(t, "accel.kd.hqd.filter_cycles=0");
  t = c;
  t.cycles = QueryFilterRtl::cycles() + 1;
  named(t, "accel.kd.hqd.filter_cycles=" + std::to_string(t.cycles));
  // A filter the distributor does not ask (accel.kd.hqd.enabled false) is not checked.
  t.used = false;
  EXPECT_EQ(QueryFilterRtl::config_error(t, p), "");
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
