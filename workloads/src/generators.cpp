#include "arborist/workloads/generators.hpp"

#include <vector>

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

}  // namespace arborist
