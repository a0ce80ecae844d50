#pragma once
// Moving AI benchmark formats (Sturtevant 2012): octile .map grids and version-1 .scen files.
#include <string>
#include <vector>

#include "arborist/workloads/grid_map.hpp"

namespace arborist {

struct Scenario {
  int bucket = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;
};

// '.', 'G' and 'S' are passable; '@', 'O', 'T' and 'W' are obstacles.
GridMap load_movingai_map(const std::string& path);
std::vector<Scenario> load_movingai_scen(const std::string& path);

}  // namespace arborist
