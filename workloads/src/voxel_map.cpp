#include "arborist/workloads/voxel_map.hpp"

#include <cmath>

#include "arborist/workloads/collision_semantics.hpp"

namespace arborist {

size_t VoxelMap::free_voxels() const {
  size_t n = 0;
  for (uint8_t b : blocked) n += b ? 0 : 1;
  return n;
}

std::array<long, 3> VoxelMap::voxel_of(const double* p) const {
  // valid() and the traversal both go through this one formula, so they agree on every point.
  return voxel_cell(origin, res, p);
}

std::array<double, 3> VoxelMap::centre(long i, long j, long k) const {
  return {origin[0] + (static_cast<double>(i) + 0.5) * res, origin[1] + (static_cast<double>(j) + 0.5) * res,
          origin[2] + (static_cast<double>(k) + 0.5) * res};
}

VoxelValidator::VoxelValidator(VoxelMap map) : map_(std::move(map)) {
  space_ = voxel_space(map_.origin, map_.res, map_.nx, map_.ny, map_.nz);
}

bool VoxelValidator::valid(const double* q) const {
  return voxel_state_valid(space_, map_.origin, map_.res, q,
                           [&](const Cell3& c) { return map_.is_blocked(c[0], c[1], c[2]); });
}

bool VoxelValidator::discrete_valid(const double* a, const double* b, double res) const {
  const VoxelStateCheck check(space_, map_.origin, map_.res);
  const auto blocked = [&](const Cell3& c) { return map_.is_blocked(c[0], c[1], c[2]); };
  return discrete_box_motion_valid<3>(space_, a, b, res, [&](const double* q) { return check(q, blocked); });
}

bool VoxelValidator::traversal_valid(const double* a, const double* b) const {
  return voxel_traversal_valid(map_.origin, map_.res, a, b,
                               [&](const Cell3& c) { return map_.is_blocked(c[0], c[1], c[2]); });
}

}  // namespace arborist
