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
  long line = 0;  // its line in the .scen file
};

// '.', 'G' and 'S' are passable; '@', 'O', 'T' and 'W' are obstacles. The header is strict
// ("height N" and "width N", N a whole number of at most kMaxGridSide), exactly `height` rows
// follow, then only blank lines; anything else is refused naming the file and the line.
GridMap load_movingai_map(const std::string& path);
std::vector<Scenario> load_movingai_scen(const std::string& path);

}  // namespace arborist
