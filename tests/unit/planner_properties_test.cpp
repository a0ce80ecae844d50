// Properties of the golden planners that hold on every workload: Arborist with one tree is
// FMT*, every path is collision-free under a finer re-check and joins start to goal, the
// multi-threaded Arborist equals the single-threaded one, runs are deterministic, and an
// unreachable goal is a "no path" result.
#include <gtest/gtest.h>

#include "arborist/host/planners.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "support/problems.hpp"

using namespace arborist;
using arborist::test::make_case;

namespace {

void expect_valid_path(const test::Case& c, const PlanResult& r) {
  ASSERT_TRUE(r.success) << r.planner;
  ASSERT_GE(r.waypoints.size(), 2u);
  EXPECT_EQ(r.path.front(), 0u);
  if (r.path_iteration == 0) {
    EXPECT_EQ(r.path.back(), c.problem.samples.size() + 1);
  }
  EXPECT_EQ(r.waypoints.front(), c.problem.start);
  EXPECT_EQ(r.waypoints.back(), c.problem.goal);
  EdgeMode fine;
  fine.kind = EdgeMode::Kind::Discrete;
  fine.resolution = c.workload.validator->fine_resolution();
  double length = 0.0;
  Metric<double> m(c.workload.validator->space());
  for (size_t k = 1; k < r.waypoints.size(); ++k) {
    EXPECT_TRUE(c.workload.validator->edge_valid(r.waypoints[k - 1].data(), r.waypoints[k].data(), fine))
        << r.planner << ": edge " << k << " collides under the fine re-check";
    const double d = m.dist(r.waypoints[k - 1].data(), r.waypoints[k].data());
    EXPECT_LE(d, c.problem.radius * (1 + 1e-6)) << "edge longer than the radius";
    length += d;
  }
  EXPECT_NEAR(length, r.path_cost, 1e-3 * r.path_cost);
}

void expect_same(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.path_cost, b.path_cost);
  EXPECT_EQ(a.counters.expansions, b.counters.expansions);
  EXPECT_EQ(a.counters.rounds, b.counters.rounds);
  EXPECT_EQ(a.counters.collision_checks, b.counters.collision_checks);
  EXPECT_EQ(a.counters.neighbour_queries, b.counters.neighbour_queries);
  EXPECT_EQ(a.counters.splits, b.counters.splits);
  EXPECT_EQ(a.counters.overrides, b.counters.overrides);
  EXPECT_EQ(a.counters.hibernations, b.counters.hibernations);
  EXPECT_EQ(a.counters.reactivations, b.counters.reactivations);
  EXPECT_EQ(a.counters.trees_pruned, b.counters.trees_pruned);
  EXPECT_EQ(a.parent, b.parent);
  EXPECT_EQ(a.owner, b.owner);
}

class EveryWorkload : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryWorkload, ArboristWithOneTreeIsFmt) {
  for (Precision p : {Precision::Float64, Precision::Float32}) {
    auto c = make_case(GetParam(), 3, 4000);
    c.options.precision = p;
    c.options.max_trees = 1;
    const PlanResult f = plan("fmt", c.problem, c.options);
    const PlanResult a = plan("arborist", c.problem, c.options);
    EXPECT_EQ(f.success, a.success);
    EXPECT_EQ(f.path, a.path);
    EXPECT_EQ(f.path_cost, a.path_cost);
    EXPECT_EQ(f.counters.expansions, a.counters.expansions);
    EXPECT_EQ(f.counters.collision_checks, a.counters.collision_checks);
    EXPECT_EQ(f.parent, a.parent);
  }
}

TEST_P(EveryWorkload, ArboristExactIsFmt) {
  // The exact mode's golden twin: FMT*'s expansions in FMT*'s order, whatever MAX_TREE.
  for (Precision p : {Precision::Float64, Precision::Float32}) {
    auto c = make_case(GetParam(), 5, 3000);
    c.options.precision = p;
    c.options.max_trees = 8;
    const PlanResult f = plan("fmt", c.problem, c.options);
    const PlanResult e = plan("arborist-exact", c.problem, c.options);
    EXPECT_EQ(e.planner, "arborist-exact");
    EXPECT_EQ(f.success, e.success);
    EXPECT_EQ(f.path, e.path);
    EXPECT_EQ(f.path_cost, e.path_cost);
    EXPECT_EQ(f.counters.expansions, e.counters.expansions);
    EXPECT_EQ(f.parent, e.parent);
  }
}

TEST_P(EveryWorkload, PathsAreCollisionFreeAndJoinStartToGoal) {
  auto c = make_case(GetParam(), 5, 4000);
  for (const std::string planner : {"fmt", "arborist", "naive-split", "bfmt", "iafmt", "iabfmt"}) {
    for (Precision p : {Precision::Float64, Precision::Float32}) {
      c.options.precision = p;
      c.options.iterations = 2;
      const PlanResult r = plan(planner, c.problem, c.options);
      expect_valid_path(c, r);
    }
  }
}

TEST_P(EveryWorkload, MultiThreadedArboristEqualsSingleThreaded) {
  auto c = make_case(GetParam(), 7, 4000);
  c.options.threads = 1;
  const PlanResult one = plan("arborist", c.problem, c.options);
  for (int t : {2, 4}) {
    c.options.threads = t;
    expect_same(one, plan("arborist", c.problem, c.options));
  }
}

TEST_P(EveryWorkload, SameInputsSameResult) {
  auto c1 = make_case(GetParam(), 11, 3000);
  auto c2 = make_case(GetParam(), 11, 3000);
  EXPECT_EQ(c1.problem.samples.coords, c2.problem.samples.coords);
  expect_same(plan("arborist", c1.problem, c1.options), plan("arborist", c2.problem, c2.options));
}

INSTANTIATE_TEST_SUITE_P(Workloads, EveryWorkload,
                         ::testing::Values("2d-city", "2d-maze", "3d-drone", "5d-arm", "7d-arm"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

TEST(Planners, UnreachableGoalIsNoPathNotAnError) {
  auto c = make_case("2d-city", 1, 3000);
  // Wall the goal in: a map whose goal cell is free but enclosed.
  GridMap m = dynamic_cast<const GridValidator&>(*c.workload.validator).map();
  const long gx = static_cast<long>(c.problem.goal[0]), gy = static_cast<long>(c.problem.goal[1]);
  for (long y = gy - 3; y <= gy + 3; ++y)
    for (long x = gx - 3; x <= gx + 3; ++x)
      if (std::max(std::labs(x - gx), std::labs(y - gy)) == 3) m.set(x, y, true);
  c.problem.validator = std::make_shared<GridValidator>(m);
  c.problem.samples = sample_free(*c.problem.validator, 3000, 1);
  for (const std::string planner : {"fmt", "arborist", "naive-split", "bfmt", "iafmt", "iabfmt"}) {
    const PlanResult r = plan(planner, c.problem, c.options);
    EXPECT_FALSE(r.success) << planner;
    EXPECT_TRUE(r.path.empty()) << planner;
  }
}

TEST(Planners, RejectsBadInput) {
  auto c = make_case("2d-city", 1, 100);
  EXPECT_THROW(plan("nope", c.problem, c.options), InputError);
  auto bad = c;
  bad.problem.samples.coords.clear();
  EXPECT_THROW(plan("fmt", bad.problem, bad.options), InputError);
  bad = c;
  bad.options.beta = -1.0;
  EXPECT_THROW(plan("arborist", bad.problem, bad.options), InputError);
  bad = c;
  bad.problem.radius = 0.0;
  EXPECT_THROW(plan("fmt", bad.problem, bad.options), InputError);
}

}  // namespace
