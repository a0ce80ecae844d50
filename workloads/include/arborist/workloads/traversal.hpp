#pragma once
// Exact grid/voxel traversal of a segment, shared by the 2D and 3D checkers (and, later,
// the chip's collision units). Cells are unit cubes on the integer lattice of the given
// coordinates; blocked(cell) returns true for an obstacle or a cell outside the map.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace arborist {

// Visits the cells of the closed segment a->b in order; returns false as soon as a visited
// cell is blocked. On exact ties (the segment crosses an edge or corner of several cells at
// once), every cell around the crossing point is visited: the supercover of the segment.
template <int D, class Blocked>
bool traverse_cells(const double* a, const double* b, Blocked&& blocked) {
  std::array<long, D> cell, last, step;
  std::array<double, D> t_max, t_delta;
  for (int d = 0; d < D; ++d) {
    cell[d] = static_cast<long>(std::floor(a[d]));
    last[d] = static_cast<long>(std::floor(b[d]));
    const double delta = b[d] - a[d];
    if (delta > 0) {
      step[d] = 1;
      t_delta[d] = 1.0 / delta;
      t_max[d] = (static_cast<double>(cell[d]) + 1.0 - a[d]) / delta;
    } else if (delta < 0) {
      step[d] = -1;
      t_delta[d] = -1.0 / delta;
      t_max[d] = (a[d] - static_cast<double>(cell[d])) / -delta;
    } else {
      step[d] = 0;
      t_delta[d] = std::numeric_limits<double>::infinity();
      t_max[d] = std::numeric_limits<double>::infinity();
    }
  }
  if (blocked(cell)) return false;
  // The number of steps is bounded by the Manhattan distance between the end cells.
  long remaining = 0;
  for (int d = 0; d < D; ++d) remaining += std::labs(last[d] - cell[d]);
  while (remaining > 0) {
    double t = std::numeric_limits<double>::infinity();
    for (int d = 0; d < D; ++d) t = std::min(t, t_max[d]);
    if (!(t <= 1.0)) break;  // numerical guard: the end cell is reached
    // The axes whose boundary is crossed at t.
    int tied[D];
    int n_tied = 0;
    for (int d = 0; d < D; ++d)
      if (t_max[d] == t && cell[d] != last[d]) tied[n_tied++] = d;
    if (n_tied == 0) break;
    if (n_tied > 1) {
      // Supercover: the cells reached by stepping any proper, non-empty subset of the tied axes.
      for (int mask = 1; mask < (1 << n_tied) - 1; ++mask) {
        std::array<long, D> c = cell;
        for (int i = 0; i < n_tied; ++i)
          if (mask & (1 << i)) c[tied[i]] += step[tied[i]];
        if (blocked(c)) return false;
      }
    }
    for (int i = 0; i < n_tied; ++i) {
      const int d = tied[i];
      cell[d] += step[d];
      t_max[d] += t_delta[d];
      --remaining;
    }
    if (blocked(cell)) return false;
  }
  return !blocked(last);
}

}  // namespace arborist
