#pragma once
// The embedded workloads: deterministic generators written by this project, so that
// everything runs without the real data. The same seed gives the same map everywhere.
#include <cstdint>

#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/voxel_map.hpp"

namespace arborist {

// A city-like grid: blocks of buildings between streets of varying width, the border
// rows and columns kept as streets (start and goal lie there), a few open squares.
GridMap generate_city(int size, uint64_t seed);

// A maze: a perfect maze (recursive backtracker) of corridors `corridor` cells wide and
// walls one cell thick, like Moving AI's maze512-32-*.
GridMap generate_maze(int size, int corridor, uint64_t seed);

// A 3D scene like RTRBench's freiburg.map (use 100 x 51 x 11): a ground-level city of
// box buildings (heights 2 .. nz-3, some split by an alley, some with a one-voxel-thick
// overhang reaching over the street) between streets 3..5 voxels wide, and a few pillars on
// the open squares. Res 1, origin (0, 0, 0). The outer ring two voxels wide and the top
// layer are kept free, so every street and the sky above the roofs are connected, and the
// corners (1.5, 1.5, z) and (nx - 1.5, ny - 1.5, z) are free at every height. Throws
// InputError for sizes under 8 x 8 x 4.
VoxelMap generate_voxel_scene(int nx, int ny, int nz, uint64_t seed);

// An arm map like RTRBench's Map-C (use 50): 4 to 6 rectangular bars, 3..4 cells thick and
// 6..18 long, none within 11 cells of the base (size/2, 0), so the base and its surroundings
// stay free and the first link (10 cells) can point anywhere in [0, pi]. Throws InputError
// for sizes under 20.
GridMap generate_arm_map(int size = 50, uint64_t seed = 1);

}  // namespace arborist
