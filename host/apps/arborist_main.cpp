// `arborist`: the golden planners' front end.
//   arborist plan --workload 2d-city --planner arborist --seed 1 [...]
//   arborist workloads
// The command line is parsed with Boost.Program_options: one table per subcommand is the parser
// and its --help; the problem and planner flags are the ones `arborist-vp run` takes
// (arborist/workloads/problem_flags.hpp).
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "arborist/host/output_file.hpp"
#include "arborist/host/plan_svg.hpp"
#include "arborist/host/planners.hpp"
#include "arborist/host/result_json.hpp"
#include "arborist/workloads/build_info.hpp"
#include "arborist/workloads/command_line.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/problem_flags.hpp"
#include "arborist/workloads/provenance.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

using namespace arborist;

namespace {

// What the run is building, for an out-of-memory message that names the input.
std::string g_building = "the command line";

namespace po = boost::program_options;
using cli::given;
using cli::text;

// The exit codes of arborist, as --help lists them.
constexpr int kExitOk = 0;
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;
const std::vector<cli::ExitCode> kExitCodes = {
    {kExitOk, "the run finished (a query with no path between start and goal included)"},
    {kExitBadInput, "bad input: options, maps, sample and configuration files, outputs"},
    {kExitInternal, "internal error"}};

const char* kCommands = R"(usage:
  arborist plan [options]      plan one query with a golden planner
  arborist workloads           list the workloads and their evaluation settings
  arborist --help | --version  this text | the version (also after plan)
  arborist COMMAND --help      the options of one command
)";

std::string workload_names() {
  std::string names;
  for (const auto& s : workload_specs()) names += (names.empty() ? "" : " | ") + s.name;
  return names;
}

// The options of `arborist plan`: the problem and planner flags shared with `arborist-vp run`,
// then the golden planners' own.
po::options_description plan_options() {
  po::options_description golden("plan options", cli::kHelpWidth);
  golden.add_options()
      ("workload", po::value<std::string>()->value_name("NAME")->default_value("2d-city"), workload_names().c_str())
      ("precision", po::value<std::string>()->value_name("P")->default_value("float64"), "float64 | float32")
      ("threads", po::value<std::string>()->value_name("N")->default_value("1"),
       "threads of the CPU Arborist, 1 to 256")
      ("bucket-size", po::value<std::string>()->value_name("N")->default_value("32"), "KD-tree bucket size")
      ("compare-fmt", po::bool_switch(), "also run FMT* on the same samples and print both costs")
      ("json", po::value<std::string>()->value_name("FILE"), "write the result as JSON")
      ("svg", po::value<std::string>()->value_name("FILE"), "draw the map, the trees and the path")
      ("help,h", "this text")
      ("version", "the version");
  po::options_description problem("problem (as arborist-vp run takes them)", cli::kHelpWidth);
  add_problem_options(problem);
  po::options_description planner("planner (as arborist-vp run takes them)", cli::kHelpWidth);
  std::string names;
  for (const auto& p : planner_names()) names += (names.empty() ? "" : " | ") + p;
  add_planner_options(planner, {"arborist", names, "at most 1000", "2 to 2^20"});
  po::options_description all(cli::kHelpWidth);
  all.add(golden).add(problem).add(planner);
  return all;
}

po::options_description workloads_options() {
  po::options_description d("workloads options", cli::kHelpWidth);
  d.add_options()("help,h", "this text");
  return d;
}

std::string plan_help() {
  return cli::help_text("usage: arborist plan [options]", plan_options(), kExitCodes);
}

int print_version() {
  std::printf("arborist %s (commit %s)\n", build_info::version(), build_info::commit());
  return 0;
}

int cmd_workloads() {
  std::printf("%-9s %4s %6s %5s %8s %3s  %s\n", "name", "dims", "N", "beta", "MAX_TREE", "L", "description");
  for (const auto& s : workload_specs())
    std::printf("%-9s %4d %6zu %5.2f %8d %3d  %s\n", s.name.c_str(), s.dims, s.samples, s.beta, s.max_tree, s.lookahead,
                s.summary.c_str());
  return 0;
}

int cmd_plan(const po::variables_map& vm) {
  // Every option first, then every output path, then the work: a refused run leaves nothing.
  const std::string name = text(vm, "workload");
  find_workload_spec(name);
  const PlannerFlags planner_flags = read_planner_flags(vm);
  const std::string& planner = planner_flags.planner;
  bool planner_known = false;
  for (const auto& p : planner_names()) planner_known = planner_known || p == planner;
  if (!planner_known)
    throw InputError("--planner " + planner,
                     "unknown planner (fmt, arborist, naive-split, bfmt, iafmt, iabfmt, arborist-exact)");
  const ProblemFlags flags = read_problem_flags(vm);
  const uint64_t seed = flags.seed;

  PlannerOptions opt;
  opt.precision = parse_precision(text(vm, "precision"));
  opt.threads = static_cast<int>(cli::to_int("--threads", text(vm, "threads"), 1, 256));
  opt.bucket_size = static_cast<uint32_t>(cli::to_int("--bucket-size", text(vm, "bucket-size"), 1, 1 << 20));
  opt.seed = seed;

  // Outputs: each is written to a temporary file beside it and renamed once everything worked.
  OutputFile samples_out, json_out, svg_out;
  if (!flags.samples_out.empty()) samples_out = OutputFile("--samples-out", flags.samples_out);
  if (given(vm, "json")) json_out = OutputFile("--json", text(vm, "json"));
  if (given(vm, "svg")) svg_out = OutputFile("--svg", text(vm, "svg"));

  // Points given by the user: exactly as given in float64; rounded to float32 in float32 (the
  // planner's format), and the rounding is reported.
  Problem problem = resolve_problem(name, flags, opt.precision == Precision::Float32);
  const Workload& w = problem.workload;
  const int D = w.dims();
  const PlannerFlags pf = planner_flags.with_defaults(w.spec);
  opt.max_trees = pf.max_trees;
  opt.beta = *pf.beta;
  opt.split = pf.split_histogram ? SplitMethod::Histogram : SplitMethod::Gap;
  opt.histogram_bins = pf.histogram_bins;
  opt.parents = pf.parents_all_trees ? ParentSource::AllTrees : ParentSource::OwnTree;
  opt.termination_check = pf.termination_check;
  opt.heuristic = pf.heuristic;
  opt.iterations = pf.iterations;
  // What ran on what: the problem as resolved, the planner with its defaults, the options that
  // change the result (--threads changes none: det.threads.*).
  results::Provenance provenance = build_provenance("arborist");
  provenance.problem = problem_provenance(flags, problem);
  provenance.planner = planner_provenance(pf, {{"precision", to_string(opt.precision)},
                                               {"bucket_size", std::to_string(opt.bucket_size)}});

  PlanProblem prob;
  prob.validator = w.validator;
  prob.edge = problem.edge;
  prob.start = problem.start;
  prob.goal = problem.goal;
  prob.samples = std::move(problem.samples);
  prob.radius = problem.radius;
  Rounding rounded;
  rounded.samples = problem.rounded_samples;
  rounded.start = problem.rounded_start;
  rounded.goal = problem.rounded_goal;
  const double sampling_ms = problem.sampling_ms;

  g_building = "the " + planner + " plan of " + std::to_string(prob.samples.size()) + " samples";
  const PlanResult r = plan(planner, prob, opt);
  PlanResult fmt_ref;
  const bool compare = vm["compare-fmt"].as<bool>() && planner != "fmt";
  if (compare) fmt_ref = plan("fmt", prob, opt);

  std::printf("workload   %s (%d-D) on %s\n", name.c_str(), D, w.source.c_str());
  std::printf("samples    %zu (seed %llu), radius %.6g, edge check %s, %s\n", prob.samples.size(),
              static_cast<unsigned long long>(seed), prob.radius, prob.edge.str().c_str(), to_string(opt.precision));
  if (rounded_any(problem))
    std::printf("rounded    to float32 (--precision float32): %s\n", rounding_summary(problem).c_str());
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
  info.provenance = std::move(provenance);
  if (samples_out.active())
    samples_out.write(samples_out_text(name, prob.samples, seed));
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
    if (argc < 2) {
      std::fputs(kCommands, stderr);
      return kExitBadInput;
    }
    const std::string cmd = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (cmd == "--help" || cmd == "-h") {
      std::printf("%s\n%s", kCommands, plan_help().c_str());
      return kExitOk;
    }
    if (cmd == "--version") return print_version();
    if (cmd == "workloads") {
      // --help answers before anything else is checked.
      if (cli::asks_for_help(args)) {
        std::fputs(cli::help_text("usage: arborist workloads", workloads_options(), kExitCodes).c_str(), stdout);
        return kExitOk;
      }
      cli::parse(args, workloads_options(), " of workloads (see arborist workloads --help)");
      return cmd_workloads();
    }
    if (cmd == "plan") {
      if (cli::asks_for_help(args)) {
        std::fputs(plan_help().c_str(), stdout);
        return kExitOk;
      }
      const po::variables_map vm = cli::store(cli::parse(args, plan_options(), " (see arborist plan --help)"));
      if (vm.count("version")) return print_version();
      return cmd_plan(vm);
    }
    throw InputError(cmd, "unknown command (plan, workloads)");
  } catch (const InputError& e) {
    std::fprintf(stderr, "arborist: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "arborist: error: %s: out of memory (the input is too large for this host)\n",
                 g_building.c_str());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arborist: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
