#include "arborist/workloads/arm.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace arborist {

ArmModel::ArmModel(int dof_, double link_length_, GridMap map_)
    : dof(dof_), link_length(link_length_), base(map_.width / 2.0, 0.0), map(std::move(map_)) {}

Eigen::Matrix2Xd ArmModel::forward_kinematics(const double* q) const {
  Eigen::Matrix2Xd p(2, dof + 1);
  p.col(0) = base;
  int i = 0;
  arm_pose_free(geometry(), q, [&](double, double, double x1, double y1) {
    ++i;
    p(0, i) = x1;
    p(1, i) = y1;
    return true;
  });
  return p;
}

bool ArmModel::link_valid(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) const {
  return arm_link_valid(geometry(), p0.x(), p0.y(), p1.x(), p1.y(),
                        [&](const Cell2& c) { return map.is_blocked(c[0], c[1]); });
}

bool ArmModel::collision_free(const double* q) const {
  const ArmGeometry g = geometry();
  return arm_pose_free(g, q, [&](double x0, double y0, double x1, double y1) {
    return arm_link_valid(g, x0, y0, x1, y1, [&](const Cell2& c) { return map.is_blocked(c[0], c[1]); });
  });
}

ArmValidator::ArmValidator(ArmModel model, double joint_step) : model_(std::move(model)), joint_step_(joint_step) {
  space_ = arm_space(model_.dof);
}

bool ArmValidator::valid(const double* q) const { return space_.inside(q) && model_.collision_free(q); }

bool ArmValidator::edge_valid(const double* a, const double* b, const EdgeMode& mode) const {
  if (mode.kind == EdgeMode::Kind::Traversal && mode.resolution > 0.0) {
    if (!valid(a) || !valid(b)) return false;
    return joint_steps_valid(a, b, mode.resolution);
  }
  return StateValidator::edge_valid(a, b, mode);
}

double ArmValidator::edge_step(const EdgeMode& mode) const {
  if (mode.kind == EdgeMode::Kind::Traversal) return mode.resolution > 0.0 ? mode.resolution : joint_step_;
  return mode.resolution;
}

bool ArmValidator::traversal_valid(const double* a, const double* b) const { return joint_steps_valid(a, b, joint_step_); }

bool ArmValidator::joint_steps_valid(const double* a, const double* b, double step) const {
  // collision_free, not valid(): an interpolated angle may round onto 2pi itself, which is
  // the same arm pose as 0.
  return joint_step_motion_valid(space_, a, b, step, [&](const double* q) { return model_.collision_free(q); });
}

}  // namespace arborist
