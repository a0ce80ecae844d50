// The KD-tree constructor: the slot -> id order, the permuted Point Memory and the top-tree
// nodes equal the golden KdTree<float> for several D, n (incl. n <= bucket_size, repeated
// coordinates) and seeds; the tree is exactly balanced; capacity errors are statuses; the
// build stays fast and its TLM traffic is bursts.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "arborist/host/kdtree.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "kd_bench.hpp"

namespace {

using namespace kdtest;
using arborist::KdTree;
using arborist::vp::kdtree::KdConstructor;
using arborist::vp::kdtree::NodeHead;
using arborist::vp::kdtree::TreeHeader;
using arborist::vp::kdtree::kNoNode;
using arborist::vp::kdtree::node_address;
using Status = KdConstructor::Status;

// Builds the points on the chip and checks everything against the golden tree.
void check_build(Bench& b, const std::vector<float>& pts, int D, uint32_t bucket) {
  const uint32_t n = uint32_t(pts.size() / D);
  SCOPED_TRACE("D=" + std::to_string(D) + " n=" + std::to_string(n));
  b.load(pts);
  KdConstructor::Result res;
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  ASSERT_EQ(b.kd.build(n, D, res, t), Status::Ok);
  const auto m = metric(D, false);
  const KdTree<float> gold(pts.data(), n, m, bucket);
  // slot -> id and the permuted records.
  for (uint32_t s = 0; s < n; ++s) {
    ASSERT_EQ(b.slot_id(s), gold.order()[s]) << "slot " << s;
    ASSERT_EQ(std::memcmp(b.slot_point(s, D), &pts[size_t(gold.order()[s]) * D], 4 * D), 0) << "slot " << s;
  }
  if (n > 0) {
    EXPECT_EQ(b.slot_id(res.start_slot), 0u);
    EXPECT_EQ(b.slot_id(res.goal_slot), n - 1);
  }
  TreeHeader h;
  std::memcpy(&h, b.kd.tree_memory.data(), sizeof h);
  EXPECT_EQ(h.points, n);
  EXPECT_EQ(h.nodes, gold.nodes().size());
  EXPECT_EQ(res.nodes, gold.nodes().size());
  EXPECT_EQ(h.start_slot, res.start_slot);
  EXPECT_EQ(h.goal_slot, res.goal_slot);
  for (size_t i = 0; i < gold.nodes().size(); ++i) {
    const auto& g = gold.nodes()[i];
    NodeHead nd;
    const uint8_t* rec = b.kd.tree_memory.data() + node_address(uint32_t(i), D);
    std::memcpy(&nd, rec, sizeof nd);
    ASSERT_EQ(nd.begin, g.begin) << "node " << i;
    ASSERT_EQ(nd.end, g.end) << "node " << i;
    if (g.leaf()) {
      ASSERT_EQ(nd.left, kNoNode);
      ASSERT_EQ(nd.right, kNoNode);
      ASSERT_LE(g.end - g.begin, bucket);
    } else {
      ASSERT_EQ(nd.left, uint32_t(g.left)) << "node " << i;
      ASSERT_EQ(nd.right, uint32_t(g.right)) << "node " << i;
      ASSERT_EQ(nd.dim, uint32_t(g.dim)) << "node " << i;
      ASSERT_EQ(std::memcmp(&nd.split, &g.split, 4), 0) << "node " << i;
      // Exactly balanced: the halves differ by at most one.
      const auto& l = gold.nodes()[g.left];
      const auto& r = gold.nodes()[g.right];
      ASSERT_LE((r.end - r.begin) - (l.end - l.begin), 1u);
    }
    // The box is the tight bounding box of the node's points.
    float box[14];
    std::memcpy(box, rec + sizeof nd, 8 * D);
    for (int d = 0; d < D; ++d) {
      float lo = b.slot_point(g.begin, D)[d], hi = lo;
      for (uint32_t s = g.begin; s < g.end; ++s) {
        lo = std::min(lo, b.slot_point(s, D)[d]);
        hi = std::max(hi, b.slot_point(s, D)[d]);
      }
      ASSERT_EQ(box[d], lo) << "node " << i << " axis " << d;
      ASSERT_EQ(box[D + d], hi) << "node " << i << " axis " << d;
    }
  }
}

void run_dims(int D) {
  KdSubsystem::Config cfg;
  Bench b("bench", cfg, [D](Bench& b) {
    for (uint32_t seed : {1u, 2u, 3u})
      for (uint32_t n : {0u, 1u, 2u, 31u, 32u, 33u, 65u, 500u, 1777u}) {
        check_build(b, random_points(n, D, seed * 100 + n), D, 32);
        if (::testing::Test::HasFatalFailure()) return;
      }
    // Repeated coordinates: few distinct values per axis (ties broken by id).
    for (uint32_t seed : {5u, 6u}) {
      check_build(b, random_points(1000, D, seed, 0.0f, 1.0f, 3), D, 32);
      if (::testing::Test::HasFatalFailure()) return;
    }
  });
  sc_core::sc_start();
}

TEST(KdConstructor, GoldenD2) { run_dims(2); }
TEST(KdConstructor, GoldenD3) { run_dims(3); }
TEST(KdConstructor, GoldenD5) { run_dims(5); }
TEST(KdConstructor, GoldenD7) { run_dims(7); }

TEST(KdConstructor, GoldenSmallBucketsAndSmallBursts) {
  KdSubsystem::Config cfg;
  cfg.constructor.bucket_size = 1;
  cfg.constructor.burst_bytes = 12;  // narrower than a 7D record
  Bench b("bench", cfg, [](Bench& b) {
    for (int D : {2, 7}) {
      check_build(b, random_points(300, D, 9), D, 1);
      check_build(b, random_points(200, D, 10, 0.0f, 1.0f, 2), D, 1);
    }
  });
  sc_core::sc_start();
}

TEST(KdConstructor, CapacityIsAStatus) {
  KdSubsystem::Config cfg;
  cfg.tree_memory.size_bytes = 512;
  cfg.index_memory.size_bytes = 1024;
  Bench b("bench", cfg, [](Bench& b) {
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    KdConstructor::Result res;
    b.load(random_points(300, 2, 1));
    EXPECT_EQ(b.kd.build(300, 2, res, t), Status::IndexMemoryTooSmall);  // 1200 bytes of ids
    EXPECT_EQ(res.status, Status::IndexMemoryTooSmall);
    EXPECT_EQ(b.kd.build(200, 2, res, t), Status::TreeMemoryTooSmall);  // 15 nodes * 48 + 64 > 512
    EXPECT_EQ(b.kd.build(64, 2, res, t), Status::Ok);                   // 3 nodes
    EXPECT_EQ(b.kd.build(10, 8, res, t), Status::BadDims);
    EXPECT_EQ(b.kd.build(10, 0, res, t), Status::BadDims);
  });
  sc_core::sc_start();
}

TEST(KdConstructor, PointMemoryTooSmallIsAMemoryError) {
  KdSubsystem::Config cfg;
  Bench b("bench", cfg, [](Bench& b) {
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    KdConstructor::Result res;
    EXPECT_EQ(b.kd.build(200, 3, res, t), Status::MemoryError);  // 2400 bytes, the Point Memory has 1024
    EXPECT_EQ(res.status, Status::MemoryError);
  }, 1024);
  sc_core::sc_start();
}

TEST(KdConstructor, Build20kPoints2DIsBursty) {
  KdSubsystem::Config cfg;
  Bench b("bench", cfg, [](Bench& b) {
    const uint32_t n = 20000;
    const auto pts = random_points(n, 2, 42);
    b.load(pts);
    KdConstructor::Result res;
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    ASSERT_EQ(b.kd.build(n, 2, res, t), Status::Ok);
    arborist::vp::CounterList c;
    b.kd.add_counters(c, "kd");
    b.kd.add_memory_counters(c, "kd");
    std::printf("20k 2D build: %llu cycles, %llu passes, %llu compares, %llu swaps, "
                "%llu point-port + %llu index-port transactions\n",
                (unsigned long long)res.cycles,
                (unsigned long long)*c.find("kd.constructor.passes"),
                (unsigned long long)*c.find("kd.constructor.compares"),
                (unsigned long long)*c.find("kd.constructor.swaps"),
                (unsigned long long)b.kd.constructor.point_port.transactions(),
                (unsigned long long)b.kd.constructor.index_port.transactions());
    const uint64_t streamed = *c.find("kd.constructor.elements_streamed");
    const uint64_t passes = *c.find("kd.constructor.passes") + *c.find("kd.constructor.leaf_passes");
    // Reads and write-backs in 128-byte bursts: O(passes + elements * bytes / burst).
    EXPECT_LE(b.kd.constructor.point_port.transactions(), 2 * (streamed * 8 / 128 + 2 * passes));
    EXPECT_GT(res.cycles, 0u);
    const KdTree<float> gold(pts.data(), n, metric(2, false), 32);
    for (uint32_t s = 0; s < n; ++s) ASSERT_EQ(b.slot_id(s), gold.order()[s]);
    EXPECT_GT(*c.find("kd.index_mem.writes"), 0u);
    EXPECT_GT(*c.find("kd.tree_mem.writes"), 0u);
  });
  sc_core::sc_start();
}

TEST(KdConstructor, TimingKnobsChangeCyclesOnly) {
  KdSubsystem::Config fast, slow;
  slow.constructor.burst_bytes = 32;
  slow.constructor.compare_ii = 2;
  slow.constructor.issue_interval = 2;
  slow.index_memory.read_latency_cycles = 3;
  uint64_t cyc[2] = {0, 0};
  std::vector<uint32_t> ids[2];
  const auto pts = random_points(3000, 3, 7);
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      b.load(pts);
      KdConstructor::Result res;
      sc_core::sc_time t = sc_core::SC_ZERO_TIME;
      ASSERT_EQ(b.kd.build(3000, 3, res, t), Status::Ok);
      cyc[k] = res.cycles;
      for (uint32_t s = 0; s < 3000; ++s) ids[k].push_back(b.slot_id(s));
    };
  };
  Bench a("a", fast, body(0)), b("b", slow, body(1));
  sc_core::sc_start();
  EXPECT_EQ(ids[0], ids[1]);
  EXPECT_LT(cyc[0], cyc[1]);
}

// Bursts in flight: one at a time is slower than four (each waits for the last); with four the
// memory never sees more than four of the stream waiting, so its conflict stalls stay bounded.
TEST(KdConstructor, OutstandingBurstsBoundTheQueueAtTheMemory) {
  KdSubsystem::Config one, four, many;
  one.constructor.max_outstanding = 1;
  four.constructor.max_outstanding = 4;
  many.constructor.max_outstanding = 64;
  uint64_t cyc[3] = {0, 0, 0}, stalls[3] = {0, 0, 0};
  std::vector<uint32_t> ids[3];
  const auto pts = random_points(3000, 2, 11);
  auto body = [&](int k) {
    return [&, k](Bench& b) {
      b.load(pts);
      KdConstructor::Result res;
      sc_core::sc_time t = sc_core::SC_ZERO_TIME;
      ASSERT_EQ(b.kd.build(3000, 2, res, t), Status::Ok);
      cyc[k] = res.cycles;
      arborist::vp::CounterList c;
      b.kd.add_memory_counters(c, "m");
      stalls[k] = *c.find("m.index_mem.conflict_stall_cycles");
      for (uint32_t s = 0; s < 3000; ++s) ids[k].push_back(b.slot_id(s));
    };
  };
  Bench a("a", one, body(0)), b("b", four, body(1)), c("c", many, body(2));
  sc_core::sc_start();
  EXPECT_EQ(ids[0], ids[1]);
  EXPECT_EQ(ids[0], ids[2]);
  EXPECT_GT(cyc[0], cyc[1]);
  EXPECT_EQ(stalls[0], 0u);
  EXPECT_LT(stalls[1], stalls[2]);
}

TEST(KdConstructor, OutstandingBurstsOutOfRangeIsBadConfig) {
  KdSubsystem::Config cfg;
  cfg.constructor.max_outstanding = 0;
  const auto pts = random_points(100, 2, 3);
  Bench b("b", cfg, [&](Bench& bb) {
    bb.load(pts);
    KdConstructor::Result res;
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    EXPECT_EQ(bb.kd.build(100, 2, res, t), Status::BadConfig);
  });
  sc_core::sc_start();
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
