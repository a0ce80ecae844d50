// `arborist`: the golden planners' front end.
//   arborist plan --workload 2d-city --planner arborist --seed 1 [...]
//   arborist workloads
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <new>
#include <string>
#include <vector>

#include "arborist/host/output_file.hpp"
#include "arborist/host/plan_svg.hpp"
#include "arborist/host/planners.hpp"
#include "arborist/host/result_json.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

using namespace arborist;

namespace {

const char* kUsage = R"(usage:
  arborist plan [options]      plan one query with a golden planner
  arborist workloads           list the workloads and their evaluation settings
  arborist --help | --version  this text | the version (also after plan)

plan options:
  --workload NAME              2d-city | 2d-maze | 3d-drone | 5d-arm | 7d-arm (default 2d-city)
  --planner NAME               fmt | arborist | naive-split | bfmt | iafmt | iabfmt (default arborist)
  --seed N                     sample seed (default 1)
  --samples N                  number of samples, at most 100000000 (default: the workload's N)
  --map FILE                   a real map (Moving AI .map, RTRBench .map/.txt, OctoMap .bt)
  --cfgs FILE                  arm start/goal configurations (default: <map>_cfgs.txt)
  --scenario K                 scenario / test index in the .scen or cfgs file
  --map-seed N                 seed of the embedded map generator (default 1)
  --samples-in FILE            read the samples from FILE instead of drawing them
  --samples-out FILE           write the samples used to FILE (%.17g, one per line)
  --radius R                   connection radius (default: r_n of Janson et al. 2015)
  --start X,Y[,...]            start (default: the workload's)
  --goal X,Y[,...]             goal (default: the workload's)
  --edge-check MODE            traversal | discrete:RES (default traversal); ceil(r / RES), the states
                               an edge of length r takes, must be at most 2^20
  --precision P                float64 | float32 (default float64)
  --threads N                  threads of the CPU Arborist (default 1)
  --beta B                     split threshold factor (default: the workload's)
  --max-trees N                MAX_TREE (default: the workload's)
  --split gap|histogram        Step 1 gap test or Split Detector histogram (default gap)
  --histogram-bins N           Split Detector bins per axis (default 256)
  --parents own|all            candidate parents from z's own tree (default) or every tree
  --no-termination-check       ablation: stop when the goal is first reached
  --no-heuristic               ablation: cross-tree check with h = 0
  --iterations N               informed-anytime batches after the first path (default 4)
  --bucket-size N              KD-tree bucket size (default 32)
  --compare-fmt                also run FMT* on the same samples and print both costs
  --json FILE                  write the result as JSON
  --svg FILE                   draw the map, the trees and the path
)";

// What the run is building, for an out-of-memory message that names the input.
std::string g_building = "the command line";

struct Args {
  std::map<std::string, std::string> values;
  std::map<std::string, bool> flags;
};

const std::vector<std::string> kValueOptions = {
    "--workload", "--planner", "--seed", "--samples", "--map", "--cfgs", "--scenario", "--map-seed", "--samples-in",
    "--samples-out", "--radius", "--start", "--goal", "--edge-check", "--precision", "--threads", "--beta",
    "--max-trees", "--split", "--histogram-bins", "--parents", "--iterations", "--bucket-size", "--json", "--svg"};
const std::vector<std::string> kFlagOptions = {"--compare-fmt", "--no-termination-check", "--no-heuristic"};

Args parse(int argc, char** argv, int first) {
  Args a;
  for (int i = first; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--help" || k == "-h" || k == "--version") {
      a.flags[k == "-h" ? "--help" : k] = true;
      continue;
    }
    bool known = false;
    for (const auto& f : kFlagOptions)
      if (k == f) {
        a.flags[k] = known = true;
      }
    if (known) continue;
    for (const auto& v : kValueOptions)
      if (k == v) known = true;
    if (!known) throw InputError(k, "unknown option (see arborist --help)");
    if (i + 1 >= argc) throw InputError(k, "needs a value");
    a.values[k] = argv[++i];
  }
  return a;
}

long long to_int(const std::string& flag, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') throw InputError(flag + " " + text, "not an integer");
  if (v < lo || v > hi) throw InputError(flag + " " + text, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

double to_real(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw InputError(flag + " " + text, "not a finite number");
  return v;
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int print_version() {
  std::printf("arborist %s\n", ARBORIST_VERSION);
  return 0;
}

int cmd_workloads() {
  std::printf("%-9s %4s %6s %5s %8s %3s  %s\n", "name", "dims", "N", "beta", "MAX_TREE", "L", "description");
  for (const auto& s : workload_specs())
    std::printf("%-9s %4d %6zu %5.2f %8d %3d  %s\n", s.name.c_str(), s.dims, s.samples, s.beta, s.max_tree, s.lookahead,
                s.summary.c_str());
  return 0;
}

int cmd_plan(const Args& a) {
  auto get = [&](const std::string& k, const std::string& def) {
    auto it = a.values.find(k);
    return it == a.values.end() ? def : it->second;
  };
  auto has = [&](const std::string& k) { return a.values.count(k) > 0; };

  // Every option first, then every output path, then the work: a refused run leaves nothing.
  const std::string name = get("--workload", "2d-city");
  const WorkloadSpec& spec = find_workload_spec(name);
  const std::string planner = get("--planner", "arborist");
  bool planner_known = false;
  for (const auto& p : planner_names()) planner_known = planner_known || p == planner;
  if (!planner_known) throw InputError("--planner " + planner, "unknown planner (fmt, arborist, naive-split, bfmt, iafmt, iabfmt)");
  const uint64_t seed = static_cast<uint64_t>(to_int("--seed", get("--seed", "1"), 0, (1LL << 62)));

  WorkloadOptions wo;
  wo.map_path = get("--map", "");
  wo.cfg_path = get("--cfgs", "");
  wo.scenario = static_cast<int>(to_int("--scenario", get("--scenario", "-1"), -1, 1 << 30));
  wo.map_seed = static_cast<uint64_t>(to_int("--map-seed", get("--map-seed", "1"), 0, (1LL << 62)));
  long long n_samples = 0;
  if (!has("--samples-in")) {
    const long long max = static_cast<long long>(kMaxSamples);
    n_samples = to_int("--samples", get("--samples", std::to_string(spec.samples)), 0, max);
    if (n_samples == 0) throw InputError("--samples 0", "N = 0: FMT* needs at least one sample");
  }
  const double radius_given = has("--radius") ? to_real("--radius", get("--radius", "")) : 0.0;
  if (has("--radius") && !(radius_given > 0)) throw InputError("--radius " + get("--radius", ""), "must be positive");
  if (has("--edge-check")) EdgeMode::parse(get("--edge-check", ""));

  PlannerOptions opt;
  opt.precision = parse_precision(get("--precision", "float64"));
  opt.threads = static_cast<int>(to_int("--threads", get("--threads", "1"), 1, 256));
  opt.beta = to_real("--beta", get("--beta", std::to_string(spec.beta)));
  if (opt.beta < 0) throw InputError("--beta " + get("--beta", ""), "must be non-negative");
  opt.max_trees = static_cast<int>(to_int("--max-trees", get("--max-trees", std::to_string(spec.max_tree)), 1, 1000));
  const std::string split = get("--split", "gap");
  if (split != "gap" && split != "histogram") throw InputError("--split " + split, "expected gap or histogram");
  opt.split = split == "gap" ? SplitMethod::Gap : SplitMethod::Histogram;
  opt.histogram_bins = static_cast<int>(to_int("--histogram-bins", get("--histogram-bins", "256"), 2, 1 << 20));
  const std::string parents = get("--parents", "own");
  if (parents != "own" && parents != "all") throw InputError("--parents " + parents, "expected own or all");
  opt.parents = parents == "own" ? ParentSource::OwnTree : ParentSource::AllTrees;
  opt.termination_check = !a.flags.count("--no-termination-check");
  opt.heuristic = !a.flags.count("--no-heuristic");
  opt.iterations = static_cast<int>(to_int("--iterations", get("--iterations", "4"), 0, 1000));
  opt.bucket_size = static_cast<uint32_t>(to_int("--bucket-size", get("--bucket-size", "32"), 1, 1 << 20));
  opt.seed = seed;

  // Outputs: each is written to a temporary file beside it and renamed once everything worked.
  OutputFile samples_out, json_out, svg_out;
  if (has("--samples-out")) samples_out = OutputFile("--samples-out", get("--samples-out", ""));
  if (has("--json")) json_out = OutputFile("--json", get("--json", ""));
  if (has("--svg")) svg_out = OutputFile("--svg", get("--svg", ""));

  g_building = "the workload " + name + (wo.map_path.empty() ? "" : " from " + wo.map_path);
  const Workload w = load_workload(name, wo);
  const int D = w.dims();

  PlanProblem prob;
  prob.validator = w.validator;
  prob.edge = EdgeMode::parse(get("--edge-check", w.edge.str()));
  // Points given by the user: exactly as given in float64; rounded to float32 in float32 (the
  // planner's format), and the rounding is reported. (The workload's own start and goal are
  // float32 values already.)
  const bool round = opt.precision == Precision::Float32;
  Rounding rounded;
  auto user_point = [&](const std::string& flag, bool& was_rounded) {
    const std::vector<double> given = parse_point(flag, get(flag, ""), D);
    const std::vector<double> p = checked_point(*w.validator, given, flag, round);
    was_rounded = p != given;
    return p;
  };
  prob.start = has("--start") ? user_point("--start", rounded.start) : w.start;
  prob.goal = has("--goal") ? user_point("--goal", rounded.goal) : w.goal;

  const auto t_sample = std::chrono::steady_clock::now();
  if (has("--samples-in")) {
    const std::string path = get("--samples-in", "");
    g_building = "the samples of " + path;
    prob.samples = read_samples(path, D);
    for (size_t i = 0; i < prob.samples.size(); ++i) {
      bool changed = false;
      for (int d = 0; d < D && round; ++d) {
        double& c = prob.samples.coords[i * D + d];
        changed = changed || to_float_grid(c) != c;
        c = to_float_grid(c);
      }
      rounded.samples += changed ? 1 : 0;
      if (!w.validator->valid(prob.samples[i]))
        throw InputError(path, "sample " + std::to_string(i + 1) + " lies outside the map or in an obstacle");
    }
  } else {
    g_building = "--samples " + std::to_string(n_samples);
    prob.samples = sample_free(*w.validator, static_cast<size_t>(n_samples), seed);
  }
  const double sampling_ms = ms_since(t_sample);
  prob.radius = has("--radius") ? radius_given : fmt_radius(D, prob.samples.size(), w.free_volume);
  if (!(prob.radius > 0))
    throw InputError("--samples " + std::to_string(prob.samples.size()),
                     "the connection radius r_n is 0 for fewer than 2 samples: use at least 2");
  // Every edge is at most r long: a step resolution must keep ceil(r / res) within the bound.
  if (const std::string e = edge_mode_error(*w.validator, prob.edge, prob.radius); !e.empty())
    throw InputError("--edge-check " + get("--edge-check", w.edge.str()),
                     e + " (--radius " + (has("--radius") ? get("--radius", "") : "default, r_n") +
                         "): use a coarser --edge-check resolution or a smaller --radius");

  g_building = "the " + planner + " plan of " + std::to_string(prob.samples.size()) + " samples";
  const PlanResult r = plan(planner, prob, opt);
  PlanResult fmt_ref;
  const bool compare = a.flags.count("--compare-fmt") && planner != "fmt";
  if (compare) fmt_ref = plan("fmt", prob, opt);

  std::printf("workload   %s (%d-D) on %s\n", name.c_str(), D, w.source.c_str());
  std::printf("samples    %zu (seed %llu), radius %.6g, edge check %s, %s\n", prob.samples.size(),
              static_cast<unsigned long long>(seed), prob.radius, prob.edge.str().c_str(), to_string(opt.precision));
  if (rounded.samples || rounded.start || rounded.goal)
    std::printf("rounded    to float32 (--precision float32): %zu samples%s%s\n", rounded.samples,
                rounded.start ? ", the start" : "", rounded.goal ? ", the goal" : "");
  std::printf("planner    %s\n", planner.c_str());
  if (r.success) std::printf("path cost  %.9g (%zu waypoints)\n", r.path_cost, r.path.size());
  else std::printf("result     no path between start and goal\n");
  if (compare) {
    if (fmt_ref.success) {
      std::printf("FMT* cost  %.9g", fmt_ref.path_cost);
      if (r.success) std::printf("  (%+.4f%%)", 100.0 * (r.path_cost - fmt_ref.path_cost) / fmt_ref.path_cost);
      std::printf("\n");
    } else {
      std::printf("FMT* cost  no path\n");
    }
  }
  const Counters& c = r.counters;
  std::printf("search     %llu expansions in %llu rounds", static_cast<unsigned long long>(c.expansions),
              static_cast<unsigned long long>(c.rounds));
  if (compare && c.rounds) std::printf(" (FMT* expansions / rounds = %.2f)", static_cast<double>(fmt_ref.counters.expansions) / c.rounds);
  std::printf("\n           %llu collision checks, %llu splits, %llu overrides, %llu hibernations, %llu trees pruned\n",
              static_cast<unsigned long long>(c.collision_checks), static_cast<unsigned long long>(c.splits),
              static_cast<unsigned long long>(c.overrides), static_cast<unsigned long long>(c.hibernations),
              static_cast<unsigned long long>(c.trees_pruned));
  std::printf("time       build %.2f ms (sampling %.2f + KD-tree %.2f), search %.2f ms\n", sampling_ms + r.build_ms,
              sampling_ms, r.build_ms, r.search_ms);

  RunInfo info;
  info.workload = name;
  info.source = w.source;
  info.edge_check = prob.edge.str();
  info.precision = to_string(opt.precision);
  info.rounded = rounded;
  info.seed = seed;
  info.samples = prob.samples.size();
  info.radius = prob.radius;
  info.sampling_ms = sampling_ms;
  info.fmt_reference = compare ? &fmt_ref : nullptr;
  if (samples_out.active())
    samples_out.write(samples_text(prob.samples, "arborist samples: workload " + name + ", dims " + std::to_string(D) +
                                                     ", seed " + std::to_string(seed)));
  if (json_out.active()) json_out.write(result_json(r, info));
  if (svg_out.active()) svg_out.write(plan_svg(w, prob, r));
  samples_out.commit();
  json_out.commit();
  svg_out.commit();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
      std::fputs(kUsage, argc < 2 ? stderr : stdout);
      return argc < 2 ? 2 : 0;
    }
    const std::string cmd = argv[1];
    if (cmd == "--version") return print_version();
    if (cmd == "workloads") return cmd_workloads();
    if (cmd == "plan") {
      // --help and --version answer before anything else is checked.
      const Args a = parse(argc, argv, 2);
      if (a.flags.count("--help")) {
        std::fputs(kUsage, stdout);
        return 0;
      }
      if (a.flags.count("--version")) return print_version();
      return cmd_plan(a);
    }
    throw InputError(cmd, "unknown command (plan, workloads)");
  } catch (const InputError& e) {
    std::fprintf(stderr, "arborist: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "arborist: error: %s: out of memory (the input is too large for this host)\n",
                 g_building.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arborist: internal error: %s\n", e.what());
    return 3;
  }
}
