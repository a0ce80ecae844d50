#pragma once
// The machine-readable result of `arborist plan --json`. The top level keeps `success`,
// `path_cost`, `path` and `counters`; everything but `timing_ms` is deterministic.
#include <string>

#include "arborist/host/plan_types.hpp"

namespace arborist {

struct RunInfo {
  std::string workload, source, edge_check, precision;
  uint64_t seed = 0;
  size_t samples = 0;
  double radius = 0.0;
  double sampling_ms = 0.0;
  const PlanResult* fmt_reference = nullptr;  // --compare-fmt
};

std::string result_json(const PlanResult& r, const RunInfo& info);
void write_text_file(const std::string& path, const std::string& text);  // throws InputError

}  // namespace arborist
