#pragma once
// What the VP loads into system RAM for the chip's collision units, and what the map
// registers say about it (vp/regmap/arborist_regs.def: MAP_KIND, MAP_DIM0..2, MAP_RES,
// MAP_ORIGIN0..2, ARM_LINK_LENGTH, ARM_BASE_X/Y, EDGE_MODE, EDGE_RES), made from a golden
// validator so that the chip checks exactly the map and the rule the golden planners use.
//
// The byte image: one byte per cell, 0 free, nonzero blocked (1 here), in the index order of
// the MapKind: GRID2D and ARM y * DIM0 + x; VOXEL3D (k * DIM1 + j) * DIM0 + i.
//
// Number formats: the registers hold float32. The geometry here is kept in float64, the
// values the golden validator uses; for the project's workloads the map values (res 1,
// origins 0, link length 10, base width / 2) are float32-exact. The arm's default joint step
// (1 degree) is not: EDGE_RES = 0 stands for it (see docs/accel/collision.md).
#include <array>
#include <cstdint>
#include <vector>

#include "arborist/regmap/arborist_regs.hpp"
#include "arborist/workloads/validator.hpp"

namespace arborist::vp::toolbox {

// The collision units' view of the map registers (configure() takes it at query start).
struct MapGeometry {
  regmap::MapKind kind = regmap::MapKind::NONE;
  int dims = 0;                              // state dimensions: 2 (grid), 3 (voxel), dof (arm)
  std::array<uint32_t, 3> dim{{0, 0, 1}};    // MAP_DIM0..2, cells
  double res = 1.0;                          // MAP_RES (voxel edge length; 1 otherwise)
  std::array<double, 3> origin{{0, 0, 0}};   // MAP_ORIGIN0..2 (voxel maps)
  double link_length = 10.0;                 // ARM_LINK_LENGTH, cells
  double base_x = 0.0, base_y = 0.0;         // ARM_BASE_X/Y, cells
  regmap::EdgeMode edge_mode = regmap::EdgeMode::TRAVERSAL;
  // EDGE_RES: DISCRETE: the step (cells, metric units or radians); TRAVERSAL on arms: the
  // joint step in radians, 0 = the default (ArmValidator::kDefaultJointStep); else unused.
  double edge_res = 0.0;

  uint64_t cells() const { return static_cast<uint64_t>(dim[0]) * dim[1] * dim[2]; }
};

struct MapImage : MapGeometry {
  std::vector<uint8_t> bytes;  // cells() bytes, the layout above
};

// Recognises GridValidator, VoxelValidator and ArmValidator (dynamic_cast); throws
// arborist::InputError for any other validator, for a discrete mode without a positive
// resolution, or for a map with no cells. Arms: dims = dof; TRAVERSAL's joint step is the
// one ArmValidator::edge_valid uses (the mode's resolution if positive, else the
// validator's joint_step()), written out explicitly.
MapImage make_map_image(const StateValidator& validator, const EdgeMode& mode);

}  // namespace arborist::vp::toolbox
