#pragma once
// The machine-readable result of `arborist plan --json`: a results::PlanRecord (the schema in
// arborist/workloads/result_schema.hpp, docs/results.md); everything but `timing_ms` is
// deterministic.
// `rounded_to_float32` says which of the given points (samples read with --samples-in,
// --start, --goal) were changed by rounding them to float32.
#include <string>

#include "arborist/host/plan_types.hpp"
#include "arborist/workloads/result_schema.hpp"

namespace arborist {

// The user's points that the front end rounded to float32 (--precision float32 only; in float64
// every point is used exactly as given).
struct Rounding {
  size_t samples = 0;  // samples with at least one coordinate changed
  bool start = false, goal = false;
};

struct RunInfo {
  std::string workload, source, edge_check, precision;
  uint64_t seed = 0;
  size_t samples = 0;
  double radius = 0.0;
  double sampling_ms = 0.0;
  const PlanResult* fmt_reference = nullptr;  // --compare-fmt
  Rounding rounded;
  results::Provenance provenance;
};

std::string result_json(const PlanResult& r, const RunInfo& info);

}  // namespace arborist
