// planner_bench: the golden planners side by side with OMPL's FMT*, on the same samples.
//
// For each workload: the map is the workload's generator (or --map FILE), the samples are drawn
// once (sample_free, N = --samples or the workload's, --seed) and the radius is
// fmt_radius(d, N, mu(X_free)); for each edge check (--edge-check, repeatable; default the
// workload's) every planner runs --repeat times on that one problem and the table shows the run
// with the median
// total: its build time (our planners: the KD-tree; OMPL: setup, replaying the samples through
// FMT::sampleFree with its validity test, and the GNAT nearest-neighbour structure), its search
// time (our planners: PlanResult::search_ms; OMPL: from its first goal query to the end of
// solve()) and their sum, and the
// ratio of the total to OMPL's FMT* (collision-check cache off: the same work as ours, see
// tests/ompl/ompl_fmt_bridge.hpp). "ompl-fmt+cc" is OMPL with its cache on (its default).
//
// With --ompl-log DIR it also writes each (workload, edge check) experiment as OMPL's benchmark
// log (ompl::tools::Benchmark::saveResultsToStream's format), DIR/<workload>.<edge>.log, every
// run of every planner a row, for ompl_benchmark_statistics and Planner Arena (docs/planners.md).
//
// A plain program, not a test: it prints a markdown table and exits 0 (2 on bad flags or a --map
// that cannot be loaded).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "arborist/host/planners.hpp"
#include "arborist/workloads/build_info.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"

#ifdef ARBORIST_BENCH_OMPL
#include "ompl_fmt_bridge.hpp"
#endif

namespace {

using namespace arborist;

const std::vector<std::string> kOurPlanners = {"fmt", "arborist", "bfmt", "iafmt", "iabfmt"};

struct Flags {
  std::vector<std::string> workloads;
  std::vector<std::string> planners;  // ours; empty: all of kOurPlanners
  int repeat = 3;
  uint64_t seed = 1;
  size_t samples = 0;             // 0: the workload's N
  std::vector<std::string> edges;  // empty: the workload's default
  std::string map;                // empty: the workload's generator
  std::string ompl_log;            // a folder: OMPL benchmark logs; empty: none
};

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "planner_bench: %s\n", msg.c_str());
  std::fprintf(stderr, "usage: planner_bench [--workload NAME|all]... [--map FILE] [--planner NAME]... [--repeat N]\n"
                       "       [--seed N] [--samples N] [--edge-check MODE]... [--ompl-log DIR]\n"
                       "       (planner_bench --help for details)\n");
  std::exit(2);
}

void print_help() {
  std::printf(
      "usage: planner_bench [options]\n"
      "  --workload NAME   workload to run (repeatable; 'all' = every workload; default all):\n"
      "                   ");
  for (const auto& s : workload_specs()) std::printf(" %s", s.name.c_str());
  std::printf(
      "\n"
      "  --map FILE        a real map for the one --workload given (as arborist plan --map)\n"
      "  --planner NAME    our planner to run (repeatable; default all): fmt arborist bfmt iafmt iabfmt\n"
      "  --repeat N        runs per planner, the median is shown (default 3)\n"
      "  --seed N          sample seed (default 1)\n"
      "  --samples N       number of samples (default: the workload's N)\n"
      "  --edge-check MODE traversal | discrete:RES (repeatable: one table section per mode, on the\n"
      "                    same samples; default: the workload's)\n"
      "  --ompl-log DIR    also write OMPL benchmark logs, DIR/<workload>.<edge>.log (one experiment\n"
      "                    each, every run a row), for ompl_benchmark_statistics and Planner Arena\n"
      "Planners: fmt, arborist with 1/2/4 threads, bfmt, iafmt, iabfmt, and OMPL's FMT*\n"
      "(ompl-fmt: collision-check cache off, the reference of the ratio column; ompl-fmt+cc: on).\n");
}

unsigned long long parse_count(const std::string& flag, const std::string& text, unsigned long long lo,
                               unsigned long long hi) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
    usage_error(flag + " " + text + ": expected a non-negative integer");
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi)
    usage_error(flag + " " + text + ": out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

Flags parse_flags(int argc, char** argv) {
  Flags f;
  bool all = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const std::string& flag) -> std::string {
      if (i + 1 >= argc) usage_error(flag + ": missing value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      print_help();
      std::exit(0);
    } else if (a == "--workload") {
      const std::string w = value(a);
      if (w == "all") {
        all = true;
        continue;
      }
      bool known = false;
      for (const auto& s : workload_specs()) known = known || s.name == w;
      if (!known) {
        std::string names;
        for (const auto& s : workload_specs()) names += " " + s.name;
        usage_error("--workload " + w + ": unknown workload (known:" + names + ", or all)");
      }
      if (std::find(f.workloads.begin(), f.workloads.end(), w) == f.workloads.end()) f.workloads.push_back(w);
    } else if (a == "--repeat") {
      f.repeat = static_cast<int>(parse_count(a, value(a), 1, 1000));
    } else if (a == "--seed") {
      f.seed = parse_count(a, value(a), 0, ~0ULL);
    } else if (a == "--samples") {
      f.samples = static_cast<size_t>(parse_count(a, value(a), 1, 100000000));
    } else if (a == "--edge-check") {
      const std::string e = value(a);
      try {
        EdgeMode::parse(e);
      } catch (const std::exception& ex) {
        usage_error(ex.what());
      }
      if (std::find(f.edges.begin(), f.edges.end(), e) == f.edges.end()) f.edges.push_back(e);
    } else if (a == "--ompl-log") {
      f.ompl_log = value(a);
      if (f.ompl_log.empty()) usage_error("--ompl-log: empty folder name");
    } else if (a == "--map") {
      f.map = value(a);
      if (f.map.empty()) usage_error("--map: empty file name");
    } else if (a == "--planner") {
      const std::string p = value(a);
      if (std::find(kOurPlanners.begin(), kOurPlanners.end(), p) == kOurPlanners.end())
        usage_error("--planner " + p + ": unknown planner (known: fmt arborist bfmt iafmt iabfmt)");
      if (std::find(f.planners.begin(), f.planners.end(), p) == f.planners.end()) f.planners.push_back(p);
    } else {
      usage_error("unknown flag '" + a + "'");
    }
  }
  if (!f.map.empty() && (all || f.workloads.size() != 1))
    usage_error("--map " + f.map + ": name the one workload the map is for (--workload NAME)");
  if (all || f.workloads.empty()) {
    f.workloads.clear();
    for (const auto& s : workload_specs()) f.workloads.push_back(s.name);
  }
  if (f.planners.empty()) f.planners = kOurPlanners;
  return f;
}

struct Timing {
  bool success;
  double cost, build, search;
  std::vector<uint32_t> path;
};

struct Row {
  std::string planner;
  bool ran = false;
  std::string error;
  bool success = false;
  double cost = 0.0;
  double build = NAN, search = NAN, total = NAN;
  std::vector<uint32_t> path;
  std::vector<Timing> runs;  // every run, in order (the OMPL log's rows)
};

// Runs `repeat` times and keeps the run with the median total (the lower middle one for an
// even count), so build + search = total in every row.
Row measure(const std::string& label, int repeat, const std::function<Timing()>& run) {
  Row row;
  row.planner = label;
  std::vector<Timing> runs;
  try {
    for (int k = 0; k < repeat; ++k) runs.push_back(run());
    row.ran = true;
  } catch (const std::exception& e) {
    row.error = e.what();
    return row;
  }
  row.runs = runs;
  std::sort(runs.begin(), runs.end(),
            [](const Timing& a, const Timing& b) { return a.build + a.search < b.build + b.search; });
  const Timing& m = runs[(runs.size() - 1) / 2];
  row.success = m.success;
  row.cost = m.cost;
  row.path = m.path;
  row.build = m.build;
  row.search = m.search;
  row.total = m.build + m.search;
  return row;
}

std::string fmt_ms(double v) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '|') c = ' ';
  return s.size() > 90 ? s.substr(0, 87) + "..." : s;
}

// OMPL's planner names have no blanks: "arborist (2T)" -> "golden_arborist_2T", "ompl-fmt" -> "ompl_FMT".
std::string ompl_planner_name(const std::string& label) {
  if (label == "ompl-fmt") return "ompl_FMT";
  if (label == "ompl-fmt+cc") return "ompl_FMT_collision_cache";
  std::string out = "golden_";
  for (char c : label) {
    if (c == ' ' || c == '(' || c == ')') {
      if (out.back() != '_') out += '_';
      continue;
    }
    out += c;
  }
  while (out.back() == '_') out.pop_back();
  return out;
}

std::string ompl_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return "inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// One experiment in OMPL's benchmark log format (ompl::tools::Benchmark::saveResultsToStream):
// the header, the planners with their common properties, each run's properties a row.
void write_ompl_log(const std::string& path, const std::string& experiment, const std::string& setup, uint64_t seed,
                    int repeat, double total_s, const std::vector<Row>& rows) {
  std::ofstream out(path);
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  out << "Arborist version " << build_info::version() << "\n";
  out << "Experiment " << experiment << "\n";
  out << "0 experiment properties\n";
  out << "Running on localhost\n";
  out << "Starting at " << date << "\n";
  out << "<<<|\n" << setup << "\n|>>>\n";
  out << "<<<|\n|>>>\n";
  out << seed << " is the random seed\n";
  out << "0 seconds per run\n";  // no time limit: each planner runs to its end
  out << "0 MB per run\n";
  out << repeat << " runs per planner\n";
  out << ompl_number(total_s) << " seconds spent to collect the data\n";
  out << "0 enum types\n";
  size_t ran = 0;
  for (const Row& r : rows) ran += r.ran;
  out << ran << " planners\n";
  for (const Row& r : rows) {
    if (!r.ran) continue;
    out << ompl_planner_name(r.planner) << "\n";
    out << "1 common properties\n";
    out << "label = " << r.planner << "\n";
    out << "6 properties for each run\n";
    out << "time REAL\nbuild_time REAL\nsearch_time REAL\nsolved BOOLEAN\nbest_cost REAL\npath_states INTEGER\n";
    out << r.runs.size() << " runs\n";
    for (const Timing& t : r.runs)
      out << ompl_number((t.build + t.search) / 1e3) << "; " << ompl_number(t.build / 1e3) << "; "
          << ompl_number(t.search / 1e3) << "; " << (t.success ? 1 : 0) << "; "
          << (t.success ? ompl_number(t.cost) : "inf") << "; " << t.path.size() << "; \n";
    out << ".\n";
  }
  out.close();
  if (!out) throw std::runtime_error("--ompl-log: cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  const Flags flags = parse_flags(argc, argv);
#ifdef ARBORIST_BENCH_OMPL
  omplbridge::quiet_ompl();
  const bool have_ompl = true;
#else
  const bool have_ompl = false;
#endif

  std::printf("# planner_bench: seed %llu, median of %d run(s)%s\n\n", static_cast<unsigned long long>(flags.seed),
              flags.repeat, have_ompl ? "" : " (built without OMPL: no OMPL rows)");
  std::printf("| workload | planner | success | cost | build ms | search ms | total ms | / OMPL FMT* |\n");
  std::printf("|---|---|---|---|---:|---:|---:|---:|\n");

  std::vector<std::pair<std::string, double>> city_ratios;  // (edge check, median pair ratio)
  std::vector<std::string> notes;
  for (const std::string& name : flags.workloads) {
    const WorkloadSpec& spec = find_workload_spec(name);
    Workload w;
    PlanProblem base;
    std::vector<EdgeMode> modes;
    try {
      WorkloadOptions wo;
      wo.map_path = flags.map;
      w = load_workload(name, wo);
      base.validator = w.validator;
      base.start = w.start;
      base.goal = w.goal;
      const size_t n = flags.samples ? flags.samples : spec.samples;
      base.samples = sample_free(*w.validator, n, flags.seed);
      base.radius = fmt_radius(w.dims(), n, w.free_volume);
      if (flags.edges.empty()) modes.push_back(w.edge);
      for (const std::string& e : flags.edges) modes.push_back(EdgeMode::parse(e));
      for (const EdgeMode& m : modes) {
        const std::string err = edge_mode_error(*w.validator, m, base.radius);
        if (!err.empty()) throw InputError("--edge-check " + m.str(), err);
      }
    } catch (const std::exception& e) {
      std::printf("| %s | - | not available: %s | | | | | |\n", name.c_str(), one_line(e.what()).c_str());
      std::fflush(stdout);
      if (!flags.map.empty()) {  // the map the user named: bad input
        std::fprintf(stderr, "planner_bench: %s\n", e.what());
        return 2;
      }
      continue;
    }
    for (const EdgeMode& mode : modes) {
      PlanProblem prob = base;
      prob.edge = mode;
      const std::string label = name + " " + mode.str();
      notes.push_back(label + ": " + w.source + ", " + std::to_string(prob.samples.size()) + " samples, radius " +
                      std::to_string(prob.radius));

      std::vector<Row> rows;
      const auto started = std::chrono::steady_clock::now();
      auto ours = [&](const std::string& planner, int threads) {
        PlannerOptions opt;
        opt.precision = Precision::Float64;
        opt.threads = threads;
        opt.beta = spec.beta;
        opt.max_trees = spec.max_tree;
        opt.seed = flags.seed;
        const std::string row_label =
            planner == "arborist" ? planner + " (" + std::to_string(threads) + "T)" : planner;
        rows.push_back(measure(row_label, flags.repeat, [&] {
          const PlanResult r = plan(planner, prob, opt);
          return Timing{r.success, r.path_cost, r.build_ms, r.search_ms, r.path};
        }));
      };
      for (const std::string& planner : flags.planners) {
        if (planner == "arborist")
          for (int t : {1, 2, 4}) ours(planner, t);
        else
          ours(planner, 1);
      }

      double ompl_total = NAN;
#ifdef ARBORIST_BENCH_OMPL
      std::string radius_method;
      for (bool cc : {false, true}) {
        omplbridge::OmplFmtOptions oo;
        oo.cache_cc = cc;
        Row row = measure(cc ? "ompl-fmt+cc" : "ompl-fmt", flags.repeat, [&] {
          const omplbridge::OmplFmtResult r = omplbridge::run_ompl_fmt(prob, oo);
          if (r.radius_used != prob.radius)  // set by the multiplier or the fallback hook
            throw std::runtime_error("OMPL's radius could not be set to ours exactly");
          radius_method = r.radius_method;
          return Timing{r.solved, r.path_cost, r.build_ms, r.search_ms, r.path};
        });
        if (!cc && row.ran) ompl_total = row.total;
        rows.push_back(row);
      }
      if (!radius_method.empty())
        notes.push_back(label + ": OMPL's radius set to ours exactly by the " + radius_method);
      // Head to head: our FMT* and OMPL's alternately, so both see the same machine load; the
      // ratio of each pair, then the median pair. This is the figure the 0.3 target is read from.
      if (name == "2d-city" && !std::isnan(ompl_total)) {
        std::vector<double> ratios, builds, searches, ompls;
        PlannerOptions opt;
        for (int k = 0; k < std::max(7, flags.repeat); ++k) {
          const PlanResult r = plan("fmt", prob, opt);
          const omplbridge::OmplFmtResult o = omplbridge::run_ompl_fmt(prob, omplbridge::OmplFmtOptions{});
          ratios.push_back((r.build_ms + r.search_ms) / (o.build_ms + o.search_ms));
          builds.push_back(r.build_ms);
          searches.push_back(r.search_ms);
          ompls.push_back(o.build_ms + o.search_ms);
        }
        auto median = [](std::vector<double> v) {
          std::sort(v.begin(), v.end());
          return v[v.size() / 2];
        };
        const double ratio = median(ratios);
        city_ratios.emplace_back(mode.str(), ratio);
        char buf[300];
        std::snprintf(buf, sizeof buf,
                      "%s head to head: our FMT* / OMPL FMT* over %zu alternating pairs: median %.3f"
                      " (min %.3f, max %.3f); medians: our build %.2f ms, search %.2f ms, OMPL total %.2f ms",
                      label.c_str(), ratios.size(), ratio, *std::min_element(ratios.begin(), ratios.end()),
                      *std::max_element(ratios.begin(), ratios.end()), median(builds), median(searches),
                      median(ompls));
        notes.push_back(buf);
      }
#endif

      if (!flags.ompl_log.empty()) {
        std::string edge = mode.str();
        for (char& c : edge)
          if (c == ':') c = '-';
        const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        write_ompl_log(flags.ompl_log + "/" + name + "." + edge + ".log", name + "." + edge,
                       label + ": " + w.source + ", " + std::to_string(prob.samples.size()) + " samples, radius " +
                           std::to_string(prob.radius),
                       flags.seed, flags.repeat, total_s, rows);
      }

      const Row* fmt_row = nullptr;
      for (const Row& r : rows)
        if (r.planner == "fmt") fmt_row = &r;
      for (const Row& r : rows) {
        if (!r.ran) {
          std::printf("| %s | %s | not available: %s | | | | | |\n", label.c_str(), r.planner.c_str(),
                      one_line(r.error).c_str());
          continue;
        }
        char cost[32] = "-";
        if (r.success) std::snprintf(cost, sizeof cost, "%.4f", r.cost);
        std::string ratio = "-";
        if (!std::isnan(ompl_total) && ompl_total > 0) {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.3f", r.total / ompl_total);
          ratio = buf;
        }
        std::printf("| %s | %s | %s | %s | %s | %s | %s | %s |\n", label.c_str(), r.planner.c_str(),
                    r.success ? "yes" : "no", cost, fmt_ms(r.build).c_str(), fmt_ms(r.search).c_str(),
                    fmt_ms(r.total).c_str(), ratio.c_str());
      }
      std::fflush(stdout);
      for (const Row& r : rows)
        if (r.planner == "ompl-fmt" && r.ran && fmt_row && fmt_row->ran)
          notes.push_back(label + ": OMPL FMT* path " +
                          (r.success == fmt_row->success && r.path == fmt_row->path ? "identical to"
                                                                                      : "DIFFERS from") +
                          " our FMT* path");
    }
  }

  std::printf("\n");
  for (const auto& n : notes) std::printf("- %s\n", n.c_str());
  if (city_ratios.empty()) std::printf("\nour FMT* / OMPL FMT* on 2d-city: not measured\n");
  for (const auto& cr : city_ratios)
    std::printf("\nour FMT* / OMPL FMT* on 2d-city, %s: %.3f (total time, median alternating pair;"
                " target <= 0.3: %s)\n",
                cr.first.c_str(), cr.second, cr.second <= 0.3 ? "met" : "NOT met");
  return 0;
}
