#include "arborist/workloads/validator.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "arborist/workloads/collision_semantics.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist {

EdgeMode EdgeMode::parse(const std::string& text) {
  EdgeMode m;
  if (text == "traversal") {
    m.kind = Kind::Traversal;
    return m;
  }
  const std::string prefix = "discrete:";
  if (text.compare(0, prefix.size(), prefix) == 0) {
    const std::string num = text.substr(prefix.size());
    char* end = nullptr;
    const double res = std::strtod(num.c_str(), &end);
    if (num.empty() || *end != '\0' || !(res > 0.0) || !std::isfinite(res))
      throw InputError("--edge-check " + text, "the resolution must be a positive number");
    m.kind = Kind::Discrete;
    m.resolution = res;
    return m;
  }
  throw InputError("--edge-check " + text, "expected 'traversal' or 'discrete:RES'");
}

std::string EdgeMode::str() const {
  if (kind == Kind::Traversal) return "traversal";
  char buf[64];
  std::snprintf(buf, sizeof buf, "discrete:%.17g", resolution);
  return buf;
}

bool StateValidator::edge_valid(const double* a, const double* b, const EdgeMode& mode) const {
  if (!valid(a) || !valid(b)) return false;
  if (mode.kind == EdgeMode::Kind::Discrete) return discrete_valid(a, b, mode.resolution);
  return traversal_valid(a, b);
}

double StateValidator::edge_step(const EdgeMode& mode) const {
  return mode.kind == EdgeMode::Kind::Discrete ? mode.resolution : 0.0;
}

std::string edge_mode_error(const StateValidator& v, const EdgeMode& mode, double radius) {
  const bool stepped = mode.kind == EdgeMode::Kind::Discrete || v.edge_step(mode) != 0.0;
  return stepped ? edge_resolution_error(radius, v.edge_step(mode)) : std::string();
}

void StateValidator::interpolate(const double* a, const double* b, double t, double* out) const {
  interpolate_state(space(), a, b, t, out);
}

bool StateValidator::discrete_valid(const double* a, const double* b, double res) const {
  return discrete_motion_valid(space(), a, b, res, [&](const double* q) { return valid(q); });
}

}  // namespace arborist
