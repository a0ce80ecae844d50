#pragma once
// The energy model (vp/energy) on this platform: its Design read from the parameters, and a
// chip query's `energy` result.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/energy/energy_model.hpp"
#include "arborist/workloads/result_schema.hpp"

namespace arborist::vp {

energy::Design energy_design(const ParamSet& p);
// The design of a preset: the platform's parameters, the preset applied (InputError for an unknown one).
energy::Design preset_energy_design(const std::string& preset);

// What --baseline FILE gives the efficiency metric: another chip query's latency, design power, area.
struct EnergyBaseline {
  std::string path;
  double latency_ms = 0, design_power_mw = 0, area_mm2 = 0;
};
// Reads a chip_query result (InputError naming --baseline when it is not one or has no latency).
EnergyBaseline read_energy_baseline(const std::string& path);

results::EnergyRecord energy_record(const ParamSet& p, const std::vector<std::pair<std::string, uint64_t>>& counters,
                                    uint64_t cycles, const std::optional<EnergyBaseline>& baseline);

}  // namespace arborist::vp
