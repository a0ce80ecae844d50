// `arborist-json`: reads the tools' JSON results through the schema (result_schema.hpp), for
// scripts and tests that need a value from a result rather than a match on its text.
//   arborist-json check FILE...        each file is a valid result: prints "FILE: KIND, schema N"
//   arborist-json get FILE FIELD...    each field's value, one a line (strings bare, the rest as JSON)
//   arborist-json fields [KIND]        the fields of each kind (or one): kind, name, type
// A field is named with dots from the top level: success, build.cycles, path.0, and a chip
// counter as counters.accel.control.expansions. Exit codes: 0 done, 2 bad input (a file that
// cannot be read, is not JSON, misses or mistypes a field, or has no such field).
#include <cstdio>
#include <exception>
#include <string>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/result_schema.hpp"

using namespace arborist;
using namespace arborist::results;

namespace {

const char kUsage[] =
    "usage: arborist-json check FILE...\n"
    "       arborist-json get FILE FIELD...\n"
    "       arborist-json fields [plan|chip_query|vp_run]\n"
    "Reads results of `arborist plan --json` and `arborist-vp run --json` (docs/results.md).\n"
    "FIELD is dotted from the top level: success, build.cycles, path.0, counters.accel.cycles.\n";

int run(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "--help" || cmd == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (cmd == "check" && argc > 2) {
    for (int i = 2; i < argc; ++i) {
      const Json j = read_result_file(argv[i]);
      std::printf("%s: %s, schema %d\n", argv[i], j["kind"].get<std::string>().c_str(), kSchemaVersion);
    }
    return 0;
  }
  if (cmd == "get" && argc > 3) {
    const Json j = read_result_file(argv[2]);
    for (int i = 3; i < argc; ++i) {
      const Json* v = find_field(j, argv[i]);
      if (!v)
        throw InputError(argv[2], std::string("no field ") + argv[i] + " in this " + j["kind"].get<std::string>() +
                                      " result (arborist-json fields lists them)");
      std::printf("%s\n", v->is_string() ? v->get_ref<const std::string&>().c_str() : dump_inline(*v).c_str());
    }
    return 0;
  }
  if (cmd == "fields" && argc <= 3) {
    const Schema* one = argc == 3 ? schema_for_kind(argv[2]) : nullptr;
    if (argc == 3 && !one) throw InputError(argv[2], "unknown kind (plan, chip_query or vp_run)");
    for (const Schema* s : all_schemas()) {
      if (one && s != one) continue;
      for (const Field& f : s->fields)
        std::printf("%s %s %s\n", s->kind.c_str(), f.name.c_str(), type_name(f).c_str());
    }
    return 0;
  }
  std::fputs(kUsage, stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arborist-json: error: %s\n", e.what());
    return 2;
  }
}
