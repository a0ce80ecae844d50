// The 2D workloads on the real Moving AI maps (registered only where the data is): the
// loaders read the known facts of the files, and Arborist's cost stays within the bound
// against FMT* on the same samples.
#include <gtest/gtest.h>

#include "arborist/workloads/movingai.hpp"
#include "support/problems.hpp"

using namespace arborist;

TEST(RealData, BostonMapFacts) {
  const std::string dir = test::data_dir();
  ASSERT_FALSE(dir.empty()) << "ARBORIST_WORKLOAD_DATA is not set";
  const GridMap m = load_movingai_map(dir + "/boston_city/Boston_0_1024.map");
  EXPECT_EQ(m.width, 1024);
  EXPECT_EQ(m.height, 1024);
  EXPECT_EQ(m.free_cells(), 796896u);
  const auto scen = load_movingai_scen(dir + "/boston_city/Boston_0_1024.map.scen");
  EXPECT_GT(scen.size(), 1000u);
}

TEST(RealData, MazeMapFacts) {
  const GridMap m = load_movingai_map(test::data_dir() + "/maze512/maze512-32-9.map");
  EXPECT_EQ(m.width, 512);
  EXPECT_EQ(m.height, 512);
  EXPECT_TRUE(m.is_blocked(0, 0));
  EXPECT_FALSE(m.is_blocked(1, 1));
}

class RealMap : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(RealMap, ArboristAgainstFmtOnThreeSeeds) {
  const auto [workload, file] = GetParam();
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    auto c = test::make_case(workload, seed, 0, test::data_dir() + "/" + file);
    const PlanResult f = plan("fmt", c.problem, c.options);
    const PlanResult a = plan("arborist", c.problem, c.options);
    ASSERT_TRUE(f.success) << workload << " seed " << seed;
    ASSERT_TRUE(a.success) << workload << " seed " << seed;
    const double rel = (a.path_cost - f.path_cost) / f.path_cost;
    std::printf("%s seed %llu: fmt %.6f arborist %.6f (%+.4f%%), FMT* expansions / rounds %.2f\n", file,
                static_cast<unsigned long long>(seed), f.path_cost, a.path_cost, 100 * rel,
                static_cast<double>(f.counters.expansions) / a.counters.rounds);
    EXPECT_LE(rel, 0.005);
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, RealMap,
                         ::testing::Values(std::make_pair("2d-city", "boston_city/Boston_0_1024.map"),
                                           std::make_pair("2d-maze", "maze512/maze512-32-9.map")),
                         [](const auto& info) { return std::string(info.param.first[3] == 'c' ? "boston" : "maze512_32_9"); });

// The worst case found (seeds 1-70 on maze512-32-9): seed 39, where Arborist lands 0.0116%
// above FMT*. A node on the path is claimed by a tree before the parent FMT*'s order would
// give it is open; overriding only replaces a label by a strictly lower one, so the slightly
// higher label stays (docs/planners.md). Kept as a regression: it must stay within 0.5%.
TEST(RealDataRegression, WorstCaseMaze512Seed39) {
  auto c = test::make_case("2d-maze", 39, 0, test::data_dir() + "/maze512/maze512-32-9.map");
  const PlanResult f = plan("fmt", c.problem, c.options);
  const PlanResult a = plan("arborist", c.problem, c.options);
  ASSERT_TRUE(f.success);
  ASSERT_TRUE(a.success);
  const double rel = (a.path_cost - f.path_cost) / f.path_cost;
  std::printf("maze512-32-9 seed 39: fmt %.9f arborist %.9f (%+.4f%%)\n", f.path_cost, a.path_cost, 100 * rel);
  EXPECT_GT(rel, 0.0) << "the known higher case changed: re-run the seed sweep and update docs/planners.md";
  EXPECT_LE(rel, 0.005);
}
