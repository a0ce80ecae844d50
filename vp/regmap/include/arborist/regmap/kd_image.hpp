#pragma once
// The KD-tree as the chip's KD memories hold it, and the host-build buffer at HOST_KD_ADDR
// (PLANNER_OPTS.KD_HOST_BUILD). Freestanding (the firmware compiles it too); the VP's
// kdtree/kd_layout.hpp takes its tree layout from here, so the chip's constructor and a
// firmware builder write the same bytes.
//
// Tree memory:  a 64-byte TreeHeader at byte 0, then node i at byte kNodeBase + i * node_stride(D)
//               (pre-order numbering, root 0): a NodeHead, lo[D] and hi[D] float32, zero padding.
// Index memory: slot s -> the point's id (u32) at byte 4 s.
// Point Memory: slot s -> the point's D float32 at byte 4 D s (bucket order after a build).
//
// The host-build buffer, HostRequest at byte 0:
//   points_offset  n * D float32: the node set in slot order, as Point Memory holds it
//   ids_offset     n u32: slot -> id, as the index memory holds it (id i at slot i for BUILD)
//   tree_offset    tree_bytes: where the firmware writes the tree memory's image
// The firmware permutes the points and ids in place into bucket order (as the constructor
// does in Point Memory and the index memory) and writes the image; CTRL.KD_READY hands the
// three back, and the chip loads them into Point Memory, the index memory and the tree memory.
#include <stdint.h>

namespace arborist::regmap::kd {

constexpr uint32_t kTreeMagic = 0x4B44544Eu;     // "NTDK" read as bytes: a built tree
constexpr uint32_t kNoNode = 0xFFFFFFFFu;        // a bucket's children
constexpr uint32_t kNodeBase = 64;               // byte of node 0 in the tree memory
constexpr uint32_t kRequestMagic = 0x5152444Bu;  // "KDRQ" read as bytes: a host-build request
constexpr uint32_t kRequestBytes = 64;           // the request header, before the points
constexpr uint32_t kHostBufferAlign = 16;        // HOST_KD_ADDR and the buffer's sections

// Byte 0 of the tree memory (64 bytes reserved, the rest zero).
struct TreeHeader {
  uint32_t magic;        // kTreeMagic once the tree is built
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
  float split;     // the median's coordinate: left < (split, id) <= right; 0 on a bucket
  uint32_t begin;  // first slot of the node's points
  uint32_t end;    // one past the last slot
};
static_assert(sizeof(NodeHead) == 24, "node head is 24 bytes");

// 24 bytes + the bounding box (2 * D float32), rounded up to 16 bytes: D=2 48, D=3 48, D=4 64,
// D=5 64, D=6 80, D=7 80.
constexpr uint32_t node_stride(int dims) { return (uint32_t(sizeof(NodeHead)) + 8u * uint32_t(dims) + 15u) & ~15u; }

// The number of node records the exactly balanced build of n points makes (the recursion on
// sizes only): 1 for n <= bucket_size (and for n = 0).
constexpr uint64_t tree_node_count(uint64_t n, uint64_t bucket_size) {
  return n <= (bucket_size ? bucket_size : 1)
             ? 1
             : 1 + tree_node_count(n / 2, bucket_size) + tree_node_count(n - n / 2, bucket_size);
}
// Bytes of tree memory a build of n points needs.
constexpr uint64_t tree_bytes(uint64_t n, uint64_t bucket_size, int dims) {
  return kNodeBase + tree_node_count(n, bucket_size) * node_stride(dims);
}

// The chip's request, at HOST_KD_ADDR.
struct HostRequest {
  uint32_t magic;          // kRequestMagic
  uint32_t points;         // n: the node set (start, samples, goal)
  uint32_t dims;           // D
  uint32_t bucket_size;    // the chip's leaf bucket size (accel.kd.bucket_size)
  uint32_t points_offset;  // from HOST_KD_ADDR: n * D float32, slot order
  uint32_t ids_offset;     // n u32, slot -> id
  uint32_t tree_offset;    // the tree image (TreeHeader, nodes)
  uint32_t tree_bytes;     // its size: tree_bytes(points, bucket_size, dims)
  uint32_t iteration;      // 0: the BUILD of the loaded samples; k: IAFMT/IABFMT iteration k
};
static_assert(sizeof(HostRequest) <= kRequestBytes, "the request fits its 64 bytes");

constexpr uint64_t align_up(uint64_t v, uint64_t a) { return (v + a - 1) / a * a; }
// The sections of the buffer for n points in D dimensions.
constexpr uint64_t points_offset() { return kRequestBytes; }
constexpr uint64_t ids_offset(uint64_t n, int dims) {
  return align_up(points_offset() + n * uint64_t(dims) * 4u, kHostBufferAlign);
}
constexpr uint64_t tree_offset(uint64_t n, int dims) {
  return align_up(ids_offset(n, dims) + n * 4u, kHostBufferAlign);
}
// HOST_KD_BYTES must be at least this for a node set of n points.
constexpr uint64_t host_build_bytes(uint64_t n, uint64_t bucket_size, int dims) {
  return tree_offset(n, dims) + tree_bytes(n, bucket_size, dims);
}

}  // namespace arborist::regmap::kd
