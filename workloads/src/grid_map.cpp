#include "arborist/workloads/grid_map.hpp"

#include <cmath>

#include "arborist/workloads/traversal.hpp"

namespace arborist {

size_t GridMap::free_cells() const {
  size_t n = 0;
  for (uint8_t b : blocked) n += b ? 0 : 1;
  return n;
}

GridValidator::GridValidator(GridMap map) : map_(std::move(map)) {
  space_.dims = 2;
  space_.lo = {0.0, 0.0};
  space_.hi = {static_cast<double>(map_.width), static_cast<double>(map_.height)};
  space_.wrap = {false, false};
}

bool GridValidator::valid(const double* q) const {
  if (!space_.inside(q)) return false;
  return !map_.is_blocked(static_cast<long>(std::floor(q[0])), static_cast<long>(std::floor(q[1])));
}

bool GridValidator::traversal_valid(const double* a, const double* b) const {
  return traverse_cells<2>(a, b, [&](const std::array<long, 2>& c) { return map_.is_blocked(c[0], c[1]); });
}

}  // namespace arborist
