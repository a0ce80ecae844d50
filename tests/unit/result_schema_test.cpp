// The result schema (workloads/result_schema.hpp): every record reads back as written, the text
// is the documented layout whatever the locale, a malformed file is refused naming the file and
// the field, and docs/result.schema.json and docs/results.md list the fields of the C++ tables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <locale>
#include <sstream>
#include <string>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/provenance.hpp"
#include "arborist/workloads/result_schema.hpp"

using namespace arborist;
using namespace arborist::results;

namespace {

// Every part filled (the tools leave one or two null), so the table-driven tests reach every field.
Provenance sample_provenance(const std::string& tool) {
  Provenance p;
  p.tool = tool;
  p.version = "0.1.0";
  p.commit = "0123456789abcdef0123456789abcdef01234567-dirty";
  ProblemProvenance& q = p.problem.emplace();
  q.workload = "2d-maze";
  q.map_file = "maps/m \"q\".map";
  q.map_hash = "fnv1a64:00000000deadbeef";
  q.map_seed = 7;
  q.scenario = -1;
  q.seed = 9;
  q.samples = 2000;
  q.samples_file = "s.txt";
  q.samples_hash = "fnv1a64:0123456789abcdef";
  q.start = {0.5, 1e-300};
  q.goal = {static_cast<double>(1.1f), 1023.75};
  q.radius = 0.1 + 0.2;
  q.edge_check = "discrete:0.25";
  PlannerProvenance& pl = p.planner.emplace();
  pl.name = "arborist";
  pl.max_trees = 8;
  pl.beta = 0.75;
  pl.split = "histogram";
  pl.histogram_bins = 256;
  pl.parents = "own";
  pl.heuristic = false;
  pl.iterations = 4;
  pl.options = {{"precision", "float32"}, {"bucket_size", "32"}};
  PlatformProvenance& pf = p.platform.emplace();
  pf.firmware = "build/fw/plan.elf";
  pf.firmware_hash = "fnv1a64:1111111111111111";
  pf.presets = {"asic-tigris", "pqr"};
  pf.params = {{"accel.clock_hz", "4.5e8"}, {"core.dmi", "false"}};
  pf.params_hash = "fnv1a64:2222222222222222";
  return p;
}

PlanRecord sample_plan() {
  PlanRecord r;
  r.success = true;
  r.path_cost = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  r.path = {0, 17, 3, 501};
  r.path_iteration = 2;
  r.waypoints = {{0.5, 0.25}, {1e-300, -3.0}, {static_cast<double>(1.1f), 1023.75}};
  r.counters = {21, 19, 38, 555, 132, 1, 1, 1, 0, 0, 2, 3, 1.1052631578947369};
  r.planner = "arborist";
  r.workload = "2d-maze";
  r.map = "maps/a \"quoted\"\tname\n\xc3\xa4.map";  // a quote, a tab, a newline, a UTF-8 letter
  r.precision = "float32";
  r.rounded_to_float32 = {30, true, false};
  r.edge_check = "discrete:0.25";
  r.seed = (1ULL << 62) + 7;
  r.samples = 3000;
  r.radius = 12.345678901234567;
  r.cost_history = {2200.5, 2140.9580078125};
  r.fmt_reference = FmtReference{false, std::nullopt, 4000};
  r.timing_ms = {0.037379999999999997, 0.08, 0.11738, 1.5};
  r.provenance = sample_provenance("arborist");
  return r;
}

QueryRecord sample_query() {
  QueryRecord r;
  r.success = true;
  r.path_cost = static_cast<double>(2140.958f);
  r.path = {0, 2420, 389, 3001};
  r.cycles = 1038514;
  r.latency_ms = 1038514 / 5e8 * 1e3;
  r.build = {73354, 73354 / 5e8 * 1e3};
  r.search = {941917, 941917 / 5e8 * 1e3};
  r.dma = {23243, 23243 / 5e8 * 1e3};
  r.workload = "3d-drone";
  r.firmware_exit_code = 0;
  r.samples = 3000;
  r.kd_build = "host";
  r.error = "NONE";
  r.counters = {{"accel.cycles", 1038514}, {"accel.control.expansions", 412}, {"weird \"name\"", 0}};
  r.energy.model = "energy 16 nm";
  r.energy.energy_per_query_uj = 12.5;
  r.energy.dynamic_uj = 10.25;
  r.energy.static_uj = 2.25;
  r.energy.average_power_mw = 6.0185;
  r.energy.design_power_mw = 380.5;
  r.energy.area_mm2 = 1.25;
  r.energy.backing_area_mm2 = 2.25;
  r.energy.backing_dynamic_uj = 0.5;
  r.energy.efficiency = EfficiencyRecord{"base \"x\".json", 8.8, 3.1, 4.6};
  r.provenance = sample_provenance("arborist-vp");
  return r;
}

RunRecord sample_run() {
  RunRecord r;
  r.firmware = "build/fw/fa\"il.elf";
  r.outcome = "exited";
  r.firmware_exit_code = -3;
  r.exit_code = 1;
  r.instructions = 846;
  r.cycles = 2496;
  r.simulated_ps = 4992000;
  r.provenance = sample_provenance("arborist-vp");
  return r;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "result_schema_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The JSON of every kind, for the table-driven tests.
Json sample_json(const Schema& s) {
  if (&s == &plan_schema()) return Json(sample_plan());
  if (&s == &query_schema()) return Json(sample_query());
  return Json(sample_run());
}

// The parent object and the member name of a dotted field.
std::pair<Json*, std::string> locate(Json& j, const std::string& name) {
  Json* p = &j;
  size_t from = 0;
  for (size_t dot; (dot = name.find('.', from)) != std::string::npos; from = dot + 1)
    p = &(*p)[name.substr(from, dot - from)];
  return {p, name.substr(from)};
}

// A value of another JSON type than the field takes.
Json wrong_value(const Field& f) { return f.type == Type::String ? Json(7) : Json("x"); }

}  // namespace

TEST(ResultSchema, EveryRecordReadsBackAsWritten) {
  const PlanRecord p = sample_plan();
  const QueryRecord q = sample_query();
  const RunRecord r = sample_run();
  const std::string pt = to_text(p), qt = to_text(q), rt = to_text(r);
  EXPECT_EQ(read_plan_file(temp_file("p.json", pt)), p);
  EXPECT_EQ(read_run_file(temp_file("r.json", rt)), r);
  // The chip's milliseconds are written with six decimals: they read back rounded to them, and
  // write the same text again.
  const QueryRecord q2 = read_query_file(temp_file("q.json", qt));
  EXPECT_EQ(to_text(q2), qt);
  EXPECT_EQ(q2.counters, q.counters);
  EXPECT_EQ(q2.path_cost, q.path_cost);
  EXPECT_DOUBLE_EQ(q2.latency_ms, q.latency_ms);
  EXPECT_EQ(q2.latency_ms, 2.077028);
  // A plan without a path or a reference, and a run that did not exit: the nulls read back.
  PlanRecord none = p;
  none.success = false;
  none.path_cost.reset();
  none.path.clear();
  none.waypoints.clear();
  none.fmt_reference.reset();
  EXPECT_EQ(read_plan_file(temp_file("none.json", to_text(none))), none);
  RunRecord cut = r;
  cut.firmware_exit_code.reset();
  cut.outcome = "max_time";
  EXPECT_EQ(read_run_file(temp_file("cut.json", to_text(cut))), cut);
}

TEST(ResultSchema, TheChipResultKeepsItsLayout) {
  QueryRecord r;
  r.path_cost = static_cast<double>(117.41768f);
  r.path = {0, 5, 3};
  r.cycles = 400820;
  r.latency_ms = 400820 / 5e8 * 1e3;
  r.build = {131950, 131950 / 5e8 * 1e3};
  r.search = {699, 699 / 5e8 * 1e3};
  r.dma = {0, 0.0};
  r.workload = "2d-city";
  r.samples = 3000;
  r.kd_build = "chip";
  r.error = "UNFINISHED";
  r.counters = {{"accel.cycles", 400820}, {"accel.build_cycles", 131950}};
  r.energy = {"m", 1.5, 1.0, 0.5, 1.8712, 140.5, 0.625, 2.0, 0.25, std::nullopt};
  r.provenance.tool = "arborist-vp";
  r.provenance.commit = "unknown";
  r.provenance.platform.emplace();
  r.provenance.platform->params = {{"core.dmi", "false"}};
  EXPECT_EQ(to_text(r),
            "{\n"
            "  \"schema_version\": 3,\n"
            "  \"kind\": \"chip_query\",\n"
            "  \"provenance\": {\"tool\": \"arborist-vp\", \"version\": \"\", \"commit\": \"unknown\", "
            "\"problem\": null, \"planner\": null, \"platform\": {\"firmware\": \"\", \"firmware_hash\": \"\", "
            "\"presets\": [], \"params\": {\"core.dmi\": \"false\"}, \"params_hash\": \"\"}},\n"
            "  \"success\": false,\n"
            "  \"path_cost\": 117.41767883300781,\n"
            "  \"path\": [0, 5, 3],\n"
            "  \"cycles\": 400820,\n"
            "  \"latency_ms\": 0.801640,\n"
            "  \"build\": {\"cycles\": 131950, \"ms\": 0.263900},\n"
            "  \"search\": {\"cycles\": 699, \"ms\": 0.001398},\n"
            "  \"dma\": {\"cycles\": 0, \"ms\": 0.000000},\n"
            "  \"workload\": \"2d-city\",\n"
            "  \"firmware_exit_code\": null,\n"
            "  \"samples\": 3000,\n"
            "  \"kd_build\": \"chip\",\n"
            "  \"error\": \"UNFINISHED\",\n"
            "  \"counters\": {\"accel.cycles\": 400820, \"accel.build_cycles\": 131950},\n"
            "  \"energy\": {\"model\": \"m\", \"energy_per_query_uj\": 1.5, \"dynamic_uj\": 1, \"static_uj\": 0.5, "
            "\"average_power_mw\": 1.8712, \"design_power_mw\": 140.5, \"area_mm2\": 0.625, \"backing_area_mm2\": 2, "
            "\"backing_dynamic_uj\": 0.25, \"efficiency\": null}\n"
            "}\n");
}

TEST(ResultSchema, ThePlanResultPutsOneWaypointALine) {
  const std::string t = to_text(sample_plan());
  EXPECT_NE(t.find("  \"path_cost\": 0.30000000000000004,\n"), std::string::npos) << t;
  EXPECT_NE(t.find("  \"waypoints\": [\n    [0.5, 0.25],\n    [1e-300, -3],\n"
                   "    [1.1000000238418579, 1023.75]\n  ],\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("  \"map\": \"maps/a \\\"quoted\\\"\\tname\\n\xc3\xa4.map\",\n"), std::string::npos) << t;
  EXPECT_NE(t.find("  \"seed\": 4611686018427387911,\n"), std::string::npos) << t;
  EXPECT_NE(t.find("  \"rounded_to_float32\": {\"samples\": 30, \"start\": true, \"goal\": false},\n"),
            std::string::npos)
      << t;
}

// A global C++ locale with a decimal comma and digit grouping changes nothing (the writer and
// the reader use no stream formatting; the tools under LC_ALL=de_DE are det.locale.*).
TEST(ResultSchema, TheTextDoesNotDependOnTheLocale) {
  struct Comma : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
    char do_thousands_sep() const override { return '.'; }
    std::string do_grouping() const override { return "\3"; }
  };
  const std::string plan = to_text(sample_plan()), query = to_text(sample_query());
  const std::locale old = std::locale::global(std::locale(std::locale::classic(), new Comma));
  std::ostringstream probe;
  probe.imbue(std::locale());
  probe << 1234567 << ' ' << 0.5;
  const std::string plan_de = to_text(sample_plan()), query_de = to_text(sample_query());
  const PlanRecord back = read_plan_file(temp_file("de.json", plan_de));
  std::locale::global(old);
  ASSERT_EQ(probe.str(), "1.234.567 0,5");  // the locale is in effect
  EXPECT_EQ(plan_de, plan);
  EXPECT_EQ(query_de, query);
  EXPECT_EQ(back, sample_plan());
}

TEST(ResultSchema, AMissingFieldIsRefusedByName) {
  for (const Schema* s : all_schemas()) {
    for (const Field& f : s->fields) {
      Json j = sample_json(*s);
      auto [parent, key] = locate(j, f.name);
      ASSERT_TRUE(parent->is_object()) << f.name;
      parent->erase(key);
      try {
        check(j, *s);
        ADD_FAILURE() << s->kind << ": no error without " << f.name;
      } catch (const SchemaError& e) {
        EXPECT_EQ(e.field(), f.name);
        EXPECT_EQ(std::string(e.what()), "field " + f.name + ": missing");
      }
    }
  }
}

TEST(ResultSchema, AMistypedFieldIsRefusedByName) {
  for (const Schema* s : all_schemas()) {
    for (const Field& f : s->fields) {
      Json j = sample_json(*s);
      auto [parent, key] = locate(j, f.name);
      (*parent)[key] = wrong_value(f);
      try {
        check(j, *s);
        ADD_FAILURE() << s->kind << ": " << f.name << " = " << (*parent)[key].dump() << " accepted";
      } catch (const SchemaError& e) {
        EXPECT_EQ(e.field(), f.name) << e.what();
        EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
      }
      if (!f.nullable) {  // a null where null is no value
        (*parent)[key] = nullptr;
        EXPECT_THROW(check(j, *s), SchemaError) << f.name;
      }
    }
  }
}

TEST(ResultSchema, NumbersMustFitTheirType) {
  const auto refused = [](const std::string& field, const Json& v, const std::string& message) {
    Json j = Json(sample_query());
    auto [parent, key] = locate(j, field);
    (*parent)[key] = v;
    try {
      check(j, query_schema());
      ADD_FAILURE() << field << " = " << v.dump() << " accepted";
    } catch (const SchemaError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  refused("cycles", -5, "field cycles: expected a non-negative integer, found a negative integer");
  refused("cycles", 1.5, "field cycles: expected a non-negative integer, found a number with a fraction or exponent");
  refused("firmware_exit_code", 1e3, "field firmware_exit_code: expected an integer or null, found a number with a "
                                     "fraction or exponent");
  refused("firmware_exit_code", std::numeric_limits<uint64_t>::max(),
          "field firmware_exit_code: expected an integer or null, found an integer above 2^63 - 1");
  refused("path", Json::array({0, 1, "2"}), "field path[2]: expected a non-negative integer, found a string");
  refused("counters", Json{{"accel.cycles", 1}, {"accel.bad", -1}},
          "field counters.accel.bad: expected a non-negative integer, found a negative integer");
  refused("path_cost", "1.5", "field path_cost: expected a number or null, found a string");
  // An integer is a number: a cost that happens to be whole is fine.
  Json j = Json(sample_query());
  j["path_cost"] = 12;
  EXPECT_NO_THROW(check(j, query_schema()));
}

TEST(ResultSchema, AnUnknownFieldOrKindOrVersionIsRefused) {
  Json j = Json(sample_plan());
  j["timing_ms"]["total"] = 1.0;
  EXPECT_THROW(
      {
        try {
          check(j, plan_schema());
        } catch (const SchemaError& e) {
          EXPECT_EQ(std::string(e.what()),
                    "field timing_ms.total: not a field of a plan result (see docs/results.md)");
          throw;
        }
      },
      SchemaError);
  Json v = Json(sample_run());
  v["schema_version"] = 1;  // before provenance: refused, not read without it
  EXPECT_THROW(check(v, run_schema()), SchemaError);
  v["schema_version"] = 2;  // before energy: refused
  EXPECT_THROW(check(v, run_schema()), SchemaError);
  v["schema_version"] = 4;
  EXPECT_THROW(check(v, run_schema()), SchemaError);
  const std::string run_path = temp_file("kind.json", to_text(sample_run()));
  try {
    read_plan_file(run_path);
    ADD_FAILURE() << "a vp_run result read as a plan";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), run_path + ": field kind: is vp_run, expected plan");
  }
  Json k = Json(sample_run());
  k["kind"] = "gantt";
  EXPECT_THROW(check_any(k), SchemaError);
}

TEST(ResultSchema, AFileThatIsNotAResultIsRefusedNamingIt) {
  const auto message = [](const std::string& name, const std::string& text) {
    const std::string path = temp_file(name, text);
    try {
      read_result_file(path);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
      return m.substr(path.size() + 2);
    }
    ADD_FAILURE() << name << " accepted";
    return std::string();
  };
  EXPECT_EQ(message("empty.json", "").rfind("not a JSON result: ", 0), 0u);
  EXPECT_EQ(message("text.json", "success: true\n").rfind("not a JSON result: ", 0), 0u);
  EXPECT_EQ(message("cut.json", to_text(sample_run()).substr(0, 40)).rfind("not a JSON result: ", 0), 0u);
  EXPECT_EQ(message("list.json", "[1, 2]"), "field (top level): expected an object, found an array");
  EXPECT_EQ(message("nokind.json", "{\"success\": true}"), "field kind: missing");
  std::string bad = to_text(sample_plan());
  bad.replace(bad.find("\"samples\": 3000"), 15, "\"samples\": \"3000\"");
  EXPECT_EQ(message("mistyped.json", bad), "field samples: expected a non-negative integer, found a string");
  const std::string missing = ::testing::TempDir() + "no/such/r.json";
  try {
    read_plan_file(missing);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open for reading");
  }
}

TEST(ResultSchema, TheWriterRefusesWhatJsonCannotHold) {
  PlanRecord p = sample_plan();
  p.cost_history[1] = std::numeric_limits<double>::infinity();
  try {
    to_text(p);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "field cost_history[1]: not a finite number (JSON has none)");
  }
  QueryRecord q = sample_query();
  q.counters.emplace_back("accel.cycles", 3);
  EXPECT_THROW(to_text(q), std::invalid_argument);
}

TEST(ResultSchema, FindFieldFollowsDotsIntoNamesThatHoldDots) {
  const Json j = Json(sample_query());
  ASSERT_NE(find_field(j, "counters.accel.control.expansions"), nullptr);
  EXPECT_EQ(*find_field(j, "counters.accel.control.expansions"), 412);
  EXPECT_EQ(*find_field(j, "build.cycles"), 73354);
  EXPECT_EQ(*find_field(j, "path.1"), 2420);
  EXPECT_EQ(dump_inline(*find_field(j, "path")), "[0, 2420, 389, 3001]");
  EXPECT_EQ(dump_inline(*find_field(j, "path_cost")), "2140.9580078125");
  EXPECT_EQ(find_field(j, "path.4"), nullptr);
  EXPECT_EQ(find_field(j, "counters.accel.nothing"), nullptr);
  EXPECT_EQ(find_field(j, "build.cycles.x"), nullptr);
}

// ---- the documents list the C++ tables' fields --------------------------------------------

namespace {

// A property, or the definition its "$ref" names ("#/$defs/provenance").
const Json& resolved(const Json& p, const Json& defs) {
  if (!p.contains("$ref")) return p;
  const std::string ref = p["$ref"].get<std::string>(), prefix = "#/$defs/";
  EXPECT_EQ(ref.rfind(prefix, 0), 0u) << ref;
  return defs.at(ref.substr(prefix.size()));
}

// "count", "number|null", "array<array<number>>", ... from a JSON Schema property.
std::string schema_type(const Json& p) {
  std::string t;
  bool null = false;
  if (p.at("type").is_array()) {
    t = p["type"][0].get<std::string>();
    null = p["type"].size() == 2 && p["type"][1] == "null";
  } else {
    t = p["type"].get<std::string>();
  }
  if (t == "integer" && p.contains("minimum") && p["minimum"] == 0) t = "count";
  if (t == "array") t = "array<" + schema_type(p.at("items")) + ">";
  if (t == "object" && p.contains("additionalProperties") && p["additionalProperties"].is_object())
    t = "map<" + schema_type(p["additionalProperties"]) + ">";
  return t + (null ? "|null" : "");
}

// name type, one a line, in order: the properties of a JSON Schema object, its members after it.
void schema_fields(const Json& obj, const Json& defs, const std::string& prefix, std::string& out) {
  const Json& props = obj.at("properties");
  std::vector<std::string> required = obj.at("required").get<std::vector<std::string>>();
  std::vector<std::string> names;
  for (const auto& [k, ref] : props.items()) {
    const Json& p = resolved(ref, defs);
    names.push_back(k);
    out += prefix + k + " " + schema_type(p) + "\n";
    if (p.contains("properties")) schema_fields(p, defs, prefix + k + ".", out);
  }
  EXPECT_EQ(required, names) << prefix << ": every property is required";
}

std::string table_fields(const Schema& s) {
  std::string out;
  for (const Field& f : s.fields) out += f.name + " " + type_name(f) + "\n";
  return out;
}

}  // namespace

TEST(ResultSchema, TheJsonSchemaFileListsTheTablesFields) {
  const std::string path = std::string(ARBORIST_SOURCE_DIR) + "/docs/result.schema.json";
  const Json doc = Json::parse(read_text(path));
  const Json& defs = doc.at("$defs");
  ASSERT_EQ(defs.size(), all_schemas().size() + 1);  // and the provenance every kind refers to
  ASSERT_TRUE(defs.contains("provenance"));
  for (const Schema* s : all_schemas()) {
    ASSERT_TRUE(defs.contains(s->kind)) << path << " has no $defs/" << s->kind;
    std::string got;
    schema_fields(defs[s->kind], defs, "", got);
    EXPECT_EQ(got, table_fields(*s)) << path << ", " << s->kind;
    EXPECT_EQ(defs[s->kind]["properties"]["kind"]["const"], s->kind);
    EXPECT_EQ(defs[s->kind]["properties"]["schema_version"]["const"], kSchemaVersion);
  }
}

TEST(ResultSchema, TheResultsDocumentListsTheTablesFields) {
  const std::string path = std::string(ARBORIST_SOURCE_DIR) + "/docs/results.md";
  const std::string md = read_text(path);
  // The table after "<!-- fields:NAME -->": "| `name` | type | unit | meaning |" rows, as "name type" lines.
  const auto table = [&](const std::string& name, const std::string& prefix) {
    const std::string mark = "<!-- fields:" + name + " -->\n";
    const size_t at = md.find(mark);
    EXPECT_NE(at, std::string::npos) << path << " has no " << mark;
    if (at == std::string::npos) return std::string();
    std::istringstream rows(md.substr(at + mark.size()));
    std::string line, got;
    while (std::getline(rows, line) && line.rfind("|", 0) == 0) {
      if (line.rfind("| `", 0) != 0) continue;  // the header and its rule
      const size_t name_end = line.find("` |", 3);
      const size_t type_end = line.find(" | ", name_end + 3);
      EXPECT_NE(type_end, std::string::npos) << line;
      if (type_end == std::string::npos) break;
      std::string type = line.substr(name_end + 4, type_end - name_end - 4);
      for (const auto& [from, to] : {std::pair<std::string, std::string>{"\\|", "|"}, {"&lt;", "<"}, {"&gt;", ">"}})
        for (size_t p; (p = type.find(from)) != std::string::npos;) type.replace(p, from.size(), to);
      got += prefix + line.substr(3, name_end - 3) + " " + type + "\n";
    }
    return got;
  };
  // Each kind's table has one row for the provenance object; its members are the Provenance table's.
  const std::string provenance = table("provenance", "provenance.");
  for (const Schema* s : all_schemas()) {
    std::string got = table(s->kind, "");
    const std::string row = "provenance object\n";
    const size_t at = got.find(row);
    ASSERT_NE(at, std::string::npos) << path << ", " << s->kind << " has no provenance row";
    got.insert(at + row.size(), provenance);
    EXPECT_EQ(got, table_fields(*s)) << path << ", " << s->kind;
  }
}

// FNV-1a's published 64-bit test vectors; a file hashes as its bytes do.
TEST(Provenance, HashesAreFnv1a64OfTheBytes) {
  EXPECT_EQ(text_hash(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(text_hash("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(text_hash("foobar"), "fnv1a64:85944171f73967e8");
  const std::string bytes = std::string("map\0\xff\n", 6) + std::string(70000, 'x');  // beyond one read
  EXPECT_EQ(file_hash(temp_file("hash.bin", bytes), "--map"), text_hash(bytes));
  EXPECT_EQ(params_hash({{"a", "1"}, {"b", "2"}}), text_hash("a=1\nb=2\n"));
  EXPECT_NE(params_hash({{"a", "1"}, {"b", "2"}}), params_hash({{"a", "1"}, {"b", "3"}}));
  try {
    file_hash("/no/such.map", "--map");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--map /no/such.map: cannot read the file to hash it");
  }
}
