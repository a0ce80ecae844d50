#pragma once
// The one definition of state and edge validity, shared by the golden validators
// (GridValidator, VoxelValidator, ArmValidator, StateValidator's discrete mode) and the chip's
// collision detection units (vp/toolbox). Every check is a template over how a cell is looked
// up: blocked(cell) returns true for an obstacle; the checkers only call it for the cells the
// semantics inspects, in the order it inspects them, so a caller that reads the map from a
// memory (the chip) sees exactly the accesses the rule needs. The callers decide what a cell
// outside the map is (every caller of this project: blocked, without looking it up).
//
// All arithmetic is float64, one IEEE-754 operation at a time in the order written here
// (the project compiles with -ffp-contract=off).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "arborist/workloads/space.hpp"
#include "arborist/workloads/traversal.hpp"

namespace arborist {

// ---- Spaces -----------------------------------------------------------------------------

// A 2D grid of unit cells: [0, width) x [0, height).
inline Space grid_space(int width, int height) {
  Space s;
  s.dims = 2;
  s.lo = {0.0, 0.0};
  s.hi = {static_cast<double>(width), static_cast<double>(height)};
  s.wrap = {false, false};
  return s;
}

// A voxel grid: origin + res * ([0, nx) x [0, ny) x [0, nz)).
inline Space voxel_space(const std::array<double, 3>& origin, double res, int nx, int ny, int nz) {
  Space s;
  s.dims = 3;
  s.lo = {origin[0], origin[1], origin[2]};
  s.hi = {origin[0] + nx * res, origin[1] + ny * res, origin[2] + nz * res};
  s.wrap = {false, false, false};
  return s;
}

// A planar arm's joint space [0, 2pi)^dof, every axis periodic.
inline Space arm_space(int dof) {
  Space s;
  s.dims = dof;
  s.lo.assign(dof, 0.0);
  s.hi.assign(dof, 2.0 * M_PI);
  s.wrap.assign(dof, true);
  return s;
}

// ---- Interpolation (discrete mode, arm joint steps) ---------------------------------------

// a + (b - a) * t, axis by axis; periodic axes go the shorter way round and the result is
// wrapped back into [lo, hi).
inline void interpolate_state(const Space& s, const double* a, const double* b, double t, double* out) {
  for (int d = 0; d < s.dims; ++d) {
    double delta = b[d] - a[d];
    if (s.wrap[d]) {
      const double p = s.extent(d);
      if (delta > p / 2) delta -= p;
      else if (delta < -p / 2) delta += p;
      double v = a[d] + delta * t;
      if (v < s.lo[d]) v += p;
      else if (v >= s.hi[d]) v -= p;
      out[d] = v;
    } else {
      out[d] = a[d] + delta * t;
    }
  }
}

// ---- Step counts (discrete mode, arm joint steps) -----------------------------------------
//
// The one rule on a step resolution. The discrete rule and the arm's joint-step rule check
// n = max(1, ceil(len / res)) states of an edge, len its length (discrete) or its largest
// per-joint move (joint steps, at most its length). A roadmap's edges are at most the
// connection radius r long, so an edge takes at most ceil(r / res) steps. A resolution res is
// accepted for radius r when res is finite and positive and ceil(r / res) <= kMaxEdgeSteps
// (2^20 states per edge); the front ends refuse any other (edge_resolution_error), and the
// chip refuses such an EDGE_RES.
constexpr double kMaxEdgeSteps = 1048576.0;  // 2^20

// max(1, ceil(len / res)), in double (no conversion to an integer type that could overflow);
// +inf or NaN for a resolution that is 0, negative or not finite.
inline double edge_step_count(double len, double res) {
  if (!(res > 0.0) || !std::isfinite(res)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(1.0, std::ceil(len / res));
}

// Empty when `res` is a valid step for edges up to `radius` long (the rule above), else what
// is wrong, naming both numbers.
inline std::string edge_resolution_error(double radius, double res) {
  char buf[200];
  if (!(res > 0.0) || !std::isfinite(res)) {
    std::snprintf(buf, sizeof buf, "the step resolution %.17g is not a positive finite number", res);
    return buf;
  }
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    std::snprintf(buf, sizeof buf, "the connection radius %.17g is not a positive finite number", radius);
    return buf;
  }
  const double n = edge_step_count(radius, res);
  if (n > kMaxEdgeSteps) {
    std::snprintf(buf, sizeof buf,
                  "an edge as long as the connection radius %.9g takes %.6g steps of %.9g, more than the limit of "
                  "%.0f (2^20) states per edge",
                  radius, n, res, kMaxEdgeSteps);
    return buf;
  }
  return {};
}

// The stepping below is exact for every count up to kMaxSteppedStates (edges a rounding
// longer than the radius included); an edge that would take more steps (only a caller that
// skips edge_resolution_error can ask for one) is invalid without being stepped, never
// passed on its endpoints alone.
constexpr double kMaxSteppedStates = 2.0 * kMaxEdgeSteps;

constexpr int kStackDims = 16;  // every workload's D fits: no allocation per edge

namespace detail {

// stepped_motion_valid on D non-periodic axes: a[d] + delta[d] * (k / n), delta = b - a.
template <int D, class Valid>
bool stepped_box_valid(const double* a, const double* b, int64_t n, Valid& valid) {
  double delta[D], q[D];
  for (int d = 0; d < D; ++d) delta[d] = b[d] - a[d];
  const double dn = static_cast<double>(n);
  for (int64_t k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / dn;
    for (int d = 0; d < D; ++d) q[d] = a[d] + delta[d] * t;
    if (!valid(static_cast<const double*>(q))) return false;
  }
  return true;
}

}  // namespace detail

// The interior states k / n, k = 1..n-1, in order, must each satisfy valid(q). Each state is
// interpolate_state(s, a, b, k / n), its per-edge part (the wrapped difference per axis, the
// axes' bounds) computed once: a[d] + delta[d] * (k / n), then the wrap, the same operations.
template <class Valid>
bool stepped_motion_valid(const Space& s, const double* a, const double* b, double steps, Valid&& valid) {
  if (!(steps <= kMaxSteppedStates)) return false;  // NaN too
  const int64_t n = static_cast<int64_t>(steps);
  if (n < 2) return true;
  const double dn = static_cast<double>(n);
  if (s.dims > kStackDims) {
    std::vector<double> q(s.dims);
    for (int64_t k = 1; k < n; ++k) {
      interpolate_state(s, a, b, static_cast<double>(k) / dn, q.data());
      if (!valid(static_cast<const double*>(q.data()))) return false;
    }
    return true;
  }
  const int dims = s.dims;
  double delta[kStackDims], q[kStackDims];
  double lo[kStackDims], hi[kStackDims], period[kStackDims];
  bool wrap[kStackDims];
  for (int d = 0; d < dims; ++d) {
    delta[d] = b[d] - a[d];
    wrap[d] = s.wrap[d];
    if (!wrap[d]) continue;
    const double p = s.extent(d);
    if (delta[d] > p / 2) delta[d] -= p;
    else if (delta[d] < -p / 2) delta[d] += p;
    lo[d] = s.lo[d];
    hi[d] = s.hi[d];
    period[d] = p;
  }
  for (int64_t k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / dn;
    for (int d = 0; d < dims; ++d) {
      q[d] = a[d] + delta[d] * t;
      if (!wrap[d]) continue;
      if (q[d] < lo[d]) q[d] += period[d];
      else if (q[d] >= hi[d]) q[d] -= period[d];
    }
    if (!valid(static_cast<const double*>(q))) return false;
  }
  return true;
}

// The Discrete rule's step count: n = max(1, ceil(|b - a| / res)) with the planners' metric.
inline double discrete_step_count(const Space& s, const double* a, const double* b, double res) {
  // Metric<double>::dist, operation for operation, without building a Metric per edge.
  double sum = 0.0;
  for (int d = 0; d < s.dims; ++d) {
    double diff = std::fabs(a[d] - b[d]);
    const double period = s.extent(d);
    if (s.wrap[d] && diff > period / 2.0) diff = period - diff;
    sum = sum + diff * diff;
  }
  return edge_step_count(std::sqrt(sum), res);
}

// OMPL's DiscreteMotionValidator: n = discrete_step_count(s, a, b, res), and the interior
// states k / n, k = 1..n-1, in order, must each satisfy valid(q). (The endpoints are the
// caller's.)
template <class Valid>
bool discrete_motion_valid(const Space& s, const double* a, const double* b, double res, Valid&& valid) {
  return stepped_motion_valid(s, a, b, discrete_step_count(s, a, b, res), valid);
}

// discrete_motion_valid on a space of D axes, none periodic (grids: 2, voxels: 3), D known at
// compile time: the same states, in order.
template <int D, class Valid>
bool discrete_box_motion_valid(const Space& s, const double* a, const double* b, double res, Valid&& valid) {
  const double steps = discrete_step_count(s, a, b, res);
  if (!(steps <= kMaxSteppedStates)) return false;  // NaN too
  const int64_t n = static_cast<int64_t>(steps);
  return n < 2 || detail::stepped_box_valid<D>(a, b, n, valid);
}

// The arm's joint-space rule: n = max(1, ceil(max_i |d_i| / step)), d_i the wrapped per-joint
// difference, and the interior configurations k / n, k = 1..n-1, in order, must each satisfy
// pose_free(q).
template <class PoseFree>
bool joint_step_motion_valid(const Space& s, const double* a, const double* b, double step, PoseFree&& pose_free) {
  const Metric<double> metric(s);
  double max_diff = 0.0;
  for (int d = 0; d < s.dims; ++d) max_diff = std::max(max_diff, metric.axis_diff(d, a[d], b[d]));
  return stepped_motion_valid(s, a, b, edge_step_count(max_diff, step), pose_free);
}

// ---- 2D grid ------------------------------------------------------------------------------

// floor(u) as an integer, without a call to floor(): truncate, then step down where that
// rounded up (negative non-integers). Exact for every finite u of magnitude below 2^63.
inline long floor_to_long(double u) {
  const long t = static_cast<long>(u);
  return static_cast<double>(t) > u ? t - 1 : t;
}

using Cell2 = std::array<long, 2>;
using Cell3 = std::array<long, 3>;

// Point (x, y) lies in cell (floor(x), floor(y)).
template <class Blocked>
bool grid_state_valid(const Space& s, const double* q, Blocked&& blocked) {
  if (!s.inside(q)) return false;
  return !blocked(Cell2{floor_to_long(q[0]), floor_to_long(q[1])});
}

// grid_state_valid(s, q, blocked) for many q of one 2D space, its bounds read once. On a space
// that starts at or above 0 (grid_space) an inside q is >= 0, and floor is truncation.
struct GridStateCheck {
  double lo0, lo1, hi0, hi1;
  bool nonneg;
  explicit GridStateCheck(const Space& s)
      : lo0(s.lo[0]), lo1(s.lo[1]), hi0(s.hi[0]), hi1(s.hi[1]), nonneg(lo0 >= 0.0 && lo1 >= 0.0) {}
  template <class Blocked>
  bool operator()(const double* q, Blocked&& blocked) const {
    if (!(q[0] >= lo0 && q[0] < hi0) || !(q[1] >= lo1 && q[1] < hi1)) return false;
    if (nonneg) return !blocked(Cell2{static_cast<long>(q[0]), static_cast<long>(q[1])});
    return !blocked(Cell2{floor_to_long(q[0]), floor_to_long(q[1])});
  }
};

// Supercover traversal of the closed segment (traverse_cells<2>).
template <class Blocked>
bool grid_traversal_valid(const double* a, const double* b, Blocked&& blocked) {
  return traverse_cells<2>(a, b, blocked);
}

// ---- 3D voxels ----------------------------------------------------------------------------

// The voxel a metric point lies in: floor((p - origin) / res) (may be outside the map).
inline Cell3 voxel_cell(const std::array<double, 3>& origin, double res, const double* p) {
  Cell3 v;
  for (int d = 0; d < 3; ++d) v[d] = static_cast<long>(std::floor((p[d] - origin[d]) / res));
  return v;
}

template <class Blocked>
bool voxel_state_valid(const Space& s, const std::array<double, 3>& origin, double res, const double* q, Blocked&& blocked) {
  if (!s.inside(q)) return false;
  Cell3 v;  // voxel_cell, with floor_to_long (the point is inside the space, so within range)
  for (int d = 0; d < 3; ++d) v[d] = floor_to_long((q[d] - origin[d]) / res);
  return !blocked(v);
}

// voxel_state_valid(s, origin, res, q, blocked) for many q of one 3D space, its bounds read once.
struct VoxelStateCheck {
  double lo[3], hi[3], origin[3], res;
  VoxelStateCheck(const Space& s, const std::array<double, 3>& o, double r) : res(r) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = s.lo[d];
      hi[d] = s.hi[d];
      origin[d] = o[d];
    }
  }
  template <class Blocked>
  bool operator()(const double* q, Blocked&& blocked) const {
    for (int d = 0; d < 3; ++d)
      if (!(q[d] >= lo[d] && q[d] < hi[d])) return false;
    Cell3 v;
    for (int d = 0; d < 3; ++d) v[d] = floor_to_long((q[d] - origin[d]) / res);
    return !blocked(v);
  }
};

// Supercover traversal (traverse_cells<3>) of the segment in voxel units (p - origin) / res.
template <class Blocked>
bool voxel_traversal_valid(const std::array<double, 3>& origin, double res, const double* a, const double* b,
                           Blocked&& blocked) {
  double ua[3], ub[3];
  for (int d = 0; d < 3; ++d) {
    ua[d] = (a[d] - origin[d]) / res;
    ub[d] = (b[d] - origin[d]) / res;
  }
  return traverse_cells<3>(ua, ub, blocked);
}

// ---- Planar arm ---------------------------------------------------------------------------

// Visits the cells of RTRBench's integer Bresenham line from cell (x0, y0) to (x1, y1), both
// included, stopping early (and returning false) when visit(x, y) returns false. The major
// axis is x unless |dy| > |dx|; at step k along it the minor offset is k * |minor| / |major|
// rounded to the nearest integer, halves rounded away from the start when the line runs
// towards +major and towards the start when it runs towards -major (RTRBench's tie rule,
// kept so that validity matches the benchmark cell for cell).
template <class Visit>
bool for_each_bresenham_cell(long x0, long y0, long x1, long y1, Visit&& visit) {
  const bool y_major = std::labs(y1 - y0) > std::labs(x1 - x0);
  const long u0 = y_major ? y0 : x0, v0 = y_major ? x0 : y0;
  const long du = (y_major ? y1 : x1) - u0, dv = (y_major ? x1 : y1) - v0;
  const long n = std::labs(du), m = std::labs(dv);
  const long su = du > 0 ? 1 : -1, sv = dv >= 0 ? 1 : -1;
  for (long k = 0; k <= n; ++k) {
    // Nearest integer to k * m / n: floor((2km + n) / 2n) rounds halves up, floor((2km + n - 1) / 2n) down.
    const long off = n == 0 ? 0 : (2 * k * m + n - (du > 0 ? 0 : 1)) / (2 * n);
    const long u = u0 + su * k, v = v0 + sv * off;
    if (!(y_major ? visit(v, u) : visit(u, v))) return false;
  }
  return true;
}

// What the arm checks need of the arm and its map (not the cells).
struct ArmGeometry {
  int dof = 0;
  double link_length = 10.0;
  double base_x = 0.0, base_y = 0.0;
  long width = 0, height = 0;  // the 2D map's cells
};

// RTRBench's link rule: both endpoints in [0, width) x [0, height) and every cell of the
// Bresenham line between the truncated endpoint cells (int(x), int(y)) free.
template <class Blocked>
bool arm_link_valid(const ArmGeometry& g, double x0, double y0, double x1, double y1, Blocked&& blocked) {
  const double w = static_cast<double>(g.width), h = static_cast<double>(g.height);
  if (!(x0 >= 0 && x0 < w && x1 >= 0 && x1 < w && y0 >= 0 && y0 < h && y1 >= 0 && y1 < h)) return false;
  // Inside the map, truncation is floor.
  return for_each_bresenham_cell(static_cast<long>(x0), static_cast<long>(y0), static_cast<long>(x1),
                                 static_cast<long>(y1), [&](long x, long y) { return !blocked(Cell2{x, y}); });
}

// Forward kinematics with absolute angles, p_0 = base, p_{i+1} = p_i + L * (cos a_i, sin a_i)
// (one multiply and one add per coordinate, in this order, as RTRBench computes it), link by
// link: link i is handed to link_valid(x0, y0, x1, y1) as soon as p_{i+1} is known, and the
// first invalid link ends the check. Angles are not range-checked (cos and sin are periodic).
template <class LinkValid>
bool arm_pose_free(const ArmGeometry& g, const double* q, LinkValid&& link_valid) {
  double x = g.base_x, y = g.base_y;
  for (int i = 0; i < g.dof; ++i) {
    const double nx = x + g.link_length * std::cos(q[i]);
    const double ny = y + g.link_length * std::sin(q[i]);
    if (!link_valid(x, y, nx, ny)) return false;
    x = nx;
    y = ny;
  }
  return true;
}

}  // namespace arborist
