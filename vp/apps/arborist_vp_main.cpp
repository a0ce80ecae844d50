// `arborist-vp`: the virtual chip's front end.
//   arborist-vp run --firmware FILE.elf [--set key=value ...] [--config FILE] [--max-instructions N]
//                   [--max-time T] [--trace FILE.vcd] [--gdb PORT]
//   arborist-vp params
// The run exits with the firmware's exit code (tohost or semihosting SYS_EXIT). Exit codes of
// the VP itself: 2 bad input, 3 the core faulted (e.g. an illegal instruction with no trap
// handler), 4 --max-instructions reached, 5 --max-time reached, 6 the core sleeps and nothing
// can wake it.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include <cmath>
#include <fstream>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/vp/loader/elf_loader.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/vp/soc/plan_loader.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"
#include "arborist/vp/soc/arborist_soc.hpp"
#include "arborist/vp/soc/gdb_bridge.hpp"
#include "arborist/workloads/error.hpp"

using namespace arborist;
using namespace arborist::vp;

namespace {

const char* kUsage = R"(usage:
  arborist-vp run --firmware FILE.elf [options]   run a firmware image on the platform
  arborist-vp run --workload NAME [options]       plan on the accelerator: the plan firmware programs it
  arborist-vp params [--preset NAME]              list every parameter and its default (after a preset)
  arborist-vp presets                             list the presets

run options:
  --set NAME=VALUE        override a parameter (repeatable; see arborist-vp params)
  --config FILE           parameters from a file: NAME = VALUE lines, # comments
  --max-instructions N    stop after N retired instructions (exit code 4)
  --max-time T            stop at simulated time T, e.g. 10ms, 500us, 2s (exit code 5)
  --trace FILE.vcd        write a VCD of the platform's signals
  --gdb PORT              wait for gdb-multiarch on 127.0.0.1:PORT (0: any free port)
  --quiet                 no run summary on stderr
  --preset NAME           apply a preset before --set/--config (asic-tigris, asic-tigris+pqr)

planning (--workload): the firmware defaults to the plan image of this build
  --workload NAME         2d-city, 2d-maze, 3d-drone, 5d-arm, 7d-arm (as `arborist plan`)
  --map FILE              the workload's map file (default: the embedded generator)
  --seed N                sample seed (default 1)      --samples N   sample count (default: the paper's)
  --samples-in FILE       samples from a file (as `arborist plan --samples-out` wrote them)
  --scenario K            Moving AI scenario / arm test index
  --edge-check MODE       traversal (default) or discrete:RES
  --json FILE             the result: success, path_cost, path, cycles, latency_ms, counters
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
)";

sc_core::sc_time parse_time(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const std::string unit(end);
  double scale = 0;
  if (unit == "s") scale = 1;
  else if (unit == "ms") scale = 1e-3;
  else if (unit == "us") scale = 1e-6;
  else if (unit == "ns") scale = 1e-9;
  if (text.empty() || end == text.c_str() || scale == 0 || !(v > 0))
    throw InputError("--max-time " + text, "expected a positive time with a unit: s, ms, us or ns");
  return sc_core::sc_time(v * scale, sc_core::SC_SEC);
}

uint64_t parse_count(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-' || v == 0) throw InputError(flag + " " + text, "expected a positive integer");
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
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string cmd = argv[1];
  if (cmd == "params") {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--preset" && i + 1 < argc) apply_preset(params, argv[++i]);
      else throw InputError(a, "unknown option of params (--preset NAME)");
    }
    std::fputs(params.listing().c_str(), stdout);
    return 0;
  }
  if (cmd == "presets") {
    for (const Preset& pr : presets()) {
      std::printf("%s: %s\n", pr.name.c_str(), pr.description.c_str());
      for (const auto& [k, v] : pr.settings) std::printf("  %s = %s\n", k.c_str(), v.c_str());
    }
    return 0;
  }
  if (cmd != "run") throw InputError(cmd, "unknown command (run, params, presets)");

  std::string firmware, trace;
  uint64_t max_instructions = 0;
  sc_core::sc_time max_time = sc_core::SC_ZERO_TIME;
  int gdb_port = -1;
  bool quiet = false;
  std::string workload, map_path, samples_in, json_path, edge_check, seed_text = "1", samples_text, scenario_text = "-1";
  std::vector<std::pair<std::string, std::string>> sets;  // applied after the preset
  PlanQuery query;
  std::string planner = "fmt", max_trees_text, beta_text, split = "gap", bins_text = "256", parents = "own";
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
    else throw InputError(a, "unknown option (see arborist-vp --help)");
  }
  for (const auto& [kind, v] : sets) {
    if (kind == "set") params.set_assignment(v, "--set");
    else params.load_file(v);
  }
  if (firmware.empty() && !workload.empty()) firmware = ARBORIST_PLAN_FIRMWARE;
  if (firmware.empty()) throw InputError("run", "--firmware FILE.elf (or --workload NAME) is required");

  const ElfImage image = load_elf(firmware);  // refuses a missing, truncated or non-RISC-V file
  ArboristSoc soc("soc", params);
  place_elf(image, {{soc.ram_base(), static_cast<uint32_t>(soc.ram.size()), soc.ram.data(), "ram"}});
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
    wl = std::make_unique<Workload>(load_workload(workload, wo));
    const int D = wl->dims();
    query.start = wl->start;
    query.goal = wl->goal;
    query.edge = edge_check.empty() ? wl->edge : EdgeMode::parse(edge_check);
    if (!samples_in.empty()) {
      query.samples = read_samples(samples_in, D);
      for (size_t i = 0; i < query.samples.size(); ++i) {
        for (int d = 0; d < D; ++d) query.samples.coords[i * D + d] = to_float_grid(query.samples.coords[i * D + d]);
        if (!wl->validator->valid(query.samples[i]))
          throw InputError(samples_in, "sample " + std::to_string(i + 1) + " lies outside the map or in an obstacle");
      }
    } else {
      const uint64_t n = samples_text.empty() ? wl->spec.samples : parse_count("--samples", samples_text);
      query.samples = sample_free(*wl->validator, n, static_cast<uint64_t>(parse_integer("--seed", seed_text, 0, 1LL << 62)));
    }
    set_planner(query, *wl, planner, max_trees_text, beta_text, split, bins_text, parents);
    query.radius = fmt_radius(D, query.samples.size(), wl->free_volume);
    if (!(query.radius > 0))
      throw InputError("--samples " + std::to_string(query.samples.size()),
                       "the connection radius r_n is 0 for fewer than 2 samples: use at least 2");
    layout = place_plan(*wl, query, soc.ram, soc.ram_base());
  }
  cpu.set_limits(max_instructions, max_time);
  std::unique_ptr<GdbBridge> gdb;
  if (gdb_port >= 0) gdb = std::make_unique<GdbBridge>(cpu, static_cast<uint16_t>(gdb_port));

  sc_core::sc_trace_file* tf = nullptr;
  if (!trace.empty()) {
    std::string base = trace;
    if (base.size() > 4 && base.substr(base.size() - 4) == ".vcd") base.resize(base.size() - 4);
    tf = sc_core::sc_create_vcd_trace_file(base.c_str());
    if (!tf) throw InputError(trace, "cannot create the trace file");
    sc_core::sc_trace(tf, soc.accel_irq, "accel_irq");
    sc_core::sc_trace(tf, cpu.mtip_sig, "mtip");
    sc_core::sc_trace(tf, cpu.msip_sig, "msip");
    sc_core::sc_trace(tf, cpu.wfi_sig, "wfi");
  }

  const auto t0 = std::chrono::steady_clock::now();
  sc_core::sc_start();
  const double host_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (tf) sc_core::sc_close_vcd_trace_file(tf);
  soc.uart->flush();

  int code = 0;
  switch (cpu.outcome()) {
    case CoreRunner::Outcome::Exited: code = cpu.exit_code(); break;
    case CoreRunner::Outcome::Running:
      code = 6;
      std::fprintf(stderr, "arborist-vp: the simulation ran out of events: the core sleeps in wfi at pc 0x%08x and nothing can wake it\n",
                   cpu.core().pc());
      break;
    default:
      code = cpu.exit_code();
      std::fprintf(stderr, "arborist-vp: %s\n", cpu.message().c_str());
  }
  if (wl) {
    const ControlUnit::Summary& sm = soc.accel->control.summary();
    const CounterList& names = soc.accel->control.counters();
    const PlanReadback rb = read_plan_result(layout, soc.ram, names.entries().size());
    const double hz = params.get_double("accel.clock_hz");
    const double latency_ms = sm.cycles / hz * 1e3;
    if (!quiet)
      std::fprintf(stderr, "arborist-vp: %s: %s, cost %.9g, %u states, %llu accelerator cycles (%.4f ms at %.0f MHz)%s%s\n",
                   workload.c_str(), rb.found ? "path found" : "no path", rb.cost, rb.points,
                   static_cast<unsigned long long>(sm.cycles), latency_ms, hz / 1e6, sm.message.empty() ? "" : "; ",
                   sm.message.c_str());
    if (!json_path.empty()) {
      std::ofstream js(json_path);
      if (!js) throw InputError(json_path, "cannot write the JSON result");
      char buf[64];
      js << "{\n  \"success\": " << (rb.found && code == 0 ? "true" : "false") << ",\n";
      if (rb.found) std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(rb.cost));
      else std::snprintf(buf, sizeof buf, "null");
      js << "  \"path_cost\": " << buf << ",\n  \"path\": [";
      for (size_t k = 0; k < rb.path.size(); ++k) js << (k ? ", " : "") << rb.path[k];
      js << "],\n  \"cycles\": " << sm.cycles << ",\n";
      std::snprintf(buf, sizeof buf, "%.6f", latency_ms);
      js << "  \"latency_ms\": " << buf << ",\n";
      std::snprintf(buf, sizeof buf, "%.6f", sm.build_cycles / hz * 1e3);
      js << "  \"build\": {\"cycles\": " << sm.build_cycles << ", \"ms\": " << buf << "},\n";
      std::snprintf(buf, sizeof buf, "%.6f", sm.search_cycles / hz * 1e3);
      js << "  \"search\": {\"cycles\": " << sm.search_cycles << ", \"ms\": " << buf << "},\n";
      std::snprintf(buf, sizeof buf, "%.6f", sm.dma_cycles / hz * 1e3);
      js << "  \"dma\": {\"cycles\": " << sm.dma_cycles << ", \"ms\": " << buf << "},\n";
      js << "  \"workload\": \"" << workload << "\",\n  \"samples\": " << query.samples.size() << ",\n";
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
    }
  }
  if (!quiet) {
    const double mips = host_s > 0 ? cpu.core().instret() / host_s / 1e6 : 0.0;
    std::fprintf(stderr, "arborist-vp: %s, exit code %d; %llu instructions, %llu cycles, simulated %s, host %.3f s (%.1f MIPS)\n",
                 firmware.c_str(), code, static_cast<unsigned long long>(cpu.core().instret()),
                 static_cast<unsigned long long>(cpu.core().cycle()), sc_core::sc_time_stamp().to_string().c_str(), host_s, mips);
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
    return 2;
  } catch (const sc_core::sc_report& e) {
    std::fprintf(stderr, "arborist-vp: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arborist-vp: error: %s\n", e.what());
    return 2;
  }
}
