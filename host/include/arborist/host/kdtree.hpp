#pragma once
// The KD-tree the accelerator uses (after Tigris): a top tree, exactly balanced by a
// Quickselect median split (no full sort), over leaf buckets of at most `bucket_size`
// points; radius search visits the top tree and scans the buckets it cannot prune.
#include <cstdint>
#include <vector>

#include "arborist/workloads/space.hpp"

namespace arborist {

template <class T>
struct Neighbour {
  uint32_t id;
  T cost;  // the edge cost, computed during the radius search (the neighbour cache keeps it)
};

// What one or more radius searches did (counts, not time): nodes taken from the stack, far
// children decided away before being visited, buckets pruned by their box, points tested.
struct KdSearchStats {
  uint64_t nodes_visited = 0, far_skipped = 0, buckets_pruned = 0, points_tested = 0;
};

template <class T>
class KdTree {
 public:
  struct Node {
    int32_t left = -1, right = -1;  // children; -1 on a bucket
    int32_t dim = -1;               // split axis (depth mod D)
    T split = T(0);                 // median coordinate: left < (split, id) <= right
    uint32_t begin = 0, end = 0;    // range of order() under this node
    bool leaf() const { return left < 0; }
  };

  // `points` holds n points of `metric.dims` coordinates each, row-major; it must outlive the tree.
  KdTree(const T* points, uint32_t n, const Metric<T>& metric, uint32_t bucket_size);

  // Appends every point p with dist2(q, p) <= r2 except `exclude` (inclusive radius test).
  void radius_search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out) const;
  // The same search, adding what it did to `stats`.
  void radius_search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out, KdSearchStats& stats) const;

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& order() const { return order_; }  // point ids, bucket by bucket
  uint32_t bucket_size() const { return bucket_size_; }
  uint32_t size() const { return n_; }

 private:
  int32_t build(uint32_t begin, uint32_t end, int depth);
  void select_median(uint32_t begin, uint32_t end, uint32_t k, int dim);
  bool key_less(uint32_t a, uint32_t b, int dim) const;
  T box_lower_bound(int32_t node, const T* q) const;
  template <int DC, bool WRAP>
  T far_lower_bound(int32_t node, const T* q, bool far_right) const;
  // The search, specialised on the dimension (0: any) and on periodic axes: the hot loop of
  // every planner. Every variant performs the same IEEE operations as Metric<T>::dist2.
  template <int DC, bool WRAP>
  void search(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out, KdSearchStats* stats) const;
  void dispatch(const T* q, T r2, uint32_t exclude, std::vector<Neighbour<T>>& out, KdSearchStats* stats) const;

  const T* pts_;
  uint32_t n_;
  Metric<T> metric_;
  uint32_t bucket_size_;
  bool any_wrap_ = false;
  std::vector<uint32_t> order_;
  std::vector<Node> nodes_;
  std::vector<T> box_;     // per node: the bounding box of its points, lo[D] then hi[D] (pruning)
  std::vector<T> bucket_;  // the points in order() order, so a bucket scan reads contiguous memory
};

extern template class KdTree<float>;
extern template class KdTree<double>;

}  // namespace arborist
