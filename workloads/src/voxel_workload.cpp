// 3d-drone: RTRBench's voxel text (.map, .txt), an OctoMap binary tree (.bt) or the embedded
// generator.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/generators.hpp"
#include "arborist/workloads/octomap_loader.hpp"
#include "arborist/workloads/rtrbench.hpp"
#include "arborist/workloads/voxel_map.hpp"
#include "arborist/workloads/workload.hpp"
#include "arborist/workloads/sampling.hpp"

namespace arborist {

namespace {
std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool free_with_clearance(const VoxelMap& m, long i, long j, long k) {
  for (long dk = -1; dk <= 1; ++dk)
    for (long dj = -1; dj <= 1; ++dj)
      for (long di = -1; di <= 1; ++di)
        if (m.is_blocked(i + di, j + dj, k + dk)) return false;
  return true;
}

// The centre of the voxel nearest to `target` (metric) that is free together with its 26
// neighbours (so the start is not glued to a wall); if there is none, the nearest free voxel.
// Voxels are scanned in index order (x fastest, then y, then z) and the first of equally
// near ones wins, so the choice is deterministic.
std::vector<double> nearest_free_centre(const VoxelMap& m, const std::array<double, 3>& target, const std::string& what,
                                        const std::string& source) {
  for (int pass = 0; pass < 2; ++pass) {
    double best = std::numeric_limits<double>::infinity();
    long bi = -1, bj = -1, bk = -1;
    for (long k = 0; k < m.nz; ++k)
      for (long j = 0; j < m.ny; ++j)
        for (long i = 0; i < m.nx; ++i) {
          if (m.blocked[m.index(i, j, k)]) continue;
          if (pass == 0 && !free_with_clearance(m, i, j, k)) continue;
          const auto c = m.centre(i, j, k);
          const double d2 = (c[0] - target[0]) * (c[0] - target[0]) + (c[1] - target[1]) * (c[1] - target[1]) +
                            (c[2] - target[2]) * (c[2] - target[2]);
          if (d2 < best) {
            best = d2;
            bi = i, bj = j, bk = k;
          }
        }
    if (bi >= 0) {
      const auto c = m.centre(bi, bj, bk);
      return {c[0], c[1], c[2]};
    }
  }
  throw InputError(source, "no free voxel for the " + what);
}

// Start and goal for a map without a harness: near the two ends of the longest axis of the
// map's box (at 10% and 90% of it), mid-way across the other horizontal axis and at 40% of the
// height; for geb079.bt those points lie inside the corridor, which runs along x.
void box_endpoints(const VoxelMap& m, const std::string& source, std::vector<double>& start, std::vector<double>& goal) {
  const double ext[3] = {m.nx * m.res, m.ny * m.res, m.nz * m.res};
  const int along = ext[1] > ext[0] ? 1 : 0, across = 1 - along;
  std::array<double, 3> s, g;
  s[along] = m.origin[along] + 0.1 * ext[along];
  g[along] = m.origin[along] + 0.9 * ext[along];
  s[across] = g[across] = m.origin[across] + 0.5 * ext[across];
  s[2] = g[2] = m.origin[2] + 0.4 * ext[2];
  start = nearest_free_centre(m, s, "start", source);
  goal = nearest_free_centre(m, g, "goal", source);
}
}  // namespace

Workload make_voxel_workload(const WorkloadSpec& spec, const WorkloadOptions& opt) {
  Workload w;
  w.spec = spec;
  VoxelMap map;
  std::vector<double> start, goal;
  if (opt.map_path.empty()) {
    map = generate_voxel_scene(100, 51, 11, opt.map_seed);
    w.source = "generated voxel scene 100x51x11 (seed " + std::to_string(opt.map_seed) + ")";
    // Opposite corners of the free outer ring, low and high as in RTRBench's harness.
    start = {1.5, 1.5, 1.5};
    goal = {map.nx - 1.5, map.ny - 1.5, 6.5};
  } else {
    const std::string ext = lower_extension(opt.map_path);
    if (ext == ".map") {
      map = load_rtrbench_voxels(opt.map_path);
      // RTRBench pp3d harness: start {30, 1, 1}, goal {40, 5, 6}, at the voxel centres.
      start = {30.5, 1.5, 1.5};
      goal = {40.5, 5.5, 6.5};
      w.source = opt.map_path + " (RTRBench voxel map, harness start/goal)";
    } else if (ext == ".txt") {
      map = load_rtrbench_voxels(opt.map_path);
      box_endpoints(map, opt.map_path, start, goal);
      w.source = opt.map_path + " (RTRBench voxel map, start/goal near the ends of the box)";
    } else if (ext == ".bt") {
      map = load_octomap_bt(opt.map_path);
      box_endpoints(map, opt.map_path, start, goal);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%g", map.res);
      w.source = opt.map_path + " (OctoMap, res " + buf + ", unknown space free, start/goal near the ends of the box)";
    } else {
      throw InputError(opt.map_path, "unknown 3D map format '" + ext + "' (expected .map or .txt: RTRBench voxels, .bt: OctoMap)");
    }
  }
  // The map's geometry in the datapath's format, like every point: the chip's registers
  // (MAP_RES, MAP_ORIGIN) carry float32, so both sides check against the same voxel lattice.
  map.res = to_float_grid(map.res);
  for (double& o : map.origin) o = to_float_grid(o);
  w.free_volume = static_cast<double>(map.free_voxels()) * map.res * map.res * map.res;
  auto v = std::make_shared<VoxelValidator>(std::move(map));
  attach(w, v, start, goal);
  return w;
}

}  // namespace arborist
