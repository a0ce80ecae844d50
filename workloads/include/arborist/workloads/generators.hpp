#pragma once
// The embedded workloads: deterministic generators written by this project, so that
// everything runs without the real data. The same seed gives the same map everywhere.
#include <cstdint>

#include "arborist/workloads/grid_map.hpp"

namespace arborist {

// A city-like grid: blocks of buildings between streets of varying width, the border
// rows and columns kept as streets (start and goal lie there), a few open squares.
GridMap generate_city(int size, uint64_t seed);

// A maze: a perfect maze (recursive backtracker) of corridors `corridor` cells wide and
// walls one cell thick, like Moving AI's maze512-32-*.
GridMap generate_maze(int size, int corridor, uint64_t seed);

}  // namespace arborist
