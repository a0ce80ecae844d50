#pragma once
// The RTRBench planar arm (planning/07-10.robot-arm): `dof` links of equal length on a 2D
// occupancy grid, the base at (mapX / 2, 0), each joint angle ABSOLUTE (measured from +x,
// not from the previous link):
//   p_0 = base,  p_{i+1} = p_i + L * (cos a_i, sin a_i).
// The configuration space is [0, 2pi)^dof, every axis periodic.
#include <Eigen/Core>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/validator.hpp"

namespace arborist {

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

struct ArmModel {
  int dof = 0;
  double link_length = 10.0;
  Eigen::Vector2d base{0.0, 0.0};
  GridMap map;

  ArmModel() = default;
  // RTRBench's placement: the base at (map.width / 2, 0).
  ArmModel(int dof_, double link_length_, GridMap map_);

  // The dof + 1 joint positions p_0 (the base) .. p_dof (the tip), one per column.
  Eigen::Matrix2Xd forward_kinematics(const double* q) const;
  // RTRBench's link rule: both endpoints in [0, width) x [0, height) and every cell of the
  // Bresenham line between the truncated endpoint cells (int(x), int(y)) free.
  bool link_valid(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) const;
  // Every link valid (angles are not range-checked here: cos and sin are periodic).
  bool collision_free(const double* q) const;
};

class ArmValidator : public StateValidator {
 public:
  // One degree. Between two checked configurations the arm's tip then moves at most
  // dof * L * step (0.9 cells for 5 DoF): RTRBench's pi/20 lets it jump about 8 cells, and a
  // finer re-check finds collisions between the checked configurations.
  static constexpr double kDefaultJointStep = M_PI / 180.0;

  // joint_step: the largest per-joint move between two checked configurations of an edge.
  explicit ArmValidator(ArmModel model, double joint_step = kDefaultJointStep);
  const Space& space() const override { return space_; }
  // Inside [0, 2pi)^dof and every link valid.
  bool valid(const double* q) const override;
  // As StateValidator's, except that a Traversal mode carrying a positive resolution uses
  // it as the joint step instead of the constructor's (EdgeMode: "Traversal on arms: joint
  // step (rad)"), so the workload's default edge mode and this validator cannot disagree.
  bool edge_valid(const double* a, const double* b, const EdgeMode& mode) const override;
  double fine_resolution() const override { return 0.01; }  // rad
  const ArmModel& model() const { return model_; }
  double joint_step() const { return joint_step_; }

 protected:
  // The collision unit's joint-space rule: n = max(1, ceil(max_i |d_i| / step)) with d_i the
  // wrapped per-joint difference, and the interior configurations k/n, k = 1..n-1, each
  // joint interpolated the shorter way round, must be collision-free. (RTRBench's canConnect
  // takes n = int(max_i |d_i| / step), i.e. floor, and skips the check when n < 2; ceil
  // never checks fewer configurations.)
  bool traversal_valid(const double* a, const double* b) const override;

 private:
  bool joint_steps_valid(const double* a, const double* b, double step) const;

  ArmModel model_;
  double joint_step_;
  Space space_;
};

}  // namespace arborist
