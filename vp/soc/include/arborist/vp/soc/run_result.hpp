#pragma once
// The JSON results of `arborist-vp run --json`, filled into the shared schema's records
// (arborist/workloads/result_schema.hpp, docs/results.md): a planning query on the chip
// (run --workload) or, without a workload, how the firmware's run ended.
#include <cstddef>
#include <string>
#include <vector>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/control/control_unit.hpp"
#include "arborist/vp/soc/core_runner.hpp"
#include "arborist/vp/soc/output_file.hpp"
#include "arborist/vp/soc/plan_loader.hpp"
#include "arborist/workloads/result_schema.hpp"

namespace arborist::vp {

// The query's result: the control unit's summary (cycles, the error), the path and the counters
// as the firmware left them in RAM (rb), under the names of the counter window (names), the
// milliseconds at the accelerator's clock_hz. cycles: the query's, or those run so far when the
// run stopped before it ended. kd_build: who builds the KD-tree ("chip" or "host"). exit_code is
// the process's (success needs 0).
results::QueryRecord query_record(const ControlUnit::Summary& sm, uint64_t cycles, const CounterList& names,
                                  const PlanReadback& rb, double clock_hz, const std::string& workload,
                                  size_t samples, const std::string& kd_build, CoreRunner& cpu, int exit_code,
                                  results::Provenance provenance);
// How the run of `firmware` ended; the simulated time is sc_time_stamp() now.
results::RunRecord run_record(const std::string& firmware, CoreRunner& cpu, int exit_code,
                              results::Provenance provenance);
// The platform's part of the provenance: the ELF image and its hash, the presets in the order
// applied, every parameter not at its default and the hash of all of them (InputError naming
// the image when it cannot be read).
results::PlatformProvenance platform_provenance(const std::string& firmware, const std::vector<std::string>& presets,
                                                const ParamSet& params);
// Writes `text` to out's temporary file and renames it into place (InputError naming --json and
// the path when it cannot be written).
void write_json(OutputFile& out, const std::string& text);

}  // namespace arborist::vp
