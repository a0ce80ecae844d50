#include "arborist/workloads/rtrbench.hpp"

#include <cfloat>
#include <cmath>
#include <fstream>

#include "arborist/workloads/error.hpp"
#include "input_file.hpp"
#include "text.hpp"

namespace arborist {

namespace {
using text::line_ref;

// Reads the next line that has tokens; false at the end of the file.
bool next_tokens(std::istream& in, long& lineno, std::vector<std::string>& toks) {
  std::string line;
  while (std::getline(in, line)) {
    ++lineno;
    toks = text::tokens(line);
    if (!toks.empty()) return true;
  }
  return false;
}

// Dense grids are allocated from the header, so implausible sizes are refused up front.
constexpr long kMaxVoxels = 1L << 28;
constexpr long kMaxSide = kMaxGridSide;
}  // namespace

VoxelMap load_rtrbench_voxels(const std::string& path) {
  std::ifstream in = input::open(path, "a voxel map file");
  long lineno = 0;
  std::vector<std::string> toks;
  long lo[3], hi[3];
  const char* axes[3] = {"X", "Y", "Z"};
  for (int d = 0; d < 3; ++d) {
    if (!next_tokens(in, lineno, toks))
      throw InputError(path, std::string("truncated header: missing the '") + axes[d] + " min max' line");
    if (toks.size() != 3 || toks[0] != axes[d] || !text::parse_long(toks[1], lo[d]) || !text::parse_long(toks[2], hi[d]))
      throw InputError(path, line_ref(lineno) + ": bad header, expected '" + axes[d] + " min max' (integers)");
    // The side hi - lo + 1 in unsigned arithmetic: exact for hi >= lo, where the signed
    // difference of far-apart bounds would overflow.
    if (hi[d] < lo[d] || static_cast<unsigned long>(hi[d]) - static_cast<unsigned long>(lo[d]) >= kMaxSide)
      throw InputError(path, line_ref(lineno) + ": bad header, " + axes[d] + " bounds [" + std::to_string(lo[d]) + ", " +
                                 std::to_string(hi[d]) + "] are empty or implausibly large");
  }
  const long n[3] = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
  if (n[0] * n[1] * n[2] > kMaxVoxels)
    throw InputError(path, "bad header: " + std::to_string(n[0] * n[1] * n[2]) + " voxels is more than the limit " +
                               std::to_string(kMaxVoxels));
  VoxelMap m(static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2]),
             {{static_cast<double>(lo[0]), static_cast<double>(lo[1]), static_cast<double>(lo[2])}}, 1.0);
  while (next_tokens(in, lineno, toks)) {
    long v[3];
    if (toks.size() != 3 || !text::parse_long(toks[0], v[0]) || !text::parse_long(toks[1], v[1]) ||
        !text::parse_long(toks[2], v[2]))
      throw InputError(path, line_ref(lineno) + ": malformed voxel line, expected 'x y z' (three integers)");
    for (int d = 0; d < 3; ++d)
      if (v[d] < lo[d] || v[d] > hi[d])
        throw InputError(path, line_ref(lineno) + ": voxel " + axes[d] + " = " + std::to_string(v[d]) +
                                   " is outside the header's bounds [" + std::to_string(lo[d]) + ", " + std::to_string(hi[d]) + "]");
    m.set(v[0] - lo[0], v[1] - lo[1], v[2] - lo[2], true);
  }
  if (in.bad()) throw InputError(path, "read error");
  return m;
}

GridMap load_rtrbench_arm_map(const std::string& path) {
  std::ifstream in = input::open(path, "an arm map file");
  long lineno = 0;
  std::vector<std::string> toks;
  long dims[2];
  const char* names[2] = {"mapX", "mapY"};
  for (int d = 0; d < 2; ++d) {
    if (!next_tokens(in, lineno, toks)) throw InputError(path, std::string("truncated header: missing ") + names[d]);
    if (toks.size() != 1 || !text::parse_long(toks[0], dims[d]) || dims[d] <= 0 || dims[d] > kMaxSide)
      throw InputError(path, line_ref(lineno) + ": bad header, expected " + names[d] + " (a positive integer)");
  }
  const long long cells = static_cast<long long>(dims[0]) * dims[1];
  if (cells > kMaxGridCells)
    throw InputError(path, "bad header: mapX x mapY = " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                               " = " + std::to_string(cells) + " cells, more than the limit of " +
                               std::to_string(kMaxGridCells));
  // The values first (less memory than the file), the grid once every row is there.
  std::vector<uint8_t> values;
  for (long x = 0; x < dims[0]; ++x) {
    if (!next_tokens(in, lineno, toks))
      throw InputError(path, "truncated: " + std::to_string(dims[0]) + " rows announced, " + std::to_string(x) + " found");
    if (static_cast<long>(toks.size()) != dims[1])
      throw InputError(path, line_ref(lineno) + ": row " + std::to_string(x) + " has " + std::to_string(toks.size()) +
                                 " values, mapY is " + std::to_string(dims[1]));
    for (long y = 0; y < dims[1]; ++y) {
      if (toks[y] != "0" && toks[y] != "1")
        throw InputError(path, line_ref(lineno) + ": row " + std::to_string(x) + " column " + std::to_string(y) +
                                   ": expected 0 or 1, got '" + text::printable(toks[y]) + "'");
      values.push_back(toks[y] == "1" ? 1 : 0);
    }
  }
  GridMap m(static_cast<int>(dims[0]), static_cast<int>(dims[1]));
  for (long x = 0; x < dims[0]; ++x)
    for (long y = 0; y < dims[1]; ++y) m.set(x, y, values[x * dims[1] + y] != 0);  // GridMap (x, y) = map[x][y]
  if (next_tokens(in, lineno, toks))
    throw InputError(path, line_ref(lineno) + ": unexpected data after the " + std::to_string(dims[0]) + " announced rows");
  return m;
}

ArmConfigs load_rtrbench_arm_cfgs(const std::string& path) {
  std::ifstream in = input::open(path, "a configuration file");
  long lineno = 0;
  std::vector<std::string> toks;
  ArmConfigs c;
  long dof = -1, tests = -1;
  double link = -1.0;
  // "KEY = VALUE" lines until "START:".
  while (true) {
    if (!next_tokens(in, lineno, toks)) throw InputError(path, "truncated: no 'START:' section");
    if (toks.size() == 1 && toks[0] == "START:") break;
    if (toks.size() != 3 || toks[1] != "=")
      throw InputError(path, line_ref(lineno) + ": malformed header line, expected 'KEY = VALUE' or 'START:'");
    if (toks[0] == "DOF") {
      if (!text::parse_long(toks[2], dof) || dof <= 0 || dof > 64)
        throw InputError(path, line_ref(lineno) + ": DOF must be an integer in [1, 64]");
    } else if (toks[0] == "LINK_LENGTH") {
      // The chip holds it as a float32: a length that rounds to 0 or overflows is refused.
      if (!text::parse_double(toks[2], link) || !(link > 0.0) || !(static_cast<float>(link) >= FLT_MIN) ||
          !std::isfinite(static_cast<float>(link)))
        throw InputError(path, line_ref(lineno) + ": LINK_LENGTH must be a positive number within float32's normal range");
    } else if (toks[0] == "NUM_TESTS") {
      if (!text::parse_long(toks[2], tests) || tests <= 0 || tests > 1000000)
        throw InputError(path, line_ref(lineno) + ": NUM_TESTS must be a positive integer");
    } else {
      throw InputError(path, line_ref(lineno) + ": unknown header key '" + text::printable(toks[0]) + "'");
    }
  }
  if (dof < 0 || tests < 0 || link < 0.0) throw InputError(path, "bad header: DOF, LINK_LENGTH and NUM_TESTS are all required");
  c.dof = static_cast<int>(dof);
  c.link_length = link;
  auto read_rows = [&](const char* section, std::vector<std::vector<double>>& rows, std::vector<long>& lines) {
    for (long t = 0; t < tests; ++t) {
      if (!next_tokens(in, lineno, toks))
        throw InputError(path, std::string("truncated: ") + section + " has " + std::to_string(t) + " of " +
                                   std::to_string(tests) + " configurations");
      if (static_cast<long>(toks.size()) != dof)
        throw InputError(path, line_ref(lineno) + ": " + section + " configuration " + std::to_string(t) + " has " +
                                   std::to_string(toks.size()) + " angles, DOF is " + std::to_string(dof));
      std::vector<double> q(dof);
      for (long i = 0; i < dof; ++i)
        if (!text::parse_double(toks[i], q[i]) || !(q[i] >= 0.0 && q[i] < 2.0 * M_PI))
          throw InputError(path, line_ref(lineno) + ": '" + text::printable(toks[i]) + "' is not an angle in [0, 2pi)");
      rows.push_back(std::move(q));
      lines.push_back(lineno);
    }
  };
  read_rows("START", c.starts, c.start_lines);
  if (!next_tokens(in, lineno, toks)) throw InputError(path, "truncated: no 'GOAL:' section");
  if (toks.size() != 1 || toks[0] != "GOAL:")
    throw InputError(path, line_ref(lineno) + ": expected 'GOAL:' after " + std::to_string(tests) + " START rows");
  read_rows("GOAL", c.goals, c.goal_lines);
  if (next_tokens(in, lineno, toks)) throw InputError(path, line_ref(lineno) + ": unexpected data after the GOAL rows");
  return c;
}

}  // namespace arborist
