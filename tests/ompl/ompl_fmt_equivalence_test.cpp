// Our FMT* against OMPL's ompl::geometric::FMT on the embedded 2d-city and 2d-maze workloads:
// the same samples, radius and edge checker must give the same path (cost to 1e-9 relative,
// vertex sequence), the same tree, the same expansions and the same collision checks. See
// fmt_equivalence.hpp and ompl_fmt_bridge.hpp.
#include <gtest/gtest.h>

#include <cctype>
#include <map>
#include <ostream>
#include <string>

#include "fmt_equivalence.hpp"

namespace arborist {
namespace {

const Workload& generated(const std::string& name) {
  static std::map<std::string, Workload> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, load_workload(name, WorkloadOptions{})).first;
  return it->second;
}

struct Case {
  std::string workload;
  size_t n;
  uint64_t seed;
  std::string edge;
  bool must_solve = true;
  bool radius_hook = false;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.workload << " N=" << c.n << " seed=" << c.seed << " " << c.edge; }

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  std::string s = c.workload + "_N" + std::to_string(c.n) + "_seed" + std::to_string(c.seed) + "_" + c.edge +
                  (c.radius_hook ? "_hook" : "");
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class OmplFmtEquivalence : public ::testing::TestWithParam<Case> {};

TEST_P(OmplFmtEquivalence, SamePathTreeAndChecks) {
  const Case& c = GetParam();
  omplbridge::check_fmt_equivalence(c.workload, generated(c.workload), c.n, c.seed, c.edge, c.must_solve,
                                    c.radius_hook);
}

// N = 5000, three seeds each, discrete edge checks at 1/4 cell.
INSTANTIATE_TEST_SUITE_P(Discrete, OmplFmtEquivalence,
                         ::testing::Values(Case{"2d-city", 5000, 1, "discrete:0.25"},
                                           Case{"2d-city", 5000, 2, "discrete:0.25"},
                                           Case{"2d-city", 5000, 3, "discrete:0.25"},
                                           Case{"2d-maze", 5000, 1, "discrete:0.25"},
                                           Case{"2d-maze", 5000, 2, "discrete:0.25"},
                                           Case{"2d-maze", 5000, 3, "discrete:0.25"}),
                         case_name);

// The paper's N, the exact traversal checker, and OMPL's radius set through the fallback hook.
INSTANTIATE_TEST_SUITE_P(More, OmplFmtEquivalence,
                         ::testing::Values(Case{"2d-city", 20000, 4, "discrete:0.25"},
                                           Case{"2d-maze", 20000, 4, "discrete:0.25"},
                                           Case{"2d-city", 5000, 5, "traversal"},
                                           Case{"2d-maze", 5000, 5, "traversal"},
                                           Case{"2d-city", 5000, 1, "discrete:0.25", true, true}),
                         case_name);

}  // namespace
}  // namespace arborist
