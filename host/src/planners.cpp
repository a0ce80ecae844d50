#include "arborist/host/planners.hpp"

#include <chrono>

#include "arborist/host/arborist_planner.hpp"
#include "arborist/host/bfmt.hpp"
#include "arborist/host/fmt.hpp"
#include "arborist/host/iafmt.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist {

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = {"fmt",   "arborist", "naive-split",
                                                 "bfmt",  "iafmt",    "iabfmt", "arborist-exact"};
  return names;
}

PlannerOptions options_for(const std::string& planner, PlannerOptions o) {
  if (planner == "naive-split") {
    o.overriding = false;
    o.termination_check = false;
  }
  return o;
}

namespace {
template <class T>
PlanResult plan_in(const std::string& name, const PlanProblem& p, const PlannerOptions& opt) {
  if (name == "iafmt" || name == "iabfmt") return run_informed_anytime<T>(p, opt, name == "iabfmt");
  Roadmap<T> rm(p, opt.bucket_size);
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  // arborist-exact: FMT*'s expansions in FMT*'s order (the chip speculates them on several Tree
  // Units and commits them through its reorder buffers: docs/accel/lpe.md), so FMT*'s result.
  if (name == "fmt" || name == "arborist-exact") r = run_fmt(rm, opt);
  else if (name == "bfmt") r = run_bfmt(rm, opt);
  else r = run_arborist(rm, options_for(name, opt));
  r.search_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.build_ms = rm.build_ms();
  r.planner = name;
  return r;
}
}  // namespace

PlanResult plan(const std::string& planner, const PlanProblem& p, const PlannerOptions& opt) {
  bool known = false;
  for (const auto& n : planner_names()) known = known || n == planner;
  if (!known) throw InputError("--planner " + planner, "unknown planner (fmt, arborist, naive-split, bfmt, iafmt, iabfmt, arborist-exact)");
  if (!p.validator) throw InputError("problem", "no workload");
  if (p.samples.size() == 0) throw InputError("samples", "N = 0: FMT* needs at least one sample");
  if (!(p.radius > 0.0)) throw InputError("--radius", "the connection radius must be positive");
  if (opt.threads < 1) throw InputError("--threads", "must be at least 1");
  if (!(opt.beta >= 0.0)) throw InputError("--beta", "must be non-negative");
  if (opt.max_trees < 1) throw InputError("--max-trees", "must be at least 1");
  return opt.precision == Precision::Float64 ? plan_in<double>(planner, p, opt) : plan_in<float>(planner, p, opt);
}

}  // namespace arborist
