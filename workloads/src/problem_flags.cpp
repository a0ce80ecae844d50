#include "arborist/workloads/problem_flags.hpp"

#include <chrono>
#include <new>
#include <utility>

#include "arborist/workloads/command_line.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist {

namespace po = boost::program_options;
using cli::given;
using cli::text;
using cli::to_int;
using cli::to_real;

namespace {

po::typed_value<std::string>* value(const char* name) { return po::value<std::string>()->value_name(name); }
po::typed_value<std::string>* value(const char* name, const char* def) {
  return po::value<std::string>()->value_name(name)->default_value(def);
}

// Runs `build`; running out of memory is bad input naming `what` (the input too large for the host).
template <typename F>
auto building(const std::string& what, F&& build) {
  try {
    return build();
  } catch (const std::bad_alloc&) {
    throw InputError(what, "out of memory (the input is too large for this host)");
  }
}

}  // namespace

void add_problem_options(po::options_description& desc) {
  desc.add_options()
      ("map", value("FILE"), "a real map (Moving AI .map, RTRBench .map/.txt, OctoMap .bt); default: the embedded "
                             "generator")
      ("cfgs", value("FILE"), "arm start/goal configurations (default: <map>_cfgs.txt)")
      ("scenario", value("K", "-1"), "scenario / test index in the .scen or cfgs file (-1: the workload's, see "
                                     "docs/workloads.md)")
      ("map-seed", value("N", "1"), "seed of the embedded map generator")
      ("seed", value("N", "1"), "sample seed")
      ("samples", value("N"), "number of samples, at most 100000000 (default: the workload's N)")
      ("samples-in", value("FILE"), "read the samples from FILE instead of drawing them")
      ("samples-out", value("FILE"), "write the samples used to FILE (%.17g, one per line)")
      ("radius", value("R"), "connection radius (default: r_n of Janson et al. 2015)")
      ("start", value("X,Y[,...]"), "start (default: the workload's)")
      ("goal", value("X,Y[,...]"), "goal (default: the workload's)")
      ("edge-check", value("MODE"), "traversal | discrete:RES (default: the workload's, traversal); ceil(r / RES), "
                                    "the states an edge of length r takes, must be at most 2^20");
}

void add_planner_options(po::options_description& desc, const PlannerChoices& c) {
  desc.add_options()
      ("planner", value("NAME", c.default_planner.c_str()), c.planners.c_str())
      ("max-trees", value("N"), ("MAX_TREE, the trees Arborist grows, " + c.max_trees + " (default: the workload's)")
                                    .c_str())
      ("beta", value("B"), "Arborist's split threshold factor (default: the workload's)")
      ("split", value("gap|histogram", "gap"), "Step 1 gap test or the Split Detector's histogram")
      ("histogram-bins", value("N", "256"), ("Split Detector bins per axis, " + c.histogram_bins).c_str())
      ("parents", value("own|all", "own"), "candidate parents from z's own tree or every tree")
      ("no-termination-check", po::bool_switch(), "ablation: stop when the goal is first reached")
      ("no-heuristic", po::bool_switch(), "ablation: the cross-tree check with h = 0")
      ("iterations", value("N", "4"), "informed-anytime batches after the first path (IAFMT*, IABFMT*)");
}

ProblemFlags read_problem_flags(const po::variables_map& vm) {
  ProblemFlags f;
  f.workload.map_path = text(vm, "map");
  f.workload.cfg_path = text(vm, "cfgs");
  f.workload.scenario = static_cast<int>(to_int("--scenario", text(vm, "scenario"), -1, 1 << 30));
  f.workload.map_seed = static_cast<uint64_t>(to_int("--map-seed", text(vm, "map-seed"), 0, 1LL << 62));
  f.seed = static_cast<uint64_t>(to_int("--seed", text(vm, "seed"), 0, 1LL << 62));
  f.samples_in = text(vm, "samples-in");
  f.samples_out = text(vm, "samples-out");
  if (given(vm, "samples")) {
    const long long n = to_int("--samples", text(vm, "samples"), 0, static_cast<long long>(kMaxSamples));
    if (n == 0 && f.samples_in.empty()) throw InputError("--samples 0", "N = 0: FMT* needs at least one sample");
    f.samples = static_cast<size_t>(n);
  }
  if (given(vm, "radius")) {
    f.radius_text = text(vm, "radius");
    f.radius = to_real("--radius", f.radius_text);
    if (!(f.radius > 0)) throw InputError("--radius " + f.radius_text, "must be positive");
  }
  f.start = text(vm, "start");
  f.goal = text(vm, "goal");
  f.edge_check = text(vm, "edge-check");
  if (given(vm, "edge-check")) EdgeMode::parse(f.edge_check);
  return f;
}

PlannerFlags read_planner_flags(const po::variables_map& vm) {
  PlannerFlags p;
  p.planner = text(vm, "planner");
  if (given(vm, "max-trees")) p.max_trees = static_cast<int>(to_int("--max-trees", text(vm, "max-trees"), 1, 1000));
  if (given(vm, "beta")) {
    p.beta = to_real("--beta", text(vm, "beta"));
    if (*p.beta < 0) throw InputError("--beta " + text(vm, "beta"), "must be non-negative");
  }
  const std::string split = text(vm, "split");
  if (split != "gap" && split != "histogram") throw InputError("--split " + split, "expected gap or histogram");
  p.split_histogram = split == "histogram";
  p.histogram_bins = static_cast<int>(to_int("--histogram-bins", text(vm, "histogram-bins"), 2, 1 << 20));
  const std::string parents = text(vm, "parents");
  if (parents != "own" && parents != "all") throw InputError("--parents " + parents, "expected own or all");
  p.parents_all_trees = parents == "all";
  p.termination_check = !vm["no-termination-check"].as<bool>();
  p.heuristic = !vm["no-heuristic"].as<bool>();
  p.iterations = static_cast<int>(to_int("--iterations", text(vm, "iterations"), 0, 1000));
  return p;
}

PlannerFlags PlannerFlags::with_defaults(const WorkloadSpec& spec) const {
  PlannerFlags p = *this;
  if (p.max_trees == 0) p.max_trees = spec.max_tree;
  if (!p.beta) p.beta = spec.beta;
  return p;
}

Problem resolve_problem(const std::string& name, const ProblemFlags& f, bool round) {
  Problem p;
  p.name = name;
  const std::string& map = f.workload.map_path;
  p.workload = building("the workload " + name + (map.empty() ? "" : " from " + map),
                        [&] { return load_workload(name, f.workload); });
  const Workload& w = p.workload;
  const int D = w.dims();
  p.edge = f.edge_check.empty() ? w.edge : EdgeMode::parse(f.edge_check);
  // Points given by the user: exactly as given, or rounded to float32 (and the rounding counted).
  // The workload's own start and goal are float32 values already.
  auto user_point = [&](const std::string& flag, const std::string& given_text, bool& was_rounded) {
    const std::vector<double> given_point = parse_point(flag, given_text, D);
    const std::vector<double> q = checked_point(*w.validator, given_point, flag, round);
    was_rounded = q != given_point;
    return q;
  };
  p.start = f.start.empty() ? w.start : user_point("--start", f.start, p.rounded_start);
  p.goal = f.goal.empty() ? w.goal : user_point("--goal", f.goal, p.rounded_goal);

  const auto t0 = std::chrono::steady_clock::now();
  if (!f.samples_in.empty()) {
    const std::string& path = f.samples_in;
    p.samples = building("the samples of " + path, [&] { return read_samples(path, D); });
    for (size_t i = 0; i < p.samples.size(); ++i) {
      bool changed = false;
      for (int d = 0; d < D && round; ++d) {
        double& c = p.samples.coords[i * D + d];
        changed = changed || to_float_grid(c) != c;
        c = to_float_grid(c);
      }
      p.rounded_samples += changed ? 1 : 0;
      if (!w.validator->valid(p.samples[i]))
        throw InputError(path, "sample " + std::to_string(i + 1) + " lies outside the map or in an obstacle");
    }
  } else {
    const size_t n = f.samples ? f.samples : w.spec.samples;
    p.samples = building("--samples " + std::to_string(n), [&] { return sample_free(*w.validator, n, f.seed); });
  }
  p.sampling_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  p.radius = f.radius > 0 ? f.radius : fmt_radius(D, p.samples.size(), w.free_volume);
  if (!(p.radius > 0))
    throw InputError("--samples " + std::to_string(p.samples.size()),
                     "the connection radius r_n is 0 for fewer than 2 samples: use at least 2");
  // Every edge is at most r long: a step resolution must keep ceil(r / res) within the bound.
  if (const std::string e = edge_mode_error(*w.validator, p.edge, p.radius); !e.empty())
    throw InputError("--edge-check " + (f.edge_check.empty() ? w.edge.str() : f.edge_check),
                     e + " (--radius " + (f.radius_text.empty() ? "default, r_n" : f.radius_text) +
                         "): use a coarser --edge-check resolution or a smaller --radius");
  return p;
}

std::string samples_out_text(const std::string& workload, const SampleSet& samples, uint64_t seed) {
  return samples_text(samples, "arborist samples: workload " + workload + ", dims " + std::to_string(samples.dims) +
                                   ", seed " + std::to_string(seed));
}

std::string rounding_summary(const Problem& p) {
  return std::to_string(p.rounded_samples) + " samples" + (p.rounded_start ? ", the start" : "") +
         (p.rounded_goal ? ", the goal" : "");
}

bool rounded_any(const Problem& p) { return p.rounded_samples || p.rounded_start || p.rounded_goal; }

}  // namespace arborist
