// Our FMT* against OMPL's FMT* on the real Moving AI maps (Boston_0_1024 for 2d-city,
// maze512-32-9 for 2d-maze, each with the last scenario of its .scen file), read from
// $ARBORIST_WORKLOAD_DATA. Skips when the folder or a map is missing. See fmt_equivalence.hpp
// for what is compared.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>

#include "fmt_equivalence.hpp"

namespace arborist {
namespace {

const std::map<std::string, std::string>& maps() {
  static const std::map<std::string, std::string> m = {{"2d-city", "boston_city/Boston_0_1024.map"},
                                                       {"2d-maze", "maze512/maze512-32-9.map"}};
  return m;
}

std::string map_path(const std::string& workload) {
  const char* dir = std::getenv("ARBORIST_WORKLOAD_DATA");
  if (!dir || !*dir) return {};
  const std::filesystem::path p = std::filesystem::path(dir) / maps().at(workload);
  return std::filesystem::exists(p) ? p.string() : std::string();
}

const Workload& real(const std::string& name, const std::string& path) {
  static std::map<std::string, Workload> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    WorkloadOptions o;
    o.map_path = path;
    it = cache.emplace(name, load_workload(name, o)).first;
  }
  return it->second;
}

struct Case {
  std::string workload;
  size_t n;
  uint64_t seed;
  std::string edge;
  bool must_solve = true;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.workload << " N=" << c.n << " seed=" << c.seed << " " << c.edge; }

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  std::string s = c.workload + "_N" + std::to_string(c.n) + "_seed" + std::to_string(c.seed) + "_" + c.edge;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

class OmplFmtRealData : public ::testing::TestWithParam<Case> {};

TEST_P(OmplFmtRealData, SamePathTreeAndChecks) {
  const Case& c = GetParam();
  const std::string path = map_path(c.workload);
  // Registered only where the build found the data: a missing map is a failure.
  ASSERT_FALSE(path.empty()) << "ARBORIST_WORKLOAD_DATA unset or " << maps().at(c.workload) << " missing";
  const Workload& w = real(c.workload, path);
  omplbridge::check_fmt_equivalence(c.workload + " " + std::filesystem::path(path).filename().string(), w, c.n, c.seed,
                                    c.edge, c.must_solve);
}

// Three seeds each. maze512-32-9's last scenario needs more samples than the generated maze:
// at N = 5000 seeds 1 and 2 find no path (for both planners), at N = 8000 seeds 1-6 all do.
INSTANTIATE_TEST_SUITE_P(Discrete, OmplFmtRealData,
                         ::testing::Values(Case{"2d-city", 5000, 1, "discrete:0.25"},
                                           Case{"2d-city", 5000, 2, "discrete:0.25"},
                                           Case{"2d-city", 5000, 3, "discrete:0.25"},
                                           Case{"2d-maze", 8000, 1, "discrete:0.25"},
                                           Case{"2d-maze", 8000, 2, "discrete:0.25"},
                                           Case{"2d-maze", 8000, 3, "discrete:0.25"}),
                         case_name);

// The paper's N, the exact traversal checker, and a case without a path (same partial tree).
INSTANTIATE_TEST_SUITE_P(More, OmplFmtRealData,
                         ::testing::Values(Case{"2d-city", 20000, 4, "discrete:0.25"},
                                           Case{"2d-maze", 20000, 4, "discrete:0.25"},
                                           Case{"2d-city", 5000, 5, "traversal"},
                                           Case{"2d-maze", 8000, 5, "traversal"},
                                           Case{"2d-maze", 5000, 1, "discrete:0.25", false}),
                         case_name);

}  // namespace
}  // namespace arborist
