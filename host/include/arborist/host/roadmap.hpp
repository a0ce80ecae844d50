#pragma once
// The implicit random geometric graph the FMT* family plans on: the node set (start,
// samples, goal) in the datapath's number format T, its KD-tree, lazily computed and cached
// r-neighbourhoods with their edge costs, and the counted edge-validity check.
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "arborist/host/kdtree.hpp"
#include "arborist/host/plan_types.hpp"
#include "arborist/host/worker_pool.hpp"

namespace arborist {

template <class T>
class Roadmap {
 public:
  static constexpr T kInf = std::numeric_limits<T>::infinity();

  Roadmap(const PlanProblem& p, uint32_t bucket_size);

  uint32_t size() const { return n_; }
  uint32_t start_id() const { return 0; }
  uint32_t goal_id() const { return n_ - 1; }
  int dims() const { return dims_; }
  const T* point(uint32_t i) const { return pts_.data() + static_cast<size_t>(i) * dims_; }
  const double* point_d(uint32_t i) const { return ptsd_.data() + static_cast<size_t>(i) * dims_; }
  T radius() const { return r_; }
  const Metric<T>& metric() const { return metric_; }
  T dist(uint32_t a, uint32_t b) const { return metric_.dist(point(a), point(b)); }
  T heuristic(uint32_t i) const { return metric_.dist(point(i), point(goal_id())); }
  const KdTree<T>& kdtree() const { return *tree_; }
  double build_ms() const { return build_ms_; }

  // The r-neighbourhood of node i (without i), computed on first use.
  const std::vector<Neighbour<T>>& neighbours(uint32_t i);
  bool has_neighbours(uint32_t i) const { return ready_[i]; }
  // The cached neighbourhood (must have been computed): safe to read from several threads.
  const std::vector<Neighbour<T>>& neighbours_ready(uint32_t i) const { return nbrs_[i]; }
  const Space& space() const { return prob_.validator->space(); }
  // Computes the missing neighbourhoods of `ids` (distinct), on the pool's threads if given.
  void prefetch(const std::vector<uint32_t>& ids, WorkerPool* pool);

  // Edge validity under the problem's edge mode (thread-safe, counted).
  bool edge_valid(uint32_t a, uint32_t b) const;

  uint64_t neighbour_queries() const { return queries_; }
  uint64_t neighbours_returned() const { return returned_; }
  uint64_t collision_checks() const { return checks_.load(); }

 private:
  void compute(uint32_t i);

  const PlanProblem& prob_;
  uint32_t n_;
  int dims_;
  std::vector<T> pts_;
  std::vector<double> ptsd_;
  Metric<T> metric_;
  T r_, r2_;
  std::unique_ptr<KdTree<T>> tree_;
  double build_ms_ = 0.0;
  std::vector<std::vector<Neighbour<T>>> nbrs_;
  std::vector<uint8_t> ready_;
  std::vector<Neighbour<T>> scratch_;
  uint64_t queries_ = 0, returned_ = 0;
  mutable std::atomic<uint64_t> checks_{0};
};

extern template class Roadmap<float>;
extern template class Roadmap<double>;

}  // namespace arborist
