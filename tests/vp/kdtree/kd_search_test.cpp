// The KD-tree search: results equal brute force with the exact float metric (incl. periodic
// axes) for D = 2, 3, 5, 7 and the golden KdTree on 20k points; timing knobs change cycles,
// never results; caches count hits and misses; busy units stall the queries that wait; in the
// arms' joint space (queries near 0 and 2pi, radii up to pi) fewer nodes than the rule that
// fetched every far child on a periodic axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "arborist/host/kdtree.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/rng.hpp"
#include "kd_bench.hpp"

namespace {

using namespace kdtest;
using arborist::KdTree;
using arborist::Metric;
using arborist::vp::CounterList;
using arborist::vp::accel::kNoSlot;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::Slot;
using arborist::vp::kdtree::KdConstructor;
using arborist::vp::kdtree::KdSearch;

constexpr float kPi = 3.14159265f;

uint64_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
std::vector<std::pair<Slot, uint64_t>> canon(const std::vector<NeighbourEntry>& v) {
  std::vector<std::pair<Slot, uint64_t>> c;
  for (const auto& e : v) c.emplace_back(e.slot, bits(e.cost));
  std::sort(c.begin(), c.end());
  return c;
}

// Every slot != exclude within r2, by the metric itself.
std::vector<NeighbourEntry> brute(Bench& b, uint32_t n, const Metric<float>& m, const float* q, Slot exclude, float r2) {
  std::vector<NeighbourEntry> out;
  for (uint32_t s = 0; s < n; ++s) {
    const float d2 = m.dist2(q, b.slot_point(s, m.dims));
    if (s != exclude && d2 <= r2) out.push_back({s, std::sqrt(d2)});
  }
  return out;
}

// A radius that gives about k neighbours for n uniform points in a box of side `side`.
float radius_for(int D, uint32_t n, float side, float k) {
  const double unit_ball[8] = {1, 2, 3.14159, 4.18879, 4.9348, 5.26379, 5.16771, 4.72477};
  return float(side * std::pow(k / (n * unit_ball[D]), 1.0 / D));
}

void build(Bench& b, const std::vector<float>& pts, int D) {
  b.load(pts);
  KdConstructor::Result res;
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  ASSERT_EQ(b.kd.build(uint32_t(pts.size() / D), D, res, t), KdConstructor::Status::Ok);
  sc_core::wait(t);
}

void run_brute(int D, bool wrap) {
  KdSubsystem::Config cfg;
  Bench bench("bench", cfg, [D, wrap](Bench& b) {
    const uint32_t n = D >= 5 ? 3000 : 2000;
    const float lo = wrap ? -kPi : 0.0f, hi = wrap ? kPi : 1.0f;
    const auto pts = random_points(n, D, 11 + D, lo, hi);
    build(b, pts, D);
    const auto m = metric(D, wrap, lo, hi);
    uint64_t total = 0;
    for (float k : {3.0f, 30.0f}) {
      const float r = radius_for(D, n, hi - lo, k);
      ASSERT_TRUE(b.kd.search.configure(D, m, r));
      const float r2 = r * r;
      const auto qs = random_points(200, D, 99 + D, lo, hi);
      for (uint32_t i = 0; i < 400; ++i) {
        // Half random queries, half the stored points themselves (excluding their own slot).
        const bool own = i % 2;
        const Slot ex = own ? (i * 37) % n : kNoSlot;
        std::vector<float> q(b.slot_point(own ? ex : 0, D), b.slot_point(own ? ex : 0, D) + D);
        if (!own) q.assign(&qs[size_t(i / 2) * D], &qs[size_t(i / 2) * D] + D);
        std::vector<NeighbourEntry> got;
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        b.kd.search.radius_search(q.data(), ex, got, t);
        const auto want = brute(b, n, m, q.data(), ex, r2);
        ASSERT_EQ(canon(got), canon(want)) << "query " << i << " k " << k;
        total += got.size();
        sc_core::wait(t);
      }
    }
    EXPECT_GT(total, 400u);
    CounterList c;
    b.kd.add_counters(c, "kd");
    // Pruning works: fewer points tested than a full scan (in 6D and 7D on a torus the radius
    // of 30 neighbours is a large part of the period, so pruning is weak there).
    EXPECT_LT(*c.find("kd.search.points_tested"), uint64_t(800) * n * (D >= 6 ? 9 : 3) / 10);
    EXPECT_EQ(*c.find("kd.search.neighbours"), total);
    EXPECT_EQ(*c.find("kd.search.queries"), 800u);
    EXPECT_EQ(*c.find("kd.search.errors"), 0u);
  });
  sc_core::sc_start();
}

TEST(KdSearch, BruteForceD2) { run_brute(2, false); }
TEST(KdSearch, BruteForceD3) { run_brute(3, false); }
TEST(KdSearch, BruteForceD5) { run_brute(5, false); }
TEST(KdSearch, BruteForceD7) { run_brute(7, false); }
TEST(KdSearch, BruteForceWrappedD2) { run_brute(2, true); }
TEST(KdSearch, BruteForceWrappedD3) { run_brute(3, true); }
TEST(KdSearch, BruteForceWrappedD5) { run_brute(5, true); }
TEST(KdSearch, BruteForceWrappedD7) { run_brute(7, true); }
// D without an unrolled datapath loop (the workloads' are 2, 3, 5, 7): the general one.
TEST(KdSearch, BruteForceD4) { run_brute(4, false); }
TEST(KdSearch, BruteForceWrappedD6) { run_brute(6, true); }

// A joint space [0, 2pi) on the axes of `wrap` (the arms' space), [0, 2pi] unwrapped elsewhere.
Metric<float> joint_metric(int D, const std::vector<bool>& wrap) {
  arborist::Space s;
  s.dims = D;
  s.lo.assign(D, 0.0);
  s.hi.assign(D, 2.0 * M_PI);
  s.wrap = wrap;
  return Metric<float>(s);
}

// Points uniform in [0, 2pi)^D, from the project's fully specified generator (fixed counts).
std::vector<float> joint_points(uint32_t n, int D, uint64_t seed, float period) {
  arborist::Rng rng(seed);
  std::vector<float> p(size_t(n) * D);
  for (float& v : p) v = std::min(float(rng.uniform(0.0, double(period))), std::nextafter(period, 0.0f));
  return p;
}

// Queries with coordinates at and near both ends of [0, 2pi) on most axes, random on the others.
std::vector<float> edge_queries(int D, uint32_t count, uint64_t seed, float period) {
  const float ends[] = {0.0f, 1e-6f, 0.01f, 0.3f, period - 0.3f, period - 0.01f, std::nextafter(period, 0.0f)};
  const auto u = joint_points(count, D, seed + 1000, period);
  arborist::Rng rng(seed);
  std::vector<float> q(size_t(count) * D);
  for (uint32_t i = 0; i < count; ++i)
    for (int d = 0; d < D; ++d)
      q[size_t(i) * D + d] = (i + d) % 3 == 0 ? u[size_t(i) * D + d] : ends[rng.below(sizeof ends / sizeof ends[0])];
  return q;
}

struct SearchCounts {
  uint64_t visited = 0, pruned = 0, far_skipped = 0, tested = 0, neighbours = 0;
};

// n points in [0, 2pi)^D; every query of edge_queries at each radius against brute force; then
// the search's counters over all queries against `before`, the counts of the rule that fetched
// every far child on a periodic axis and pruned it by its box afterwards: fewer nodes visited,
// fewer visited only to be pruned, no more points tested.
void run_joint_brute(int D, const std::vector<bool>& wrap, uint32_t n, uint32_t queries,
                     const std::vector<float>& radii, const SearchCounts& before) {
  SearchCounts got_counts;
  KdSubsystem::Config cfg;
  Bench bench("bench", cfg, [&](Bench& b) {
    const auto m = joint_metric(D, wrap);
    const auto pts = joint_points(n, D, 21 + D, m.period[0]);
    build(b, pts, D);
    const auto qs = edge_queries(D, queries, 5 + D, m.period[0]);
    uint64_t total = 0;
    for (float r : radii) {
      ASSERT_TRUE(b.kd.search.configure(D, m, r));
      for (uint32_t i = 0; i < queries; ++i) {
        const float* q = &qs[size_t(i) * D];
        const Slot ex = i % 4 == 0 ? (i * 53) % n : kNoSlot;
        std::vector<NeighbourEntry> got;
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        ASSERT_TRUE(b.kd.search.radius_search(q, ex, got, t));
        ASSERT_EQ(canon(got), canon(brute(b, n, m, q, ex, r * r))) << "query " << i << " r " << r;
        total += got.size();
        sc_core::wait(t);
      }
    }
    CounterList c;
    b.kd.add_counters(c, "kd");
    EXPECT_EQ(*c.find("kd.search.neighbours"), total);
    EXPECT_EQ(*c.find("kd.search.errors"), 0u);
    got_counts = {*c.find("kd.search.nodes_visited"), *c.find("kd.search.nodes_pruned"),
                  *c.find("kd.search.far_skipped"), *c.find("kd.search.points_tested"), total};
    std::printf("D=%d n=%u: %llu nodes visited (%llu pruned after the fetch), %llu far children skipped, "
                "%llu points tested, %llu neighbours\n",
                D, n, (unsigned long long)got_counts.visited, (unsigned long long)got_counts.pruned,
                (unsigned long long)got_counts.far_skipped, (unsigned long long)got_counts.tested,
                (unsigned long long)total);
  });
  sc_core::sc_start();
  EXPECT_EQ(got_counts.neighbours, before.neighbours);
  EXPECT_LT(got_counts.visited, before.visited);
  EXPECT_LT(got_counts.pruned, before.pruned);
  EXPECT_LE(got_counts.tested, before.tested);
}

const std::vector<float> kJointRadii = {0.05f, 0.4f, 1.21f, 2.16f, kPi};

// The counts before: nodes visited, of them pruned after the fetch, far children skipped, points
// tested, neighbours (the fetch-then-prune rule, measured on these cases).
TEST(KdSearch, JointSpaceBruteForceD5) {
  run_joint_brute(5, std::vector<bool>(5, true), 3000, 60, kJointRadii, {47618, 8504, 0, 362320, 33531});
}
TEST(KdSearch, JointSpaceBruteForceD7) {
  run_joint_brute(7, std::vector<bool>(7, true), 3000, 60, kJointRadii, {49338, 4357, 0, 479787, 6892});
}
TEST(KdSearch, JointSpaceBruteForceMixedD5) {
  run_joint_brute(5, {true, false, true, false, true}, 3000, 60, kJointRadii, {18854, 2855, 2398, 129356, 12154});
}
TEST(KdSearch, JointSpaceBruteForceMixedD7) {
  run_joint_brute(7, {false, true, true, false, true, false, true}, 3000, 60, kJointRadii,
                  {17629, 2115, 2885, 126842, 1769});
}

// The same 2 x 64 parallel queries on two benches with different knobs.
TEST(KdSearch, TimingKnobsChangeCyclesOnly) {
  KdSubsystem::Config fast, slow;
  slow.search.ttus = 2;
  slow.search.bus = 1;
  slow.search.dims_per_cycle = 1;
  slow.search.top_cache.size_bytes = 256;
  slow.search.top_cache.line_bytes = 32;
  slow.search.top_cache.ways = 1;
  slow.search.bucket_cache.size_bytes = 128;
  slow.search.bucket_cache.line_bytes = 16;
  slow.search.bucket_cache.ways = 4;
  slow.search.bucket_cache.banks = 1;
  slow.search.bucket_cache.read_latency_cycles = 2;
  slow.tree_memory.read_latency_cycles = 3;
  const int D = 3;
  const auto pts = random_points(2500, D, 5);
  const auto qs = random_points(128, D, 6);
  std::vector<std::vector<std::pair<Slot, uint64_t>>> res[2];
  sc_core::sc_time span[2];
  uint64_t misses[2] = {0, 0}, stalls[2] = {0, 0};
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      build(b, pts, D);
      ASSERT_TRUE(b.kd.search.configure(D, metric(D, false), radius_for(D, 2500, 1.0f, 20.0f)));
      const sc_core::sc_time t0 = sc_core::sc_time_stamp();
      for (int batch = 0; batch < 2; ++batch) {
        sc_core::sc_time last = sc_core::SC_ZERO_TIME;
        for (int i = 0; i < 64; ++i) {
          sc_core::sc_time t = sc_core::SC_ZERO_TIME;  // all 64 issued at once
          std::vector<NeighbourEntry> out;
          b.kd.search.radius_search(&qs[size_t(batch * 64 + i) * D], kNoSlot, out, t);
          res[k].push_back(canon(out));
          last = std::max(last, t);
        }
        sc_core::wait(last);
      }
      span[k] = sc_core::sc_time_stamp() - t0;
      CounterList c;
      b.kd.add_counters(c, "kd");
      misses[k] = *c.find("kd.search.bucket_cache.misses");
      stalls[k] = *c.find("kd.search.top_tree_units.stall_cycles") + *c.find("kd.search.bucket_units.stall_cycles");
    };
  };
  Bench a("a", fast, body(0)), b("b", slow, body(1));
  sc_core::sc_start();
  ASSERT_EQ(res[0].size(), 128u);
  EXPECT_EQ(res[0], res[1]);
  EXPECT_LT(span[0], span[1]);
  EXPECT_LT(misses[0], misses[1]);
  EXPECT_LT(stalls[0], stalls[1]);
  std::printf("128 queries: %s (64 TTUs, 64 BUs) vs %s (2 TTUs, 1 BU, small caches)\n", span[0].to_string().c_str(),
              span[1].to_string().c_str());
}

TEST(KdSearch, CachesCountHitsAndMisses) {
  KdSubsystem::Config cfg;
  cfg.search.bucket_cache.size_bytes = 4096;  // the query's buckets fit: the repeat hits everywhere
  cfg.search.bucket_cache.ways = 4;
  Bench bench("bench", cfg, [](Bench& b) {
    const int D = 2;
    const auto pts = random_points(300, D, 3);  // 15 nodes: the top tree fits the 2 KiB cache
    build(b, pts, D);
    ASSERT_TRUE(b.kd.search.configure(D, metric(D, false), 0.1f));
    const float q[2] = {0.5f, 0.5f};
    std::vector<NeighbourEntry> out;
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    b.kd.search.radius_search(q, kNoSlot, out, t);
    const uint64_t top_m = b.kd.search.top_cache.misses(), bkt_m = b.kd.search.bucket_cache.misses();
    EXPECT_GT(top_m, 0u);
    EXPECT_GT(bkt_m, 0u);
    const sc_core::sc_time cold = t;
    // The same query again: everything hits, and it is faster.
    std::vector<NeighbourEntry> again;
    sc_core::wait(t);
    sc_core::sc_time t2 = sc_core::SC_ZERO_TIME;
    b.kd.search.radius_search(q, kNoSlot, again, t2);
    EXPECT_EQ(canon(out), canon(again));
    EXPECT_EQ(b.kd.search.top_cache.misses(), top_m);
    EXPECT_EQ(b.kd.search.bucket_cache.misses(), bkt_m);
    EXPECT_GT(b.kd.search.top_cache.hits(), 0u);
    EXPECT_GT(b.kd.search.bucket_cache.hits(), 0u);
    EXPECT_LT(t2, cold);
    CounterList c;
    b.kd.add_counters(c, "kd");
    EXPECT_EQ(*c.find("kd.search.top_cache.hits"), b.kd.search.top_cache.hits());
    EXPECT_GT(*c.find("kd.search.top_cache.sram.reads"), 0u);
    EXPECT_GT(*c.find("kd.search.bucket_cache.sram.writes"), 0u);
  });
  sc_core::sc_start();
}

TEST(KdSearch, BusyUnitsStall) {
  KdSubsystem::Config one, many;
  one.search.ttus = 1;
  one.search.bus = 1;
  uint64_t stall[2] = {0, 0}, busy[2] = {0, 0};
  const auto pts = random_points(1000, 2, 8);
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      build(b, pts, 2);
      ASSERT_TRUE(b.kd.search.configure(2, metric(2, false), 0.05f));
      for (int i = 0; i < 16; ++i) {
        const float q[2] = {float(i) / 16.0f, 0.5f};
        std::vector<NeighbourEntry> out;
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        b.kd.search.radius_search(q, kNoSlot, out, t);
      }
      CounterList c;
      b.kd.add_counters(c, "kd");
      stall[k] = *c.find("kd.search.top_tree_units.stall_cycles");
      busy[k] = *c.find("kd.search.top_tree_units.busy_cycles");
    };
  };
  Bench a("a", one, body(0)), b("b", many, body(1));
  sc_core::sc_start();
  EXPECT_GT(stall[0], 0u);
  EXPECT_EQ(stall[1], 0u);
  EXPECT_GT(busy[1], 0u);
}

TEST(KdSearch, Golden20kQueries2D) {
  KdSubsystem::Config cfg;
  Bench bench("bench", cfg, [](Bench& b) {
    const uint32_t n = 20000;
    const int D = 2;
    const auto pts = random_points(n, D, 77);
    build(b, pts, D);
    const auto m = metric(D, false);
    const float r = radius_for(D, n, 1.0f, 25.0f);
    ASSERT_TRUE(b.kd.search.configure(D, m, r));
    // Query every point (excluding itself), 64 in flight at a time.
    std::vector<Slot> slot_of(n);
    for (uint32_t s = 0; s < n; ++s) slot_of[b.slot_id(s)] = s;
    std::vector<std::vector<NeighbourEntry>> got(n);
    const auto h0 = std::chrono::steady_clock::now();
    const sc_core::sc_time t0 = sc_core::sc_time_stamp();
    for (uint32_t i = 0; i < n; i += 64) {
      sc_core::sc_time last = sc_core::SC_ZERO_TIME;
      for (uint32_t id = i; id < std::min(n, i + 64); ++id) {
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        b.kd.search.radius_search(&pts[size_t(id) * D], slot_of[id], got[id], t);
        last = std::max(last, t);
      }
      sc_core::wait(last);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - h0).count();
    CounterList c;
    b.kd.add_counters(c, "kd");
    std::printf("20k 2D queries: host %.1f ms, simulated %s, %llu neighbours, %llu points tested, top-tree cache "
                "%llu/%llu, bucket cache %llu/%llu (hits/misses)\n",
                ms, (sc_core::sc_time_stamp() - t0).to_string().c_str(),
                (unsigned long long)*c.find("kd.search.neighbours"), (unsigned long long)*c.find("kd.search.points_tested"),
                (unsigned long long)*c.find("kd.search.top_cache.hits"), (unsigned long long)*c.find("kd.search.top_cache.misses"),
                (unsigned long long)*c.find("kd.search.bucket_cache.hits"),
                (unsigned long long)*c.find("kd.search.bucket_cache.misses"));
    const KdTree<float> gold(pts.data(), n, m, 32);
    for (uint32_t id = 0; id < n; ++id) {
      std::vector<arborist::Neighbour<float>> want;
      gold.radius_search(&pts[size_t(id) * D], r * r, id, want);
      std::vector<std::pair<Slot, uint64_t>> w, g;
      for (const auto& e : want) w.emplace_back(e.id, bits(e.cost));
      for (const auto& e : got[id]) g.emplace_back(b.slot_id(e.slot), bits(e.cost));
      std::sort(w.begin(), w.end());
      std::sort(g.begin(), g.end());
      ASSERT_EQ(g, w) << "id " << id;
    }
  });
  sc_core::sc_start();
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
