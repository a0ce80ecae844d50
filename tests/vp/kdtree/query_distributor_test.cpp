// The Hierarchical Query Distributor with Query Filter (HQD-QF): disabled, the batch is the plain
// KdSearch's, answer for answer and time for time; a duplicate is discarded (no TTU, a copy of
// the recorded list) unless discard is off; the history replaces its oldest entry; a query goes
// to set (slot mod N) and runs on that set's TTUs; a full FIFO stalls the issuer; sets and
// discard change times only, never lists; the filter is asked only through QueryFilterIf; bad
// parameters are refused naming them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/issue_order.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/workloads/error.hpp"
#include "kd_bench.hpp"

namespace {

using namespace kdtest;
using arborist::vp::CounterList;
using arborist::vp::ParamSet;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::Slot;
using arborist::vp::kdtree::KdConstructor;
using arborist::vp::kdtree::NearRequest;
using arborist::vp::kdtree::NearResponse;
using sc_core::SC_NS;
using sc_core::sc_time;

constexpr int D = 2;
constexpr uint32_t kPoints = 2000;
constexpr float kRadius = 0.04f;

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
// A list as slots and cost bits, in the order the search found them.
std::vector<std::pair<Slot, uint32_t>> exact(const std::vector<NeighbourEntry>& v) {
  std::vector<std::pair<Slot, uint32_t>> c;
  for (const auto& e : v) c.emplace_back(e.slot, bits(e.cost));
  return c;
}

void build(Bench& b) {
  b.load(random_points(kPoints, D, 11));
  KdConstructor::Result res;
  sc_time t = sc_core::SC_ZERO_TIME;
  ASSERT_EQ(b.kd.build(kPoints, D, res, t), KdConstructor::Status::Ok);
  sc_core::wait(t);
  ASSERT_TRUE(b.kd.configure(D, metric(D, false), kRadius));
}

// Near(s) of each slot, issued at the given cycle.
std::vector<NearRequest> near_of(Bench& b, const std::vector<Slot>& slots, const std::vector<unsigned>& issue) {
  std::vector<NearRequest> in;
  for (size_t i = 0; i < slots.size(); ++i)
    in.push_back({b.slot_point(slots[i], D), slots[i], sc_time(2.0 * issue[i], SC_NS)});
  return in;
}

uint64_t counter(const Bench& b, const std::string& name) {
  CounterList c;
  b.kd.add_counters(c, "kd");
  const auto v = c.find(name);
  EXPECT_TRUE(v.has_value()) << name;
  return v.value_or(~0ull);
}

KdSubsystem::Config hqd_config(unsigned sets = 8) {
  KdSubsystem::Config c;
  c.hqd.enabled = true;
  c.hqd.sets = sets;
  return c;
}

// A batch of 300 queries over 120 slots (so with repeats), issued in random order over 400 cycles.
struct RandomBatch {
  std::vector<Slot> slots;
  std::vector<unsigned> issue;
  explicit RandomBatch(uint32_t seed, size_t n = 300) {
    std::mt19937 rng(seed);
    for (size_t i = 0; i < n; ++i) {
      slots.push_back(Slot(rng() % 120) * 13 % kPoints);
      issue.push_back(unsigned(rng() % 400));
    }
  }
};

TEST(QueryDistributor, DisabledIsThePlainSearch) {
  // Disabled (the default), and the degenerate distributor (one set, no arbiter or filter
  // latency, deep FIFO, discard off): the batch is KdSearch's, query by query in issue order.
  const RandomBatch rb(1);
  std::vector<NearResponse> got[3];
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      build(b);
      if (k == 2) {
        ASSERT_TRUE(b.kd.configure_hqd(0, false));
      }
      const std::vector<NearRequest> in = near_of(b, rb.slots, rb.issue);
      if (k == 0) {  // the reference: the search itself, one call per query in issue order
        std::vector<uint32_t> order;
        arborist::vp::accel::issue_order(in, order);
        got[k].resize(in.size());
        for (uint32_t i : order) {
          got[k][i].done = in[i].issue;
          got[k][i].ok =
              b.kd.search.radius_search(in[i].q, in[i].exclude, got[k][i].list, got[k][i].done, &got[k][i].at);
        }
      } else {
        b.kd.radius_search_batch(in, got[k]);
      }
      CounterList c;
      b.kd.add_counters(c, "kd");
      EXPECT_EQ(c.find("kd.hqd.queries").has_value(), k == 2);  // no HQD counters while disabled
    };
  };
  KdSubsystem::Config degenerate = hqd_config(1);
  degenerate.hqd.arbiter_cycles = 0;
  degenerate.hqd.filter_cycles = 0;
  degenerate.hqd.fifo_entries = 1024;
  Bench a("ref", KdSubsystem::Config{}, body(0)), b("off", KdSubsystem::Config{}, body(1)),
      c("one_set", degenerate, body(2));
  sc_core::sc_start();
  for (int k = 1; k < 3; ++k) {
    ASSERT_EQ(got[k].size(), got[0].size());
    for (size_t i = 0; i < got[0].size(); ++i) {
      EXPECT_EQ(exact(got[k][i].list), exact(got[0][i].list)) << "config " << k << " query " << i;
      EXPECT_EQ(got[k][i].at, got[0][i].at) << "config " << k << " query " << i;
      EXPECT_EQ(got[k][i].done, got[0][i].done) << "config " << k << " query " << i;
    }
  }
}

TEST(QueryDistributor, DuplicateIsDiscardedUnlessSwitchedOff) {
  std::vector<NearResponse> got[2];
  uint64_t search_queries[2], discarded[2], hits[2], issued[2];
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      build(b);
      ASSERT_TRUE(b.kd.configure_hqd(0, k == 0));
      // Near(77) at cycle 0 and again at cycle 3 (still in flight), Near(6) between them.
      b.kd.radius_search_batch(near_of(b, {77, 6, 77}, {0, 1, 3}), got[k]);
      search_queries[k] = counter(b, "kd.search.queries");
      discarded[k] = counter(b, "kd.hqd.discarded");
      hits[k] = counter(b, "kd.hqd.set5.history_hits");  // 77 mod 8
      issued[k] = counter(b, "kd.hqd.set5.issued");
      EXPECT_EQ(counter(b, "kd.hqd.queries"), 3u);
    };
  };
  Bench on("on", hqd_config(), body(0)), off("off", hqd_config(), body(1));
  sc_core::sc_start();
  for (int k = 0; k < 2; ++k) {
    ASSERT_FALSE(got[k][0].list.empty());
    EXPECT_EQ(exact(got[k][2].list), exact(got[k][0].list));  // the same node: the same list
  }
  // Discard on: the duplicate takes no TTU; its entries come no earlier than the original's and
  // no earlier than its own lookup (issue + arbiter selection + filter cycle).
  EXPECT_EQ(search_queries[0], 2u);
  EXPECT_EQ(discarded[0], 1u);
  EXPECT_EQ(hits[0], 1u);
  EXPECT_EQ(issued[0], 1u);
  for (size_t j = 0; j < got[0][0].at.size(); ++j) {
    EXPECT_EQ(got[0][2].at[j], std::max(got[0][0].at[j], sc_time(8, SC_NS)));
  }
  EXPECT_EQ(got[0][2].done, std::max(got[0][0].done, sc_time(8, SC_NS)));
  // Off: both go to TTUs, nothing is discarded or looked up.
  EXPECT_EQ(search_queries[1], 3u);
  EXPECT_EQ(discarded[1], 0u);
  EXPECT_EQ(hits[1], 0u);
  EXPECT_EQ(issued[1], 2u);
}

// The distributor asks the Query Filter only through QueryFilterIf: a filter that never hits
// and takes 3 cycles a lookup makes every query go to a TTU, 3 cycles after its selection.
struct NeverHits : arborist::vp::kdtree::QueryFilterIf {
  std::vector<std::pair<unsigned, Slot>> looked, recorded;
  unsigned sets = 0, clears = 0;
  void configure(unsigned n) override { sets = n; }
  void clear() override { ++clears; }
  Lookup lookup(unsigned set, Slot key, const sc_time&) override {
    looked.emplace_back(set, key);
    return {false, 0, 3};
  }
  unsigned record(unsigned set, Slot key, const sc_time&) override {
    recorded.emplace_back(set, key);
    return 0;
  }
  unsigned entries() const override { return 64; }
  void add_counters(CounterList& l, const std::string& p) const override { l.add(p + ".lookups", looked.size()); }
  void reset_counters() override {}
};

TEST(QueryDistributor, TheFilterIsAskedThroughItsInterface) {
  NeverHits f;
  std::vector<NearResponse> alone_stub, alone_model, dup;
  Bench stub("stub", hqd_config(), [&](Bench& b) {
    build(b);
    b.kd.hqd.use_filter(f);
    EXPECT_EQ(f.sets, 8u);
    b.kd.radius_search_batch(near_of(b, {6}, {1}), alone_stub);
    b.kd.radius_search_batch(near_of(b, {77, 6, 77}, {0, 1, 3}), dup);
    EXPECT_EQ(counter(b, "kd.hqd.discarded"), 0u);
    EXPECT_EQ(counter(b, "kd.search.queries"), 4u);
    EXPECT_EQ(counter(b, "kd.hqd.qf.lookups"), 4u);
  });
  Bench model("model", hqd_config(), [&](Bench& b) {
    build(b);
    b.kd.radius_search_batch(near_of(b, {6}, {1}), alone_model);
    EXPECT_EQ(counter(b, "kd.hqd.qf.lookups"), 1u);
    EXPECT_EQ(counter(b, "kd.hqd.qf.records"), 1u);
  });
  sc_core::sc_start();
  const std::vector<std::pair<unsigned, Slot>> want = {{6, 6}, {5, 77}, {6, 6}, {5, 77}};
  EXPECT_EQ(f.looked, want);
  EXPECT_EQ(f.recorded, want);
  // The same search, dispatched 2 cycles later than after the TLM model's 1-cycle lookup.
  ASSERT_EQ(alone_stub.size(), 1u);
  EXPECT_EQ(alone_stub[0].done, alone_model[0].done + sc_time(4, SC_NS));
  EXPECT_EQ(exact(alone_stub[0].list), exact(alone_model[0].list));
  EXPECT_EQ(exact(dup[2].list), exact(dup[0].list));
}

TEST(QueryDistributor, HistoryReplacesTheOldestEntry) {
  KdSubsystem::Config cfg = hqd_config(1);
  cfg.hqd.history_entries = 2;
  Bench bench("bench", cfg, [](Bench& b) {
    build(b);
    // One query a batch; after each, whether it was discarded.
    const std::vector<Slot> keys = {10, 20, 30, 10, 30, 20, 30};
    // History (oldest first) before each: {} {10} {10,20} {20,30} {30,10} {30,10} {10,20}
    const std::vector<bool> want = {false, false, false, false, true, false, false};
    unsigned cycle = 0;
    for (size_t i = 0; i < keys.size(); ++i) {
      const uint64_t before = b.kd.hqd.discarded();
      std::vector<NearResponse> out;
      b.kd.radius_search_batch(near_of(b, {keys[i]}, {cycle}), out);
      cycle += 50;
      EXPECT_EQ(b.kd.hqd.discarded() - before, want[i] ? 1u : 0u) << "query " << i << " (Near(" << keys[i] << "))";
    }
    // configure() (a new radius or query) forgets the history: Near(20) is searched again.
    ASSERT_TRUE(b.kd.configure(D, metric(D, false), kRadius));
    const uint64_t before = b.kd.hqd.discarded();
    std::vector<NearResponse> out;
    b.kd.radius_search_batch(near_of(b, {20}, {cycle}), out);
    EXPECT_EQ(b.kd.hqd.discarded(), before);
  });
  sc_core::sc_start();
}

TEST(QueryDistributor, QueriesGoToTheirSlotsSet) {
  // 8 TTUs as 8 sets of 1: set k takes the slots = k mod 8 and only its own TTU; against the
  // same 8 TTUs as one set.
  sc_time last[2];
  uint64_t busy_other = 0, busy_set3 = 0;
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      build(b);
      std::vector<NearResponse> out;
      if (k == 0) {
        std::vector<Slot> slots;
        for (Slot s = 0; s < 16; ++s) slots.push_back(s * 7);  // every set twice
        b.kd.radius_search_batch(near_of(b, slots, std::vector<unsigned>(16, 0)), out);
        for (unsigned u = 0; u < 8; ++u)
          EXPECT_EQ(counter(b, "kd.hqd.set" + std::to_string(u) + ".issued"), 2u) << "set " << u;
        sc_core::wait(sc_time(100, sc_core::SC_US));
        b.kd.reset_counters();
      }
      // Eight distinct slots of set 3 (none searched before), all at once.
      std::vector<Slot> slots;
      for (Slot s = 0; s < 8; ++s) slots.push_back(3 + 8 * (s + 20));
      b.kd.radius_search_batch(near_of(b, slots, std::vector<unsigned>(8, 0)), out);
      for (const NearResponse& r : out) last[k] = std::max(last[k], r.done);
      if (k == 1) return;
      busy_set3 = counter(b, "kd.hqd.set3.ttu_busy_cycles");
      for (unsigned u = 0; u < 8; ++u)
        if (u != 3) busy_other += counter(b, "kd.hqd.set" + std::to_string(u) + ".ttu_busy_cycles");
    };
  };
  KdSubsystem::Config eight = hqd_config(8), one = hqd_config(1);
  eight.search.ttus = one.search.ttus = 8;
  Bench a("eight", eight, body(0)), b("one", one, body(1));
  sc_core::sc_start();
  EXPECT_GT(busy_set3, 0u);
  EXPECT_EQ(busy_other, 0u);
  // On one TTU the eight walks run one after another; in one set of 8 side by side.
  EXPECT_GT(last[0], last[1]);
}

TEST(QueryDistributor, FullFifoStallsTheIssuer) {
  std::vector<NearResponse> got[2];
  uint64_t stall[2];
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      build(b);
      std::vector<Slot> slots;
      for (Slot s = 0; s < 32; ++s) slots.push_back(s * 8);  // all set 0
      b.kd.radius_search_batch(near_of(b, slots, std::vector<unsigned>(32, 0)), got[k]);
      stall[k] = counter(b, "kd.hqd.fifo_stall_cycles");
    };
  };
  KdSubsystem::Config shallow = hqd_config(8), deep = hqd_config(8);
  shallow.hqd.fifo_entries = 2;
  shallow.hqd.arbiter_cycles = 4;
  deep.hqd.fifo_entries = 64;
  deep.hqd.arbiter_cycles = 4;
  Bench a("shallow", shallow, body(0)), b("deep", deep, body(1));
  sc_core::sc_start();
  // 32 queries, one taken every 4 cycles, two FIFO places: the issuer waits for places.
  EXPECT_GT(stall[0], 0u);
  EXPECT_EQ(stall[1], 0u);
  for (size_t i = 0; i < got[0].size(); ++i) EXPECT_EQ(exact(got[0][i].list), exact(got[1][i].list));
}

TEST(QueryDistributor, ListsInvariantUnderSetsAndDiscard) {
  const RandomBatch rb(7);
  struct Case {
    bool enabled;
    unsigned sets;
    bool discard;
  };
  const std::vector<Case> cases = {{false, 0, true}, {true, 1, true},  {true, 8, true},
                                   {true, 8, false}, {true, 16, true}, {true, 64, true}};
  std::vector<std::vector<NearResponse>> got(cases.size());
  std::vector<uint64_t> discarded(cases.size(), 0);
  std::vector<sc_time> last(cases.size());
  std::vector<std::unique_ptr<Bench>> benches;
  for (size_t k = 0; k < cases.size(); ++k) {
    KdSubsystem::Config cfg;
    cfg.hqd.enabled = cases[k].enabled;
    benches.push_back(std::make_unique<Bench>(("b" + std::to_string(k)).c_str(), cfg, [&, k](Bench& b) {
      build(b);
      ASSERT_TRUE(b.kd.configure_hqd(cases[k].enabled ? cases[k].sets : 0, cases[k].discard));
      b.kd.radius_search_batch(near_of(b, rb.slots, rb.issue), got[k]);
      if (cases[k].enabled) discarded[k] = b.kd.hqd.discarded();
      for (const NearResponse& r : got[k]) last[k] = std::max(last[k], r.done);
    }));
  }
  sc_core::sc_start();
  for (size_t k = 1; k < cases.size(); ++k)
    for (size_t i = 0; i < got[0].size(); ++i) {
      EXPECT_EQ(exact(got[k][i].list), exact(got[0][i].list)) << "case " << k << " query " << i;
      EXPECT_TRUE(got[k][i].ok);
    }
  EXPECT_GT(discarded[2], 0u);  // the batch repeats slots: 8 sets of 8 entries catch some
  EXPECT_EQ(discarded[3], 0u);
  EXPECT_NE(last[1], last[5]);  // one set vs 64: only the times move
}

TEST(QueryDistributor, BadParametersAreRefused) {
  // The parameter, by its name: sets must divide the TTUs.
  ParamSet p;
  KdSubsystem::declare_params(p, "accel.kd");
  p.set("accel.kd.hqd.sets", "3", "test");
  EXPECT_NO_THROW(KdSubsystem::read_params(p, "accel.kd", arborist::vp::accel::Clock{}));  // disabled: unused
  p.set("accel.kd.hqd.enabled", "true", "test");
  try {
    KdSubsystem::read_params(p, "accel.kd", arborist::vp::accel::Clock{});
    FAIL() << "accel.kd.hqd.sets 3 accepted";
  } catch (const arborist::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("accel.kd.hqd.sets"), std::string::npos) << e.what();
  }
  p.set("accel.kd.hqd.sets", "128", "test");
  EXPECT_THROW(KdSubsystem::read_params(p, "accel.kd", arborist::vp::accel::Clock{}), arborist::InputError);
  EXPECT_THROW(p.set("accel.kd.hqd.fifo_entries", "0", "test"), arborist::InputError);
  // Per query: a set count that does not divide the TTUs; without a distributor, any but 0.
  KdSubsystem on("on", hqd_config(8));
  EXPECT_FALSE(on.configure_hqd(5, true));
  EXPECT_EQ(on.hqd.sets(), 8u);
  EXPECT_TRUE(on.configure_hqd(16, false));
  EXPECT_EQ(on.hqd.sets(), 16u);
  EXPECT_EQ(on.hqd_caps().sets, 8u);
  KdSubsystem off("off", KdSubsystem::Config{});
  EXPECT_FALSE(off.configure_hqd(8, true));
  EXPECT_TRUE(off.configure_hqd(0, false));
  EXPECT_EQ(off.hqd_caps().sets, 0u);
  EXPECT_EQ(off.hqd_caps().ttus, 64u);
  // Elaboration from a Config: the same check (last: the module under construction throws).
  try {
    KdSubsystem kd("kd", hqd_config(3));
    FAIL() << "3 sets of 64 TTUs accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sets 3 does not divide the 64"), std::string::npos) << e.what();
  }
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
