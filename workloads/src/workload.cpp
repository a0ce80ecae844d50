#include "arborist/workloads/workload.hpp"

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/sampling.hpp"

namespace arborist {

const std::vector<WorkloadSpec>& workload_specs() {
  static const std::vector<WorkloadSpec> specs = {
      {"2d-city", 2, 20000, 0.75, 8, 5, "2D city streets (Moving AI Boston_0_1024 or generated)"},
      {"2d-maze", 2, 20000, 0.50, 8, 5, "2D maze, 32-cell corridors (Moving AI maze512-32-9 or generated)"},
      {"3d-drone", 3, 20000, 0.50, 8, 10, "3D voxel scene (RTRBench freiburg.map, OctoMap .bt, or generated)"},
      {"5d-arm", 5, 10000, 0.50, 8, 5, "5-DoF planar arm (RTRBench Map-C, or generated)"},
      {"7d-arm", 7, 10000, 0.25, 8, 10, "7-DoF planar arm on the same maps"},
  };
  return specs;
}

const WorkloadSpec& find_workload_spec(const std::string& name) {
  for (const auto& s : workload_specs())
    if (s.name == name) return s;
  std::string names;
  for (const auto& s : workload_specs()) names += (names.empty() ? "" : ", ") + s.name;
  throw InputError("--workload " + name, "unknown workload (known: " + names + ")");
}

Workload load_workload(const std::string& name, const WorkloadOptions& opt) {
  const WorkloadSpec& spec = find_workload_spec(name);
  if (spec.dims == 2) return make_grid_workload(spec, opt);
  if (spec.dims == 3) return make_voxel_workload(spec, opt);
  return make_arm_workload(spec, opt);
}

std::vector<double> checked_point(const StateValidator& v, std::vector<double> p, const std::string& what,
                                  bool round_to_float32) {
  if (round_to_float32)
    for (double& c : p) c = to_float_grid(c);
  std::string text;
  for (size_t i = 0; i < p.size(); ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, round_to_float32 ? "%s%.9g" : "%s%.17g", i ? "," : "", p[i]);
    text += buf;
  }
  if (!v.space().inside(p.data())) throw InputError(what + " " + text, "lies outside the map");
  if (!v.valid(p.data())) throw InputError(what + " " + text, "lies in an obstacle");
  return p;
}

void attach(Workload& w, std::shared_ptr<const StateValidator> v, const std::vector<double>& start,
            const std::vector<double>& goal, EdgeMode edge, const EndpointSource& from) {
  w.start = checked_point(*v, start, from.start);
  w.goal = checked_point(*v, goal, from.goal);
  w.validator = std::move(v);
  w.edge = edge;
}

}  // namespace arborist
