// `arborist-vp`: the virtual chip's front end.
//   arborist-vp run --firmware FILE.elf [--set key=value ...] [--config FILE] [--max-instructions N]
//                   [--max-time T] [--trace FILE.vcd] [--rtl LIST|all] [--wave FILE.fst] [--gdb PORT]
//                   [--json FILE] [--timeline FILE.json]
//   arborist-vp run --workload NAME [...]
//   arborist-vp sweep GRID --store DIR [--jobs N] [--backend local|slurm] [--wait]
//   arborist-vp plot STORE [--out DIR] [--x AXIS] [--y METRIC]
//   arborist-vp explore SPEC --study DIR [--trials N] [--jobs N]
//   arborist-vp params | presets | --version | COMMAND --help
// Exit codes (kExit* below): 0 the firmware exited with 0, 1 it exited with another code (given
// in the summary and the JSON), 2 bad input, 3 the core faulted, 4 --max-instructions reached,
// 5 --max-time reached, 6 the core sleeps and nothing can wake it, 7 gdb killed the run.
// The command line is parsed with Boost.Program_options: one table per subcommand is the parser
// and its --help; the problem and planner flags are the ones `arborist plan` takes
// (arborist/workloads/problem_flags.hpp).
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include <systemc>

#include <cmath>
#include <fstream>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/rtl/commit_arbiter_rtl.hpp"
#include "arborist/rtl/wave.hpp"
#include "arborist/vp/loader/elf_loader.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/vp/soc/plan_loader.hpp"
#include "arborist/vp/soc/run_result.hpp"
#include "arborist/workloads/build_info.hpp"
#include "arborist/workloads/command_line.hpp"
#include "arborist/workloads/plan_svg.hpp"
#include "arborist/workloads/problem_flags.hpp"
#include "arborist/workloads/provenance.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"
#include "arborist/vp/soc/energy_params.hpp"
#include "arborist/vp/soc/gdb_bridge.hpp"
#include "arborist/vp/soc/log_levels.hpp"
#include "arborist/vp/soc/output_file.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/soc/accel_vcd.hpp"
#include "arborist/workloads/error.hpp"

using namespace arborist;
using namespace arborist::vp;

namespace {

// The exit codes of arborist-vp run: the firmware's own code is never the process's exit code
// (it would collide with these); the summary and the JSON's firmware_exit_code give it.
constexpr int kExitOk = 0;                // the firmware exited with code 0
constexpr int kExitFirmwareFailed = 1;    // the firmware exited with a non-zero code
constexpr int kExitBadInput = 2;          // bad input: options, parameters, ELF, workload, outputs
constexpr int kExitFault = 3;             // the core faulted (e.g. an illegal instruction with no handler)
constexpr int kExitInstructionLimit = 4;  // --max-instructions reached
constexpr int kExitTimeLimit = 5;         // --max-time reached
constexpr int kExitAsleepForever = 6;     // the core sleeps in WFI and nothing can wake it
constexpr int kExitKilled = GdbBridge::kExitKilled;  // 7: gdb's kill ended the run (--gdb)
static_assert(kExitKilled == 7 && kExitKilled != kExitAsleepForever, "the documented exit code of a kill");
static_assert(kExitFault == 3 && kExitInstructionLimit == 4 && kExitTimeLimit == 5, "CoreRunner::finish uses these");

// What the front end is building: an allocation that fails is reported against it.
std::string g_building = "the command line";

// The exit codes as --help lists them.
const std::vector<cli::ExitCode> kExitCodes = {
    {kExitOk, "the firmware exited with 0"},
    {kExitFirmwareFailed, "the firmware exited with another code (the summary and the JSON's firmware_exit_code "
                          "give it)"},
    {kExitBadInput, "bad input: options, parameters, ELF, workload, outputs"},
    {kExitFault, "the core faulted (e.g. an illegal instruction with no handler)"},
    {kExitInstructionLimit, "--max-instructions reached"},
    {kExitTimeLimit, "--max-time reached"},
    {kExitAsleepForever, "the core sleeps in WFI and nothing can wake it"},
    {kExitKilled, "gdb killed the run (--gdb)"}};
// Those of the listing commands (params, presets).
const std::vector<cli::ExitCode> kListExitCodes = {
    {kExitOk, "listed"}, {kExitBadInput, "bad input: an unknown option, preset or parameter, a bad value or config file"}};

const char* kCommands = R"(usage:
  arborist-vp run --firmware FILE.elf [options]   run a firmware image on the platform
  arborist-vp run --workload NAME [options]       plan on the accelerator: the plan firmware programs it
  arborist-vp sweep GRID --store DIR [options]    run a grid of workload points into a result store
  arborist-vp plot STORE [options]                draw a store's results (PNG, SVG): axes, Pareto fronts
  arborist-vp explore SPEC --study DIR [options]  search the parameter space (optuna): the Pareto front
  arborist-vp params [options]                    list every parameter and its value (--format cfg: a --config file)
  arborist-vp presets                             list the presets
  arborist-vp --version                           the version of this build
  arborist-vp COMMAND --help                      the options of one command
)";

namespace po = boost::program_options;
using cli::given;
using cli::text;

po::typed_value<std::string>* value(const char* name) { return po::value<std::string>()->value_name(name); }
// A repeatable option, applied in command-line order.
po::typed_value<std::vector<std::string>>* values(const char* name) {
  return po::value<std::vector<std::string>>()->value_name(name)->composing();
}

std::string preset_names() {
  std::string names;
  for (const Preset& p : presets()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

// The blocks with an RTL model, comma-separated.
std::string rtl_names() {
  std::string names;
  for (const std::string& b : ArboristAccel::rtl_blocks()) names += (names.empty() ? "" : ", ") + b;
  return names;
}

// --rtl LIST|all: the blocks whose RTL replaces their TLM model.
std::vector<std::string> rtl_list(const std::string& list) {
  const std::vector<std::string>& known = ArboristAccel::rtl_blocks();
  if (list == "all") return known;
  std::vector<std::string> out;
  size_t from = 0;
  while (true) {
    const size_t comma = list.find(',', from);
    const std::string b = list.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
    if (std::find(known.begin(), known.end(), b) == known.end())
      throw InputError("--rtl " + list, (b.empty() ? std::string("an empty block name") : "'" + b + "' has no RTL") +
                                            " (blocks with RTL: " + rtl_names() + "; or all)");
    if (std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

// One RTL block's waveform (--wave): its FST file and the GTKWave save file beside it.
struct Wave {
  std::string block;
  OutputFile fst, gtkw;
  bool kept = false;
};

std::string exit_code(int code) { return " (exit code " + std::to_string(code) + ")"; }

// The options of `arborist-vp run`: the platform's, the planning query's, and the problem and
// planner flags shared with `arborist plan`.
po::options_description run_options() {
  po::options_description run("run options", cli::kHelpWidth);
  run.add_options()
      ("firmware", value("FILE.elf"), "the firmware image (with --workload: the plan image of this build)")
      ("set", values("NAME=VALUE"), "override a parameter (repeatable; see arborist-vp params)")
      ("config", values("FILE"), "parameters from a file: NAME = VALUE lines, # comments (repeatable; applied "
                                 "with --set in command-line order)")
      ("preset", values("NAME"), ("apply a preset before --set/--config (" + preset_names() + ")").c_str())
      ("max-instructions", value("N"),
       ("stop after N retired instructions" + exit_code(kExitInstructionLimit)).c_str())
      ("max-time", value("T"), ("stop at simulated time T, e.g. 10ms, 500us, 2s" + exit_code(kExitTimeLimit) +
                                "; a time below the resolution (1 ps) is refused").c_str())
      ("json", value("FILE"), "the outcome: firmware_exit_code, instructions, cycles; with --workload the query's "
                              "result: success, path_cost, path, cycles, latency_ms, build/search/dma, counters, "
                              "energy")
      ("baseline", value("FILE"), "with --workload and --json: another chip query's result (e.g. the asic-tigris "
                                  "preset's on the same problem) to give energy.efficiency against (docs/energy.md)")
      ("trace", value("FILE.vcd"),
       "write a VCD of the platform's signals and the accelerator's phase, busy and per-block busy units")
      ("rtl", value("LIST"), ("run these blocks' RTL in place of their TLM models: all, or a comma-separated list "
                              "of " + rtl_names() + " (each is --set accel.BLOCK.model=rtl, applied after the "
                              "presets and before --set/--config)").c_str())
      ("wave", value("FILE.fst"), "dump the RTL blocks' signals to FILE.fst (several blocks: one file each, "
                                  "FILE.BLOCK.fst), with a GTKWave save file beside each (.gtkw)")
      ("timeline", value("FILE.json"), ("write the accelerator's busy intervals as a Chrome/Perfetto trace: a track "
                                        "per block and unit, the phases, counters (docs/cli.md); written after the "
                                        "result, a file that cannot be written" + exit_code(kExitBadInput)).c_str())
      ("gdb", value("PORT"), ("wait for gdb-multiarch on 127.0.0.1:PORT (0: any free port); after a detach the run "
                              "goes on and the next gdb may attach; a kill ends it" + exit_code(kExitKilled)).c_str())
      ("quiet", po::bool_switch(), "no run summary on stderr")
      ("log-level", values("LEVEL"), "messages shown: error, warning, info (default) or debug; or one module's, "
                                     "TYPE=LEVEL (e.g. arborist/vp/control=debug; repeatable)")
      ("help,h", "this text");
  std::string workloads;
  for (const auto& s : workload_specs()) workloads += (workloads.empty() ? "" : " | ") + s.name;
  po::options_description planning("planning (--workload): the plan firmware programs the accelerator",
                                   cli::kHelpWidth);
  planning.add_options()
      ("workload", value("NAME"), (workloads + ": plan this workload's query on the chip").c_str())
      ("svg", value("FILE"), "draw the map, the chip's trees (one colour each) and its path, from what the firmware "
                             "wrote (the result and the trees dump at TREE_ADDR)")
      ("plan-flags", po::value<std::string>()->value_name("BITS")->default_value("0"),
       "test switches of the plan firmware: 1 poll STATUS instead of WFI, 2 write START twice, 4 program no spill "
       "regions, 8 compute until the interrupt handler runs, 16 ABORT after a delay loop, 32 ABORT at a host "
       "build's interrupt, 64 never answer a host build")
      ("lookahead", value("L"),
       "LOOKAHEAD, the Look-ahead Planning Engine's depth: wavefront nodes issued beyond the committed head, 0 to "
       "CAPS.MAX_LOOKAHEAD (default: the workload's L on a chip with the LPE, accel.lpe.enabled; else 0)")
      ("kd-build", po::value<std::string>()->value_name("WHO")->default_value("chip"),
       "who builds the KD-tree, at BUILD and at each IAFMT/IABFMT rebuild: chip (the on-chip constructor) or host "
       "(the firmware on the RV32 core, PLANNER_OPTS.KD_HOST_BUILD; its time counts in BUILD)")
      ("hqd-sets", value("N"), "HQD_CTRL.SETS: the query distributor's TTU sets for this query; 0 (the default) is "
                               "accel.kd.hqd.sets; else N divides the Top-Tree Units; needs accel.kd.hqd.enabled "
                               "(else the chip refuses it: BAD_CONFIG naming HQD_CTRL)")
      ("discard", value("on|off"), "HQD_CTRL.DISCARD: the Query Filter discards duplicate queries (on, the default) "
                                   "or is bypassed (off); cycles only, never the plan");
  // The chip's points are float32: the user's are rounded as `arborist plan --precision float32` rounds them.
  po::options_description problem("problem (--workload; as arborist plan takes them, points rounded to float32)",
                                  cli::kHelpWidth);
  add_problem_options(problem);
  po::options_description planner("planner (--workload; as arborist plan takes them)", cli::kHelpWidth);
  add_planner_options(planner, {"fmt",
                                "fmt | arborist | bfmt | iafmt | iabfmt | arborist-exact: the variant the firmware programs",
                                "at most 255 (the Tree Units)", "a power of two, 2 to 2^15"});
  po::options_description all(cli::kHelpWidth);
  all.add(run).add(planning).add(problem).add(planner);
  return all;
}

po::options_description params_options() {
  po::options_description d("params options", cli::kHelpWidth);
  d.add_options()
      ("preset", values("NAME"), ("apply a preset first (repeatable; " + preset_names() + ")").c_str())
      ("set", values("NAME=VALUE"), "override a parameter, as run takes it (repeatable)")
      ("config", values("FILE"), "parameters from a file, as run takes it (repeatable; with --set in order)")
      ("format", po::value<std::string>()->value_name("F")->default_value("listing"),
       "listing (value, default, unit, range, description) or cfg (a file --config reads back)")
      ("help,h", "this text");
  return d;
}

po::options_description presets_options() {
  po::options_description d("presets options", cli::kHelpWidth);
  d.add_options()("help,h", "this text");
  return d;
}

std::string run_help() {
  return cli::help_text("usage: arborist-vp run --firmware FILE.elf | --workload NAME [options]", run_options(),
                        kExitCodes);
}

// A positive simulated time with a unit. A limit below the kernel's time resolution would round
// to zero (no limit at all), and one beyond the kernel's range would wrap: both are refused.
sc_core::sc_time parse_time(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::string unit(end);
  double scale = 0;
  if (unit == "s") scale = 1;
  else if (unit == "ms") scale = 1e-3;
  else if (unit == "us") scale = 1e-6;
  else if (unit == "ns") scale = 1e-9;
  else if (unit == "ps") scale = 1e-12;
  if (text.empty() || end == text.c_str() || scale == 0 || !(v > 0) || !std::isfinite(v))
    throw InputError("--max-time " + text, "expected a positive time with a unit: s, ms, us, ns or ps");
  const double seconds = v * scale;
  const sc_core::sc_time resolution = sc_core::sc_get_time_resolution();
  if (seconds < resolution.to_seconds())
    throw InputError("--max-time " + text, "below the time resolution (" + resolution.to_string() + ")");
  if (!(seconds < sc_core::sc_max_time().to_seconds()))
    throw InputError("--max-time " + text, "beyond the longest simulated time (" + sc_core::sc_max_time().to_string() + ")");
  return sc_core::sc_time(seconds, sc_core::SC_SEC);
}

uint64_t parse_count(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || *end != '\0' || errno != 0 || v == 0)
    throw InputError(flag + " " + text, "expected a positive integer below 2^64");
  return v;
}

// An integer flag value in [lo, hi]; anything else is bad input naming the flag.
long long parse_integer(const std::string& flag, const std::string& text, long long lo, long long hi) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw InputError(flag + " " + text, "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

// The planner the chip runs (the variants the plan firmware programs).
uint32_t chip_variant(const std::string& planner) {
  if (planner == "fmt") return static_cast<uint32_t>(regmap::Variant::FMT);
  if (planner == "arborist") return static_cast<uint32_t>(regmap::Variant::ARBORIST);
  if (planner == "bfmt") return static_cast<uint32_t>(regmap::Variant::BFMT);
  if (planner == "iafmt") return static_cast<uint32_t>(regmap::Variant::IAFMT);
  if (planner == "iabfmt") return static_cast<uint32_t>(regmap::Variant::IABFMT);
  if (planner == "arborist-exact") return static_cast<uint32_t>(regmap::Variant::ARBORIST_EXACT);
  throw InputError("--planner " + planner,
                   "unknown planner on the chip (fmt, arborist, bfmt, iafmt, iabfmt, arborist-exact)");
}

// The planner flags (those of `arborist plan`, the workload's defaults applied) as the control
// layer's registers; the chip's own bounds are checked here.
void set_planner(PlanQuery& q, const PlannerFlags& p, const po::variables_map& vm) {
  namespace f = regmap::field;
  q.variant = chip_variant(p.planner);
  if (p.max_trees > 255) throw InputError(cli::flag(vm, "max-trees"), "expected an integer from 1 to 255");
  q.num_trees = static_cast<uint32_t>(p.max_trees);
  q.beta = *p.beta;
  if (!(q.beta > 0)) throw InputError(cli::flag(vm, "beta"), "expected a finite number > 0");
  const int nb = p.histogram_bins;
  if (nb > (1 << 15)) throw InputError(cli::flag(vm, "histogram-bins"), "expected an integer from 2 to 32768");
  int log2 = 0;
  while ((1 << log2) < nb) ++log2;
  if ((1 << log2) != nb)
    throw InputError(cli::flag(vm, "histogram-bins"), "the Split Detector's bins are a power of two");
  q.planner_opts = regmap::set<f::PLANNER_OPTS_SPLIT_HISTOGRAM>(q.planner_opts, p.split_histogram);
  q.planner_opts = regmap::set<f::PLANNER_OPTS_PARENTS_ALL_TREES>(q.planner_opts, p.parents_all_trees);
  q.planner_opts = regmap::set<f::PLANNER_OPTS_HIST_BINS_LOG2>(q.planner_opts, static_cast<uint32_t>(log2));
  q.planner_opts = regmap::set<f::PLANNER_OPTS_TERMINATION_CHECK>(q.planner_opts, p.termination_check);
  q.planner_opts = regmap::set<f::PLANNER_OPTS_HEURISTIC>(q.planner_opts, p.heuristic);
  q.iterations = static_cast<uint32_t>(p.iterations);
}

// `arborist-vp sweep|plot|explore ...`: these tools are Python (vp/apps/sweep/arborist_COMMAND.py),
// beside this binary in the build tree (sweep/) and in the install tree (../share/arborist-vp/sweep/).
// They run this binary (ARBORIST_VP) for each point. Returns only when the exec failed.
int exec_tool(int argc, char** argv) {
  namespace fs = std::filesystem;
  const std::string cmd = argv[1];
  const std::string file = "arborist_" + cmd + ".py";
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError(cmd, "cannot find this binary (/proc/self/exe): " + ec.message());
  const fs::path dir = exe.parent_path();
  fs::path script;
  for (const fs::path& cand : {dir / "sweep" / file, dir / ".." / "share" / "arborist-vp" / "sweep" / file})
    if (fs::is_regular_file(cand, ec)) {
      script = cand.lexically_normal();
      break;
    }
  if (script.empty())
    throw InputError(cmd, "the " + cmd + " tool " + file + " is not installed next to " + exe.string() +
                              " (sweep/ or ../share/arborist-vp/sweep/)");
  const char* env_python = std::getenv("ARBORIST_PYTHON");
  const std::string python = env_python && *env_python ? env_python : "python3";
  setenv("ARBORIST_VP", exe.c_str(), 1);
  std::vector<char*> args = {const_cast<char*>(python.c_str()), const_cast<char*>(script.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execvp(python.c_str(), args.data());
  throw InputError(cmd, "cannot run " + python + " (set ARBORIST_PYTHON): " + std::strerror(errno));
}

int run(int argc, char** argv) {
  if (argc >= 2 &&
      (std::string(argv[1]) == "sweep" || std::string(argv[1]) == "plot" || std::string(argv[1]) == "explore"))
    return exec_tool(argc, argv);
  ParamSet params;
  declare_platform_params(params);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::FILE* out = argc < 2 ? stderr : stdout;
    std::fputs(kCommands, out);
    std::fputs("\n", out);
    std::fputs(run_help().c_str(), out);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  const std::string cmd = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (cmd == "--version" || cmd == "-V") {
    std::printf("arborist-vp %s (SystemC %s, commit %s)\n", build_info::version(), sc_core::sc_release(),
                build_info::commit());
    return 0;
  }
  // --help answers before anything else is checked.
  if (cmd == "params") {
    if (cli::asks_for_help(args))
      return std::fputs(cli::help_text("usage: arborist-vp params [--preset NAME] [--set NAME=VALUE] [--config FILE] "
                                       "[--format listing|cfg]\n  Lists every parameter: its value (after the presets, "
                                       "--set and --config), its default, [unit range] and description.",
                                       params_options(), kListExitCodes)
                            .c_str(),
                        stdout),
             kExitOk;
    const po::options_description desc = params_options();  // parsed_options points at it
    const po::parsed_options parsed = cli::parse(args, desc, " of params (see arborist-vp params --help)");
    const po::variables_map vm = cli::store(parsed);
    const std::string format = text(vm, "format");
    if (format != "listing" && format != "cfg") throw InputError("--format " + format, "expected listing or cfg");
    for (const auto& [k, name] : cli::in_order(parsed, {"preset"})) apply_preset(params, name);
    for (const auto& [kind, v] : cli::in_order(parsed, {"set", "config"})) {
      if (kind == "set") params.set_assignment(v, "--set " + v);
      else params.load_file(v);
    }
    std::fputs((format == "cfg" ? params.config_text() : params.listing()).c_str(), stdout);
    return 0;
  }
  if (cmd == "presets") {
    if (cli::asks_for_help(args))
      return std::fputs(cli::help_text("usage: arborist-vp presets\n  Lists the presets and the parameters each sets.",
                                       presets_options(), kListExitCodes)
                            .c_str(),
                        stdout),
             kExitOk;
    cli::parse(args, presets_options(), " of presets (see arborist-vp presets --help)");
    for (const Preset& pr : presets()) {
      std::printf("%s: %s\n", pr.name.c_str(), pr.description.c_str());
      for (const auto& [k, v] : pr.settings) std::printf("  %s = %s\n", k.c_str(), v.c_str());
    }
    return 0;
  }
  if (cmd != "run")
    throw InputError(cmd, "unknown command (run, sweep, plot, explore, params, presets; see arborist-vp --help)");
  if (cli::asks_for_help(args)) return std::fputs(run_help().c_str(), stdout), kExitOk;

  const po::options_description desc = run_options();  // parsed_options points at it
  const po::parsed_options parsed = cli::parse(args, desc, " of run (see arborist-vp run --help)");
  const po::variables_map vm = cli::store(parsed);
  std::vector<std::string> preset_list;
  for (const auto& [k, name] : cli::in_order(parsed, {"preset"})) {
    apply_preset(params, name);
    preset_list.push_back(name);
  }
  std::string firmware = text(vm, "firmware"), trace = text(vm, "trace");
  const uint64_t max_instructions = given(vm, "max-instructions") ? parse_count("--max-instructions",
                                                                                text(vm, "max-instructions"))
                                                                   : 0;
  const sc_core::sc_time max_time = given(vm, "max-time") ? parse_time(text(vm, "max-time")) : sc_core::SC_ZERO_TIME;
  int gdb_port = -1;
  if (given(vm, "gdb")) {
    const std::string v = text(vm, "gdb");
    gdb_port = v == "0" ? 0 : static_cast<int>(parse_count("--gdb", v));
    if (gdb_port > 65535) throw InputError("--gdb " + v, "not a TCP port");
  }
  const bool quiet = vm["quiet"].as<bool>();
  const std::string workload = text(vm, "workload"), json_path = text(vm, "json"), svg_path = text(vm, "svg");
  LogLevels log_levels;
  for (const auto& [k, v] : cli::in_order(parsed, {"log-level"})) log_levels.parse(v, "--log-level " + v);
  PlanQuery query;
  query.flags = static_cast<uint32_t>(parse_integer("--plan-flags", text(vm, "plan-flags"), 0, 127));
  const std::string kd_build = text(vm, "kd-build");
  std::optional<EnergyBaseline> energy_baseline;
  if (given(vm, "baseline")) {
    if (workload.empty()) throw InputError("--baseline", "needs --workload (a chip query's result)");
    energy_baseline = read_energy_baseline(text(vm, "baseline"));
  }
  // HQD_CTRL: the query distributor's sets (the chip checks them) and the discard switch.
  std::vector<std::pair<std::string, std::string>> hqd_options;
  if (given(vm, "hqd-sets")) {
    const long long sets = parse_integer("--hqd-sets", text(vm, "hqd-sets"), 0, 65535);
    query.hqd_ctrl = regmap::set<regmap::field::HQD_CTRL_SETS>(query.hqd_ctrl, static_cast<uint32_t>(sets));
    hqd_options.emplace_back("hqd_sets", std::to_string(sets));
  }
  if (given(vm, "discard")) {
    const std::string d = text(vm, "discard");
    if (d != "on" && d != "off") throw InputError("--discard " + d, "expected on or off");
    query.hqd_ctrl = regmap::set<regmap::field::HQD_CTRL_DISCARD>(query.hqd_ctrl, d == "on" ? 1u : 0u);
    hqd_options.emplace_back("discard", d);
  }
  if (given(vm, "lookahead") && workload.empty())
    throw InputError("--lookahead", "programs a planning query: it needs --workload");
  if ((given(vm, "hqd-sets") || given(vm, "discard")) && workload.empty())
    throw InputError(given(vm, "hqd-sets") ? "--hqd-sets" : "--discard",
                     "programs a planning query: it needs --workload");
  if (kd_build != "chip" && kd_build != "host")
    throw InputError("--kd-build " + kd_build, "expected chip (the on-chip constructor) or host (the RV32 core)");
  // The problem and the planner, as `arborist plan` reads them; the planner the chip must run.
  const ProblemFlags problem_flags = read_problem_flags(vm);
  const PlannerFlags planner_flags = read_planner_flags(vm);
  const std::string& planner = planner_flags.planner;
  chip_variant(planner);
  log_levels.install();
  // --rtl after the presets; then --set and --config in command-line order.
  if (given(vm, "rtl"))
    for (const std::string& b : rtl_list(text(vm, "rtl")))
      params.set_assignment("accel." + b + ".model=rtl", "--rtl " + text(vm, "rtl"));
  for (const auto& [kind, v] : cli::in_order(parsed, {"set", "config"})) {
    if (kind == "set") params.set_assignment(v, "--set " + v);
    else params.load_file(v);
  }
  if (firmware.empty() && !workload.empty()) firmware = ARBORIST_PLAN_FIRMWARE;
  if (firmware.empty()) throw InputError("run", "--firmware FILE.elf (or --workload NAME) is required");

  // Every output is checked before any work, and written to a temporary file renamed into place.
  OutputFile json_out, trace_out, uart_out;
  if (!json_path.empty()) json_out = OutputFile(json_path, "--json");
  OutputFile svg_out;
  if (!svg_path.empty()) {
    if (workload.empty()) throw InputError("--svg " + svg_path, "draws a planning query: it needs --workload");
    svg_out = OutputFile(svg_path, "--svg");
    query.trees = true;
  }
  OutputFile samples_out;
  if (!problem_flags.samples_out.empty()) {
    if (workload.empty())
      throw InputError("--samples-out " + problem_flags.samples_out,
                       "writes a planning query's samples: it needs --workload");
    samples_out = OutputFile(problem_flags.samples_out, "--samples-out");
  }
  if (!trace.empty()) {
    std::string path = trace;
    if (path.size() <= 4 || path.substr(path.size() - 4) != ".vcd") path += ".vcd";  // SystemC appends it
    trace_out = OutputFile(path, "--trace", ".vcd");
  }
  std::vector<Wave> waves;
  if (given(vm, "wave")) {
    const std::string wave = text(vm, "wave");
    if (wave.size() <= 4 || wave.substr(wave.size() - 4) != ".fst")
      throw InputError("--wave " + wave, "expected a file name ending in .fst");
    std::vector<std::string> blocks;
    for (const std::string& b : ArboristAccel::rtl_blocks())
      if (params.get("accel." + b + ".model") == "rtl") blocks.push_back(b);
    if (blocks.empty())
      throw InputError("--wave " + wave, "dumps the RTL blocks' signals, and no block runs its RTL: choose them with "
                                         "--rtl LIST|all (blocks with RTL: " + rtl_names() + ")");
    const std::string stem = wave.substr(0, wave.size() - 4);
    for (const std::string& b : blocks) {
      const std::string base = blocks.size() == 1 ? stem : stem + "." + b;
      waves.push_back({b, OutputFile(base + ".fst", "--wave", ".fst"), OutputFile(base + ".gtkw", "--wave", ".gtkw")});
    }
  }
  if (params.get("platform.uart.output") != "-") uart_out = OutputFile(params.get("platform.uart.output"), "platform.uart.output");

  g_building = "the firmware image " + firmware;
  const ElfImage image = load_elf(firmware);  // refuses a missing, truncated or non-RISC-V file
  results::Provenance provenance = build_provenance("arborist-vp");
  provenance.platform = platform_provenance(firmware, preset_list, params);
  g_building = "the platform from its parameters (see arborist-vp params)";
  ArboristSoc soc("soc", params, uart_out.temp_path());
  const std::vector<MemoryWindow> ram_window = {{soc.ram_base(), static_cast<uint32_t>(soc.ram.size()), soc.ram.data(), "ram"}};
  place_elf(image, ram_window);
  check_tohost(image, ram_window);  // an exit word the core could never see would run forever
  CoreRunner& cpu = *soc.cpu;
  cpu.core().reset(image.entry);
  if (auto th = image.symbol("tohost")) cpu.set_tohost(*th);
  // A planning query: the workload, its samples and the parameter block in RAM.
  std::unique_ptr<Workload> wl;
  PlanLayout layout;
  if (!workload.empty()) {
    // The chip computes in float32: the user's points are rounded as `arborist plan --precision
    // float32` rounds them, and the rounding is reported.
    Problem problem = resolve_problem(workload, problem_flags, true);
    provenance.problem = problem_provenance(problem_flags, problem);
    query.start = problem.start;
    query.goal = problem.goal;
    query.edge = problem.edge;
    query.samples = std::move(problem.samples);
    query.radius = problem.radius;
    query.seed = problem_flags.seed;  // the batch sampler's (IAFMT*, IABFMT*)
    set_planner(query, planner_flags.with_defaults(problem.workload.spec), vm);
    query.planner_opts =
        regmap::set<regmap::field::PLANNER_OPTS_KD_HOST_BUILD>(query.planner_opts, kd_build == "host" ? 1u : 0u);
    query.kd_bucket_size = static_cast<uint32_t>(params.get_unsigned("accel.kd.bucket_size"));
    if (given(vm, "lookahead"))
      query.lookahead = static_cast<uint32_t>(parse_integer("--lookahead", vm["lookahead"].as<std::string>(), 0, 255));
    else if (params.get_bool("accel.lpe.enabled"))
      query.lookahead = static_cast<uint32_t>(problem.workload.spec.lookahead);
    provenance.planner = planner_provenance(planner_flags.with_defaults(problem.workload.spec),
                                            {{"kd_build", kd_build},
                                             {"plan_flags", std::to_string(query.flags)},
                                             {"lookahead", std::to_string(query.lookahead)}});
    provenance.planner->options.insert(provenance.planner->options.end(), hqd_options.begin(), hqd_options.end());
    if (!quiet && rounded_any(problem))
      std::fprintf(stderr, "arborist-vp: rounded to float32 (the chip's format): %s\n",
                   rounding_summary(problem).c_str());
    wl = std::make_unique<Workload>(std::move(problem.workload));
    g_building = "the planning query in system RAM (--workload " + workload + ")";
    layout = place_plan(*wl, query, soc.ram, soc.ram_base());
  }
  cpu.set_limits(max_instructions, max_time);
  // --timeline and --trace: the blocks record into it (the trace's accelerator signals come from
  // it); null, they do not.
  std::unique_ptr<Timeline> timeline;
  if (given(vm, "timeline") || !trace_out.empty())
    soc.accel->set_timeline((timeline = std::make_unique<Timeline>()).get());
  std::unique_ptr<GdbBridge> gdb;
  if (gdb_port >= 0) gdb = std::make_unique<GdbBridge>(soc, static_cast<uint16_t>(gdb_port));

  sc_core::sc_trace_file* tf = nullptr;
  if (!trace_out.empty()) {
    const std::string& tmp = trace_out.temp_path();
    tf = sc_core::sc_create_vcd_trace_file(tmp.substr(0, tmp.size() - 4).c_str());
    if (!tf) throw InputError(trace, "cannot create the trace file");
    sc_core::sc_trace(tf, soc.accel_irq, "accel_irq");
    sc_core::sc_trace(tf, cpu.mtip_sig, "mtip");
    sc_core::sc_trace(tf, cpu.msip_sig, "msip");
    sc_core::sc_trace(tf, cpu.wfi_sig, "wfi");
  }

  // --wave: each RTL block dumps its signals to its own FST file (its own clock count).
  const std::vector<ArboristAccel::ActiveRtl> rtl_active = soc.accel->rtl_blocks_active();
  for (Wave& w : waves)
    for (const ArboristAccel::ActiveRtl& a : rtl_active)
      if (a.block == w.block) a.model->trace(w.fst.temp_path());

  g_building = "the simulation";
  const auto t0 = std::chrono::steady_clock::now();
  // Once the firmware has run, its console output and the traces are kept, however the run ends.
  const auto keep_run_outputs = [&] {
    if (tf) {
      sc_core::sc_close_vcd_trace_file(tf);
      const std::string why = add_accel_signals(trace_out.temp_path(), *timeline);
      if (!why.empty()) throw InputError("--trace " + trace_out.path(), why);
    }
    tf = nullptr;
    soc.uart->flush();
    uart_out.commit();
    trace_out.commit();
    for (const ArboristAccel::ActiveRtl& a : rtl_active) a.model->trace("");
    for (Wave& w : waves) {
      if (w.kept) continue;
      const rtl::WaveInfo info = rtl::read_fst(w.fst.temp_path());
      std::ofstream g(w.gtkw.temp_path());
      g << rtl::gtkw_text(std::filesystem::absolute(w.fst.path()).string(), w.block, info.signals);
      g.close();
      if (!g) throw InputError("--wave " + w.gtkw.path(), "cannot write the GTKWave save file");
      w.fst.commit();
      w.gtkw.commit();
      if (!quiet)
        std::fprintf(stderr, "arborist-vp: the RTL %s's signals: %s (%zu in GTKWave's %s)\n", w.block.c_str(),
                     w.fst.path().c_str(), info.signals.size(), w.gtkw.path().c_str());
      w.kept = true;
    }
  };
  try {
    sc_core::sc_start();
  } catch (...) {
    keep_run_outputs();
    throw;
  }
  const double host_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  keep_run_outputs();

  // The process's exit code keeps the VP's own outcomes apart from the firmware's code (which
  // the summary and the JSON give as it is): see kExitCodes.
  int code = 0;
  const bool exited = cpu.outcome() == CoreRunner::Outcome::Exited;
  const int firmware_code = exited ? cpu.exit_code() : 0;
  switch (cpu.outcome()) {
    case CoreRunner::Outcome::Exited: code = firmware_code == 0 ? kExitOk : kExitFirmwareFailed; break;
    case CoreRunner::Outcome::Running:
      code = kExitAsleepForever;
      std::fprintf(stderr, "arborist-vp: the simulation ran out of events: the core sleeps in wfi at pc 0x%08x and nothing can wake it\n",
                   cpu.core().pc());
      break;
    default:
      code = cpu.exit_code();  // the runner's own outcome: kExitFault, kExitInstructionLimit, kExitTimeLimit
      std::fprintf(stderr, "arborist-vp: %s\n", cpu.message().c_str());
  }
  if (!samples_out.empty()) {
    std::ofstream so(samples_out.temp_path());
    so << samples_out_text(workload, query.samples, problem_flags.seed);
    so.close();
    if (!so) throw InputError("--samples-out " + problem_flags.samples_out, "cannot write the samples");
    samples_out.commit();
  }
  if (wl) {
    const ControlUnit::Summary& sm = soc.accel->control.summary();
    const CounterList& names = soc.accel->control.counters();
    const PlanReadback rb = read_plan_result(layout, soc.ram, names.entries().size());
    const double hz = params.get_double("accel.clock_hz");
    const uint64_t cycles = soc.accel->control.cycles_so_far();  // an unfinished query: so far
    const double latency_ms = cycles / hz * 1e3;
    if (!quiet) {
      // A query that the run stopped before it ended has no result to print (the JSON says UNFINISHED).
      char result[96];
      if (!sm.done && !sm.error) std::snprintf(result, sizeof result, "the query did not finish (UNFINISHED)");
      else if (sm.error) std::snprintf(result, sizeof result, "error %s", regmap::to_string(static_cast<regmap::ErrorCode>(sm.error)));
      else if (rb.found) std::snprintf(result, sizeof result, "path found, cost %.9g, %u states", rb.cost, rb.points);
      else std::snprintf(result, sizeof result, "no path");
      std::fprintf(stderr, "arborist-vp: %s: %s, %llu accelerator cycles%s (%.4f ms at %.0f MHz)%s%s\n",
                   workload.c_str(), result, static_cast<unsigned long long>(cycles),
                   sm.done || sm.error ? "" : " so far", latency_ms, hz / 1e6, sm.message.empty() ? "" : "; ",
                   sm.message.c_str());
    }
    if (!json_out.empty()) {
      results::QueryRecord rec = query_record(sm, cycles, names, rb, hz, workload, query.samples.size(), kd_build,
                                              cpu, code, std::move(provenance));
      rec.energy = energy_record(params, rec.counters, cycles, energy_baseline);
      write_json(json_out, to_text(rec));
    }
    if (!svg_out.empty()) {
      // The chip's trees and path as the firmware left them in RAM (result and trees dump).
      PlanPicture pic;
      pic.planner = planner + " on the chip";
      pic.start = &query.start;
      pic.goal = &query.goal;
      pic.samples = &query.samples;
      pic.success = rb.found && code == 0;
      pic.path_cost = rb.cost;
      for (const auto& st : rb.states) pic.waypoints.emplace_back(st.begin(), st.end());
      pic.parent = rb.parent;
      pic.owner = rb.owner;
      std::ofstream sv(svg_out.temp_path());
      sv << plan_svg(*wl, pic);
      sv.close();
      if (!sv) throw InputError("--svg " + svg_path, "cannot write the drawing");
      svg_out.commit();
    }
  }
  if (!wl && !json_out.empty()) write_json(json_out, to_text(run_record(firmware, cpu, code, std::move(provenance))));
  // After the result: a timeline that cannot be written loses nothing else.
  if (timeline && given(vm, "timeline")) {
    timeline->set_end(sc_core::sc_time_stamp());
    const std::string why = timeline->write(text(vm, "timeline"));
    if (!why.empty()) {
      std::fprintf(stderr, "arborist-vp: error: --timeline %s: %s\n", text(vm, "timeline").c_str(), why.c_str());
      code = kExitBadInput;
    }
  }
  if (!quiet) {
    // The core's speed over the host time it was awake: while it sleeps in WFI the host
    // simulates the rest of the platform, which says nothing about the core.
    char speed[128];
    const double awake_s = host_s - cpu.asleep_host_seconds();
    const double mips = awake_s > 0 ? cpu.core().retired() / awake_s / 1e6 : 0.0;
    if (cpu.asleep_cycles() == 0) std::snprintf(speed, sizeof speed, "%.1f MIPS", mips);
    else
      std::snprintf(speed, sizeof speed, "%.1f MIPS awake; asleep in wfi %.1f%% of the cycles", mips,
                    100.0 * static_cast<double>(cpu.asleep_cycles()) / static_cast<double>(std::max<uint64_t>(cpu.core().cycle(), 1)));
    const std::string how = exited ? "firmware exit code " + std::to_string(firmware_code) + ", exit code " + std::to_string(code)
                                   : "exit code " + std::to_string(code) + " (the firmware did not exit)";
    std::fprintf(stderr, "arborist-vp: %s, %s; %llu instructions, %llu cycles, simulated %s, host %.3f s (%s)\n",
                 firmware.c_str(), how.c_str(), static_cast<unsigned long long>(cpu.core().retired()),
                 static_cast<unsigned long long>(cpu.core().cycle()), sc_core::sc_time_stamp().to_string().c_str(), host_s, speed);
  }
  return code;
}

}  // namespace

// SystemC prints its banner in sc_elab_and_sim, before sc_main runs: the switch that silences
// it has to be set before that, so the tool has its own main.
int main(int argc, char** argv) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);
  return sc_core::sc_elab_and_sim(argc, argv);
}

int sc_main(int argc, char** argv) {
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  // Messages go through sc_report; a warning must not stop the run, an error ends it cleanly.
  sc_core::sc_report_handler::set_actions(sc_core::SC_ERROR, sc_core::SC_DISPLAY | sc_core::SC_THROW);
  try {
    return run(argc, argv);
  } catch (const InputError& e) {
    std::fprintf(stderr, "arborist-vp: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "arborist-vp: error: %s: out of memory (the input is too large for this host)\n", g_building.c_str());
    return kExitBadInput;
  } catch (const sc_core::sc_report& e) {
    std::fprintf(stderr, "arborist-vp: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arborist-vp: error: %s\n", e.what());
    return kExitBadInput;
  }
}
