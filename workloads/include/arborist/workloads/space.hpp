#pragma once
// The configuration space: an axis-aligned box, some axes periodic (arm joints).
#include <cmath>
#include <vector>

namespace arborist {

struct Space {
  int dims = 0;
  std::vector<double> lo, hi;  // box bounds; a point is inside when lo <= q < hi
  std::vector<bool> wrap;      // periodic axis with period hi - lo (joint angles)

  double extent(int d) const { return hi[d] - lo[d]; }
  double volume() const {
    double v = 1.0;
    for (int d = 0; d < dims; ++d) v *= extent(d);
    return v;
  }
  bool any_wrap() const {
    for (bool w : wrap)
      if (w) return true;
    return false;
  }
  bool inside(const double* q) const {
    for (int d = 0; d < dims; ++d)
      if (!(q[d] >= lo[d] && q[d] < hi[d])) return false;
    return true;
  }
};

// The datapath's metric, in the number format T (float or double), operation by operation:
//   diff_d = |a_d - b_d|; on a periodic axis, if diff_d > P/2 then diff_d = P - diff_d
//   dist2  = ((diff_0^2 + diff_1^2) + diff_2^2) + ...   (summed in axis order)
//   cost   = sqrt(dist2)
// Every operation is one IEEE-754 operation in T, round to nearest, no fused multiply-add.
template <class T>
struct Metric {
  int dims = 0;
  std::vector<unsigned char> wrap;
  std::vector<T> period, half_period;

  Metric() = default;
  explicit Metric(const Space& s) : dims(s.dims) {
    for (int d = 0; d < s.dims; ++d) {
      wrap.push_back(s.wrap[d] ? 1 : 0);
      period.push_back(static_cast<T>(s.extent(d)));
      half_period.push_back(static_cast<T>(s.extent(d)) / T(2));
    }
  }
  T axis_diff(int d, T a, T b) const {
    T diff = std::fabs(a - b);
    if (wrap[d] && diff > half_period[d]) diff = period[d] - diff;
    return diff;
  }
  T dist2(const T* a, const T* b) const {
    T s = T(0);
    for (int d = 0; d < dims; ++d) {
      const T diff = axis_diff(d, a[d], b[d]);
      s = s + diff * diff;
    }
    return s;
  }
  T dist(const T* a, const T* b) const { return std::sqrt(dist2(a, b)); }
};

}  // namespace arborist
