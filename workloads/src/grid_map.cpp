#include "arborist/workloads/grid_map.hpp"

#include <cmath>

#include "arborist/workloads/collision_semantics.hpp"

namespace arborist {

size_t GridMap::free_cells() const {
  size_t n = 0;
  for (uint8_t b : blocked) n += b ? 0 : 1;
  return n;
}

GridValidator::GridValidator(GridMap map) : map_(std::move(map)) {
  space_ = grid_space(map_.width, map_.height);
}

bool GridValidator::valid(const double* q) const {
  return grid_state_valid(space_, q, [&](const Cell2& c) { return map_.is_blocked(c[0], c[1]); });
}

bool GridValidator::discrete_valid(const double* a, const double* b, double res) const {
  const GridStateCheck check(space_);
  const auto blocked = [&](const Cell2& c) { return map_.is_blocked(c[0], c[1]); };
  return discrete_box_motion_valid<2>(space_, a, b, res, [&](const double* q) { return check(q, blocked); });
}

bool GridValidator::traversal_valid(const double* a, const double* b) const {
  return grid_traversal_valid(a, b, [&](const Cell2& c) { return map_.is_blocked(c[0], c[1]); });
}

}  // namespace arborist
