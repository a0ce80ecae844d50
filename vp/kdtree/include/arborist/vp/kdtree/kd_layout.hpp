#pragma once
// The in-memory formats of the KD-tree subsystem (docs/accel/kdtree.md, "Memory layouts").
//
// Point Memory:  slot s holds the point's D float32 coordinates at byte s * D * 4 (the
//                constructor permutes the records into bucket order in place).
// Index memory:  slot s holds the point's id (u32, little-endian as the host) at byte s * 4.
// Tree memory:   a 64-byte header at byte 0, then node i at byte kNodeBase + i * node_stride(D).
//                Nodes are numbered in the golden builder's order (pre-order, root = 0).
#include <cstdint>

#include "arborist/regmap/kd_image.hpp"
#include "arborist/vp/common/limits.hpp"

namespace arborist::vp::kdtree {

constexpr int kMinDims = 1;
// The layout is defined for D = 1..kMaxDims (vp/common/limits.hpp; the workloads: 2..7).

// The tree layout is the register map's (arborist/regmap/kd_image.hpp): the firmware's host
// build writes the same bytes.
using regmap::kd::kNoNode;
using regmap::kd::kTreeMagic;
using regmap::kd::NodeHead;
using regmap::kd::node_stride;
using regmap::kd::TreeHeader;
constexpr uint64_t kNodeBase = regmap::kd::kNodeBase;  // byte of node 0 in the tree memory

constexpr uint64_t node_address(uint32_t node, int dims) { return kNodeBase + uint64_t(node) * node_stride(dims); }
constexpr uint64_t point_address(uint32_t slot, int dims) { return uint64_t(slot) * uint64_t(dims) * 4u; }
constexpr uint64_t index_address(uint32_t slot) { return uint64_t(slot) * 4u; }

using regmap::kd::tree_bytes;
using regmap::kd::tree_node_count;

}  // namespace arborist::vp::kdtree
