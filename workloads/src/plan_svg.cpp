#include "arborist/workloads/plan_svg.hpp"

#include <cstdio>
#include <sstream>

#include "arborist/workloads/arm.hpp"
#include "arborist/workloads/grid_map.hpp"
#include "arborist/workloads/voxel_map.hpp"

namespace arborist {

namespace {
const char* kTreeColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                              "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

std::string f3(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// Obstacles of a grid as one rectangle per horizontal run of blocked cells.
void draw_grid(std::ostringstream& o, const GridMap& m) {
  o << "<g fill=\"#404040\" shape-rendering=\"crispEdges\">\n";
  for (int y = 0; y < m.height; ++y) {
    int x = 0;
    while (x < m.width) {
      if (!m.blocked[static_cast<size_t>(y) * m.width + x]) {
        ++x;
        continue;
      }
      int x1 = x;
      while (x1 < m.width && m.blocked[static_cast<size_t>(y) * m.width + x1]) ++x1;
      o << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << (x1 - x) << "\" height=\"1\"/>\n";
      x = x1;
    }
  }
  o << "</g>\n";
}
// A voxel scene seen from above: each column shaded by how many of its voxels are blocked.
void draw_voxels(std::ostringstream& o, const VoxelMap& m) {
  o << "<g shape-rendering=\"crispEdges\">\n";
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      int n = 0;
      for (int k = 0; k < m.nz; ++k) n += m.is_blocked(i, j, k) ? 1 : 0;
      if (n == 0) continue;
      const int grey = 200 - 160 * n / m.nz;
      const auto c = m.centre(i, j, 0);
      o << "<rect x=\"" << f3(c[0] - m.res / 2) << "\" y=\"" << f3(c[1] - m.res / 2) << "\" width=\"" << f3(m.res)
        << "\" height=\"" << f3(m.res) << "\" fill=\"rgb(" << grey << "," << grey << "," << grey << ")\"/>\n";
    }
  o << "</g>\n";
}

// An arm workload: its 2D map, and the arm drawn at every waypoint of the path (start green,
// goal red), since a path in joint space means little drawn as a line.
std::string arm_svg(const ArmValidator& v, const PlanPicture& p, const std::string& title) {
  const ArmModel& a = v.model();
  const GridMap& m = a.map;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"800\" viewBox=\"0 0 " << m.width << " "
    << m.height << "\">\n<title>" << title << "</title>\n";
  o << "<rect width=\"" << m.width << "\" height=\"" << m.height << "\" fill=\"white\"/>\n";
  draw_grid(o, m);
  auto pose = [&](const double* q, const char* colour, double width) {
    const Eigen::Matrix2Xd j = a.forward_kinematics(q);
    o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << f3(width) << "\" points=\"";
    for (int c = 0; c < j.cols(); ++c) o << f3(j(0, c)) << "," << f3(j(1, c)) << " ";
    o << "\"/>\n";
  };
  if (p.success)
    for (size_t k = 1; k + 1 < p.waypoints.size(); ++k) pose(p.waypoints[k].data(), "#6baed6", 0.3);
  pose(p.start->data(), "#00a000", 0.5);
  pose(p.goal->data(), "#e00000", 0.5);
  o << "</svg>\n";
  return o.str();
}
}  // namespace

std::string plan_svg(const Workload& w, const PlanPicture& p) {
  const std::string title = w.spec.name + " " + p.planner + (p.success ? " cost " + f3(p.path_cost) : " no path");
  if (auto* arm = dynamic_cast<const ArmValidator*>(w.validator.get())) return arm_svg(*arm, p, title);
  const Space& s = w.validator->space();
  // Draw the first two axes; 3D scenes are seen from above.
  const double x0 = s.lo[0], y0 = s.lo[1], wx = s.extent(0), wy = s.extent(1);
  const double scale = 1024.0 / std::max(wx, wy);
  const size_t n = p.samples->size() + 2;
  auto pt = [&](size_t id) -> const double* {
    if (id == 0) return p.start->data();
    if (id == n - 1) return p.goal->data();
    return (*p.samples)[id - 1];
  };
  const double stroke = std::max(wx, wy) / 1024.0;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << f3(wx * scale) << "\" height=\"" << f3(wy * scale)
    << "\" viewBox=\"" << f3(x0) << " " << f3(y0) << " " << f3(wx) << " " << f3(wy) << "\">\n";
  o << "<title>" << title << "</title>\n";
  o << "<rect x=\"" << f3(x0) << "\" y=\"" << f3(y0) << "\" width=\"" << f3(wx) << "\" height=\"" << f3(wy)
    << "\" fill=\"white\"/>\n";
  if (auto* g = dynamic_cast<const GridValidator*>(w.validator.get())) draw_grid(o, g->map());
  if (auto* v = dynamic_cast<const VoxelValidator*>(w.validator.get())) draw_voxels(o, v->map());
  // The trees: every node's edge to its parent, coloured by the node's tree.
  const bool planar = s.dims <= 3 && !s.any_wrap();
  if (planar) {
    o << "<g stroke-width=\"" << f3(stroke) << "\" fill=\"none\">\n";
    for (size_t i = 0; i < p.parent.size() && i < n; ++i) {
      if (p.parent[i] < 0 || static_cast<size_t>(p.parent[i]) >= n) continue;
      const int64_t tree = i < p.owner.size() ? p.owner[i] : 0;
      const double* a = pt(i);
      const double* b = pt(static_cast<size_t>(p.parent[i]));
      o << "<line x1=\"" << f3(a[0]) << "\" y1=\"" << f3(a[1]) << "\" x2=\"" << f3(b[0]) << "\" y2=\"" << f3(b[1])
        << "\" stroke=\"" << kTreeColours[(tree < 0 ? 0 : tree) % 10] << "\"/>\n";
    }
    o << "</g>\n";
    if (p.success) {
      o << "<polyline fill=\"none\" stroke=\"#e00000\" stroke-width=\"" << f3(4 * stroke) << "\" points=\"";
      for (const auto& wp : p.waypoints) o << f3(wp[0]) << "," << f3(wp[1]) << " ";
      o << "\"/>\n";
    }
    o << "<circle cx=\"" << f3((*p.start)[0]) << "\" cy=\"" << f3((*p.start)[1]) << "\" r=\"" << f3(8 * stroke) << "\" fill=\"#00a000\"/>\n";
    o << "<circle cx=\"" << f3((*p.goal)[0]) << "\" cy=\"" << f3((*p.goal)[1]) << "\" r=\"" << f3(8 * stroke) << "\" fill=\"#e00000\"/>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace arborist
