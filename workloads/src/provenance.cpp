#include "arborist/workloads/provenance.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>

#include "arborist/workloads/build_info.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist {

namespace {

constexpr uint64_t kFnvOffset = 14695981039346656037ull, kFnvPrime = 1099511628211ull;

uint64_t fnv1a(uint64_t h, const char* p, size_t n) {
  for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * kFnvPrime;
  return h;
}

std::string hash_text(uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string text_hash(const std::string& bytes) { return hash_text(fnv1a(kFnvOffset, bytes.data(), bytes.size())); }

std::string file_hash(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what + " " + path, "cannot read the file to hash it");
  uint64_t h = kFnvOffset;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) h = fnv1a(h, buf, static_cast<size_t>(in.gcount()));
  if (in.bad()) throw InputError(what + " " + path, "read error while hashing the file");
  return hash_text(h);
}

std::string params_hash(const std::vector<std::pair<std::string, std::string>>& values) {
  std::string text;
  for (const auto& [name, value] : values) text += name + "=" + value + "\n";
  return text_hash(text);
}

results::Provenance build_provenance(const std::string& tool) {
  results::Provenance p;
  p.tool = tool;
  p.version = build_info::version();
  p.commit = build_info::commit();
  return p;
}

results::ProblemProvenance problem_provenance(const ProblemFlags& flags, const Problem& problem) {
  results::ProblemProvenance p;
  const WorkloadOptions& w = flags.workload;
  p.workload = problem.name;
  if (w.map_path.empty()) {
    p.map_generator = problem.workload.source;
    p.map_seed = w.map_seed;
  } else {
    p.map_file = w.map_path;
    p.map_hash = file_hash(w.map_path, "--map");
  }
  p.scenario = w.scenario;
  if (!w.cfg_path.empty()) {
    p.cfgs_file = w.cfg_path;
    p.cfgs_hash = file_hash(w.cfg_path, "--cfgs");
  }
  p.seed = flags.seed;
  p.samples = problem.samples.size();
  if (!flags.samples_in.empty()) {
    p.samples_file = flags.samples_in;
    p.samples_hash = file_hash(flags.samples_in, "--samples-in");
  }
  p.start = problem.start;
  p.goal = problem.goal;
  p.radius = problem.radius;
  p.edge_check = problem.edge.str();
  return p;
}

results::PlannerProvenance planner_provenance(const PlannerFlags& f,
                                              std::vector<std::pair<std::string, std::string>> options) {
  results::PlannerProvenance p;
  p.name = f.planner;
  p.max_trees = static_cast<uint64_t>(f.max_trees);
  p.beta = f.beta.value_or(0.0);
  p.split = f.split_histogram ? "histogram" : "gap";
  p.histogram_bins = static_cast<uint64_t>(f.histogram_bins);
  p.parents = f.parents_all_trees ? "all" : "own";
  p.termination_check = f.termination_check;
  p.heuristic = f.heuristic;
  p.iterations = static_cast<uint64_t>(f.iterations);
  p.options = std::move(options);
  return p;
}

}  // namespace arborist
