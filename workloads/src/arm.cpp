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
  // One multiply and one add per coordinate, in this order (as RTRBench computes it).
  for (int i = 0; i < dof; ++i) {
    p(0, i + 1) = p(0, i) + link_length * std::cos(q[i]);
    p(1, i + 1) = p(1, i) + link_length * std::sin(q[i]);
  }
  return p;
}

bool ArmModel::link_valid(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) const {
  const double w = map.width, h = map.height;
  if (!(p0.x() >= 0 && p0.x() < w && p1.x() >= 0 && p1.x() < w && p0.y() >= 0 && p0.y() < h && p1.y() >= 0 && p1.y() < h))
    return false;
  // Inside the map, truncation is floor.
  return for_each_bresenham_cell(static_cast<long>(p0.x()), static_cast<long>(p0.y()), static_cast<long>(p1.x()),
                                 static_cast<long>(p1.y()), [&](long x, long y) { return !map.is_blocked(x, y); });
}

bool ArmModel::collision_free(const double* q) const {
  const Eigen::Matrix2Xd p = forward_kinematics(q);
  for (int i = 0; i < dof; ++i)
    if (!link_valid(p.col(i), p.col(i + 1))) return false;
  return true;
}

ArmValidator::ArmValidator(ArmModel model, double joint_step) : model_(std::move(model)), joint_step_(joint_step) {
  space_.dims = model_.dof;
  space_.lo.assign(model_.dof, 0.0);
  space_.hi.assign(model_.dof, 2.0 * M_PI);
  space_.wrap.assign(model_.dof, true);
}

bool ArmValidator::valid(const double* q) const { return space_.inside(q) && model_.collision_free(q); }

bool ArmValidator::edge_valid(const double* a, const double* b, const EdgeMode& mode) const {
  if (mode.kind == EdgeMode::Kind::Traversal && mode.resolution > 0.0) {
    if (!valid(a) || !valid(b)) return false;
    return joint_steps_valid(a, b, mode.resolution);
  }
  return StateValidator::edge_valid(a, b, mode);
}

bool ArmValidator::traversal_valid(const double* a, const double* b) const { return joint_steps_valid(a, b, joint_step_); }

bool ArmValidator::joint_steps_valid(const double* a, const double* b, double step) const {
  const Metric<double> metric(space_);
  double max_diff = 0.0;
  for (int d = 0; d < space_.dims; ++d) max_diff = std::max(max_diff, metric.axis_diff(d, a[d], b[d]));
  const long n = std::max(1L, static_cast<long>(std::ceil(max_diff / step)));
  std::vector<double> q(space_.dims);
  for (long k = 1; k < n; ++k) {
    interpolate(a, b, static_cast<double>(k) / static_cast<double>(n), q.data());
    // collision_free, not valid(): an interpolated angle may round onto 2pi itself, which is
    // the same arm pose as 0.
    if (!model_.collision_free(q.data())) return false;
  }
  return true;
}

}  // namespace arborist
