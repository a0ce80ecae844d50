// Bidirectional FMT* and the informed anytime planners (IAFMT*, IABFMT*) against FMT*.
// tests/CMakeLists.txt:
//   add_executable(bfmt_iafmt_test bfmt_iafmt_test.cpp)
//   target_link_libraries(bfmt_iafmt_test PRIVATE arborist_host GTest::gtest_main)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arborist/host/bfmt.hpp"
#include "arborist/host/fmt.hpp"
#include "arborist/host/iafmt.hpp"
#include "arborist/host/roadmap.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/sampling.hpp"

namespace arborist {
namespace {

PlanProblem make_problem(GridMap map, std::vector<double> start, std::vector<double> goal, size_t n, uint64_t seed) {
  const double free_volume = static_cast<double>(map.free_cells());
  auto v = std::make_shared<const GridValidator>(std::move(map));
  PlanProblem p;
  p.validator = v;
  p.edge = EdgeMode{};  // exact traversal
  p.start = std::move(start);
  p.goal = std::move(goal);
  p.samples = sample_free(*v, n, seed);
  p.radius = fmt_radius(2, n, free_volume);
  return p;
}

PlanProblem free_square() { return make_problem(GridMap(100, 100), {1.5, 1.5}, {98.5, 97.5}, 2000, 11); }
// Maze 64x64, corridors 6 wide: cell (0,0) spans [1,7)^2, the far cell (8,8) spans [57,63)^2.
PlanProblem maze() { return make_problem(generate_maze(64, 6, 3), {3.5, 3.5}, {60.5, 59.5}, 3000, 5); }
// City 256x256: the border streets are at least 12 cells wide.
PlanProblem city() { return make_problem(generate_city(256, 7), {3.5, 4.5}, {252.5, 251.5}, 3000, 9); }

// A free 50x50 square with a closed one-cell ring of obstacles on the cells x0..x1, y0..y1.
GridMap walled(int x0, int y0, int x1, int y1) {
  GridMap m(50, 50);
  for (int x = x0; x <= x1; ++x) {
    m.set(x, y0, true);
    m.set(x, y1, true);
  }
  for (int y = y0; y <= y1; ++y) {
    m.set(x0, y, true);
    m.set(x1, y, true);
  }
  return m;
}

template <class T>
PlanResult fmt(const PlanProblem& p) {
  Roadmap<T> rm(p, 32);
  return run_fmt(rm, PlannerOptions{});
}

template <class T>
PlanResult bfmt(const PlanProblem& p) {
  Roadmap<T> rm(p, 32);
  return run_bfmt(rm, PlannerOptions{});
}

double straight_line(const PlanProblem& p) {
  const Metric<double> m(p.validator->space());
  return m.dist(p.start.data(), p.goal.data());
}

// The waypoints join start to goal, every state and every edge is valid, and path_cost is the
// sum of the edge lengths, never below the straight line.
void expect_valid_path(const PlanProblem& p, const PlanResult& r) {
  ASSERT_TRUE(r.success);
  ASSERT_GE(r.waypoints.size(), 2u);
  ASSERT_EQ(r.waypoints.size(), r.path.size());
  EXPECT_EQ(r.waypoints.front(), p.start);
  EXPECT_EQ(r.waypoints.back(), p.goal);
  const Metric<double> m(p.validator->space());
  double cost = 0.0;
  for (size_t k = 0; k < r.waypoints.size(); ++k) {
    EXPECT_TRUE(p.validator->valid(r.waypoints[k].data())) << "waypoint " << k;
    if (k == 0) continue;
    EXPECT_TRUE(p.validator->edge_valid(r.waypoints[k - 1].data(), r.waypoints[k].data(), p.edge)) << "edge " << k;
    // The finer discrete re-check as well.
    EdgeMode fine;
    fine.kind = EdgeMode::Kind::Discrete;
    fine.resolution = p.validator->fine_resolution();
    EXPECT_TRUE(p.validator->edge_valid(r.waypoints[k - 1].data(), r.waypoints[k].data(), fine)) << "edge " << k;
    cost += m.dist(r.waypoints[k - 1].data(), r.waypoints[k].data());
  }
  EXPECT_NEAR(r.path_cost, cost, 1e-4 * cost);
  EXPECT_GE(r.path_cost, straight_line(p) * (1.0 - 1e-6));
}

// Path ids of a single-roadmap planner: start (0) to goal (N + 1).
void expect_ids_join(const PlanProblem& p, const PlanResult& r) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), 0u);
  EXPECT_EQ(r.path.back(), static_cast<uint32_t>(p.samples.size() + 1));
}

// BFMT*'s drawing arrays: sized to the roadmap, roots and path nodes visited, every visited
// non-root node has a parent, every unvisited node has none; the start .. meeting part of the
// path follows parent[] (those nodes are in the forward tree).
void expect_bfmt_tree(const PlanProblem& p, const PlanResult& r) {
  const size_t n = p.samples.size() + 2;
  ASSERT_EQ(r.parent.size(), n);
  ASSERT_EQ(r.owner.size(), n);
  EXPECT_EQ(r.owner[0], 0);
  EXPECT_EQ(r.parent[0], -1);
  EXPECT_NE(r.owner[n - 1], -1);
  for (size_t i = 1; i + 1 < n; ++i) {
    EXPECT_TRUE(r.owner[i] >= -1 && r.owner[i] <= 1);
    if (r.owner[i] == -1) {
      EXPECT_EQ(r.parent[i], -1) << i;
    } else {
      EXPECT_GE(r.parent[i], 0) << i;
    }
  }
  for (uint32_t v : r.path) EXPECT_NE(r.owner[v], -1);
  // The forward part: start .. the first node whose parent[] is not its predecessor.
  size_t k = 1;
  while (k < r.path.size() && r.owner[r.path[k]] == 0 && r.parent[r.path[k]] == static_cast<int32_t>(r.path[k - 1])) ++k;
  // After it, the path follows backward parents: a node only in the backward tree shows the
  // next path node as its parent.
  for (size_t j = k; j + 1 < r.path.size(); ++j) {
    if (r.owner[r.path[j]] == 1) {
      EXPECT_EQ(r.parent[r.path[j]], static_cast<int32_t>(r.path[j + 1])) << j;
    }
  }
}

void expect_same(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.waypoints, b.waypoints);
  EXPECT_EQ(a.path_cost, b.path_cost);
  EXPECT_EQ(a.parent, b.parent);
  EXPECT_EQ(a.owner, b.owner);
  EXPECT_EQ(a.cost_history, b.cost_history);
  EXPECT_EQ(a.counters.expansions, b.counters.expansions);
  EXPECT_EQ(a.counters.collision_checks, b.counters.collision_checks);
  EXPECT_EQ(a.counters.neighbour_queries, b.counters.neighbour_queries);
  EXPECT_EQ(a.counters.iterations, b.counters.iterations);
}

struct Named {
  const char* name;
  PlanProblem (*make)();
};
const Named kMaps[] = {{"free", free_square}, {"maze", maze}, {"city", city}};

template <class T>
void bfmt_matches_fmt(const char* precision) {
  for (const auto& m : kMaps) {
    SCOPED_TRACE(std::string(m.name) + " " + precision);
    const PlanProblem p = m.make();
    const PlanResult f = fmt<T>(p), b = bfmt<T>(p);
    expect_valid_path(p, f);
    expect_valid_path(p, b);
    expect_ids_join(p, b);
    expect_bfmt_tree(p, b);
    EXPECT_NEAR(b.path_cost, f.path_cost, 0.03 * f.path_cost);
    EXPECT_EQ(b.counters.rounds, b.counters.expansions);
    EXPECT_GT(b.counters.collision_checks, 0u);
    EXPECT_GT(b.counters.neighbour_queries, 0u);
    std::printf("[%s %s] straight %.4f  fmt %.4f (exp %llu, cc %llu)  bfmt %.4f (exp %llu, cc %llu)\n", m.name,
                precision, straight_line(p), f.path_cost, static_cast<unsigned long long>(f.counters.expansions),
                static_cast<unsigned long long>(f.counters.collision_checks), b.path_cost,
                static_cast<unsigned long long>(b.counters.expansions),
                static_cast<unsigned long long>(b.counters.collision_checks));
  }
}

TEST(Bfmt, MatchesFmtDouble) { bfmt_matches_fmt<double>("float64"); }
TEST(Bfmt, MatchesFmtFloat) { bfmt_matches_fmt<float>("float32"); }

TEST(Bfmt, Deterministic) {
  const PlanProblem p = maze();
  expect_same(bfmt<double>(p), bfmt<double>(p));
  expect_same(bfmt<float>(p), bfmt<float>(p));
}

TEST(Bfmt, UnreachableGoalFails) {
  // The goal is walled in: the backward tree exhausts its inside, no meeting.
  const PlanProblem p = make_problem(walled(30, 30, 40, 40), {2.5, 2.5}, {35.5, 35.5}, 800, 3);
  for (const PlanResult& r : {bfmt<double>(p), bfmt<float>(p)}) {
    EXPECT_FALSE(r.success);
    EXPECT_TRUE(r.path.empty());
    EXPECT_TRUE(r.waypoints.empty());
    EXPECT_GT(r.counters.expansions, 0u);
    // Nothing of the inside is in the forward tree, nothing of the outside in the backward one.
    for (size_t i = 0; i < r.owner.size(); ++i) {
      const double* q = i == 0 ? p.start.data() : i + 1 == r.owner.size() ? p.goal.data() : p.samples[i - 1];
      const bool inside = q[0] > 31 && q[0] < 40 && q[1] > 31 && q[1] < 40;
      if (r.owner[i] == 0) {
        EXPECT_FALSE(inside) << i;
      }
      if (r.owner[i] == 1) {
        EXPECT_TRUE(inside) << i;
      }
    }
  }
  EXPECT_FALSE(fmt<double>(p).success);
}

TEST(Bfmt, UnreachableFromWalledStartFails) {
  const PlanProblem p = make_problem(walled(5, 5, 15, 15), {10.5, 10.5}, {45.5, 44.5}, 800, 4);
  EXPECT_FALSE(bfmt<double>(p).success);
  EXPECT_FALSE(bfmt<float>(p).success);
}

template <class T>
void informed_improves(bool bidirectional, const char* precision) {
  PlannerOptions opt;
  opt.iterations = 4;
  opt.seed = 17;
  for (const auto& m : kMaps) {
    SCOPED_TRACE(std::string(m.name) + " " + precision + (bidirectional ? " iabfmt" : " iafmt"));
    const PlanProblem p = m.make();
    const PlanResult first = bidirectional ? bfmt<T>(p) : fmt<T>(p);
    const PlanResult f = fmt<T>(p);
    const PlanResult r = run_informed_anytime<T>(p, opt, bidirectional);
    expect_valid_path(p, r);
    EXPECT_EQ(r.planner, bidirectional ? "iabfmt" : "iafmt");
    ASSERT_FALSE(r.cost_history.empty());
    EXPECT_EQ(r.cost_history.size(), r.counters.iterations);
    EXPECT_LE(r.counters.iterations, static_cast<uint64_t>(opt.iterations) + 1);
    // Iteration 0 is the plain planner on the first batch.
    EXPECT_EQ(r.cost_history.front(), first.path_cost);
    for (size_t k = 1; k < r.cost_history.size(); ++k) EXPECT_LE(r.cost_history[k], r.cost_history[k - 1]) << k;
    EXPECT_EQ(r.path_cost, r.cost_history.back());
    EXPECT_LE(r.path_cost, f.path_cost);
    // The drawing arrays are iteration 0's trees over problem.samples.
    EXPECT_EQ(r.parent, first.parent);
    EXPECT_EQ(r.owner, first.owner);
    EXPECT_LE(r.path_cost, first.path_cost);
    EXPECT_GE(r.counters.expansions, first.counters.expansions);
    EXPECT_GE(r.counters.collision_checks, first.counters.collision_checks);
    EXPECT_GE(r.build_ms, 0.0);
    EXPECT_GT(r.search_ms, 0.0);
    std::printf("[%s %s %s] fmt %.4f  first %.4f  history", m.name, precision, bidirectional ? "iabfmt" : "iafmt",
                f.path_cost, first.path_cost);
    for (double c : r.cost_history) std::printf(" %.4f", c);
    std::printf("  (iterations %llu, exp %llu, cc %llu, build %.1f ms, search %.1f ms)\n",
                static_cast<unsigned long long>(r.counters.iterations),
                static_cast<unsigned long long>(r.counters.expansions),
                static_cast<unsigned long long>(r.counters.collision_checks), r.build_ms, r.search_ms);
  }
}

TEST(Iafmt, ImprovesOnFmtDouble) { informed_improves<double>(false, "float64"); }
TEST(Iafmt, ImprovesOnFmtFloat) { informed_improves<float>(false, "float32"); }
TEST(Iabfmt, ImprovesOnBfmtDouble) { informed_improves<double>(true, "float64"); }
TEST(Iabfmt, ImprovesOnBfmtFloat) { informed_improves<float>(true, "float32"); }

TEST(Iafmt, InformedBatchesShortenASparseFirstSolution) {
  // 300 samples on the free square give a visibly jagged first path; the informed batches
  // concentrate samples around it.
  const PlanProblem p = make_problem(GridMap(100, 100), {1.5, 1.5}, {98.5, 97.5}, 300, 2);
  PlannerOptions opt;
  opt.iterations = 4;
  for (bool bi : {false, true}) {
    const PlanResult r = run_informed_anytime<double>(p, opt, bi);
    ASSERT_TRUE(r.success);
    EXPECT_LT(r.cost_history.back(), r.cost_history.front());
    std::printf("[sparse free %s] history", bi ? "iabfmt" : "iafmt");
    for (double c : r.cost_history) std::printf(" %.4f", c);
    std::printf("  straight %.4f\n", straight_line(p));
  }
}

TEST(Iafmt, Deterministic) {
  const PlanProblem p = maze();
  PlannerOptions opt;
  opt.iterations = 3;
  opt.batch_samples = 1000;
  for (bool bi : {false, true}) {
    expect_same(run_informed_anytime<double>(p, opt, bi), run_informed_anytime<double>(p, opt, bi));
    expect_same(run_informed_anytime<float>(p, opt, bi), run_informed_anytime<float>(p, opt, bi));
  }
}

TEST(Iafmt, SeedChangesTheBatches) {
  const PlanProblem p = make_problem(GridMap(100, 100), {1.5, 1.5}, {98.5, 97.5}, 300, 2);
  PlannerOptions a, b;
  a.iterations = b.iterations = 2;
  a.seed = 1;
  b.seed = 2;
  const PlanResult ra = run_informed_anytime<double>(p, a, false), rb = run_informed_anytime<double>(p, b, false);
  EXPECT_EQ(ra.cost_history.front(), rb.cost_history.front());
  EXPECT_NE(ra.waypoints, rb.waypoints);
}

TEST(Iafmt, ZeroIterationsIsThePlainPlanner) {
  const PlanProblem p = maze();
  PlannerOptions opt;
  opt.iterations = 0;
  for (bool bi : {false, true}) {
    const PlanResult r = run_informed_anytime<double>(p, opt, bi);
    const PlanResult plain = bi ? bfmt<double>(p) : fmt<double>(p);
    EXPECT_EQ(r.counters.iterations, 1u);
    ASSERT_EQ(r.cost_history.size(), 1u);
    EXPECT_EQ(r.path, plain.path);
    EXPECT_EQ(r.path_cost, plain.path_cost);
    EXPECT_EQ(r.counters.expansions, plain.counters.expansions);
    EXPECT_EQ(r.counters.collision_checks, plain.counters.collision_checks);
  }
}

TEST(Iafmt, UnreachableGoalFails) {
  const PlanProblem p = make_problem(walled(30, 30, 40, 40), {2.5, 2.5}, {35.5, 35.5}, 800, 3);
  PlannerOptions opt;
  for (bool bi : {false, true}) {
    const PlanResult r = run_informed_anytime<double>(p, opt, bi);
    EXPECT_FALSE(r.success);
    EXPECT_TRUE(r.path.empty());
    EXPECT_TRUE(r.cost_history.empty());
    EXPECT_EQ(r.counters.iterations, 1u);
    EXPECT_FALSE(run_informed_anytime<float>(p, opt, bi).success);
  }
}

}  // namespace
}  // namespace arborist
