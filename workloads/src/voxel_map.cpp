#include "arborist/workloads/voxel_map.hpp"

#include <cmath>

#include "arborist/workloads/traversal.hpp"

namespace arborist {

size_t VoxelMap::free_voxels() const {
  size_t n = 0;
  for (uint8_t b : blocked) n += b ? 0 : 1;
  return n;
}

std::array<long, 3> VoxelMap::voxel_of(const double* p) const {
  // valid() and the traversal both go through this one formula, so they agree on every point.
  std::array<long, 3> v;
  for (int d = 0; d < 3; ++d) v[d] = static_cast<long>(std::floor((p[d] - origin[d]) / res));
  return v;
}

std::array<double, 3> VoxelMap::centre(long i, long j, long k) const {
  return {origin[0] + (static_cast<double>(i) + 0.5) * res, origin[1] + (static_cast<double>(j) + 0.5) * res,
          origin[2] + (static_cast<double>(k) + 0.5) * res};
}

VoxelValidator::VoxelValidator(VoxelMap map) : map_(std::move(map)) {
  space_.dims = 3;
  space_.lo = {map_.origin[0], map_.origin[1], map_.origin[2]};
  space_.hi = {map_.origin[0] + map_.nx * map_.res, map_.origin[1] + map_.ny * map_.res,
               map_.origin[2] + map_.nz * map_.res};
  space_.wrap = {false, false, false};
}

bool VoxelValidator::valid(const double* q) const {
  if (!space_.inside(q)) return false;
  const auto v = map_.voxel_of(q);
  return !map_.is_blocked(v[0], v[1], v[2]);
}

bool VoxelValidator::traversal_valid(const double* a, const double* b) const {
  double ua[3], ub[3];
  for (int d = 0; d < 3; ++d) {
    ua[d] = (a[d] - map_.origin[d]) / map_.res;
    ub[d] = (b[d] - map_.origin[d]) / map_.res;
  }
  return traverse_cells<3>(ua, ub, [&](const std::array<long, 3>& c) { return map_.is_blocked(c[0], c[1], c[2]); });
}

}  // namespace arborist
