#pragma once
// A 2D occupancy grid of unit cells. x is the column, y the row; point (x, y) lies in cell
// (floor(x), floor(y)); the map covers [0, width) x [0, height).
#include <cstdint>
#include <string>
#include <vector>

#include "arborist/workloads/validator.hpp"

namespace arborist {

// The largest 2D map the loaders accept: at most 65536 cells a side and 2^28 cells (256 MiB)
// in all. The loaders allocate the grid only once the file has given every announced row, so a
// header that announces more cells than the file holds costs no memory.
constexpr long kMaxGridSide = 65536;
constexpr long kMaxGridCells = 1L << 28;

struct GridMap {
  int width = 0, height = 0;
  std::vector<uint8_t> blocked;  // row-major, index y * width + x; 1 = obstacle

  GridMap() = default;
  GridMap(int w, int h) : width(w), height(h), blocked(static_cast<size_t>(w) * h, 0) {}
  bool in_map(long x, long y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool is_blocked(long x, long y) const { return !in_map(x, y) || blocked[y * width + x]; }
  void set(long x, long y, bool b) {
    if (in_map(x, y)) blocked[y * width + x] = b ? 1 : 0;
  }
  size_t free_cells() const;
};

class GridValidator : public StateValidator {
 public:
  explicit GridValidator(GridMap map);
  const Space& space() const override { return space_; }
  // final: discrete_valid inlines this rule.
  bool valid(const double* q) const final;
  double fine_resolution() const override { return 0.05; }
  const GridMap& map() const { return map_; }

 protected:
  // Exact cell traversal (Amanatides-Woo): every cell the closed segment touches must be
  // free. Where the segment passes exactly through a cell corner, both cells beside the
  // corner count as touched (a supercover), so no diagonal squeeze between two obstacles.
  bool traversal_valid(const double* a, const double* b) const override;
  // StateValidator's Discrete rule with this valid() inlined: the same states, in order.
  bool discrete_valid(const double* a, const double* b, double res) const override;

 private:
  GridMap map_;
  Space space_;
};

}  // namespace arborist
