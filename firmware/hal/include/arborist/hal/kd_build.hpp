#pragma once
// The host core's KD-tree build (PLANNER_OPTS.KD_HOST_BUILD): answers the chip's request at
// HOST_KD_ADDR (arborist/regmap/kd_image.hpp) by building, in the buffer, exactly the tree
// the on-chip constructor builds: Hoare-partition Quickselect with a median-of-three pivot on
// the key (coordinate, id), split axis depth % D, median slot begin + (end - begin) / 2, leaves
// of at most bucket_size points; records and ids move together, nodes are numbered in
// pre-order, an inner node's box is its points' box before its first partition, a leaf's its
// points' box in slot order. Same bytes, so the same neighbour sets and the same plan.
//
// The datapath's keys are float32; the hart has no FPU, so keys are compared as integers:
// binary32 bit patterns mapped to an order-preserving u32 (-0 taken as +0, as IEEE compares
// them). Exact for every non-NaN value (the chip refuses NaN samples; a NaN start or goal
// ends the query after the build in both modes). No heap: the recursion's stack only.
//
// Freestanding (only <stdint.h>): the host's unit tests compile it against the constructor.
#include <stdint.h>

#include "arborist/regmap/kd_image.hpp"

namespace arborist {
namespace hal {
namespace kd {

namespace detail {

inline uint32_t bits(float f) {
  uint32_t b;
  __builtin_memcpy(&b, &f, 4);
  return b;
}
// Order-preserving map of a non-NaN binary32 pattern to u32, without a branch: 2^31 plus the
// signed magnitude, so -0 and +0 map alike.
inline uint32_t ord(uint32_t b) {
  const uint32_t m = uint32_t(int32_t(b) >> 31);  // all ones for a negative sign
  return 0x80000000u + (((b & 0x7FFFFFFFu) ^ m) - m);
}

struct Builder {
  float* rec;     // n * D, slot order
  uint32_t* id;   // n, slot -> id
  uint8_t* tree;  // the tree image
  uint32_t n, D, bucket, next, start_slot, goal_slot;

  // (key, id) order: the coordinate first, the id on ties.
  bool key_less(uint32_t ia, uint32_t ka, uint32_t ib, uint32_t kb) const { return ka < kb || (ka == kb && ia < ib); }
  uint32_t key(uint32_t s, uint32_t dim) const { return ord(bits(rec[s * D + dim])); }
  bool less(uint32_t a, uint32_t b, uint32_t dim) const { return key_less(id[a], key(a, dim), id[b], key(b, dim)); }
  void swap(uint32_t a, uint32_t b) {
    if (a == b) return;
    float* pa = rec + a * D;
    float* pb = rec + b * D;
    for (uint32_t d = 0; d < D; ++d) {
      const float t = pa[d];
      pa[d] = pb[d];
      pb[d] = t;
    }
    const uint32_t t = id[a];
    id[a] = id[b];
    id[b] = t;
  }
  // The box of [lo, lo + count) as the constructor computes it: std::min / std::max in slot
  // order (a value replaces the bound only when strictly beyond it), the bounds' keys kept.
  void box_of(uint32_t lo, uint32_t count, float* box) const {
    uint32_t klo[7], khi[7];
    const float* p = rec + lo * D;
    for (uint32_t d = 0; d < D; ++d) {
      box[d] = box[D + d] = p[d];
      klo[d] = khi[d] = ord(bits(p[d]));
    }
    for (uint32_t e = 0; e < count; ++e, p += D)
      for (uint32_t d = 0; d < D; ++d) {
        const uint32_t k = ord(bits(p[d]));
        if (k < klo[d]) {
          klo[d] = k;
          box[d] = p[d];
        }
        if (khi[d] < k) {
          khi[d] = k;
          box[D + d] = p[d];
        }
      }
  }
  // One pass of select_median over [lo, hi]: the constructor's partition_pass.
  void pass(uint32_t lo, uint32_t hi, uint32_t dim, uint32_t& i_out, uint32_t& j_out) {
    const uint32_t mid = lo + (hi - lo) / 2;
    if (less(mid, lo, dim)) swap(mid, lo);
    if (less(hi, lo, dim)) swap(hi, lo);
    if (less(hi, mid, dim)) swap(hi, mid);
    const uint32_t pk = key(mid, dim);
    const uint32_t pid = id[mid];
    uint32_t i = lo, j = hi;
    while (i <= j) {
      while (i <= hi && key_less(id[i], key(i, dim), pid, pk)) ++i;
      while (j >= lo && j <= hi && key_less(pid, pk, id[j], key(j, dim))) --j;
      if (i <= j) {
        swap(i, j);
        ++i;
        if (j == 0) break;
        --j;
      }
    }
    i_out = i;
    j_out = j;
  }
  void write_node(uint32_t idx, const regmap::kd::NodeHead& h, const float* box) {
    const uint32_t stride = regmap::kd::node_stride(int(D));
    uint8_t* p = tree + regmap::kd::kNodeBase + idx * stride;
    for (uint32_t b = 0; b < stride; ++b) p[b] = 0;
    __builtin_memcpy(p, &h, sizeof h);
    __builtin_memcpy(p + sizeof h, box, 8 * D);
  }
  uint32_t node(uint32_t begin, uint32_t end, uint32_t depth) {
    const uint32_t idx = next++;
    regmap::kd::NodeHead h{regmap::kd::kNoNode, regmap::kd::kNoNode, 0, 0.0f, begin, end};
    float box[2 * 7];
    if (end - begin <= bucket) {
      box_of(begin, end - begin, box);
      for (uint32_t s = begin; s < end; ++s) {
        if (id[s] == 0) start_slot = s;
        if (id[s] == n - 1) goal_slot = s;
      }
    } else {
      const uint32_t dim = depth % D;
      const uint32_t k = begin + (end - begin) / 2;
      box_of(begin, end - begin, box);  // the first pass's range is the node's, before it moves
      uint32_t lo = begin, hi = end - 1;
      while (lo < hi) {
        uint32_t i = 0, j = 0;
        pass(lo, hi, dim, i, j);
        if (k <= j)
          hi = j;
        else if (k >= i)
          lo = i;
        else
          break;
      }
      h.dim = dim;
      const uint32_t kb = bits(rec[k * D + dim]);
      __builtin_memcpy(&h.split, &kb, 4);
      h.left = node(begin, k, depth + 1);
      h.right = node(k, end, depth + 1);
    }
    write_node(idx, h, box);
    return idx;
  }
};

}  // namespace detail

// Builds the tree of the request in `buf` (HOST_KD_ADDR, `bytes` long) in place. False when
// the request is not one (magic, D, sections outside the buffer): nothing is then written.
inline bool build(uint8_t* buf, uint32_t bytes) {
  regmap::kd::HostRequest r;
  if (bytes < regmap::kd::kRequestBytes) return false;
  __builtin_memcpy(&r, buf, sizeof r);
  if (r.magic != regmap::kd::kRequestMagic || r.dims < 1 || r.dims > 7 || r.bucket_size == 0 || r.points == 0)
    return false;
  const uint64_t n = r.points, D = r.dims;
  if (r.points_offset % 4 || r.ids_offset % 4 || r.tree_offset % 4 || r.points_offset + n * D * 4 > bytes ||
      r.ids_offset + n * 4 > bytes || r.tree_bytes != regmap::kd::tree_bytes(n, r.bucket_size, int(D)) ||
      r.tree_offset + uint64_t(r.tree_bytes) > bytes)
    return false;
  detail::Builder b;
  b.rec = reinterpret_cast<float*>(buf + r.points_offset);
  b.id = reinterpret_cast<uint32_t*>(buf + r.ids_offset);
  b.tree = buf + r.tree_offset;
  b.n = r.points;
  b.D = r.dims;
  b.bucket = r.bucket_size;
  b.next = 0;
  b.start_slot = b.goal_slot = 0xFFFFFFFFu;
  b.node(0, r.points, 0);
  regmap::kd::TreeHeader h{regmap::kd::kTreeMagic,          r.points,     r.dims,     r.bucket_size, b.next,
                           regmap::kd::node_stride(int(D)), b.start_slot, b.goal_slot};
  for (uint32_t k = 0; k < regmap::kd::kNodeBase; ++k) b.tree[k] = 0;
  __builtin_memcpy(b.tree, &h, sizeof h);
  return true;
}

}  // namespace kd
}  // namespace hal
}  // namespace arborist
