#include "arborist/vp/soc/run_result.hpp"

#include <fstream>
#include <utility>

#include <systemc>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/provenance.hpp"

namespace arborist::vp {

namespace {
results::Phase phase(uint64_t cycles, double hz) { return {cycles, cycles / hz * 1e3}; }
}  // namespace

results::QueryRecord query_record(const ControlUnit::Summary& sm, uint64_t cycles, const CounterList& names,
                                  const PlanReadback& rb, double clock_hz, const std::string& workload,
                                  size_t samples, const std::string& kd_build, CoreRunner& cpu, int exit_code,
                                  results::Provenance provenance) {
  results::QueryRecord r;
  r.provenance = std::move(provenance);
  r.success = rb.found && exit_code == 0;
  if (rb.found) r.path_cost = static_cast<double>(rb.cost);
  r.path.assign(rb.path.begin(), rb.path.end());
  r.cycles = cycles;
  r.latency_ms = cycles / clock_hz * 1e3;
  r.build = phase(sm.build_cycles, clock_hz);
  r.search = phase(sm.search_cycles, clock_hz);
  r.dma = phase(sm.dma_cycles, clock_hz);
  r.workload = workload;
  if (cpu.outcome() == CoreRunner::Outcome::Exited) r.firmware_exit_code = cpu.exit_code();
  r.samples = samples;
  r.kd_build = kd_build;
  // A run stopped (time or instruction limit, a firmware fault) before its query ended says so.
  r.error = sm.error ? regmap::to_string(static_cast<regmap::ErrorCode>(sm.error)) : sm.done ? "NONE" : "UNFINISHED";
  // The counters as the DMA left them in RAM (the live value where the snapshot has none).
  const auto& e = names.entries();
  for (size_t k = 0; k < e.size(); ++k)
    r.counters.emplace_back(e[k].first, k < rb.counters.size() ? rb.counters[k] : e[k].second);
  return r;
}

results::RunRecord run_record(const std::string& firmware, CoreRunner& cpu, int exit_code,
                              results::Provenance provenance) {
  // By CoreRunner::Outcome.
  static const char* const kOutcome[] = {"asleep_forever", "exited",   "fault",
                                         "max_instructions", "max_time", "killed"};
  results::RunRecord r;
  r.provenance = std::move(provenance);
  const bool exited = cpu.outcome() == CoreRunner::Outcome::Exited;
  r.success = exited && cpu.exit_code() == 0;
  r.firmware = firmware;
  r.outcome = kOutcome[static_cast<int>(cpu.outcome())];
  if (exited) r.firmware_exit_code = cpu.exit_code();
  r.exit_code = exit_code;
  r.instructions = cpu.core().retired();
  r.cycles = cpu.core().cycle();
  r.simulated_ps = sc_core::sc_time_stamp().value();
  return r;
}

results::PlatformProvenance platform_provenance(const std::string& firmware, const std::vector<std::string>& presets,
                                                const ParamSet& params) {
  results::PlatformProvenance p;
  p.firmware = firmware;
  p.firmware_hash = file_hash(firmware, "--firmware");
  p.presets = presets;
  std::vector<std::pair<std::string, std::string>> all;
  for (const ParamSet::Param& q : params.all()) {
    all.emplace_back(q.name, q.value);
    if (q.value != q.default_value) p.params.emplace_back(q.name, q.value);
  }
  p.params_hash = params_hash(all);
  return p;
}

void write_json(OutputFile& out, const std::string& text) {
  std::ofstream js(out.temp_path(), std::ios::binary);
  js << text;
  js.close();
  if (!js) throw InputError("--json " + out.path(), "cannot write the JSON result");
  out.commit();
}

}  // namespace arborist::vp
