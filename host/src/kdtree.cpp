#include "arborist/host/kdtree.hpp"

#include <algorithm>
#include <stdexcept>

namespace arborist {

template <class T>
KdTree<T>::KdTree(const T* points, uint32_t n, const Metric<T>& metric, uint32_t bucket_size)
    : pts_(points), n_(n), metric_(metric), bucket_size_(std::max<uint32_t>(1, bucket_size)) {
  order_.resize(n);
  for (uint32_t i = 0; i < n; ++i) order_[i] = i;
  nodes_.reserve(2 * (n / bucket_size_ + 1));
  if (n > 0) build(0, n, 0);
}

// Points are ordered by (coordinate, id): a strict total order, so the split is exact and
// deterministic even when coordinates repeat.
template <class T>
bool KdTree<T>::key_less(uint32_t a, uint32_t b, int dim) const {
  const int D = metric_.dims;
  const T ka = pts_[static_cast<size_t>(a) * D + dim], kb = pts_[static_cast<size_t>(b) * D + dim];
  return ka < kb || (ka == kb && a < b);
}

// Hoare-partition Quickselect with a median-of-three pivot: afterwards order_[k] holds the
// element of rank k - begin and the ranges before and after it hold the smaller and larger ones.
template <class T>
void KdTree<T>::select_median(uint32_t begin, uint32_t end, uint32_t k, int dim) {
  uint32_t lo = begin, hi = end - 1;
  while (lo < hi) {
    const uint32_t mid = lo + (hi - lo) / 2;
    if (key_less(order_[mid], order_[lo], dim)) std::swap(order_[mid], order_[lo]);
    if (key_less(order_[hi], order_[lo], dim)) std::swap(order_[hi], order_[lo]);
    if (key_less(order_[hi], order_[mid], dim)) std::swap(order_[hi], order_[mid]);
    const uint32_t pivot = order_[mid];
    uint32_t i = lo, j = hi;
    while (i <= j) {
      while (key_less(order_[i], pivot, dim)) ++i;
      while (key_less(pivot, order_[j], dim)) --j;
      if (i <= j) {
        std::swap(order_[i], order_[j]);
        ++i;
        if (j == 0) break;
        --j;
      }
    }
    if (k <= j) hi = j;
    else if (k >= i) lo = i;
    else return;
  }
}

template <class T>
int32_t KdTree<T>::build(uint32_t begin, uint32_t end, int depth) {
  const int D = metric_.dims;
  const int32_t idx = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  {
    Node& nd = nodes_[idx];
    nd.begin = begin;
    nd.end = end;
    nd.lo.assign(D, pts_[static_cast<size_t>(order_[begin]) * D]);
    nd.hi = nd.lo;
    for (int d = 0; d < D; ++d) nd.lo[d] = nd.hi[d] = pts_[static_cast<size_t>(order_[begin]) * D + d];
    for (uint32_t i = begin; i < end; ++i)
      for (int d = 0; d < D; ++d) {
        const T v = pts_[static_cast<size_t>(order_[i]) * D + d];
        nd.lo[d] = std::min(nd.lo[d], v);
        nd.hi[d] = std::max(nd.hi[d], v);
      }
  }
  if (end - begin <= bucket_size_) return idx;
  const int dim = depth % D;
  const uint32_t mid = begin + (end - begin) / 2;  // exactly balanced: halves differ by at most one
  select_median(begin, end, mid, dim);
  const T split = pts_[static_cast<size_t>(order_[mid]) * D + dim];
  const int32_t l = build(begin, mid, depth + 1);
  const int32_t r = build(mid, end, depth + 1);
  Node& nd = nodes_[idx];
  nd.dim = dim;
  nd.split = split;
  nd.left = l;
  nd.right = r;
  return idx;
}

// A lower bound of dist2(q, p) over the node's box, built from the same IEEE operations
// as the metric (each monotone), so it never exceeds the distance the bucket scan computes.
// On periodic axes the bound is scaled down slightly to stay safe under rounding.
template <class T>
T KdTree<T>::box_lower_bound(const Node& nd, const T* q) const {
  T s = T(0);
  for (int d = 0; d < metric_.dims; ++d) {
    T diff = T(0);
    if (q[d] < nd.lo[d]) diff = nd.lo[d] - q[d];
    else if (q[d] > nd.hi[d]) diff = q[d] - nd.hi[d];
    if (metric_.wrap[d] && diff > T(0)) {
      diff = std::min(metric_.axis_diff(d, q[d], nd.lo[d]), metric_.axis_diff(d, q[d], nd.hi[d])) * T(0.999);
    }
    s = s + diff * diff;
  }
  return s;
}

template <class T>
void KdTree<T>::radius_search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out) const {
  if (nodes_.empty()) return;
  const int D = metric_.dims;
  int32_t stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& nd = nodes_[stack[--sp]];
    if (box_lower_bound(nd, q) > r2) continue;
    if (nd.leaf()) {
      for (uint32_t i = nd.begin; i < nd.end; ++i) {
        const uint32_t id = order_[i];
        if (id == exclude) continue;
        const T d2 = metric_.dist2(q, pts_ + static_cast<size_t>(id) * D);
        if (d2 <= r2) out.push_back({id, std::sqrt(d2)});
      }
    } else {
      stack[sp++] = nd.right;  // left subtree first
      stack[sp++] = nd.left;
    }
  }
}

template class KdTree<float>;
template class KdTree<double>;

}  // namespace arborist
