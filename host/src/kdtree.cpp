#include "arborist/host/kdtree.hpp"

#include <algorithm>
#include <stdexcept>

namespace arborist {

template <class T>
KdTree<T>::KdTree(const T* points, uint32_t n, const Metric<T>& metric, uint32_t bucket_size)
    : pts_(points), n_(n), metric_(metric), bucket_size_(std::max<uint32_t>(1, bucket_size)) {
  for (unsigned char w : metric_.wrap) any_wrap_ = any_wrap_ || w;
  order_.resize(n);
  for (uint32_t i = 0; i < n; ++i) order_[i] = i;
  nodes_.reserve(2 * (n / bucket_size_ + 1));
  if (n > 0) build(0, n, 0);
  const int D = metric_.dims;
  bucket_.resize(static_cast<size_t>(n) * D);
  for (uint32_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) bucket_[static_cast<size_t>(i) * D + d] = pts_[static_cast<size_t>(order_[i]) * D + d];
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
  nodes_[idx].begin = begin;
  nodes_[idx].end = end;
  box_.resize(static_cast<size_t>(idx + 1) * 2 * D);
  {
    T* lo = &box_[static_cast<size_t>(idx) * 2 * D];
    T* hi = lo + D;
    for (int d = 0; d < D; ++d) lo[d] = hi[d] = pts_[static_cast<size_t>(order_[begin]) * D + d];
    for (uint32_t i = begin; i < end; ++i)
      for (int d = 0; d < D; ++d) {
        const T v = pts_[static_cast<size_t>(order_[i]) * D + d];
        lo[d] = std::min(lo[d], v);
        hi[d] = std::max(hi[d], v);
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
T KdTree<T>::box_lower_bound(int32_t node, const T* q) const {
  const int D = metric_.dims;
  const T* lo = &box_[static_cast<size_t>(node) * 2 * D];
  const T* hi = lo + D;
  T s = T(0);
  for (int d = 0; d < D; ++d) {
    T diff = T(0);
    if (q[d] < lo[d]) diff = lo[d] - q[d];
    else if (q[d] > hi[d]) diff = q[d] - hi[d];
    if (metric_.wrap[d] && diff > T(0)) {
      diff = std::min(metric_.axis_diff(d, q[d], lo[d]), metric_.axis_diff(d, q[d], hi[d])) * T(0.999);
    }
    s = s + diff * diff;
  }
  return s;
}

// The lower bound of dist2(q, p) over an inner node's far child: the node's box with the split
// as the far side's face on the split axis (keys >= split on the right, <= split on the left),
// per axis the operations of box_lower_bound (the leaf test's without periodic axes).
template <class T>
template <int DC, bool WRAP>
T KdTree<T>::far_lower_bound(int32_t node, const T* q, bool far_right) const {
  const int D = DC ? DC : metric_.dims;
  const Node& nd = nodes_[node];
  const T* lo = &box_[static_cast<size_t>(node) * 2 * D];
  const T* hi = lo + D;
  T s = T(0);
  for (int d = 0; d < D; ++d) {
    const T l = d == nd.dim && far_right ? nd.split : lo[d];
    const T h = d == nd.dim && !far_right ? nd.split : hi[d];
    T diff = q[d] < l ? l - q[d] : (q[d] > h ? q[d] - h : T(0));
    if (WRAP && metric_.wrap[d] && diff > T(0))
      diff = std::min(metric_.axis_diff(d, q[d], l), metric_.axis_diff(d, q[d], h)) * T(0.999);
    s = s + diff * diff;
  }
  return s;
}

template <class T>
void KdTree<T>::radius_search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out) const {
  dispatch(q, r2, exclude, out, nullptr);
}

template <class T>
void KdTree<T>::radius_search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out,
                              KdSearchStats& stats) const {
  dispatch(q, r2, exclude, out, &stats);
}

template <class T>
void KdTree<T>::dispatch(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out,
                         KdSearchStats* stats) const {
  if (nodes_.empty()) return;
  if (any_wrap_) return search<0, true>(q, r2, exclude, out, stats);
  switch (metric_.dims) {
    case 2: return search<2, false>(q, r2, exclude, out, stats);
    case 3: return search<3, false>(q, r2, exclude, out, stats);
    default: return search<0, false>(q, r2, exclude, out, stats);
  }
}

template <class T>
template <int DC, bool WRAP>
void KdTree<T>::search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out,
                       KdSearchStats* stats) const {
  const int D = DC ? DC : metric_.dims;
  int32_t stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const int32_t ni = stack[--sp];
    const Node& nd = nodes_[ni];
    if (stats) ++stats->nodes_visited;
    if (nd.leaf()) {
      bool pruned = false;
      if (WRAP) {
        pruned = box_lower_bound(ni, q) > r2;
      } else {
        const T* lo = &box_[static_cast<size_t>(ni) * 2 * D];
        const T* hi = lo + D;
        T s = T(0);
        for (int d = 0; d < D; ++d) {
          const T diff = q[d] < lo[d] ? lo[d] - q[d] : (q[d] > hi[d] ? q[d] - hi[d] : T(0));
          s = s + diff * diff;
        }
        pruned = s > r2;
      }
      if (pruned) {
        if (stats) ++stats->buckets_pruned;
        continue;
      }
      if (stats) stats->points_tested += nd.end - nd.begin;
      for (uint32_t i = nd.begin; i < nd.end; ++i) {
        const T* p = &bucket_[static_cast<size_t>(i) * D];
        T d2 = T(0);
        for (int d = 0; d < D; ++d) {
          // |a - b| squared equals (a - b) squared exactly, so the plain form is the metric's.
          const T diff = WRAP ? metric_.axis_diff(d, q[d], p[d]) : q[d] - p[d];
          d2 = d2 + diff * diff;
        }
        if (d2 > r2) continue;
        const uint32_t id = order_[i];
        if (id != exclude) out.push_back({id, std::sqrt(d2)});
      }
    } else {
      // The near child always; the far one only if the bound of its region (this node's box
      // with the split plane as the far side's face on the split axis) is within r2. On a
      // periodic axis the far side may be near the other way round; the wrapped bound sees it.
      const bool go_left = q[nd.dim] - nd.split < T(0);
      const bool far_ok = far_lower_bound<DC, WRAP>(ni, q, go_left) <= r2;
      if (stats && !far_ok) ++stats->far_skipped;
      if (go_left) {
        if (far_ok) stack[sp++] = nd.right;
        stack[sp++] = nd.left;
      } else {
        stack[sp++] = nd.right;
        if (far_ok) stack[sp++] = nd.left;
      }
    }
  }
}

template class KdTree<float>;
template class KdTree<double>;

}  // namespace arborist
