#pragma once
// RTRBench formats (github.com/cmu-roboarch/rtrbench): the pp3d voxel map and the robot-arm
// map and start/goal configurations (planning/05.pp3d, planning/07-10.robot-arm).
#include <string>
#include <vector>

#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/voxel_map.hpp"

namespace arborist {

// "X min max" / "Y min max" / "Z min max" (inclusive integer bounds), then one "x y z"
// occupied voxel per line (duplicates allowed). Voxel (x, y, z) is the unit cube
// [x, x+1) x [y, y+1) x [z, z+1): the map has res 1 and origin (minX, minY, minZ), so
// RTRBench coordinates are used unchanged.
VoxelMap load_rtrbench_voxels(const std::string& path);

// Line 1 mapX, line 2 mapY, then mapX rows of mapY space-separated 0/1 (1 = obstacle),
// indexed map[x][y] with x = file row. Stored so that GridMap cell (x, y) is map[x][y]:
// width = mapX (the file's row count), height = mapY, i.e. the file is the transpose of a
// Moving AI picture. The arm's workspace coordinates are these (x, y).
GridMap load_rtrbench_arm_map(const std::string& path);

struct ArmConfigs {
  int dof = 0;
  double link_length = 0.0;
  std::vector<std::vector<double>> starts, goals;  // NUM_TESTS each, angles in [0, 2pi)
  std::vector<long> start_lines, goal_lines;       // the file line of each
};

// "DOF = n", "LINK_LENGTH = l", "NUM_TESTS = t", then "START:" with t rows of n angles
// and "GOAL:" with t rows of n angles (radians).
ArmConfigs load_rtrbench_arm_cfgs(const std::string& path);

}  // namespace arborist
