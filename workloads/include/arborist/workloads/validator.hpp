#pragma once
// State and edge validity: the one interface the planners (and later the chip's collision
// units) see. Coordinates are given in double; points of the project's workloads are all
// float-representable, so both number formats hand the checker the same values.
#include <string>

#include "arborist/workloads/space.hpp"

namespace arborist {

// How an edge a->b is checked.
//  Discrete:  the points a + (b - a) * (k / n), k = 0..n, n = max(1, ceil(|b - a| / res)),
//             as OMPL's DiscreteMotionValidator does; each must be a valid state. A step
//             resolution must keep n within the bound of collision_semantics.hpp
//             (edge_resolution_error, edge_mode_error below).
//  Traversal: exact: every grid cell / voxel the segment passes through must be free
//             (for arms: see ArmValidator, the joint-space rule of the collision unit).
struct EdgeMode {
  enum class Kind { Discrete, Traversal };
  Kind kind = Kind::Traversal;
  double resolution = 0.0;  // Discrete: step length; Traversal on arms: joint step (rad)

  static EdgeMode parse(const std::string& text);  // "traversal" or "discrete:RES"
  std::string str() const;
};

class StateValidator {
 public:
  virtual ~StateValidator() = default;
  virtual const Space& space() const = 0;
  // A state is valid when it lies inside the space and is collision-free.
  virtual bool valid(const double* q) const = 0;
  // Edge validity under the given mode; both endpoints must be valid.
  virtual bool edge_valid(const double* a, const double* b, const EdgeMode& mode) const;
  // The resolution a finer re-check uses (tests): a fraction of the map's cell.
  virtual double fine_resolution() const = 0;
  // The step `mode` checks edges at: Discrete: its resolution; Traversal: 0 (exact), except
  // on arms (ArmValidator: the joint step).
  virtual double edge_step(const EdgeMode& mode) const;

 protected:
  virtual bool traversal_valid(const double* a, const double* b) const = 0;
  // The Discrete rule (discrete_motion_valid of collision_semantics.hpp) with valid() per
  // state; a validator may override it with the same rule and its state check inlined.
  virtual bool discrete_valid(const double* a, const double* b, double res) const;
  // Interpolation used by the discrete mode; periodic axes go the shorter way round.
  void interpolate(const double* a, const double* b, double t, double* out) const;
};

// Empty when `mode` checks every edge of a roadmap with connection radius `radius` within the
// bound on states per edge (edge_resolution_error of collision_semantics.hpp, applied to
// v.edge_step(mode)); otherwise what is wrong.
std::string edge_mode_error(const StateValidator& v, const EdgeMode& mode, double radius);

}  // namespace arborist
