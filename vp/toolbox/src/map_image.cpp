#include "arborist/vp/toolbox/map_image.hpp"

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/error.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/voxel_map.hpp"

namespace arborist::vp::toolbox {

namespace {
void grid_bytes(const GridMap& m, MapImage& img) {
  img.dim = {static_cast<uint32_t>(m.width), static_cast<uint32_t>(m.height), 1u};
  img.bytes.resize(img.cells());
  for (size_t i = 0; i < img.bytes.size(); ++i) img.bytes[i] = m.blocked[i] ? 1 : 0;
}
}  // namespace

MapImage make_map_image(const StateValidator& validator, const EdgeMode& mode) {
  MapImage img;
  if (mode.kind == EdgeMode::Kind::Discrete && !(mode.resolution > 0.0))
    throw InputError("edge mode " + mode.str(), "a discrete edge check needs a positive resolution");
  img.edge_mode = mode.kind == EdgeMode::Kind::Discrete ? regmap::EdgeMode::DISCRETE : regmap::EdgeMode::TRAVERSAL;
  img.edge_res = mode.kind == EdgeMode::Kind::Discrete ? mode.resolution : 0.0;
  if (const auto* g = dynamic_cast<const GridValidator*>(&validator)) {
    img.kind = regmap::MapKind::GRID2D;
    img.dims = 2;
    grid_bytes(g->map(), img);
  } else if (const auto* v = dynamic_cast<const VoxelValidator*>(&validator)) {
    const VoxelMap& m = v->map();
    img.kind = regmap::MapKind::VOXEL3D;
    img.dims = 3;
    img.dim = {static_cast<uint32_t>(m.nx), static_cast<uint32_t>(m.ny), static_cast<uint32_t>(m.nz)};
    img.res = m.res;
    img.origin = m.origin;
    img.bytes.resize(img.cells());
    for (size_t i = 0; i < img.bytes.size(); ++i) img.bytes[i] = m.blocked[i] ? 1 : 0;
  } else if (const auto* a = dynamic_cast<const ArmValidator*>(&validator)) {
    const ArmModel& arm = a->model();
    img.kind = regmap::MapKind::ARM;
    img.dims = arm.dof;
    img.link_length = arm.link_length;
    img.base_x = arm.base.x();
    img.base_y = arm.base.y();
    grid_bytes(arm.map, img);
    if (mode.kind == EdgeMode::Kind::Traversal) img.edge_res = mode.resolution > 0.0 ? mode.resolution : a->joint_step();
  } else {
    throw InputError("map image", "the chip's collision units check grid, voxel and arm maps only; this validator is none");
  }
  if (img.cells() == 0) throw InputError("map image", "the map has no cells");
  return img;
}

}  // namespace arborist::vp::toolbox
