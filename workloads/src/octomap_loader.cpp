#include "arborist/workloads/octomap_loader.hpp"

#include <octomap/OcTree.h>

#include <cfloat>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "arborist/workloads/error.hpp"
#include "input_file.hpp"
#include "text.hpp"

namespace arborist {

namespace {
constexpr unsigned kTreeDepth = 16;     // liboctomap's fixed OcTree depth
constexpr size_t kMaxVoxels = 1UL << 28;  // the dense grid is allocated from the bounding box

// Walks the bit-packed tree as liboctomap writes it (two bytes per inner node, two bits per
// child: 01 occupied leaf, 10 free leaf, 11 inner node, 00 none; children depth-first) and
// counts the nodes. Throws on a truncated stream or a tree deeper than an OcTree can be.
void check_tree(const std::string& path, const std::string& data, size_t& pos, unsigned depth, size_t& nodes) {
  if (pos > data.size() || data.size() - pos < 2) throw InputError(path, "truncated tree data (ends inside node " + std::to_string(nodes) + ")");
  const unsigned bits = static_cast<unsigned char>(data[pos]) | (static_cast<unsigned>(static_cast<unsigned char>(data[pos + 1])) << 8);
  pos += 2;
  for (int c = 0; c < 8; ++c) {
    const unsigned pair = (bits >> (2 * c)) & 3u;
    if (pair == 0) continue;
    ++nodes;
    if (pair == 3) {
      if (depth + 1 >= kTreeDepth) throw InputError(path, "corrupt tree data: an inner node below the finest level");
      check_tree(path, data, pos, depth + 1, nodes);
    }
  }
}
}  // namespace

VoxelMap load_octomap_bt(const std::string& path) {
  std::ifstream in = input::open(path, "an OctoMap file", std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");

  // The ASCII header, as liboctomap's readBinary expects it.
  std::istringstream hs(content);
  std::string line;
  if (!std::getline(hs, line) || line.rfind("# Octomap OcTree binary file", 0) != 0)
    throw InputError(path, "not an OctoMap binary file: the first line must be '# Octomap OcTree binary file'");
  std::string id;
  long size = -1;
  double res = 0.0;
  bool have_data = false;
  long lineno = 1;
  while (std::getline(hs, line)) {
    ++lineno;
    const auto toks = text::tokens(line);
    if (toks.empty() || toks[0][0] == '#') continue;
    if (toks[0] == "data") {
      have_data = true;
      break;
    }
    if (toks.size() != 2) throw InputError(path, "bad header: " + text::line_ref(lineno) + " is malformed");
    if (toks[0] == "id") id = toks[1];
    else if (toks[0] == "size") {
      if (!text::parse_long(toks[1], size) || size < 0) throw InputError(path, "bad header: size must be a non-negative integer");
    } else if (toks[0] == "res") {
      // The map's coordinates are float32 on the chip: a resolution that rounds to 0 or overflows is refused.
      if (!text::parse_double(toks[1], res) || !(res > 0.0) || !(static_cast<float>(res) >= FLT_MIN) ||
          !std::isfinite(static_cast<float>(res)))
        throw InputError(path, "bad header: res must be a positive number within float32's normal range");
    } else {
      throw InputError(path, "bad header: unknown key '" + text::printable(toks[0]) + "'");
    }
  }
  if (!have_data) throw InputError(path, "truncated header: no 'data' line");
  if (id != "OcTree") throw InputError(path, "bad header: id is '" + text::printable(id) + "', only OcTree is supported");
  if (size < 0 || res <= 0.0) throw InputError(path, "bad header: size and res are required");
  if (size == 0) throw InputError(path, "the tree is empty");

  // A 'data' line that ends the file leaves the stream at its end (tellg() is then -1): no tree.
  const std::streamoff off = hs.tellg();
  size_t pos = off < 0 ? content.size() : static_cast<size_t>(off);
  size_t nodes = 1;
  check_tree(path, content, pos, 0, nodes);
  if (nodes != static_cast<size_t>(size))
    throw InputError(path, "corrupt tree data: " + std::to_string(nodes) + " nodes, the header says " + std::to_string(size));

  octomap::OcTree tree(res);
  std::istringstream ts(content);
  if (!tree.readBinary(ts)) throw InputError(path, "liboctomap could not read the tree");

  // The key box of all known leaves (a coarse leaf spans 2^(16 - depth) keys per axis).
  unsigned kmin[3] = {65535u, 65535u, 65535u}, kmax[3] = {0, 0, 0};
  size_t leaves = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getIndexKey();
    const unsigned span = 1u << (kTreeDepth - it.getDepth());
    for (int d = 0; d < 3; ++d) {
      kmin[d] = std::min<unsigned>(kmin[d], k[d]);
      kmax[d] = std::max<unsigned>(kmax[d], k[d] + span - 1);
    }
    ++leaves;
  }
  if (leaves == 0) throw InputError(path, "the tree has no leaves");
  size_t n[3], total = 1;
  for (int d = 0; d < 3; ++d) {
    n[d] = kmax[d] - kmin[d] + 1;
    total *= n[d];
  }
  if (total > kMaxVoxels)
    throw InputError(path, "the bounding box holds " + std::to_string(total) + " voxels, more than the limit " + std::to_string(kMaxVoxels));

  // Key k is the cube [(k - 32768) * res, (k - 32768 + 1) * res) in liboctomap.
  const double key_offset = static_cast<double>(1u << (kTreeDepth - 1));
  VoxelMap m(static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2]),
             {{(kmin[0] - key_offset) * res, (kmin[1] - key_offset) * res, (kmin[2] - key_offset) * res}}, res);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::OcTreeKey k = it.getIndexKey();
    const long span = 1L << (kTreeDepth - it.getDepth());
    const long i0 = k[0] - kmin[0], j0 = k[1] - kmin[1], l0 = k[2] - kmin[2];
    // Row by row: the key box holds every leaf's span, so each row i0 .. i0 + span - 1 is in the
    // map (a coarse leaf may fill all 2^28 voxels the limit allows).
    for (long l = l0; l < l0 + span; ++l)
      for (long j = j0; j < j0 + span; ++j) std::fill_n(m.blocked.begin() + m.index(i0, j, l), span, uint8_t{1});
  }
  return m;
}

}  // namespace arborist
