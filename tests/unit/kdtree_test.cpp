// The golden KD-tree: exactly balanced by the Quickselect median, buckets of the configured
// size, and a radius search that returns exactly what brute force returns (also in the arms'
// joint space, with fewer nodes visited than when every far child on a periodic axis was taken).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "arborist/host/kdtree.hpp"
#include "arborist/workloads/rng.hpp"

using namespace arborist;

namespace {

Space box(int dims, bool wrap) {
  Space s;
  s.dims = dims;
  for (int d = 0; d < dims; ++d) {
    s.lo.push_back(0.0);
    s.hi.push_back(wrap ? 2 * M_PI : 100.0);
    s.wrap.push_back(wrap);
  }
  return s;
}

template <class T>
std::vector<T> random_points(int dims, uint32_t n, uint64_t seed, const Space& s, bool duplicates) {
  Rng rng(seed);
  std::vector<T> p;
  for (uint32_t i = 0; i < n; ++i)
    for (int d = 0; d < dims; ++d) {
      double v = rng.uniform(s.lo[d], s.hi[d]);
      if (duplicates) v = std::floor(v / 8.0) * 8.0;  // many equal coordinates
      p.push_back(static_cast<T>(v));
    }
  return p;
}

template <class T>
void check_balanced(const KdTree<T>& t) {
  for (const auto& nd : t.nodes()) {
    if (nd.leaf()) {
      EXPECT_LE(nd.end - nd.begin, t.bucket_size());
      continue;
    }
    const auto& l = t.nodes()[nd.left];
    const auto& r = t.nodes()[nd.right];
    const uint32_t nl = l.end - l.begin, nr = r.end - r.begin;
    EXPECT_EQ(nl + nr, nd.end - nd.begin);
    EXPECT_LE(nr - nl, 1u) << "not exactly balanced";  // left gets floor(n/2)
    EXPECT_GE(nr, nl);
  }
}

template <class T>
void check_against_brute_force(int dims, bool wrap, bool duplicates, uint32_t bucket) {
  const Space s = box(dims, wrap);
  const Metric<T> m(s);
  const uint32_t n = 3000;
  const auto pts = random_points<T>(dims, n, 7 + dims, s, duplicates);
  KdTree<T> tree(pts.data(), n, m, bucket);
  check_balanced(tree);
  // The buckets hold every point exactly once.
  std::vector<uint32_t> ord = tree.order();
  std::sort(ord.begin(), ord.end());
  for (uint32_t i = 0; i < n; ++i) ASSERT_EQ(ord[i], i);
  // Split property: the left subtree's keys are below the right subtree's.
  for (const auto& nd : tree.nodes()) {
    if (nd.leaf()) continue;
    for (uint32_t k = nd.begin; k < nd.end; ++k) {
      const uint32_t id = tree.order()[k];
      const T v = pts[static_cast<size_t>(id) * dims + nd.dim];
      const bool left = k < tree.nodes()[nd.left].end;
      if (left) EXPECT_LE(v, nd.split);
      else EXPECT_GE(v, nd.split);
    }
  }
  Rng rng(99);
  for (int q = 0; q < 200; ++q) {
    const uint32_t qi = static_cast<uint32_t>(rng.below(n));
    const T r = static_cast<T>(rng.uniform(0.5, wrap ? 1.5 : 20.0));
    const T r2 = r * r;
    std::vector<Neighbour<T>> got;
    tree.radius_search(&pts[static_cast<size_t>(qi) * dims], r2, qi, got);
    std::vector<uint32_t> a, b;
    for (const auto& nb : got) {
      a.push_back(nb.id);
      EXPECT_EQ(nb.cost, std::sqrt(m.dist2(&pts[static_cast<size_t>(qi) * dims], &pts[static_cast<size_t>(nb.id) * dims])));
    }
    for (uint32_t j = 0; j < n; ++j)
      if (j != qi && m.dist2(&pts[static_cast<size_t>(qi) * dims], &pts[static_cast<size_t>(j) * dims]) <= r2) b.push_back(j);
    std::sort(a.begin(), a.end());
    ASSERT_EQ(a, b) << "query " << qi << " radius " << r;
  }
}

// The arms' joint space [0, 2pi) on the axes of `wrap`, [0, 2pi) unwrapped elsewhere.
Space joint_space(const std::vector<bool>& wrap) {
  Space s;
  s.dims = int(wrap.size());
  s.lo.assign(wrap.size(), 0.0);
  s.hi.assign(wrap.size(), 2 * M_PI);
  s.wrap = wrap;
  return s;
}

// n random points; queries at and near both ends of [0, 2pi) on most axes (random on the rest),
// each radius of `radii`, against brute force. Then the search's counts over all queries against
// `before`, those of the rule that took every far child on a periodic axis and pruned only
// buckets by their box: fewer nodes visited, no more points tested.
template <class T>
void joint_brute_force(const std::vector<bool>& wrap, uint32_t n, int queries, const std::vector<T>& radii,
                       const KdSearchStats& before) {
  const Space s = joint_space(wrap);
  const int dims = s.dims;
  const Metric<T> m(s);
  const auto pts = random_points<T>(dims, n, 31 + dims, s, false);
  const KdTree<T> tree(pts.data(), n, m, 32);
  const T period = m.period[0];
  const T ends[] = {T(0), T(1e-6), T(0.01), T(0.3), period - T(0.3), period - T(0.01), std::nextafter(period, T(0))};
  Rng rng(17);
  KdSearchStats st;
  uint64_t total = 0;
  for (int k = 0; k < queries; ++k) {
    std::vector<T> q(dims);
    for (int d = 0; d < dims; ++d)
      q[d] = (k + d) % 3 == 0 ? static_cast<T>(rng.uniform(0.0, 2 * M_PI)) : ends[rng.below(7)];
    for (const T r : radii) {
      const uint32_t ex = k % 4 == 0 ? static_cast<uint32_t>(k * 53) % n : n;
      std::vector<Neighbour<T>> got;
      tree.radius_search(q.data(), r * r, ex, got, st);
      std::vector<std::pair<uint32_t, T>> a, b;
      for (const auto& nb : got) a.emplace_back(nb.id, nb.cost);
      for (uint32_t j = 0; j < n; ++j) {
        const T d2 = m.dist2(q.data(), &pts[static_cast<size_t>(j) * dims]);
        if (j != ex && d2 <= r * r) b.emplace_back(j, std::sqrt(d2));
      }
      std::sort(a.begin(), a.end());
      ASSERT_EQ(a, b) << "query " << k << " radius " << r;
      total += a.size();
    }
  }
  EXPECT_GT(total, uint64_t(queries));
  std::printf("D=%d n=%u: %llu nodes visited, %llu far children skipped, %llu buckets pruned, %llu points tested, "
              "%llu neighbours\n",
              dims, n, (unsigned long long)st.nodes_visited, (unsigned long long)st.far_skipped,
              (unsigned long long)st.buckets_pruned, (unsigned long long)st.points_tested, (unsigned long long)total);
  EXPECT_LT(st.nodes_visited, before.nodes_visited);
  EXPECT_LE(st.points_tested, before.points_tested);
}

const std::vector<float> kJointRadiiF = {0.05f, 0.4f, 1.21f, 2.16f, 3.14159265f};
const std::vector<double> kJointRadiiD = {0.05, 0.4, 1.21, 2.16, M_PI};

}  // namespace

TEST(KdTree, EqualsBruteForce2DDouble) { check_against_brute_force<double>(2, false, false, 32); }
TEST(KdTree, EqualsBruteForce3DFloat) { check_against_brute_force<float>(3, false, false, 16); }
TEST(KdTree, EqualsBruteForceWithDuplicates) { check_against_brute_force<double>(2, false, true, 8); }
TEST(KdTree, EqualsBruteForcePeriodic5D) { check_against_brute_force<double>(5, true, false, 32); }
TEST(KdTree, EqualsBruteForcePeriodic7DFloat) { check_against_brute_force<float>(7, true, false, 64); }
TEST(KdTree, BucketOfOneAndTinySets) {
  for (uint32_t n : {1u, 2u, 3u, 33u}) {
    const Space s = box(2, false);
    const auto pts = random_points<double>(2, n, n, s, false);
    KdTree<double> t(pts.data(), n, Metric<double>(s), 1);
    check_balanced(t);
    std::vector<Neighbour<double>> got;
    t.radius_search(pts.data(), 1e9, 0, got);
    EXPECT_EQ(got.size(), n - 1);
  }
}
TEST(KdTree, RadiusTestIsInclusive) {
  const Space s = box(2, false);
  const std::vector<double> pts = {0, 0, 3, 4, 6, 8};
  KdTree<double> t(pts.data(), 3, Metric<double>(s), 1);
  std::vector<Neighbour<double>> got;
  t.radius_search(pts.data(), 25.0, 0, got);  // (3,4) is exactly at distance 5
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].id, 1u);
  EXPECT_EQ(got[0].cost, 5.0);
}

// The counts before: nodes visited, far children skipped, buckets pruned, points tested (the
// rule that took every far child on a periodic axis, measured on these cases; 76500 = every
// node of the 255 for each of the 300 queries).
TEST(KdTree, JointSpaceBruteForce5DFloat) {
  joint_brute_force<float>(std::vector<bool>(5, true), 3000, 60, kJointRadiiF, {76500, 0, 22850, 364535});
}
TEST(KdTree, JointSpaceBruteForce7DFloat) {
  joint_brute_force<float>(std::vector<bool>(7, true), 3000, 60, kJointRadiiF, {76500, 0, 17564, 488438});
}
TEST(KdTree, JointSpaceBruteForce7DDouble) {
  joint_brute_force<double>(std::vector<bool>(7, true), 3000, 60, kJointRadiiD, {76500, 0, 17564, 488438});
}
TEST(KdTree, JointSpaceBruteForceMixed5DFloat) {
  joint_brute_force<float>({true, false, true, false, true}, 3000, 60, kJointRadiiF, {26987, 5509, 5049, 136771});
}
TEST(KdTree, JointSpaceBruteForceMixed7DDouble) {
  joint_brute_force<double>({false, true, true, false, true, false, true}, 3000, 60, kJointRadiiD,
                            {24557, 3841, 5144, 125704});
}
