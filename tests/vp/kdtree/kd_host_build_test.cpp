// The firmware's KD-tree builder (firmware/hal/include/arborist/hal/kd_build.hpp, compiled here
// for the host) against the on-chip constructor: from the same points and ids, the permuted
// points, the slot -> id order and the tree memory's image are the same bytes, for several D, n
// (n <= bucket size, odd sizes), bucket sizes, repeated coordinates, signed zeros, negative
// values, and ids that are not the slots (a rebuild after the batch sampler). A request that is
// not one is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

#include "arborist/hal/kd_build.hpp"
#include "arborist/regmap/kd_image.hpp"
#include "kd_bench.hpp"

namespace {

using namespace kdtest;
namespace kdi = arborist::regmap::kd;
using Status = arborist::vp::kdtree::KdConstructor::Status;

// The request the chip writes for these points and ids (slot order).
std::vector<uint8_t> request(const std::vector<float>& pts, const std::vector<uint32_t>& ids, int D, uint32_t bucket) {
  const uint32_t n = uint32_t(ids.size());
  std::vector<uint8_t> buf(kdi::host_build_bytes(n, bucket, D), 0xA5);
  kdi::HostRequest r{kdi::kRequestMagic,
                     n,
                     uint32_t(D),
                     bucket,
                     uint32_t(kdi::points_offset()),
                     uint32_t(kdi::ids_offset(n, D)),
                     uint32_t(kdi::tree_offset(n, D)),
                     uint32_t(kdi::tree_bytes(n, bucket, D)),
                     0};
  std::memcpy(buf.data(), &r, sizeof r);
  std::memcpy(buf.data() + r.points_offset, pts.data(), pts.size() * 4);
  std::memcpy(buf.data() + r.ids_offset, ids.data(), ids.size() * 4);
  return buf;
}

void check(Bench& b, const std::vector<float>& pts, std::vector<uint32_t> ids, int D, uint32_t bucket) {
  const uint32_t n = uint32_t(pts.size() / D);
  const bool loaded = !ids.empty();
  if (!loaded)
    for (uint32_t i = 0; i < n; ++i) ids.push_back(i);
  SCOPED_TRACE("D=" + std::to_string(D) + " n=" + std::to_string(n) + " bucket=" + std::to_string(bucket) +
               (loaded ? " ids loaded" : ""));
  std::vector<uint8_t> buf = request(pts, ids, D, bucket);
  // The chip: points into Point Memory, the ids into the index memory for a rebuild.
  b.load(pts);
  if (loaded) std::memcpy(b.kd.index_memory.data(), ids.data(), ids.size() * 4);
  std::memset(b.kd.tree_memory.data(), 0, kdi::tree_bytes(n, bucket, D));
  arborist::vp::kdtree::BuildResult res;
  sc_core::sc_time t = sc_core::SC_ZERO_TIME;
  ASSERT_EQ(b.kd.constructor.build(n, D, res, t, nullptr, loaded), Status::Ok);
  // The firmware's build in the buffer.
  ASSERT_TRUE(arborist::hal::kd::build(buf.data(), uint32_t(buf.size())));
  kdi::HostRequest r;
  std::memcpy(&r, buf.data(), sizeof r);
  ASSERT_EQ(std::memcmp(buf.data() + r.points_offset, b.point_sram.data(), size_t(n) * D * 4), 0);
  ASSERT_EQ(std::memcmp(buf.data() + r.ids_offset, b.kd.index_memory.data(), size_t(n) * 4), 0);
  for (uint32_t off = 0; off < r.tree_bytes; ++off)
    ASSERT_EQ(buf[r.tree_offset + off], b.kd.tree_memory.data()[off]) << "tree image byte " << off;
}

std::vector<uint32_t> shuffled_ids(uint32_t n, uint32_t seed) {
  std::vector<uint32_t> ids(n);
  for (uint32_t i = 0; i < n; ++i) ids[i] = i;
  std::mt19937 rng(seed);
  std::shuffle(ids.begin(), ids.end(), rng);
  return ids;
}

void run(uint32_t bucket) {
  KdSubsystem::Config cfg;
  cfg.constructor.bucket_size = bucket;
  cfg.tree_memory.size_bytes = 1024 * 1024;  // 7D at bucket size 1: 3553 nodes of 80 bytes
  Bench b("bench", cfg, [bucket](Bench& b) {
    for (int D : {2, 3, 5, 7})
      for (uint32_t n : {1u, 2u, 3u, 31u, 32u, 33u, 65u, 500u, 1777u}) {
        check(b, random_points(n, D, 7 * n + uint32_t(D)), {}, D, bucket);
        if (::testing::Test::HasFatalFailure()) return;
        check(b, random_points(n, D, 11 * n + uint32_t(D), -3.0f, 5.0f), shuffled_ids(n, n), D, bucket);
        if (::testing::Test::HasFatalFailure()) return;
      }
    // Ties: few distinct values per axis (broken by id), and -0 beside +0 (equal keys).
    for (int D : {2, 3}) {
      check(b, random_points(1000, D, 5, 0.0f, 1.0f, 3), {}, D, bucket);
      std::vector<float> z = random_points(600, D, 6, -1.0f, 1.0f, 2);
      for (size_t i = 0; i < z.size(); i += 3) z[i] = (i / 3) % 2 ? -0.0f : 0.0f;
      check(b, z, shuffled_ids(600, 9), D, bucket);
      if (::testing::Test::HasFatalFailure()) return;
    }
  });
  sc_core::sc_start();
}

TEST(KdHostBuild, SameBytesAsTheConstructorBucket32) { run(32); }
TEST(KdHostBuild, SameBytesAsTheConstructorBucket1) { run(1); }
TEST(KdHostBuild, SameBytesAsTheConstructorBucket7) { run(7); }

TEST(KdHostBuild, RefusesWhatIsNotARequest) {
  const std::vector<float> pts = random_points(100, 2, 1);
  std::vector<uint32_t> ids(100);
  for (uint32_t i = 0; i < 100; ++i) ids[i] = i;
  std::vector<uint8_t> good = request(pts, ids, 2, 32);
  std::vector<uint8_t> b = good;
  b[0] ^= 1;  // magic
  EXPECT_FALSE(arborist::hal::kd::build(b.data(), uint32_t(b.size())));
  EXPECT_FALSE(arborist::hal::kd::build(good.data(), uint32_t(good.size() - 1)));  // the tree leaves the buffer
  b = good;
  b[28] ^= 1;  // tree_bytes
  EXPECT_FALSE(arborist::hal::kd::build(b.data(), uint32_t(b.size())));
  b = good;
  b[8] = 8;  // D
  EXPECT_FALSE(arborist::hal::kd::build(b.data(), uint32_t(b.size())));
  EXPECT_FALSE(arborist::hal::kd::build(good.data(), 16));
  EXPECT_TRUE(arborist::hal::kd::build(good.data(), uint32_t(good.size())));
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
