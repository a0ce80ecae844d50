// 2d-city and 2d-maze: Moving AI maps (with their .scen files) or the embedded generators.
#include <filesystem>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/movingai.hpp"
#include "arborist/workloads/workload.hpp"

namespace arborist {

Workload make_grid_workload(const WorkloadSpec& spec, const WorkloadOptions& opt) {
  Workload w;
  w.spec = spec;
  GridMap map;
  std::vector<double> start, goal;
  EndpointSource from;
  if (opt.map_path.empty()) {
    if (spec.name == "2d-city") {
      map = generate_city(1024, opt.map_seed);
      w.source = "generated city 1024x1024 (seed " + std::to_string(opt.map_seed) + ")";
    } else {
      map = generate_maze(512, 31, opt.map_seed);
      w.source = "generated maze 512x512, 31-cell corridors (seed " + std::to_string(opt.map_seed) + ")";
    }
    // Corner to corner: the generators keep these cells free.
    start = {5.5, 5.5};
    goal = {map.width - 5.5, map.height - 5.5};
    if (spec.name == "2d-maze") {
      // Centres of the first and the last maze cell (corridor 31, pitch 32, from (1, 1)).
      const int cells = (map.width - 1) / 32;
      start = {16.5, 16.5};
      goal = {1 + (cells - 1) * 32 + 15.5, 1 + (cells - 1) * 32 + 15.5};
    }
  } else {
    map = load_movingai_map(opt.map_path);
    w.source = opt.map_path;
    const std::string scen_path = opt.map_path + ".scen";
    if (std::filesystem::exists(scen_path)) {
      const auto scen = load_movingai_scen(scen_path);
      const int k = opt.scenario < 0 ? static_cast<int>(scen.size()) - 1 : opt.scenario;
      if (k >= static_cast<int>(scen.size()))
        throw InputError("--scenario " + std::to_string(opt.scenario), scen_path + " has only " + std::to_string(scen.size()) + " scenarios");
      // Cell centres of the scenario's start and goal cells.
      start = {scen[k].start_x + 0.5, scen[k].start_y + 0.5};
      goal = {scen[k].goal_x + 0.5, scen[k].goal_y + 0.5};
      w.source += " (scenario " + std::to_string(k) + " of " + scen_path + ")";
      const std::string entry =
          scen_path + " line " + std::to_string(scen[k].line) + " (scenario " + std::to_string(k) + ")";
      from = {entry + " start", entry + " goal"};
    } else {
      start = {0.5, 0.5};
      goal = {map.width - 0.5, map.height - 0.5};
    }
  }
  w.free_volume = static_cast<double>(map.free_cells());
  auto v = std::make_shared<GridValidator>(std::move(map));
  attach(w, v, start, goal, EdgeMode{}, from);
  return w;
}

}  // namespace arborist
