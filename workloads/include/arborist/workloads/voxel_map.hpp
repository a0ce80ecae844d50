#pragma once
// A dense 3D occupancy grid of cubic voxels and its validator. Voxel (i, j, k) is the cube
// origin + res * ([i, i+1) x [j, j+1) x [k, k+1)); a metric point p lies in voxel
// floor((p - origin) / res). The map covers origin + res * ([0, nx) x [0, ny) x [0, nz)).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "arborist/workloads/validator.hpp"

namespace arborist {

struct VoxelMap {
  int nx = 0, ny = 0, nz = 0;
  std::array<double, 3> origin{{0.0, 0.0, 0.0}};  // metric corner of voxel (0, 0, 0)
  double res = 1.0;                               // voxel edge length
  std::vector<uint8_t> blocked;                   // index (k * ny + j) * nx + i; 1 = obstacle

  VoxelMap() = default;
  VoxelMap(int nx_, int ny_, int nz_, std::array<double, 3> origin_ = {{0.0, 0.0, 0.0}}, double res_ = 1.0)
      : nx(nx_), ny(ny_), nz(nz_), origin(origin_), res(res_),
        blocked(static_cast<size_t>(nx_) * ny_ * nz_, 0) {}

  size_t size() const { return blocked.size(); }
  bool in_map(long i, long j, long k) const { return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz; }
  size_t index(long i, long j, long k) const { return (static_cast<size_t>(k) * ny + j) * nx + i; }
  // Outside the map counts as blocked, so the checkers never leave it.
  bool is_blocked(long i, long j, long k) const { return !in_map(i, j, k) || blocked[index(i, j, k)]; }
  void set(long i, long j, long k, bool b) {
    if (in_map(i, j, k)) blocked[index(i, j, k)] = b ? 1 : 0;
  }
  size_t free_voxels() const;
  // The voxel a metric point lies in (may be outside the map).
  std::array<long, 3> voxel_of(const double* p) const;
  // The metric centre of a voxel.
  std::array<double, 3> centre(long i, long j, long k) const;
};

class VoxelValidator : public StateValidator {
 public:
  explicit VoxelValidator(VoxelMap map);
  const Space& space() const override { return space_; }
  // final: discrete_valid inlines this rule.
  bool valid(const double* q) const final;
  double fine_resolution() const override { return map_.res * 0.05; }
  const VoxelMap& map() const { return map_; }

 protected:
  // Exact voxel traversal (traverse_cells<3>, supercover on ties) of the segment expressed
  // in voxel units (p - origin) / res: every voxel the closed segment touches must be free.
  bool traversal_valid(const double* a, const double* b) const override;
  // StateValidator's Discrete rule with this valid() inlined: the same states, in order.
  bool discrete_valid(const double* a, const double* b, double res) const override;

 private:
  VoxelMap map_;
  Space space_;
};

}  // namespace arborist
