#pragma once
// The in-memory formats of the KD-tree subsystem (docs/accel/kdtree.md, "Memory layouts").
//
// Point Memory:  slot s holds the point's D float32 coordinates at byte s * D * 4 (the
//                constructor permutes the records into bucket order in place).
// Index memory:  slot s holds the point's id (u32, little-endian as the host) at byte s * 4.
// Tree memory:   a 64-byte header at byte 0, then node i at byte kNodeBase + i * node_stride(D).
//                Nodes are numbered in the golden builder's order (pre-order, root = 0).
#include <cstdint>

#include "arborist/vp/common/limits.hpp"

namespace arborist::vp::kdtree {

constexpr int kMinDims = 1;
// The layout is defined for D = 1..kMaxDims (vp/common/limits.hpp; the workloads: 2..7).

constexpr uint32_t kTreeMagic = 0x4B44544Eu;  // "NTDK" read as bytes: a built tree
constexpr uint32_t kNoNode = 0xFFFFFFFFu;     // a bucket's children
constexpr uint64_t kNodeBase = 64;            // byte of node 0 in the tree memory

// Byte 0 of the tree memory (64 bytes reserved, the rest zero).
struct TreeHeader {
  uint32_t magic;        // kTreeMagic once the constructor finished
  uint32_t points;       // n
  uint32_t dims;         // D
  uint32_t bucket_size;  // leaves hold at most this many points
  uint32_t nodes;        // node records written (0 for n = 0; an empty leaf is still at node 0)
  uint32_t node_stride;  // bytes per node record: node_stride(D)
  uint32_t start_slot;   // slot of id 0
  uint32_t goal_slot;    // slot of id n - 1
};
static_assert(sizeof(TreeHeader) <= kNodeBase, "the header fits its 64 bytes");

// The fixed part of a node record; lo[D] then hi[D] (float32) follow it directly.
struct NodeHead {
  uint32_t left;   // child node index, kNoNode on a bucket
  uint32_t right;  // child node index, kNoNode on a bucket
  uint32_t dim;    // split axis (depth % D); 0 on a bucket
  float split;     // the median's coordinate: left < (split, id) <= right
  uint32_t begin;  // first slot of the node's points
  uint32_t end;    // one past the last slot
};
static_assert(sizeof(NodeHead) == 24, "node head is 24 bytes");

// 24 bytes + the bounding box (2 * D float32), rounded up to 16 bytes: D=2 48, D=3 48, D=4 64,
// D=5 64, D=6 80, D=7 80.
constexpr uint32_t node_stride(int dims) { return (uint32_t(sizeof(NodeHead)) + 8u * uint32_t(dims) + 15u) & ~15u; }
constexpr uint64_t node_address(uint32_t node, int dims) { return kNodeBase + uint64_t(node) * node_stride(dims); }
constexpr uint64_t point_address(uint32_t slot, int dims) { return uint64_t(slot) * uint64_t(dims) * 4u; }
constexpr uint64_t index_address(uint32_t slot) { return uint64_t(slot) * 4u; }

// The number of node records the exactly balanced build of n points makes (the golden
// builder's recursion on sizes only): 1 for n <= bucket_size (and for n = 0).
inline uint64_t tree_node_count(uint64_t n, uint64_t bucket_size) {
  if (bucket_size == 0) bucket_size = 1;
  if (n <= bucket_size) return 1;
  const uint64_t h = n / 2;
  return 1 + tree_node_count(h, bucket_size) + tree_node_count(n - h, bucket_size);
}
// Bytes of tree memory a build of n points needs.
inline uint64_t tree_bytes(uint64_t n, uint64_t bucket_size, int dims) {
  return kNodeBase + tree_node_count(n, bucket_size) * node_stride(dims);
}

}  // namespace arborist::vp::kdtree
