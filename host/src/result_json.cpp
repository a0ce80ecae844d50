#include "arborist/host/result_json.hpp"

#include <cstdio>
#include <sstream>

#include "arborist/workloads/error.hpp"

namespace arborist {

namespace {
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string str(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
void counters(std::ostringstream& o, const Counters& c, const char* indent) {
  o << "{\n";
  const std::pair<const char*, uint64_t> ints[] = {
      {"expansions", c.expansions}, {"rounds", c.rounds}, {"neighbour_queries", c.neighbour_queries},
      {"neighbours_returned", c.neighbours_returned}, {"collision_checks", c.collision_checks}, {"splits", c.splits},
      {"overrides", c.overrides}, {"hibernations", c.hibernations}, {"reactivations", c.reactivations},
      {"trees_pruned", c.trees_pruned}, {"max_trees_active", c.max_trees_active}, {"iterations", c.iterations}};
  for (const auto& [k, v] : ints) o << indent << "  " << str(k) << ": " << v << ",\n";
  o << indent << "  \"avg_trees_active\": " << num(c.avg_trees_active) << "\n" << indent << "}";
}
}  // namespace

std::string result_json(const PlanResult& r, const RunInfo& info) {
  std::ostringstream o;
  o << "{\n";
  o << "  \"success\": " << (r.success ? "true" : "false") << ",\n";
  o << "  \"path_cost\": " << (r.success ? num(r.path_cost) : "null") << ",\n";
  o << "  \"path\": [";
  for (size_t i = 0; i < r.path.size(); ++i) o << (i ? ", " : "") << r.path[i];
  o << "],\n";
  o << "  \"path_iteration\": " << r.path_iteration << ",\n";
  o << "  \"waypoints\": [";
  for (size_t i = 0; i < r.waypoints.size(); ++i) {
    o << (i ? ",\n    [" : "\n    [");
    for (size_t d = 0; d < r.waypoints[i].size(); ++d) o << (d ? ", " : "") << num(r.waypoints[i][d]);
    o << "]";
  }
  o << (r.waypoints.empty() ? "],\n" : "\n  ],\n");
  o << "  \"counters\": ";
  counters(o, r.counters, "  ");
  o << ",\n";
  o << "  \"planner\": " << str(r.planner) << ",\n";
  o << "  \"workload\": " << str(info.workload) << ",\n";
  o << "  \"map\": " << str(info.source) << ",\n";
  o << "  \"precision\": " << str(info.precision) << ",\n";
  o << "  \"rounded_to_float32\": {\"samples\": " << info.rounded.samples
    << ", \"start\": " << (info.rounded.start ? "true" : "false")
    << ", \"goal\": " << (info.rounded.goal ? "true" : "false")
    << "},\n";
  o << "  \"edge_check\": " << str(info.edge_check) << ",\n";
  o << "  \"seed\": " << info.seed << ",\n";
  o << "  \"samples\": " << info.samples << ",\n";
  o << "  \"radius\": " << num(info.radius) << ",\n";
  o << "  \"cost_history\": [";
  for (size_t i = 0; i < r.cost_history.size(); ++i) o << (i ? ", " : "") << num(r.cost_history[i]);
  o << "],\n";
  if (info.fmt_reference) {
    const PlanResult& f = *info.fmt_reference;
    o << "  \"fmt_reference\": {\"success\": " << (f.success ? "true" : "false")
      << ", \"path_cost\": " << (f.success ? num(f.path_cost) : "null") << ", \"expansions\": " << f.counters.expansions
      << "},\n";
  }
  o << "  \"timing_ms\": {\"sampling\": " << num(info.sampling_ms) << ", \"kdtree\": " << num(r.build_ms)
    << ", \"build\": " << num(info.sampling_ms + r.build_ms) << ", \"search\": " << num(r.search_ms) << "}\n";
  o << "}\n";
  return o.str();
}

void write_text_file(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(path, "cannot open for writing");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw InputError(path, "write failed");
}

}  // namespace arborist
