#include "arborist/workloads/generators.hpp"

#include <algorithm>
#include <vector>

#include "arborist/workloads/error.hpp"
#include "arborist/workloads/rng.hpp"

namespace arborist {

namespace {
// Splits [0, size) into alternating street / block intervals along one axis.
std::vector<std::pair<int, int>> block_intervals(int size, Rng& rng) {
  std::vector<std::pair<int, int>> blocks;
  int pos = 12 + static_cast<int>(rng.below(8));  // first street
  while (true) {
    const int block = 48 + static_cast<int>(rng.below(80));
    const int street = 10 + static_cast<int>(rng.below(18));
    if (pos + block + 12 > size) break;
    blocks.emplace_back(pos, pos + block);
    pos += block + street;
  }
  return blocks;
}
}  // namespace

GridMap generate_city(int size, uint64_t seed) {
  Rng rng(seed * 0x100000001b3ULL + 0xc17);
  GridMap m(size, size);
  const auto xs = block_intervals(size, rng);
  const auto ys = block_intervals(size, rng);
  for (const auto& [y0, y1] : ys) {
    for (const auto& [x0, x1] : xs) {
      const uint64_t kind = rng.below(10);
      if (kind == 0) continue;  // an open square
      if (kind <= 2) {
        // Several buildings with alleys between them.
        const int split = x0 + (x1 - x0) / 3 + static_cast<int>(rng.below((x1 - x0) / 3 + 1));
        const int alley = 3 + static_cast<int>(rng.below(5));
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x)
            if (x < split || x >= split + alley) m.set(x, y, true);
      } else {
        // One building with a setback of a few cells.
        const int s = static_cast<int>(rng.below(4));
        for (int y = y0 + s; y < y1 - s; ++y)
          for (int x = x0 + s; x < x1 - s; ++x) m.set(x, y, true);
      }
    }
  }
  return m;
}

GridMap generate_maze(int size, int corridor, uint64_t seed) {
  Rng rng(seed * 0x9e3779b97f4a7c15ULL + 0x3a2e);
  const int pitch = corridor + 1;
  const int cells = (size - 1) / pitch;
  GridMap m(size, size);
  for (auto& b : m.blocked) b = 1;
  auto carve = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) m.set(x, y, false);
  };
  std::vector<uint8_t> seen(static_cast<size_t>(cells) * cells, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  carve(1, 1, 1 + corridor, 1 + corridor);
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const int c = stack.back();
    const int cx = c % cells, cy = c / cells;
    int options[4], n = 0;
    for (int k = 0; k < 4; ++k) {
      const int nx = cx + dx[k], ny = cy + dy[k];
      if (nx >= 0 && ny >= 0 && nx < cells && ny < cells && !seen[ny * cells + nx]) options[n++] = k;
    }
    if (n == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[rng.below(n)];
    const int nx = cx + dx[k], ny = cy + dy[k];
    seen[ny * cells + nx] = 1;
    const int ax = 1 + std::min(cx, nx) * pitch, ay = 1 + std::min(cy, ny) * pitch;
    // Carve both cells and the wall between them.
    if (dy[k] == 0) carve(ax, ay, ax + pitch + corridor, ay + corridor);
    else carve(ax, ay, ax + corridor, ay + pitch + corridor);
    stack.push_back(ny * cells + nx);
  }
  return m;
}

namespace {
// Street / block intervals along one axis of the voxel scene: blocks 5..12 wide, streets 3..5,
// the first and the last street at least 3 wide; the last block is shortened to fit, so no
// wide empty strip is left at the far side.
std::vector<std::pair<int, int>> scene_intervals(int size, Rng& rng) {
  std::vector<std::pair<int, int>> blocks;
  int pos = 3 + static_cast<int>(rng.below(2));
  while (true) {
    int block = 5 + static_cast<int>(rng.below(8));
    const int street = 3 + static_cast<int>(rng.below(3));
    if (pos + block + 3 > size) block = size - 3 - pos;
    if (block < 5) break;
    blocks.emplace_back(pos, pos + block);
    pos += block + street;
  }
  return blocks;
}
}  // namespace

VoxelMap generate_voxel_scene(int nx, int ny, int nz, uint64_t seed) {
  if (nx < 8 || ny < 8 || nz < 4)
    throw InputError("generate_voxel_scene", "the scene must be at least 8 x 8 x 4 voxels, got " + std::to_string(nx) +
                                                 " x " + std::to_string(ny) + " x " + std::to_string(nz));
  Rng rng(seed * 0xd1342543de82ef95ULL + 0x3d5);
  VoxelMap m(nx, ny, nz);
  auto box = [&](int x0, int x1, int y0, int y1, int z0, int z1) {
    for (int z = z0; z < z1; ++z)
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) m.set(x, y, z, true);
  };
  const int hmax = nz - 3;  // roofs stay below the top two layers
  auto height = [&] { return 2 + static_cast<int>(rng.below(static_cast<uint64_t>(std::max(1, hmax - 1)))); };
  const auto xs = scene_intervals(nx, rng);
  const auto ys = scene_intervals(ny, rng);
  for (const auto& [y0, y1] : ys) {
    for (const auto& [x0, x1] : xs) {
      const uint64_t kind = rng.below(10);
      if (kind == 0) {
        // An open square with one or two pillars reaching just below the top layer.
        const int pillars = 1 + static_cast<int>(rng.below(2));
        for (int p = 0; p < pillars; ++p) {
          const int px = x0 + 1 + static_cast<int>(rng.below(x1 - x0 - 2));
          const int py = y0 + 1 + static_cast<int>(rng.below(y1 - y0 - 2));
          box(px, px + 1, py, py + 1, 0, nz - 1);
        }
        continue;
      }
      if (kind <= 2) {
        // Two buildings of their own heights with an alley 2..3 wide between them.
        const int split = x0 + 2 + static_cast<int>(rng.below(std::max(1, x1 - x0 - 6)));
        const int alley = 2 + static_cast<int>(rng.below(2));
        box(x0, split, y0, y1, 0, height());
        if (split + alley < x1) box(split + alley, x1, y0, y1, 0, height());
        continue;
      }
      // One building with a setback of 0 or 1, sometimes with an overhang over the street
      // on its +x side at roof level, free below it.
      const int s = static_cast<int>(rng.below(2));
      const int h = height();
      box(x0 + s, x1 - s, y0 + s, y1 - s, 0, h);
      if (rng.below(4) == 0) {
        const int reach = 2 + static_cast<int>(rng.below(2));
        box(x1 - s, x1 - s + reach, y0 + s + 1, y1 - s - 1, h - 1, h);
      }
    }
  }
  // The outer ring and the top layer stay free.
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        if (x < 2 || y < 2 || x >= nx - 2 || y >= ny - 2 || z == nz - 1) m.set(x, y, z, false);
  return m;
}

GridMap generate_arm_map(int size, uint64_t seed) {
  if (size < 20) throw InputError("generate_arm_map", "the map must be at least 20 cells, got " + std::to_string(size));
  Rng rng(seed * 0xf1357aea2e62a9c5ULL + 0xa7);
  GridMap m(size, size);
  // The base (size/2, 0) and its surroundings: no bar within one link length (10) and a cell,
  // so the first link can point anywhere in [0, pi].
  const double bx = size / 2.0, keep_free = 11.0;
  const int n = 4 + static_cast<int>(rng.below(3));
  for (int k = 0; k < n; ++k) {
    // Bars like Map-C's: 3..4 cells thick, 6..18 long, either way round. A bar that would
    // come within keep_free of the base is drawn again (at most 1000 times, then dropped).
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const int thick = 3 + static_cast<int>(rng.below(2));
      const int len = std::min(size, 6 + static_cast<int>(rng.below(13)));
      const bool along_x = rng.below(2) == 0;
      const int w = along_x ? len : thick, h = along_x ? thick : len;
      const int x0 = static_cast<int>(rng.below(static_cast<uint64_t>(size - w + 1)));
      const int y0 = static_cast<int>(rng.below(static_cast<uint64_t>(size - h + 1)));
      // Nearest point of the bar to the base.
      const double nx = std::clamp(bx, static_cast<double>(x0), static_cast<double>(x0 + w));
      const double ny = static_cast<double>(y0);
      if ((nx - bx) * (nx - bx) + ny * ny < keep_free * keep_free) continue;
      for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) m.set(x, y, true);
      break;
    }
  }
  return m;
}

}  // namespace arborist
