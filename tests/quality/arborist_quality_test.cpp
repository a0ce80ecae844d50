// Arborist's path quality against FMT* on the same samples: all five workloads at the
// paper's settings (N, beta, MAX_TREE), ten seeds each. Arborist may land slightly off FMT*
// either way (FMT*'s labels depend on the expansion order): never more than 0.5% above, and
// equal or lower on at least 95% of the runs. The naive-split ablation (Step 1 alone) must
// come out clearly worse. The distribution is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "support/problems.hpp"

using namespace arborist;

namespace {

struct Tally {
  int equal = 0, lower = 0, higher = 0, runs = 0;
  double worst = 0.0, sum_naive = 0.0, worst_naive = 0.0;
  int naive_runs = 0;
  double rounds_ratio_sum = 0.0;
};

Tally& total() {
  static Tally t;
  return t;
}

void ten_seeds(const std::string& workload) {
  Tally t;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    auto c = test::make_case(workload, seed);
    const PlanResult f = plan("fmt", c.problem, c.options);
    const PlanResult a = plan("arborist", c.problem, c.options);
    const PlanResult nv = plan("naive-split", c.problem, c.options);
    ASSERT_TRUE(f.success) << workload << " seed " << seed << ": FMT* found no path";
    ASSERT_TRUE(a.success) << workload << " seed " << seed << ": Arborist found no path";
    const double rel = (a.path_cost - f.path_cost) / f.path_cost;
    if (a.path_cost == f.path_cost) ++t.equal;
    else if (rel < 0) ++t.lower;
    else ++t.higher;
    t.worst = std::max(t.worst, rel);
    ++t.runs;
    t.rounds_ratio_sum += static_cast<double>(f.counters.expansions) / a.counters.rounds;
    if (nv.success) {
      const double rn = (nv.path_cost - f.path_cost) / f.path_cost;
      t.sum_naive += rn;
      t.worst_naive = std::max(t.worst_naive, rn);
      ++t.naive_runs;
    }
    std::printf("  %-8s seed %2llu  fmt %.6f  arborist %.6f (%+.4f%%, %llu rounds, %.2fx)  naive %s\n", workload.c_str(),
                static_cast<unsigned long long>(seed), f.path_cost, a.path_cost, 100 * rel,
                static_cast<unsigned long long>(a.counters.rounds),
                static_cast<double>(f.counters.expansions) / a.counters.rounds,
                nv.success ? std::to_string(100 * (nv.path_cost - f.path_cost) / f.path_cost).append("%").c_str() : "no path");
    EXPECT_LE(rel, 0.005) << workload << " seed " << seed << " is more than 0.5% above FMT*";
  }
  std::printf("%s: equal %d, lower %d, higher %d of %d; worst %+.4f%%; FMT* expansions / rounds %.2f; naive split mean %+.2f%% worst %+.2f%% (%d runs)\n",
              workload.c_str(), t.equal, t.lower, t.higher, t.runs, 100 * t.worst, t.rounds_ratio_sum / t.runs,
              t.naive_runs ? 100 * t.sum_naive / t.naive_runs : 0.0, 100 * t.worst_naive, t.naive_runs);
  Tally& all = total();
  all.equal += t.equal;
  all.lower += t.lower;
  all.higher += t.higher;
  all.runs += t.runs;
  all.worst = std::max(all.worst, t.worst);
  all.sum_naive += t.sum_naive;
  all.naive_runs += t.naive_runs;
  all.worst_naive = std::max(all.worst_naive, t.worst_naive);
}

}  // namespace

TEST(Quality, ArboristAgainstFmtOnFiveWorkloadsTenSeedsEach) {
  for (const char* w : {"2d-city", "2d-maze", "3d-drone", "5d-arm", "7d-arm"}) ten_seeds(w);
  const Tally& t = total();
  ASSERT_EQ(t.runs, 50);
  std::printf("all: equal %d, lower %d, higher %d of %d (%.1f%% equal or lower); worst %+.4f%%\n", t.equal, t.lower, t.higher,
              t.runs, 100.0 * (t.equal + t.lower) / t.runs, 100 * t.worst);
  std::printf("naive split: mean %+.2f%%, worst %+.2f%% over %d runs that found a path\n",
              t.naive_runs ? 100 * t.sum_naive / t.naive_runs : 0.0, 100 * t.worst_naive, t.naive_runs);
  EXPECT_GE(t.equal + t.lower, 0.95 * t.runs);
  EXPECT_LE(t.worst, 0.005);
  ASSERT_GT(t.naive_runs, 0);
  EXPECT_GT(t.sum_naive / t.naive_runs, 0.01) << "the naive split should be clearly worse than FMT* on average";
}
