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

#include "arborist/workloads/collision_semantics.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/validator.hpp"

namespace arborist {

// for_each_bresenham_cell (RTRBench's integer line) and the link and pose rules live in
// collision_semantics.hpp, shared with the chip's collision units.

struct ArmModel {
  int dof = 0;
  double link_length = 10.0;
  Eigen::Vector2d base{0.0, 0.0};
  GridMap map;

  ArmModel() = default;
  // RTRBench's placement: the base at (map.width / 2, 0).
  ArmModel(int dof_, double link_length_, GridMap map_);

  // What the shared checks (collision_semantics.hpp) need of the arm and its map.
  ArmGeometry geometry() const { return {dof, link_length, base.x(), base.y(), map.width, map.height}; }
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
  // Discrete: the resolution; Traversal: the joint step edge_valid uses.
  double edge_step(const EdgeMode& mode) const override;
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
