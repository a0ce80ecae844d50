// `arborist-vp`: the virtual chip's front end.
//   arborist-vp run --firmware FILE.elf [--set key=value ...] [--config FILE] [--max-instructions N]
//                   [--max-time T] [--trace FILE.vcd] [--gdb PORT] [--json FILE]
//   arborist-vp run --workload NAME [...]
//   arborist-vp params | presets | --version | COMMAND --help
// Exit codes (kExit* below): 0 the firmware exited with 0, 1 it exited with another code (given
// in the summary and the JSON), 2 bad input, 3 the core faulted, 4 --max-instructions reached,
// 5 --max-time reached, 6 the core sleeps and nothing can wake it, 7 gdb killed the run.
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <systemc>

#include <cmath>
#include <fstream>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/vp/loader/elf_loader.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/vp/soc/plan_loader.hpp"
#include "arborist/workloads/plan_svg.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"
#include "arborist/vp/soc/gdb_bridge.hpp"
#include "arborist/vp/soc/log_levels.hpp"
#include "arborist/vp/soc/output_file.hpp"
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

const char* kCommands = R"(usage:
  arborist-vp run --firmware FILE.elf [options]   run a firmware image on the platform
  arborist-vp run --workload NAME [options]       plan on the accelerator: the plan firmware programs it
  arborist-vp params [--preset NAME]              list every parameter and its default (after a preset)
  arborist-vp presets                             list the presets
  arborist-vp --version                           the version of this build
  arborist-vp COMMAND --help                      the options of one command
)";

const char* kParamsUsage = R"(usage: arborist-vp params [--preset NAME]
  Lists every parameter: its value (after the preset), its default, [unit range] and description.
  --preset NAME           apply a preset first (see arborist-vp presets)
)";

const char* kPresetsUsage = R"(usage: arborist-vp presets
  Lists the presets and the parameters each sets.
)";

const char* kRunUsage = R"(usage: arborist-vp run --firmware FILE.elf | --workload NAME [options]

run options:
  --set NAME=VALUE        override a parameter (repeatable; see arborist-vp params)
  --config FILE           parameters from a file: NAME = VALUE lines, # comments
  --max-instructions N    stop after N retired instructions (exit code 4)
  --max-time T            stop at simulated time T, e.g. 10ms, 500us, 2s (exit code 5); a
                          time below the resolution (1 ps) is refused
  --json FILE             the outcome: firmware_exit_code, instructions, cycles (with
                          --workload: the query's result, below)
  --trace FILE.vcd        write a VCD of the platform's signals
  --gdb PORT              wait for gdb-multiarch on 127.0.0.1:PORT (0: any free port); after
                          a detach the run goes on and the next gdb may attach; kill: exit 7
  --quiet                 no run summary on stderr
  --log-level LEVEL       messages shown: error, warning, info (default) or debug; or one
                          module's, TYPE=LEVEL (e.g. arborist/vp/control=debug; repeatable)
  --preset NAME           apply a preset before --set/--config (asic-tigris, asic-tigris+pqr)

planning (--workload): the firmware defaults to the plan image of this build
  --workload NAME         2d-city, 2d-maze, 3d-drone, 5d-arm, 7d-arm (as `arborist plan`)
  --map FILE              the workload's map file (default: the embedded generator)
  --seed N                sample seed (default 1)      --samples N   sample count (default: the paper's)
  --samples-in FILE       samples from a file (as `arborist plan --samples-out` wrote them)
  --scenario K            Moving AI scenario / arm test index
  --edge-check MODE       traversal (default) or discrete:RES
  --json FILE             the result: success, path_cost, path, cycles, latency_ms, counters
  --svg FILE              draw the map, the chip's trees (one colour each) and its path, from
                          what the firmware wrote (the result and the trees dump at TREE_ADDR)
  --planner NAME          fmt (default) | arborist | bfmt: the variant the firmware programs
  --max-trees N           Arborist: NUM_TREES, at most the Tree Units (default: the workload's)
  --beta B                Arborist: the split threshold factor (default: the workload's)
  --split gap|histogram   Arborist: the Split Detector's gap test or histogram (default gap)
  --histogram-bins N      Arborist: histogram bins per axis, a power of two (default 256)
  --parents own|all       Arborist: candidate parents from z's own tree (default) or every tree
  --no-termination-check  Arborist ablation: stop when the goal is first reached
  --no-heuristic          Arborist ablation: the cross-tree check with h = 0
  --plan-flags BITS       test switches of the plan firmware: 1 poll STATUS instead of WFI,
                          2 write START twice, 4 program no spill regions, 8 compute until
                          the interrupt handler runs, 16 ABORT after a delay loop

exit codes: 0 the firmware exited with 0; 1 it exited with another code (the summary and the
JSON's firmware_exit_code give it); 2 bad input; 3 the core faulted; 4 --max-instructions;
5 --max-time; 6 the core sleeps in WFI and nothing can wake it; 7 gdb killed the run
)";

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

// The planner flags of `arborist plan`, as the control layer's registers.
void set_planner(PlanQuery& q, const Workload& w, const std::string& planner, const std::string& max_trees,
                 const std::string& beta, const std::string& split, const std::string& bins, const std::string& parents) {
  namespace f = regmap::field;
  if (planner == "fmt") q.variant = static_cast<uint32_t>(regmap::Variant::FMT);
  else if (planner == "arborist") q.variant = static_cast<uint32_t>(regmap::Variant::ARBORIST);
  else if (planner == "bfmt") q.variant = static_cast<uint32_t>(regmap::Variant::BFMT);
  else throw InputError("--planner " + planner, "unknown planner on the chip (fmt, arborist, bfmt)");
  q.num_trees = static_cast<uint32_t>(
      parse_integer("--max-trees", max_trees.empty() ? std::to_string(w.spec.max_tree) : max_trees, 1, 255));
  if (!beta.empty()) {
    char* end = nullptr;
    q.beta = std::strtod(beta.c_str(), &end);
    if (beta.empty() || *end != '\0' || !std::isfinite(q.beta) || !(q.beta > 0))
      throw InputError("--beta " + beta, "expected a finite number > 0");
  } else {
    q.beta = w.spec.beta;
  }
  if (split != "gap" && split != "histogram") throw InputError("--split " + split, "expected gap or histogram");
  if (parents != "own" && parents != "all") throw InputError("--parents " + parents, "expected own or all");
  const long long nb = parse_integer("--histogram-bins", bins, 2, 1 << 15);
  int log2 = 0;
  while ((1LL << log2) < nb) ++log2;
  if ((1LL << log2) != nb) throw InputError("--histogram-bins " + bins, "the Split Detector's bins are a power of two");
  q.planner_opts = regmap::set<f::PLANNER_OPTS_SPLIT_HISTOGRAM>(q.planner_opts, split == "histogram");
  q.planner_opts = regmap::set<f::PLANNER_OPTS_PARENTS_ALL_TREES>(q.planner_opts, parents == "all");
  q.planner_opts = regmap::set<f::PLANNER_OPTS_HIST_BINS_LOG2>(q.planner_opts, static_cast<uint32_t>(log2));
}


int run(int argc, char** argv) {
  ParamSet params;
  declare_platform_params(params);
  const auto help = [](const std::string& a) { return a == "--help" || a == "-h"; };
  if (argc < 2 || help(argv[1])) {
    std::FILE* out = argc < 2 ? stderr : stdout;
    std::fputs(kCommands, out);
    std::fputs("\n", out);
    std::fputs(kRunUsage, out);
    return argc < 2 ? kExitBadInput : 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "--version" || cmd == "-V") {
    std::printf("arborist-vp %s (SystemC %s)\n", ARBORIST_VP_VERSION, sc_core::sc_release());
    return 0;
  }
  if (cmd == "params") {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (help(a)) return std::fputs(kParamsUsage, stdout), 0;
      if (a == "--preset" && i + 1 < argc) apply_preset(params, argv[++i]);
      else throw InputError(a, "unknown option of params (--preset NAME; see arborist-vp params --help)");
    }
    std::fputs(params.listing().c_str(), stdout);
    return 0;
  }
  if (cmd == "presets") {
    for (int i = 2; i < argc; ++i) {
      if (help(argv[i])) return std::fputs(kPresetsUsage, stdout), 0;
      throw InputError(argv[i], "unknown option of presets (see arborist-vp presets --help)");
    }
    for (const Preset& pr : presets()) {
      std::printf("%s: %s\n", pr.name.c_str(), pr.description.c_str());
      for (const auto& [k, v] : pr.settings) std::printf("  %s = %s\n", k.c_str(), v.c_str());
    }
    return 0;
  }
  if (cmd != "run") throw InputError(cmd, "unknown command (run, params, presets; see arborist-vp --help)");
  for (int i = 2; i < argc; ++i)
    if (help(argv[i])) return std::fputs(kRunUsage, stdout), 0;

  std::string firmware, trace;
  uint64_t max_instructions = 0;
  sc_core::sc_time max_time = sc_core::SC_ZERO_TIME;
  int gdb_port = -1;
  bool quiet = false;
  std::string svg_path;
  std::string workload, map_path, samples_in, json_path, edge_check, seed_text = "1", samples_text, scenario_text = "-1";
  std::vector<std::pair<std::string, std::string>> sets;  // applied after the preset
  PlanQuery query;
  std::string planner = "fmt", max_trees_text, beta_text, split = "gap", bins_text = "256", parents = "own";
  LogLevels log_levels;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a, "needs a value");
      return argv[++i];
    };
    if (a == "--firmware") firmware = value();
    else if (a == "--set") sets.emplace_back("set", value());
    else if (a == "--config") sets.emplace_back("config", value());
    else if (a == "--preset") apply_preset(params, value());
    else if (a == "--workload") workload = value();
    else if (a == "--map") map_path = value();
    else if (a == "--seed") seed_text = value();
    else if (a == "--samples") samples_text = value();
    else if (a == "--samples-in") samples_in = value();
    else if (a == "--scenario") scenario_text = value();
    else if (a == "--edge-check") edge_check = value();
    else if (a == "--json") json_path = value();
    else if (a == "--svg") svg_path = value();
    else if (a == "--planner") planner = value();
    else if (a == "--max-trees") max_trees_text = value();
    else if (a == "--beta") beta_text = value();
    else if (a == "--split") split = value();
    else if (a == "--histogram-bins") bins_text = value();
    else if (a == "--parents") parents = value();
    else if (a == "--no-termination-check") query.planner_opts &= ~regmap::field::PLANNER_OPTS_TERMINATION_CHECK::mask;
    else if (a == "--no-heuristic") query.planner_opts &= ~regmap::field::PLANNER_OPTS_HEURISTIC::mask;
    else if (a == "--plan-flags") query.flags = static_cast<uint32_t>(parse_integer(a, value(), 0, 31));
    else if (a == "--max-instructions") max_instructions = parse_count(a, value());
    else if (a == "--max-time") max_time = parse_time(value());
    else if (a == "--trace") trace = value();
    else if (a == "--gdb") {
      const std::string v = value();
      gdb_port = v == "0" ? 0 : static_cast<int>(parse_count(a, v));
      if (gdb_port > 65535) throw InputError(a + " " + v, "not a TCP port");
    }
    else if (a == "--quiet") quiet = true;
    else if (a == "--log-level") {
      const std::string v = value();
      log_levels.parse(v, a + " " + v);
    }
    else throw InputError(a, "unknown option of run (see arborist-vp run --help)");
  }
  log_levels.install();
  for (const auto& [kind, v] : sets) {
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
  if (!trace.empty()) {
    std::string path = trace;
    if (path.size() <= 4 || path.substr(path.size() - 4) != ".vcd") path += ".vcd";  // SystemC appends it
    trace_out = OutputFile(path, "--trace", ".vcd");
  }
  if (params.get("platform.uart.output") != "-") uart_out = OutputFile(params.get("platform.uart.output"), "platform.uart.output");

  g_building = "the firmware image " + firmware;
  const ElfImage image = load_elf(firmware);  // refuses a missing, truncated or non-RISC-V file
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
    WorkloadOptions wo;
    wo.map_path = map_path;
    wo.scenario = static_cast<int>(parse_integer("--scenario", scenario_text, -1, 1 << 30));
    g_building = "the workload " + workload + (map_path.empty() ? "" : " from " + map_path);
    wl = std::make_unique<Workload>(load_workload(workload, wo));
    const int D = wl->dims();
    query.start = wl->start;
    query.goal = wl->goal;
    query.edge = edge_check.empty() ? wl->edge : EdgeMode::parse(edge_check);
    if (!samples_in.empty()) {
      g_building = "the samples of " + samples_in;
      query.samples = read_samples(samples_in, D);
      for (size_t i = 0; i < query.samples.size(); ++i) {
        for (int d = 0; d < D; ++d) query.samples.coords[i * D + d] = to_float_grid(query.samples.coords[i * D + d]);
        if (!wl->validator->valid(query.samples[i]))
          throw InputError(samples_in, "sample " + std::to_string(i + 1) + " lies outside the map or in an obstacle");
      }
    } else {
      const uint64_t n = samples_text.empty() ? wl->spec.samples : parse_count("--samples", samples_text);
      g_building = "--samples " + std::to_string(n);
      query.samples = sample_free(*wl->validator, n, static_cast<uint64_t>(parse_integer("--seed", seed_text, 0, 1LL << 62)));
    }
    set_planner(query, *wl, planner, max_trees_text, beta_text, split, bins_text, parents);
    query.radius = fmt_radius(D, query.samples.size(), wl->free_volume);
    if (!(query.radius > 0))
      throw InputError("--samples " + std::to_string(query.samples.size()),
                       "the connection radius r_n is 0 for fewer than 2 samples: use at least 2");
    if (const std::string e = edge_mode_error(*wl->validator, query.edge, query.radius); !e.empty())
      throw InputError("--edge-check " + (edge_check.empty() ? query.edge.str() : edge_check),
                       e + ": use a coarser --edge-check resolution");
    g_building = "the planning query in system RAM (--workload " + workload + ")";
    layout = place_plan(*wl, query, soc.ram, soc.ram_base());
  }
  cpu.set_limits(max_instructions, max_time);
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

  g_building = "the simulation";
  const auto t0 = std::chrono::steady_clock::now();
  // Once the firmware has run, its console output and the trace are kept, however the run ends.
  const auto keep_run_outputs = [&] {
    if (tf) sc_core::sc_close_vcd_trace_file(tf);
    tf = nullptr;
    soc.uart->flush();
    uart_out.commit();
    trace_out.commit();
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
      std::ofstream js(json_out.temp_path());
      if (!js) throw InputError("--json " + json_path, "cannot write the JSON result");
      char buf[64];
      js << "{\n  \"success\": " << (rb.found && code == 0 ? "true" : "false") << ",\n";
      if (rb.found) std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(rb.cost));
      else std::snprintf(buf, sizeof buf, "null");
      js << "  \"path_cost\": " << buf << ",\n  \"path\": [";
      for (size_t k = 0; k < rb.path.size(); ++k) js << (k ? ", " : "") << rb.path[k];
      js << "],\n  \"cycles\": " << cycles << ",\n";
      std::snprintf(buf, sizeof buf, "%.6f", latency_ms);
      js << "  \"latency_ms\": " << buf << ",\n";
      std::snprintf(buf, sizeof buf, "%.6f", sm.build_cycles / hz * 1e3);
      js << "  \"build\": {\"cycles\": " << sm.build_cycles << ", \"ms\": " << buf << "},\n";
      std::snprintf(buf, sizeof buf, "%.6f", sm.search_cycles / hz * 1e3);
      js << "  \"search\": {\"cycles\": " << sm.search_cycles << ", \"ms\": " << buf << "},\n";
      std::snprintf(buf, sizeof buf, "%.6f", sm.dma_cycles / hz * 1e3);
      js << "  \"dma\": {\"cycles\": " << sm.dma_cycles << ", \"ms\": " << buf << "},\n";
      js << "  \"workload\": \"" << workload << "\",\n";
      js << "  \"firmware_exit_code\": " << (exited ? std::to_string(firmware_code) : "null") << ",\n";
      js << "  \"samples\": " << query.samples.size() << ",\n";
      // A run stopped (time or instruction limit, a firmware fault) before its query ended says so.
      const char* error = sm.error ? regmap::to_string(static_cast<regmap::ErrorCode>(sm.error)) : sm.done ? "NONE" : "UNFINISHED";
      js << "  \"error\": \"" << error << "\",\n";
      // The counters as the DMA left them in RAM, under the names of the counter window.
      CounterList from_ram;
      const auto& e = names.entries();
      for (size_t k = 0; k < e.size(); ++k) from_ram.add(e[k].first, k < rb.counters.size() ? rb.counters[k] : e[k].second);
      js << "  \"counters\": ";
      from_ram.print_json(js);
      js << "\n}\n";
      js.close();
      if (!js) throw InputError("--json " + json_path, "cannot write the JSON result");
      json_out.commit();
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
  if (!wl && !json_out.empty()) {
    std::ofstream js(json_out.temp_path());
    static const char* const kOutcome[] = {"asleep_forever", "exited", "fault", "max_instructions", "max_time", "killed"};
    js << "{\n  \"success\": " << (exited && firmware_code == 0 ? "true" : "false") << ",\n";
    js << "  \"firmware\": \"" << firmware << "\",\n";
    js << "  \"outcome\": \"" << kOutcome[static_cast<int>(cpu.outcome())] << "\",\n";
    js << "  \"firmware_exit_code\": " << (exited ? std::to_string(firmware_code) : "null") << ",\n";
    js << "  \"exit_code\": " << code << ",\n";
    js << "  \"instructions\": " << cpu.core().retired() << ",\n  \"cycles\": " << cpu.core().cycle() << ",\n";
    js << "  \"simulated_ps\": " << sc_core::sc_time_stamp().value() << "\n}\n";
    js.close();
    if (!js) throw InputError("--json " + json_path, "cannot write the JSON result");
    json_out.commit();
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
