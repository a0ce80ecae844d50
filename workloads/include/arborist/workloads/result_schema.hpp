#pragma once
// The JSON results both tools write, in one place: `arborist plan --json` (a PlanRecord),
// `arborist-vp run --workload ... --json` (a QueryRecord) and `arborist-vp run --json` without a
// workload (a RunRecord). Each kind has a C++ struct with nlohmann's to_json / from_json, a field
// table (every field's dotted name and JSON type, in the order it is written), a writer and a
// validating reader. docs/results.md and docs/result.schema.json describe the same fields; a
// test keeps the three in step.
//
// Every result starts with "schema_version" (kSchemaVersion) and "kind" ("plan", "chip_query",
// "vp_run"), then "provenance": where the result came from (the build, the inputs and their
// hashes, the configuration), the same object in every kind. The text is deterministic: keys
// in the table's order, one top-level member a line, rows of arrays of arrays one a line,
// everything else inline; numbers are locale-independent, doubles with 17 significant digits
// (they read back exactly), the chip's milliseconds with six decimals.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace arborist::results {

using Json = nlohmann::ordered_json;

inline constexpr int kSchemaVersion = 3;  // 2: provenance; 3: energy in chip results

// ---- the field tables ----------------------------------------------------------------------

enum class Type {
  Boolean,
  Integer,     // a JSON integer (no fraction, no exponent) that fits int64
  Count,       // a non-negative JSON integer that fits uint64
  Number,      // any JSON number
  String,
  CountList,   // [count, ...]
  NumberList,  // [number, ...]
  NumberRows,  // [[number, ...], ...]
  Object,      // its members are the fields named "this.member"
  CountMap,    // {"any name": count, ...}
  StringList,  // [string, ...]
  StringMap,   // {"any name": string, ...}
};

enum class Digits {
  Exact,  // doubles with 17 significant digits (%.17g): they read back bit for bit
  Fixed6  // six decimals (%.6f): the chip's milliseconds, to the nanosecond
};

struct Field {
  std::string name;  // dotted from the top level: "build.cycles"
  Type type;
  bool nullable = false;  // null is a value too (path_cost of a failed plan)
  Digits digits = Digits::Exact;
};

struct Schema {
  std::string kind;  // the value of "kind"
  std::vector<Field> fields;
};

const Schema& plan_schema();
const Schema& query_schema();
const Schema& run_schema();
const std::vector<const Schema*>& all_schemas();
const Schema* schema_for_kind(const std::string& kind);  // nullptr for an unknown kind

// "count", "number|null", "array<count>", "array<array<number>>", "object", "map<count>", ...
std::string type_name(const Field& f);

// A field that is missing, has the wrong type, or is not in the table (the message names it).
class SchemaError : public std::runtime_error {
 public:
  SchemaError(const std::string& field, const std::string& problem)
      : std::runtime_error("field " + field + ": " + problem), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// Throws SchemaError unless `j` has every field of `s` with its type, no other field, the
// current schema_version and s.kind.
void check(const Json& j, const Schema& s);
// The schema of a parsed result, by its "kind" (SchemaError when it has none or an unknown one),
// after check().
const Schema& check_any(const Json& j);

// The value of a dotted field name in a result ("build.cycles", "path.0", "counters.accel.cycles":
// a member's own name may hold dots, as the chip's counters' do); nullptr when there is none.
const Json* find_field(const Json& j, const std::string& name);

// The text of a result: the layout above. Throws std::invalid_argument naming the field when a
// number is not finite (JSON has no NaN or infinity).
std::string dump(const Json& j, const Schema& s);
// A value inline ("[0, 5, 3]", "{\"cycles\": 1, \"ms\": 0.002}"), each double in the shortest text
// that reads back as the same double (so equal values print equal).
std::string dump_inline(const Json& v);

// ---- the records ---------------------------------------------------------------------------

// Where a result came from (docs/results.md, "Provenance"): enough to run it again and to tell
// whether two results had the same inputs. The same object in every kind; a part that does not
// apply to a kind is null. Hashes are "fnv1a64:" and 16 hex digits of the bytes (file_hash).
struct ProblemProvenance {  // the planning problem, as resolved (plan, chip_query)
  std::string workload;
  std::string map_file, map_hash;  // --map as given and its bytes' hash; "" for a generated map
  std::string map_generator;       // a generated map: the generator, its size and seed; "" for a file
  std::optional<uint64_t> map_seed;  // --map-seed of a generated map; null for a file
  int64_t scenario = -1;             // --scenario as given; -1: the workload's default
  std::string cfgs_file, cfgs_hash;  // --cfgs (arms) and its hash; "" without
  uint64_t seed = 0, samples = 0;    // the sampler's seed, N
  std::string samples_file, samples_hash;  // --samples-in and its hash; "" when drawn
  std::vector<double> start, goal;
  double radius = 0.0;
  std::string edge_check;
  bool operator==(const ProblemProvenance& o) const;
};

struct PlannerProvenance {  // the planner and its configuration, defaults applied (plan, chip_query)
  std::string name;
  uint64_t max_trees = 0;
  double beta = 0.0;
  std::string split, parents;  // gap | histogram, own | all
  uint64_t histogram_bins = 0, iterations = 0;
  bool termination_check = true, heuristic = true;
  std::vector<std::pair<std::string, std::string>> options;  // the tool's own options, name to value
  bool operator==(const PlannerProvenance& o) const;
};

struct PlatformProvenance {  // the virtual platform (chip_query, vp_run)
  std::string firmware, firmware_hash;  // the ELF image as given and its bytes' hash
  std::vector<std::string> presets;     // --preset, in order
  std::vector<std::pair<std::string, std::string>> params;  // every parameter not at its default
  std::string params_hash;  // of every parameter's name and value (params_hash)
  bool operator==(const PlatformProvenance& o) const;
};

struct Provenance {
  std::string tool, version, commit;  // "arborist" or "arborist-vp"; build_info.hpp
  std::optional<ProblemProvenance> problem;
  std::optional<PlannerProvenance> planner;
  std::optional<PlatformProvenance> platform;
  bool operator==(const Provenance& o) const;
};

// `arborist plan --json`: the golden planner's result.
struct PlanCounters {
  uint64_t expansions = 0, rounds = 0, neighbour_queries = 0, neighbours_returned = 0, collision_checks = 0;
  uint64_t splits = 0, overrides = 0, hibernations = 0, reactivations = 0, trees_pruned = 0;
  uint64_t max_trees_active = 0, iterations = 0;
  double avg_trees_active = 0.0;
  bool operator==(const PlanCounters& o) const;
};

struct Rounded {
  uint64_t samples = 0;
  bool start = false, goal = false;
  bool operator==(const Rounded& o) const { return samples == o.samples && start == o.start && goal == o.goal; }
};

struct FmtReference {
  bool success = false;
  std::optional<double> path_cost;
  uint64_t expansions = 0;
  bool operator==(const FmtReference& o) const {
    return success == o.success && path_cost == o.path_cost && expansions == o.expansions;
  }
};

struct PlanTiming {
  double sampling = 0.0, kdtree = 0.0, build = 0.0, search = 0.0;
  bool operator==(const PlanTiming& o) const {
    return sampling == o.sampling && kdtree == o.kdtree && build == o.build && search == o.search;
  }
};

struct PlanRecord {
  bool success = false;
  std::optional<double> path_cost;  // null without a path
  std::vector<uint64_t> path;
  int64_t path_iteration = 0;
  std::vector<std::vector<double>> waypoints;
  PlanCounters counters;
  std::string planner, workload, map, precision;
  Rounded rounded_to_float32;
  std::string edge_check;
  uint64_t seed = 0, samples = 0;
  double radius = 0.0;
  std::vector<double> cost_history;
  std::optional<FmtReference> fmt_reference;  // null without --compare-fmt
  PlanTiming timing_ms;
  Provenance provenance;
  bool operator==(const PlanRecord& o) const;
};

// `arborist-vp run --workload ... --json`: a planning query on the chip.
struct Phase {
  uint64_t cycles = 0;
  double ms = 0.0;
  bool operator==(const Phase& o) const { return cycles == o.cycles && ms == o.ms; }
};

// The energy model's figures for a chip query (docs/energy.md): predictions from 16 nm
// literature estimates, none fitted to the paper.
struct EfficiencyRecord {  // E = speedup x V_baseline / V against --baseline's result
  std::string baseline;    // --baseline as given
  double speedup = 0.0, power = 0.0, area = 0.0;
  bool operator==(const EfficiencyRecord& o) const {
    return baseline == o.baseline && speedup == o.speedup && power == o.power && area == o.area;
  }
};

struct EnergyRecord {
  std::string model;
  double energy_per_query_uj = 0.0, dynamic_uj = 0.0, static_uj = 0.0, average_power_mw = 0.0;
  double design_power_mw = 0.0, area_mm2 = 0.0, backing_area_mm2 = 0.0, backing_dynamic_uj = 0.0;
  std::optional<EfficiencyRecord> efficiency;  // null without --baseline
  bool operator==(const EnergyRecord& o) const;
};

struct QueryRecord {
  bool success = false;
  std::optional<double> path_cost;
  std::vector<uint64_t> path;
  uint64_t cycles = 0;
  double latency_ms = 0.0;
  Phase build, search, dma;
  std::string workload;
  std::optional<int64_t> firmware_exit_code;  // null when the firmware did not exit
  uint64_t samples = 0;
  std::string kd_build;                                   // who built the KD-tree: "chip" or "host"
  std::string error;                                      // NONE, UNFINISHED or the accelerator's error code
  std::vector<std::pair<std::string, uint64_t>> counters;  // the chip's counters, in their order
  EnergyRecord energy;
  Provenance provenance;
  bool operator==(const QueryRecord& o) const;
};

// `arborist-vp run --json` without a workload: how the firmware's run ended.
struct RunRecord {
  bool success = false;
  std::string firmware, outcome;
  std::optional<int64_t> firmware_exit_code;
  int64_t exit_code = 0;
  uint64_t instructions = 0, cycles = 0, simulated_ps = 0;
  Provenance provenance;
  bool operator==(const RunRecord& o) const;
};

// nlohmann's conversions: to_json writes every field (with schema_version and kind); from_json
// check()s the object first, so a missing or mistyped field throws SchemaError naming it.
void to_json(Json& j, const PlanRecord& r);
void from_json(const Json& j, PlanRecord& r);
void to_json(Json& j, const QueryRecord& r);
void from_json(const Json& j, QueryRecord& r);
void to_json(Json& j, const RunRecord& r);
void from_json(const Json& j, RunRecord& r);

std::string to_text(const PlanRecord& r);
std::string to_text(const QueryRecord& r);
std::string to_text(const RunRecord& r);

// Reads a result file. Throws InputError naming the file and the problem: it cannot be read, is
// not JSON, or a field is missing, mistyped or unknown ("r.json: field path_cost: expected a
// number or null, found a string").
Json read_result_file(const std::string& path);  // any kind, checked
PlanRecord read_plan_file(const std::string& path);
QueryRecord read_query_file(const std::string& path);
RunRecord read_run_file(const std::string& path);

}  // namespace arborist::results
