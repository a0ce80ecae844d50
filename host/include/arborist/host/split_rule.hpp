#pragma once
// Step 1 of Arborist, the split decision on one tree's wavefront (docs/accel/toolbox.md): the
// axis and the cut of the widest empty interval of the wavefront's projections when it is at
// least beta * r_n, or no split. Two forms:
//  - Gap: per axis, the largest gap between adjacent sorted projections (in T) with
//    gap >= T(beta) * r_n; the cut is the gap's midpoint.
//  - Histogram (the Split Detector's form): per axis, `bins` bins of width w = extent / bins
//    over the space box (double), the longest run of empty bins between occupied ones
//    (LZR) with LZR >= T_h = beta * r_n / w (beta as T holds it); the cut is the run's middle.
// Over the axes in order the widest qualifying interval wins (strictly wider: ties keep the
// first axis). The nodes whose coordinate on `dim` is > cut form the new tree.
// Header-only and free of SystemC: the golden planner and the chip's tests both call it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "arborist/host/plan_types.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist {

template <class T>
struct SplitChoice {
  int dim = -1;       // the axis of the cut; -1: no split
  T cut = T(0);       // nodes with coordinate on dim > cut go to the new tree
  T width = T(0);     // the chosen gap (Gap) or T(LZR * w) (Histogram)
  bool split() const { return dim >= 0; }
};

// The split decision for `count` wavefront nodes of `dims` coordinates each, point(i) giving
// node i's coordinates (const T*); the order of the nodes does not matter. Fewer than two
// nodes never split. `bins` is raised to at least 2.
template <class T, class PointAt>
SplitChoice<T> split_rule(size_t count, int dims, const PointAt& point, const Space& space, SplitMethod method,
                          double beta, T radius, int bins) {
  SplitChoice<T> best;
  if (count < 2) return best;
  const T thresh = static_cast<T>(beta) * radius;
  std::vector<T> proj(count);
  for (int d = 0; d < dims; ++d) {
    for (size_t i = 0; i < count; ++i) proj[i] = point(i)[d];
    if (method == SplitMethod::Gap) {
      std::sort(proj.begin(), proj.end());
      for (size_t i = 1; i < proj.size(); ++i) {
        const T gap = proj[i] - proj[i - 1];
        if (gap >= thresh && gap > best.width) {
          best.width = gap;
          best.dim = d;
          best.cut = proj[i - 1] + gap / T(2);
        }
      }
    } else {
      const int nb = std::max(2, bins);
      const double w = space.extent(d) / nb;
      std::vector<uint8_t> occ(nb, 0);
      for (T v : proj) {
        const int b = static_cast<int>((static_cast<double>(v) - space.lo[d]) / w);
        occ[std::clamp(b, 0, nb - 1)] = 1;
      }
      // Longest run of empty bins between occupied ones; T_h = beta * r_n / w_bin, with beta
      // in T (the float32 register the chip's Split Detector holds).
      const double th = static_cast<double>(static_cast<T>(beta)) * static_cast<double>(radius) / w;
      int run = 0, first = -1;
      bool seen = false;
      for (int b = 0; b < nb; ++b) {
        if (occ[b]) {
          if (seen && run > 0 && run >= th && static_cast<T>(run * w) > best.width) {
            best.width = static_cast<T>(run * w);
            best.dim = d;
            best.cut = static_cast<T>(space.lo[d] + (first + run / 2.0) * w);
          }
          seen = true;
          run = 0;
        } else if (seen) {
          if (run == 0) first = b;
          ++run;
        }
      }
    }
  }
  return best;
}

}  // namespace arborist
