// `arborist plan --samples-in FILE --precision float64` against OMPL's FMT* on the same file:
// the samples (and the --start) are full-precision doubles, not float32 values, and the front
// end must plan on them exactly as given. The front end runs as a user runs it (its JSON is
// read back through the result schema); OMPL runs on the file's numbers through the bridge
// (ompl_fmt_bridge.hpp) with the same radius and edge checker. Same path (node ids) and the same cost to 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <vector>

#include "arborist/host/planners.hpp"
#include "arborist/workloads/result_schema.hpp"
#include "arborist/workloads/rng.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"
#include "ompl_fmt_bridge.hpp"

namespace arborist {
namespace {

// N valid points of the workload drawn as doubles (not rounded to float32).
SampleSet full_precision_samples(const StateValidator& v, size_t n, uint64_t seed) {
  const Space& s = v.space();
  SampleSet out;
  out.dims = s.dims;
  Rng rng(seed);
  std::vector<double> q(s.dims);
  while (out.size() < n) {
    for (int d = 0; d < s.dims; ++d) q[d] = rng.uniform(s.lo[d], s.hi[d]);
    if (v.valid(q.data())) out.coords.insert(out.coords.end(), q.begin(), q.end());
  }
  return out;
}

struct Case {
  std::string workload;
  size_t n;
  uint64_t seed;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.workload << " N=" << c.n << " seed=" << c.seed; }

class OmplFmtSampleFile : public ::testing::TestWithParam<Case> {};

TEST_P(OmplFmtSampleFile, Float64UsesTheFilesNumbersExactly) {
  const Case& c = GetParam();
  const Workload w = load_workload(c.workload, WorkloadOptions{});
  const std::string dir = ::testing::TempDir();
  const std::string tag = c.workload + "_" + std::to_string(c.seed);
  const std::string samples_path = dir + "fp_samples_" + tag + ".txt", json_path = dir + "fp_result_" + tag + ".json";

  const SampleSet drawn = full_precision_samples(*w.validator, c.n, c.seed);
  size_t not_float = 0;
  for (double x : drawn.coords) not_float += to_float_grid(x) != x ? 1 : 0;
  ASSERT_GT(not_float, drawn.coords.size() * 9 / 10) << "the samples would not test full precision";
  write_samples(samples_path, drawn, "full-precision samples");

  // A start a little off the workload's (float32) start: not a float32 either.
  std::vector<double> start = w.start;
  for (size_t d = 0; d < start.size(); ++d) start[d] += 1e-9 * static_cast<double>(d + 1);
  ASSERT_NE(to_float_grid(start[0]), start[0]);
  char start_text[96];
  std::snprintf(start_text, sizeof start_text, "%.17g,%.17g", start[0], start[1]);

  std::remove(json_path.c_str());
  const std::string cmd = std::string(ARBORIST_CLI) + " plan --workload " + c.workload +
                          " --planner fmt --precision float64 --edge-check discrete:0.25 --samples-in " + samples_path +
                          " --start " + start_text + " --json " + json_path + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const results::PlanRecord json = results::read_plan_file(json_path);
  ASSERT_TRUE(json.success) << "no path: the case compares no path";

  PlanProblem p;
  p.validator = w.validator;
  p.edge = EdgeMode::parse("discrete:0.25");
  p.start = start;
  p.goal = w.goal;
  p.samples = read_samples(samples_path, w.dims());  // the file's numbers, exactly
  ASSERT_EQ(p.samples.coords, drawn.coords) << "the sample file does not round-trip";
  p.radius = fmt_radius(w.dims(), p.samples.size(), w.free_volume);
  ASSERT_EQ(json.radius, p.radius);
  ASSERT_TRUE(omplbridge::NodeIds(p).unique());

  const omplbridge::OmplFmtResult om = omplbridge::run_ompl_fmt(p);
  ASSERT_EQ(om.radius_used, p.radius) << om.radius_method;
  ASSERT_TRUE(om.solved) << om.status;
  ASSERT_TRUE(om.path_mapped);
  ASSERT_TRUE(json.path_cost.has_value());
  const double cost = *json.path_cost;
  EXPECT_NEAR(cost, om.path_cost, 1e-9 * om.path_cost);
  EXPECT_EQ(std::vector<uint32_t>(json.path.begin(), json.path.end()), om.path);
  std::printf("[ompl-fmt-file] %s N=%zu seed=%llu cost arborist plan=%.17g OMPL=%.17g, path %zu nodes\n",
              c.workload.c_str(), c.n, static_cast<unsigned long long>(c.seed), cost, om.path_cost, om.path.size());
}

INSTANTIATE_TEST_SUITE_P(FullPrecision, OmplFmtSampleFile,
                         ::testing::Values(Case{"2d-city", 5000, 11}, Case{"2d-maze", 5000, 12}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string s = info.param.workload + "_seed" + std::to_string(info.param.seed);
                           for (char& ch : s)
                             if (ch == '-') ch = '_';
                           return s;
                         });

}  // namespace
}  // namespace arborist
