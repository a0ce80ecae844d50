#include "arborist/workloads/result_schema.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

#include "arborist/workloads/error.hpp"

namespace arborist::results {

// ---- the field tables ----------------------------------------------------------------------

namespace {

Field f(std::string name, Type t, bool nullable = false, Digits d = Digits::Exact) {
  return Field{std::move(name), t, nullable, d};
}

const Field kVersion = f("schema_version", Type::Count);
const Field kKind = f("kind", Type::String);

// The provenance object, the same in every kind: it follows "kind".
std::vector<Field> with_provenance(std::vector<Field> rest) {
  std::vector<Field> v = {kVersion,
                          kKind,
                          f("provenance", Type::Object),
                          f("provenance.tool", Type::String),
                          f("provenance.version", Type::String),
                          f("provenance.commit", Type::String),
                          f("provenance.problem", Type::Object, true),
                          f("provenance.problem.workload", Type::String),
                          f("provenance.problem.map_file", Type::String),
                          f("provenance.problem.map_hash", Type::String),
                          f("provenance.problem.map_generator", Type::String),
                          f("provenance.problem.map_seed", Type::Count, true),
                          f("provenance.problem.scenario", Type::Integer),
                          f("provenance.problem.cfgs_file", Type::String),
                          f("provenance.problem.cfgs_hash", Type::String),
                          f("provenance.problem.seed", Type::Count),
                          f("provenance.problem.samples", Type::Count),
                          f("provenance.problem.samples_file", Type::String),
                          f("provenance.problem.samples_hash", Type::String),
                          f("provenance.problem.start", Type::NumberList),
                          f("provenance.problem.goal", Type::NumberList),
                          f("provenance.problem.radius", Type::Number),
                          f("provenance.problem.edge_check", Type::String),
                          f("provenance.planner", Type::Object, true),
                          f("provenance.planner.name", Type::String),
                          f("provenance.planner.max_trees", Type::Count),
                          f("provenance.planner.beta", Type::Number),
                          f("provenance.planner.split", Type::String),
                          f("provenance.planner.histogram_bins", Type::Count),
                          f("provenance.planner.parents", Type::String),
                          f("provenance.planner.termination_check", Type::Boolean),
                          f("provenance.planner.heuristic", Type::Boolean),
                          f("provenance.planner.iterations", Type::Count),
                          f("provenance.planner.options", Type::StringMap),
                          f("provenance.platform", Type::Object, true),
                          f("provenance.platform.firmware", Type::String),
                          f("provenance.platform.firmware_hash", Type::String),
                          f("provenance.platform.presets", Type::StringList),
                          f("provenance.platform.params", Type::StringMap),
                          f("provenance.platform.params_hash", Type::String)};
  v.insert(v.end(), rest.begin(), rest.end());
  return v;
}

}  // namespace

const Schema& plan_schema() {
  static const Schema s{"plan",
                        with_provenance({f("success", Type::Boolean),
                         f("path_cost", Type::Number, true),
                         f("path", Type::CountList),
                         f("path_iteration", Type::Integer),
                         f("waypoints", Type::NumberRows),
                         f("counters", Type::Object),
                         f("counters.expansions", Type::Count),
                         f("counters.rounds", Type::Count),
                         f("counters.neighbour_queries", Type::Count),
                         f("counters.neighbours_returned", Type::Count),
                         f("counters.collision_checks", Type::Count),
                         f("counters.splits", Type::Count),
                         f("counters.overrides", Type::Count),
                         f("counters.hibernations", Type::Count),
                         f("counters.reactivations", Type::Count),
                         f("counters.trees_pruned", Type::Count),
                         f("counters.max_trees_active", Type::Count),
                         f("counters.iterations", Type::Count),
                         f("counters.avg_trees_active", Type::Number),
                         f("planner", Type::String),
                         f("workload", Type::String),
                         f("map", Type::String),
                         f("precision", Type::String),
                         f("rounded_to_float32", Type::Object),
                         f("rounded_to_float32.samples", Type::Count),
                         f("rounded_to_float32.start", Type::Boolean),
                         f("rounded_to_float32.goal", Type::Boolean),
                         f("edge_check", Type::String),
                         f("seed", Type::Count),
                         f("samples", Type::Count),
                         f("radius", Type::Number),
                         f("cost_history", Type::NumberList),
                         f("fmt_reference", Type::Object, true),
                         f("fmt_reference.success", Type::Boolean),
                         f("fmt_reference.path_cost", Type::Number, true),
                         f("fmt_reference.expansions", Type::Count),
                         f("timing_ms", Type::Object),
                         f("timing_ms.sampling", Type::Number),
                         f("timing_ms.kdtree", Type::Number),
                         f("timing_ms.build", Type::Number),
                         f("timing_ms.search", Type::Number)})};
  return s;
}

const Schema& query_schema() {
  const Digits ms = Digits::Fixed6;
  static const Schema s{"chip_query",
                        with_provenance({f("success", Type::Boolean),
                         f("path_cost", Type::Number, true),
                         f("path", Type::CountList),
                         f("cycles", Type::Count),
                         f("latency_ms", Type::Number, false, ms),
                         f("build", Type::Object),
                         f("build.cycles", Type::Count),
                         f("build.ms", Type::Number, false, ms),
                         f("search", Type::Object),
                         f("search.cycles", Type::Count),
                         f("search.ms", Type::Number, false, ms),
                         f("dma", Type::Object),
                         f("dma.cycles", Type::Count),
                         f("dma.ms", Type::Number, false, ms),
                         f("workload", Type::String),
                         f("firmware_exit_code", Type::Integer, true),
                         f("samples", Type::Count),
                         f("kd_build", Type::String),
                         f("error", Type::String),
                         f("counters", Type::CountMap),
                         f("energy", Type::Object),
                         f("energy.model", Type::String),
                         f("energy.energy_per_query_uj", Type::Number),
                         f("energy.dynamic_uj", Type::Number),
                         f("energy.static_uj", Type::Number),
                         f("energy.average_power_mw", Type::Number),
                         f("energy.design_power_mw", Type::Number),
                         f("energy.area_mm2", Type::Number),
                         f("energy.backing_area_mm2", Type::Number),
                         f("energy.backing_dynamic_uj", Type::Number),
                         f("energy.efficiency", Type::Object, true),
                         f("energy.efficiency.baseline", Type::String),
                         f("energy.efficiency.speedup", Type::Number),
                         f("energy.efficiency.power", Type::Number),
                         f("energy.efficiency.area", Type::Number)})};
  return s;
}

const Schema& run_schema() {
  static const Schema s{"vp_run",
                        with_provenance({f("success", Type::Boolean), f("firmware", Type::String),
                                         f("outcome", Type::String), f("firmware_exit_code", Type::Integer, true),
                                         f("exit_code", Type::Integer), f("instructions", Type::Count),
                                         f("cycles", Type::Count), f("simulated_ps", Type::Count)})};
  return s;
}

const std::vector<const Schema*>& all_schemas() {
  static const std::vector<const Schema*> all = {&plan_schema(), &query_schema(), &run_schema()};
  return all;
}

const Schema* schema_for_kind(const std::string& kind) {
  for (const Schema* s : all_schemas()) {
    if (s->kind == kind) return s;
  }
  return nullptr;
}

std::string type_name(const Field& fd) {
  static const char* const names[] = {"boolean",       "integer",  "count",  "number",    "string", "array<count>",
                                      "array<number>", "array<array<number>>", "object", "map<count>",
                                      "array<string>", "map<string>"};
  static_assert(sizeof names / sizeof *names == static_cast<size_t>(Type::StringMap) + 1, "a name per Type");
  return std::string(names[static_cast<int>(fd.type)]) + (fd.nullable ? "|null" : "");
}

const Json* find_field(const Json& j, const std::string& name) {
  if (j.is_object()) {
    if (const auto it = j.find(name); it != j.end()) return &*it;
    for (size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', dot + 1)) {
      const auto it = j.find(name.substr(0, dot));
      if (it == j.end()) continue;
      if (const Json* v = find_field(*it, name.substr(dot + 1))) return v;
    }
  } else if (j.is_array()) {
    const size_t dot = name.find('.');
    const std::string head = name.substr(0, dot);
    size_t i = 0;
    const auto res = std::from_chars(head.data(), head.data() + head.size(), i);
    if (head.empty() || res.ptr != head.data() + head.size() || i >= j.size()) return nullptr;
    return dot == std::string::npos ? &j[i] : find_field(j[i], name.substr(dot + 1));
  }
  return nullptr;
}

// ---- checking ------------------------------------------------------------------------------

namespace {

std::string found(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::number_integer: return v.get<int64_t>() < 0 ? "a negative integer" : "an integer";
    case Json::value_t::number_unsigned:
      return v.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())
                 ? "an integer above 2^63 - 1"
                 : "an integer";
    case Json::value_t::number_float: return "a number with a fraction or exponent";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    default: return "a value of no JSON type";
  }
}

// A parsed non-negative integer is number_unsigned; one set from a signed C++ integer is not.
bool is_count(const Json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0);
}

bool is_int64(const Json& v) {
  return v.is_number_integer() &&
         (!v.is_number_unsigned() || v.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<int64_t>::max()));
}

void expect(bool ok, const std::string& name, const std::string& what, const Json& v) {
  if (!ok) throw SchemaError(name, "expected " + what + ", found " + found(v));
}

void check_value(const Json& v, const Field& fd) {
  if (fd.nullable && v.is_null()) return;
  const std::string& n = fd.name;
  const std::string null = fd.nullable ? " or null" : "";
  const auto each = [&](const Json& a, const char* what, auto&& ok) {
    for (size_t i = 0; i < a.size(); ++i) expect(ok(a[i]), n + "[" + std::to_string(i) + "]", what, a[i]);
  };
  switch (fd.type) {
    case Type::Boolean: expect(v.is_boolean(), n, "a boolean" + null, v); break;
    case Type::Integer: expect(is_int64(v), n, "an integer" + null, v); break;
    case Type::Count: expect(is_count(v), n, "a non-negative integer" + null, v); break;
    case Type::Number: expect(v.is_number(), n, "a number" + null, v); break;
    case Type::String: expect(v.is_string(), n, "a string" + null, v); break;
    case Type::Object: expect(v.is_object(), n, "an object" + null, v); break;
    case Type::CountList:
      expect(v.is_array(), n, "an array of non-negative integers" + null, v);
      each(v, "a non-negative integer", is_count);
      break;
    case Type::NumberList:
      expect(v.is_array(), n, "an array of numbers" + null, v);
      each(v, "a number", [](const Json& e) { return e.is_number(); });
      break;
    case Type::NumberRows:
      expect(v.is_array(), n, "an array of arrays of numbers" + null, v);
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string row = n + "[" + std::to_string(i) + "]";
        expect(v[i].is_array(), row, "an array of numbers", v[i]);
        for (size_t k = 0; k < v[i].size(); ++k)
          expect(v[i][k].is_number(), row + "[" + std::to_string(k) + "]", "a number", v[i][k]);
      }
      break;
    case Type::CountMap:
      expect(v.is_object(), n, "an object of non-negative integers" + null, v);
      for (const auto& [k, c] : v.items()) expect(is_count(c), n + "." + k, "a non-negative integer", c);
      break;
    case Type::StringList:
      expect(v.is_array(), n, "an array of strings" + null, v);
      each(v, "a string", [](const Json& e) { return e.is_string(); });
      break;
    case Type::StringMap:
      expect(v.is_object(), n, "an object of strings" + null, v);
      for (const auto& [k, s] : v.items()) expect(s.is_string(), n + "." + k, "a string", s);
      break;
  }
}

// The name of member `key` of the object `parent` ("" for the top level).
std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const Field* field_named(const Schema& s, const std::string& name) {
  for (const Field& fd : s.fields) {
    if (fd.name == name) return &fd;
  }
  return nullptr;
}

// The object that holds field `name` ("build" for "build.cycles"), nullptr when that object is
// null (a nullable object's members are not there then). The table lists an object before its
// members, so check() has checked it by the time it asks.
const Json* parent_of(const Json& j, const std::string& name) {
  const Json* p = &j;
  for (size_t from = 0, dot; (dot = name.find('.', from)) != std::string::npos; from = dot + 1) {
    p = &p->at(name.substr(from, dot - from));
    if (p->is_null()) return nullptr;
  }
  return p;
}

std::string last_part(const std::string& name) {
  const size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

void check_members(const Json& o, const std::string& parent, const Schema& s) {
  for (const auto& [k, v] : o.items()) {
    const std::string name = join(parent, k);
    const Field* fd = field_named(s, name);
    if (!fd) throw SchemaError(name, "not a field of a " + s.kind + " result (see docs/results.md)");
    if (fd->type == Type::Object && v.is_object()) check_members(v, name, s);
  }
}

}  // namespace

void check(const Json& j, const Schema& s) {
  if (!j.is_object()) throw SchemaError("(top level)", "expected an object, found " + found(j));
  for (const Field& fd : s.fields) {
    const Json* p = parent_of(j, fd.name);
    if (!p) continue;
    const auto it = p->find(last_part(fd.name));
    if (it == p->end()) throw SchemaError(fd.name, "missing");
    check_value(*it, fd);
    // The version and the kind come first: a result of another kind or version is refused as such.
    if (fd.name == kVersion.name && it->get<uint64_t>() != static_cast<uint64_t>(kSchemaVersion))
      throw SchemaError(fd.name, "is " + it->dump() + ", this build reads version " + std::to_string(kSchemaVersion));
    if (fd.name == kKind.name && it->get<std::string>() != s.kind)
      throw SchemaError(fd.name, "is " + it->get<std::string>() + ", expected " + s.kind);
  }
  check_members(j, "", s);
}

const Schema& check_any(const Json& j) {
  if (!j.is_object()) throw SchemaError("(top level)", "expected an object, found " + found(j));
  const auto it = j.find("kind");
  if (it == j.end()) throw SchemaError("kind", "missing");
  if (!it->is_string()) throw SchemaError("kind", "expected a string, found " + found(*it));
  const Schema* s = schema_for_kind(it->get<std::string>());
  if (!s) throw SchemaError("kind", "unknown kind " + it->dump() + " (plan, chip_query or vp_run)");
  check(j, *s);
  return *s;
}

// ---- writing -------------------------------------------------------------------------------

namespace {

std::string quote(const std::string& s) { return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string number(double v, Digits d, const std::string& name) {
  if (!std::isfinite(v)) throw std::invalid_argument("field " + name + ": not a finite number (JSON has none)");
  char buf[400];
  const auto res = d == Digits::Fixed6 ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6)
                                       : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
  return std::string(buf, res.ptr);
}

// `fd` is the field `v` is, or whose element or member it is (arrays, maps); nullptr outside a
// table. Depth 0 is the top-level object (one member a line), depth 1 its members (an array of
// rows one row a line); deeper values are inline.
void emit(std::string& out, const Json& v, const std::string& name, const Field* fd, const Schema* s, int depth) {
  switch (v.type()) {
    case Json::value_t::number_float:
      // In a result, the field's digits; a value alone (dump_inline), the shortest text that reads back the same.
      if (!s && std::isfinite(v.get<double>())) out += v.dump();
      else out += number(v.get<double>(), fd ? fd->digits : Digits::Exact, name);
      return;
    case Json::value_t::string: out += quote(v.get_ref<const std::string&>()); return;
    case Json::value_t::array: {
      const bool rows = depth == 1 && fd && fd->type == Type::NumberRows && !v.empty();
      out += '[';
      for (size_t i = 0; i < v.size(); ++i) {
        out += rows ? (i ? ",\n    " : "\n    ") : (i ? ", " : "");
        emit(out, v[i], name + "[" + std::to_string(i) + "]", fd, s, depth + 1);
      }
      out += rows ? "\n  ]" : "]";
      return;
    }
    case Json::value_t::object: {
      out += depth == 0 ? "{\n  " : "{";
      bool first = true;
      for (const auto& [k, m] : v.items()) {
        if (!first) out += depth == 0 ? ",\n  " : ", ";
        first = false;
        const std::string child = depth == 0 ? k : name + "." + k;
        const bool map = fd && (fd->type == Type::CountMap || fd->type == Type::StringMap);
        const Field* cf = map ? fd : s ? field_named(*s, child) : nullptr;
        out += quote(k) + ": ";
        emit(out, m, child, cf, s, depth + 1);
      }
      out += depth == 0 ? "\n}\n" : "}";
      return;
    }
    default: out += v.dump(); return;  // null, booleans, integers: locale-independent
  }
}

}  // namespace

std::string dump(const Json& j, const Schema& s) {
  std::string out;
  emit(out, j, "", nullptr, &s, 0);
  return out;
}

std::string dump_inline(const Json& v) {
  std::string out;
  emit(out, v, "", nullptr, nullptr, 1);
  return out;
}

// ---- the records ---------------------------------------------------------------------------

namespace {

template <class T>
Json opt(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}
template <class T>
std::optional<T> opt_get(const Json& v) {
  return v.is_null() ? std::nullopt : std::optional<T>(v.get<T>());
}

}  // namespace

bool ProblemProvenance::operator==(const ProblemProvenance& o) const {
  const auto t = [](const ProblemProvenance& p) {
    return std::tie(p.workload, p.map_file, p.map_hash, p.map_generator, p.map_seed, p.scenario, p.cfgs_file,
                    p.cfgs_hash, p.seed, p.samples, p.samples_file, p.samples_hash, p.start, p.goal, p.radius,
                    p.edge_check);
  };
  return t(*this) == t(o);
}

bool PlannerProvenance::operator==(const PlannerProvenance& o) const {
  const auto t = [](const PlannerProvenance& p) {
    return std::tie(p.name, p.max_trees, p.beta, p.split, p.parents, p.histogram_bins, p.iterations,
                    p.termination_check, p.heuristic, p.options);
  };
  return t(*this) == t(o);
}

bool PlatformProvenance::operator==(const PlatformProvenance& o) const {
  return std::tie(firmware, firmware_hash, presets, params, params_hash) ==
         std::tie(o.firmware, o.firmware_hash, o.presets, o.params, o.params_hash);
}

bool Provenance::operator==(const Provenance& o) const {
  return std::tie(tool, version, commit, problem, planner, platform) ==
         std::tie(o.tool, o.version, o.commit, o.problem, o.planner, o.platform);
}

bool PlanCounters::operator==(const PlanCounters& o) const {
  const auto t = [](const PlanCounters& c) {
    return std::tie(c.expansions, c.rounds, c.neighbour_queries, c.neighbours_returned, c.collision_checks, c.splits,
                    c.overrides, c.hibernations, c.reactivations, c.trees_pruned, c.max_trees_active, c.iterations,
                    c.avg_trees_active);
  };
  return t(*this) == t(o);
}

bool PlanRecord::operator==(const PlanRecord& o) const {
  const auto t = [](const PlanRecord& r) {
    return std::tie(r.success, r.path_cost, r.path, r.path_iteration, r.waypoints, r.counters, r.planner, r.workload,
                    r.map, r.precision, r.rounded_to_float32, r.edge_check, r.seed, r.samples, r.radius,
                    r.cost_history, r.fmt_reference, r.timing_ms, r.provenance);
  };
  return t(*this) == t(o);
}

bool QueryRecord::operator==(const QueryRecord& o) const {
  const auto t = [](const QueryRecord& r) {
    return std::tie(r.success, r.path_cost, r.path, r.cycles, r.latency_ms, r.build, r.search, r.dma, r.workload,
                    r.firmware_exit_code, r.samples, r.kd_build, r.error, r.counters, r.energy, r.provenance);
  };
  return t(*this) == t(o);
}

bool EnergyRecord::operator==(const EnergyRecord& o) const {
  const auto t = [](const EnergyRecord& r) {
    return std::tie(r.model, r.energy_per_query_uj, r.dynamic_uj, r.static_uj, r.average_power_mw, r.design_power_mw,
                    r.area_mm2, r.backing_area_mm2, r.backing_dynamic_uj, r.efficiency);
  };
  return t(*this) == t(o);
}

bool RunRecord::operator==(const RunRecord& o) const {
  const auto t = [](const RunRecord& r) {
    return std::tie(r.success, r.firmware, r.outcome, r.firmware_exit_code, r.exit_code, r.instructions, r.cycles,
                    r.simulated_ps, r.provenance);
  };
  return t(*this) == t(o);
}

namespace {

// {"name": "value", ...} in the pairs' order; a name given twice is refused.
Json string_map(const std::vector<std::pair<std::string, std::string>>& pairs, const std::string& field) {
  Json m = Json::object();
  for (const auto& [k, v] : pairs) {
    if (m.contains(k)) throw std::invalid_argument("field " + field + ": " + k + " is named twice");
    m[k] = v;
  }
  return m;
}

std::vector<std::pair<std::string, std::string>> string_pairs(const Json& m) {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& [k, s] : m.items()) v.emplace_back(k, s.get<std::string>());
  return v;
}

Json provenance_json(const Provenance& p) {
  Json j = Json::object();
  j["tool"] = p.tool;
  j["version"] = p.version;
  j["commit"] = p.commit;
  j["problem"] = nullptr;
  if (const auto& q = p.problem) {
    j["problem"] = Json{{"workload", q->workload},         {"map_file", q->map_file},
                        {"map_hash", q->map_hash},         {"map_generator", q->map_generator},
                        {"map_seed", opt(q->map_seed)},    {"scenario", q->scenario},
                        {"cfgs_file", q->cfgs_file},       {"cfgs_hash", q->cfgs_hash},
                        {"seed", q->seed},                 {"samples", q->samples},
                        {"samples_file", q->samples_file}, {"samples_hash", q->samples_hash},
                        {"start", q->start},               {"goal", q->goal},
                        {"radius", q->radius},             {"edge_check", q->edge_check}};
  }
  j["planner"] = nullptr;
  if (const auto& pl = p.planner) {
    j["planner"] = Json{{"name", pl->name},
                        {"max_trees", pl->max_trees},
                        {"beta", pl->beta},
                        {"split", pl->split},
                        {"histogram_bins", pl->histogram_bins},
                        {"parents", pl->parents},
                        {"termination_check", pl->termination_check},
                        {"heuristic", pl->heuristic},
                        {"iterations", pl->iterations},
                        {"options", string_map(pl->options, "provenance.planner.options")}};
  }
  j["platform"] = nullptr;
  if (const auto& pf = p.platform) {
    j["platform"] = Json{{"firmware", pf->firmware},
                         {"firmware_hash", pf->firmware_hash},
                         {"presets", pf->presets},
                         {"params", string_map(pf->params, "provenance.platform.params")},
                         {"params_hash", pf->params_hash}};
  }
  return j;
}

Provenance provenance_of(const Json& j) {
  Provenance p;
  p.tool = j["tool"].get<std::string>();
  p.version = j["version"].get<std::string>();
  p.commit = j["commit"].get<std::string>();
  if (const Json& q = j["problem"]; !q.is_null()) {
    ProblemProvenance& o = p.problem.emplace();
    for (auto [key, dst] : {std::pair{"workload", &o.workload},
                            {"map_file", &o.map_file},
                            {"map_hash", &o.map_hash},
                            {"map_generator", &o.map_generator},
                            {"cfgs_file", &o.cfgs_file},
                            {"cfgs_hash", &o.cfgs_hash},
                            {"samples_file", &o.samples_file},
                            {"samples_hash", &o.samples_hash},
                            {"edge_check", &o.edge_check}})
      *dst = q[key].get<std::string>();
    o.map_seed = opt_get<uint64_t>(q["map_seed"]);
    o.scenario = q["scenario"].get<int64_t>();
    o.seed = q["seed"].get<uint64_t>();
    o.samples = q["samples"].get<uint64_t>();
    o.start = q["start"].get<std::vector<double>>();
    o.goal = q["goal"].get<std::vector<double>>();
    o.radius = q["radius"].get<double>();
  }
  if (const Json& q = j["planner"]; !q.is_null()) {
    PlannerProvenance& o = p.planner.emplace();
    o.name = q["name"].get<std::string>();
    o.max_trees = q["max_trees"].get<uint64_t>();
    o.beta = q["beta"].get<double>();
    o.split = q["split"].get<std::string>();
    o.histogram_bins = q["histogram_bins"].get<uint64_t>();
    o.parents = q["parents"].get<std::string>();
    o.termination_check = q["termination_check"].get<bool>();
    o.heuristic = q["heuristic"].get<bool>();
    o.iterations = q["iterations"].get<uint64_t>();
    o.options = string_pairs(q["options"]);
  }
  if (const Json& q = j["platform"]; !q.is_null()) {
    PlatformProvenance& o = p.platform.emplace();
    o.firmware = q["firmware"].get<std::string>();
    o.firmware_hash = q["firmware_hash"].get<std::string>();
    o.presets = q["presets"].get<std::vector<std::string>>();
    o.params = string_pairs(q["params"]);
    o.params_hash = q["params_hash"].get<std::string>();
  }
  return p;
}

}  // namespace

void to_json(Json& j, const PlanRecord& r) {
  const PlanCounters& c = r.counters;
  j = Json::object();
  j["schema_version"] = kSchemaVersion;
  j["kind"] = plan_schema().kind;
  j["provenance"] = provenance_json(r.provenance);
  j["success"] = r.success;
  j["path_cost"] = opt(r.path_cost);
  j["path"] = r.path;
  j["path_iteration"] = r.path_iteration;
  j["waypoints"] = r.waypoints;
  j["counters"] = Json{{"expansions", c.expansions},
                       {"rounds", c.rounds},
                       {"neighbour_queries", c.neighbour_queries},
                       {"neighbours_returned", c.neighbours_returned},
                       {"collision_checks", c.collision_checks},
                       {"splits", c.splits},
                       {"overrides", c.overrides},
                       {"hibernations", c.hibernations},
                       {"reactivations", c.reactivations},
                       {"trees_pruned", c.trees_pruned},
                       {"max_trees_active", c.max_trees_active},
                       {"iterations", c.iterations},
                       {"avg_trees_active", c.avg_trees_active}};
  j["planner"] = r.planner;
  j["workload"] = r.workload;
  j["map"] = r.map;
  j["precision"] = r.precision;
  const Rounded& rd = r.rounded_to_float32;
  j["rounded_to_float32"] = Json{{"samples", rd.samples}, {"start", rd.start}, {"goal", rd.goal}};
  j["edge_check"] = r.edge_check;
  j["seed"] = r.seed;
  j["samples"] = r.samples;
  j["radius"] = r.radius;
  j["cost_history"] = r.cost_history;
  j["fmt_reference"] = r.fmt_reference ? Json{{"success", r.fmt_reference->success},
                                              {"path_cost", opt(r.fmt_reference->path_cost)},
                                              {"expansions", r.fmt_reference->expansions}}
                                       : Json(nullptr);
  const PlanTiming& t = r.timing_ms;
  j["timing_ms"] = Json{{"sampling", t.sampling}, {"kdtree", t.kdtree}, {"build", t.build}, {"search", t.search}};
}

void from_json(const Json& j, PlanRecord& r) {
  check(j, plan_schema());
  r.provenance = provenance_of(j["provenance"]);
  r.success = j["success"].get<bool>();
  r.path_cost = opt_get<double>(j["path_cost"]);
  r.path = j["path"].get<std::vector<uint64_t>>();
  r.path_iteration = j["path_iteration"].get<int64_t>();
  r.waypoints = j["waypoints"].get<std::vector<std::vector<double>>>();
  const Json& c = j["counters"];
  PlanCounters& o = r.counters;
  for (auto [key, dst] : {std::pair{"expansions", &o.expansions},
                          {"rounds", &o.rounds},
                          {"neighbour_queries", &o.neighbour_queries},
                          {"neighbours_returned", &o.neighbours_returned},
                          {"collision_checks", &o.collision_checks},
                          {"splits", &o.splits},
                          {"overrides", &o.overrides},
                          {"hibernations", &o.hibernations},
                          {"reactivations", &o.reactivations},
                          {"trees_pruned", &o.trees_pruned},
                          {"max_trees_active", &o.max_trees_active},
                          {"iterations", &o.iterations}})
    *dst = c[key].get<uint64_t>();
  o.avg_trees_active = c["avg_trees_active"].get<double>();
  r.planner = j["planner"].get<std::string>();
  r.workload = j["workload"].get<std::string>();
  r.map = j["map"].get<std::string>();
  r.precision = j["precision"].get<std::string>();
  const Json& rd = j["rounded_to_float32"];
  r.rounded_to_float32 = {rd["samples"].get<uint64_t>(), rd["start"].get<bool>(), rd["goal"].get<bool>()};
  r.edge_check = j["edge_check"].get<std::string>();
  r.seed = j["seed"].get<uint64_t>();
  r.samples = j["samples"].get<uint64_t>();
  r.radius = j["radius"].get<double>();
  r.cost_history = j["cost_history"].get<std::vector<double>>();
  r.fmt_reference.reset();
  if (const Json& fr = j["fmt_reference"]; !fr.is_null())
    r.fmt_reference = FmtReference{fr["success"].get<bool>(), opt_get<double>(fr["path_cost"]),
                                   fr["expansions"].get<uint64_t>()};
  const Json& t = j["timing_ms"];
  r.timing_ms = {t["sampling"].get<double>(), t["kdtree"].get<double>(), t["build"].get<double>(),
                 t["search"].get<double>()};
}

void to_json(Json& j, const QueryRecord& r) {
  j = Json::object();
  j["schema_version"] = kSchemaVersion;
  j["kind"] = query_schema().kind;
  j["provenance"] = provenance_json(r.provenance);
  j["success"] = r.success;
  j["path_cost"] = opt(r.path_cost);
  j["path"] = r.path;
  j["cycles"] = r.cycles;
  j["latency_ms"] = r.latency_ms;
  for (const auto& [key, p] : {std::pair{"build", &r.build}, {"search", &r.search}, {"dma", &r.dma}})
    j[key] = Json{{"cycles", p->cycles}, {"ms", p->ms}};
  j["workload"] = r.workload;
  j["firmware_exit_code"] = opt(r.firmware_exit_code);
  j["samples"] = r.samples;
  j["kd_build"] = r.kd_build;
  j["error"] = r.error;
  Json& c = j["counters"] = Json::object();
  for (const auto& [name, v] : r.counters) {
    if (c.contains(name)) throw std::invalid_argument("field counters: the counter " + name + " is named twice");
    c[name] = v;
  }
  const EnergyRecord& e = r.energy;
  j["energy"] = Json{{"model", e.model},
                     {"energy_per_query_uj", e.energy_per_query_uj},
                     {"dynamic_uj", e.dynamic_uj},
                     {"static_uj", e.static_uj},
                     {"average_power_mw", e.average_power_mw},
                     {"design_power_mw", e.design_power_mw},
                     {"area_mm2", e.area_mm2},
                     {"backing_area_mm2", e.backing_area_mm2},
                     {"backing_dynamic_uj", e.backing_dynamic_uj},
                     {"efficiency", e.efficiency ? Json{{"baseline", e.efficiency->baseline},
                                                        {"speedup", e.efficiency->speedup},
                                                        {"power", e.efficiency->power},
                                                        {"area", e.efficiency->area}}
                                                 : Json()}};
}

void from_json(const Json& j, QueryRecord& r) {
  check(j, query_schema());
  r.provenance = provenance_of(j["provenance"]);
  r.success = j["success"].get<bool>();
  r.path_cost = opt_get<double>(j["path_cost"]);
  r.path = j["path"].get<std::vector<uint64_t>>();
  r.cycles = j["cycles"].get<uint64_t>();
  r.latency_ms = j["latency_ms"].get<double>();
  for (auto [key, p] : {std::pair{"build", &r.build}, {"search", &r.search}, {"dma", &r.dma}})
    *p = Phase{j[key]["cycles"].get<uint64_t>(), j[key]["ms"].get<double>()};
  r.workload = j["workload"].get<std::string>();
  r.firmware_exit_code = opt_get<int64_t>(j["firmware_exit_code"]);
  r.samples = j["samples"].get<uint64_t>();
  r.kd_build = j["kd_build"].get<std::string>();
  r.error = j["error"].get<std::string>();
  r.counters.clear();
  for (const auto& [name, v] : j["counters"].items()) r.counters.emplace_back(name, v.get<uint64_t>());
  const Json& e = j["energy"];
  r.energy = EnergyRecord{};
  r.energy.model = e["model"].get<std::string>();
  for (auto [key, dst] : {std::pair{"energy_per_query_uj", &r.energy.energy_per_query_uj},
                          {"dynamic_uj", &r.energy.dynamic_uj},
                          {"static_uj", &r.energy.static_uj},
                          {"average_power_mw", &r.energy.average_power_mw},
                          {"design_power_mw", &r.energy.design_power_mw},
                          {"area_mm2", &r.energy.area_mm2},
                          {"backing_area_mm2", &r.energy.backing_area_mm2},
                          {"backing_dynamic_uj", &r.energy.backing_dynamic_uj}})
    *dst = e[key].get<double>();
  if (!e["efficiency"].is_null()) {
    const Json& f = e["efficiency"];
    r.energy.efficiency = EfficiencyRecord{f["baseline"].get<std::string>(), f["speedup"].get<double>(),
                                           f["power"].get<double>(), f["area"].get<double>()};
  }
}

void to_json(Json& j, const RunRecord& r) {
  j = Json::object();
  j["schema_version"] = kSchemaVersion;
  j["kind"] = run_schema().kind;
  j["provenance"] = provenance_json(r.provenance);
  j["success"] = r.success;
  j["firmware"] = r.firmware;
  j["outcome"] = r.outcome;
  j["firmware_exit_code"] = opt(r.firmware_exit_code);
  j["exit_code"] = r.exit_code;
  j["instructions"] = r.instructions;
  j["cycles"] = r.cycles;
  j["simulated_ps"] = r.simulated_ps;
}

void from_json(const Json& j, RunRecord& r) {
  check(j, run_schema());
  r.provenance = provenance_of(j["provenance"]);
  r.success = j["success"].get<bool>();
  r.firmware = j["firmware"].get<std::string>();
  r.outcome = j["outcome"].get<std::string>();
  r.firmware_exit_code = opt_get<int64_t>(j["firmware_exit_code"]);
  r.exit_code = j["exit_code"].get<int64_t>();
  r.instructions = j["instructions"].get<uint64_t>();
  r.cycles = j["cycles"].get<uint64_t>();
  r.simulated_ps = j["simulated_ps"].get<uint64_t>();
}

// The document is whole before to_json fills it: a refusal thrown while filling it then unwinds a
// constructed object (thrown from inside Json's converting constructor, the object leaks).
template <class Record>
std::string record_text(const Record& r, const Schema& schema) {
  Json j;
  to_json(j, r);
  return dump(j, schema);
}

std::string to_text(const PlanRecord& r) { return record_text(r, plan_schema()); }
std::string to_text(const QueryRecord& r) { return record_text(r, query_schema()); }
std::string to_text(const RunRecord& r) { return record_text(r, run_schema()); }

// ---- reading -------------------------------------------------------------------------------

namespace {

Json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "read failed");
  try {
    return Json::parse(text.str());
  } catch (const Json::parse_error& e) {
    // nlohmann's message without its "[json.exception.parse_error.101] " tag.
    std::string m = e.what();
    const size_t at = m.find("] ");
    if (m.rfind("[json.exception", 0) == 0 && at != std::string::npos) m.erase(0, at + 2);
    throw InputError(path, "not a JSON result: " + m);
  }
}

template <class Record>
Record read_as(const std::string& path, const Schema& s) {
  const Json j = parse_file(path);
  try {
    check(j, s);
    return j.get<Record>();
  } catch (const SchemaError& e) {
    throw InputError(path, e.what());
  }
}

}  // namespace

Json read_result_file(const std::string& path) {
  Json j = parse_file(path);
  try {
    check_any(j);
  } catch (const SchemaError& e) {
    throw InputError(path, e.what());
  }
  return j;
}

PlanRecord read_plan_file(const std::string& path) { return read_as<PlanRecord>(path, plan_schema()); }
QueryRecord read_query_file(const std::string& path) { return read_as<QueryRecord>(path, query_schema()); }
RunRecord read_run_file(const std::string& path) { return read_as<RunRecord>(path, run_schema()); }

}  // namespace arborist::results
