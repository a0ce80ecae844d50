#pragma once
// OctoMap binary OcTree files (.bt, Hornung et al. 2013), read with liboctomap.
#include <string>

#include "arborist/workloads/voxel_map.hpp"

namespace arborist {

// A dense voxel grid at the tree's resolution over the bounding box of its known leaves
// (free and occupied; liboctomap's getMetricMin/Max). Voxel (0,0,0) is the tree's voxel of
// lowest key inside that box, so the grid lines are the tree's own. Occupied leaves are
// blocked, a coarser occupied leaf blocking all of its finest voxels; free AND unknown
// space are free. Unknown = free is the optimistic choice (a drone planner may fly through
// unobserved space); it keeps the map usable where the scan has holes, at the price of
// paths through places nobody looked at. The file's structure is checked before liboctomap
// reads it, since liboctomap does not survive truncated or corrupt trees.
VoxelMap load_octomap_bt(const std::string& path);

}  // namespace arborist
