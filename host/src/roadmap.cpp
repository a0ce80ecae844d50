#include "arborist/host/roadmap.hpp"

#include <chrono>

#include "arborist/workloads/error.hpp"

namespace arborist {

Precision parse_precision(const std::string& text) {
  if (text == "float64") return Precision::Float64;
  if (text == "float32") return Precision::Float32;
  throw InputError("--precision " + text, "expected float64 or float32");
}

const char* to_string(Precision p) { return p == Precision::Float64 ? "float64" : "float32"; }

template <class T>
Roadmap<T>::Roadmap(const PlanProblem& p, uint32_t bucket_size)
    : prob_(p), metric_(p.validator->space()) {
  dims_ = p.validator->space().dims;
  if (p.samples.dims != dims_) throw InputError("samples", "dimension differs from the workload's");
  n_ = static_cast<uint32_t>(p.samples.size() + 2);
  ptsd_.reserve(static_cast<size_t>(n_) * dims_);
  ptsd_.insert(ptsd_.end(), p.start.begin(), p.start.end());
  ptsd_.insert(ptsd_.end(), p.samples.coords.begin(), p.samples.coords.end());
  ptsd_.insert(ptsd_.end(), p.goal.begin(), p.goal.end());
  pts_.assign(ptsd_.begin(), ptsd_.end());
  // Points in the planner's format, and the checker sees exactly those values.
  for (size_t i = 0; i < pts_.size(); ++i) ptsd_[i] = static_cast<double>(pts_[i]);
  r_ = static_cast<T>(p.radius);
  r2_ = r_ * r_;
  const auto t0 = std::chrono::steady_clock::now();
  tree_ = std::make_unique<KdTree<T>>(pts_.data(), n_, metric_, bucket_size);
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  nbrs_.resize(n_);
  ready_.assign(n_, 0);
}

template <class T>
void Roadmap<T>::compute(uint32_t i) {
  // Search into a reused scratch list, then keep an exactly sized copy: one allocation per node.
  scratch_.clear();
  tree_->radius_search(point(i), r2_, i, scratch_);
  nbrs_[i].assign(scratch_.begin(), scratch_.end());
  ready_[i] = 1;
}

template <class T>
const std::vector<Neighbour<T>>& Roadmap<T>::neighbours(uint32_t i) {
  if (!ready_[i]) {
    compute(i);
    ++queries_;
    returned_ += nbrs_[i].size();
  }
  return nbrs_[i];
}

template <class T>
void Roadmap<T>::prefetch(const std::vector<uint32_t>& ids, WorkerPool* pool) {
  std::vector<uint32_t> todo;
  for (uint32_t i : ids)
    if (!ready_[i]) todo.push_back(i);
  if (!pool || pool->threads() == 1 || todo.size() < 2) {
    for (uint32_t i : todo) neighbours(i);
    return;
  }
  pool->run(todo.size(), [&](size_t k) {
    nbrs_[todo[k]].clear();
    tree_->radius_search(point(todo[k]), r2_, todo[k], nbrs_[todo[k]]);
  });
  for (uint32_t i : todo) {
    ready_[i] = 1;
    ++queries_;
    returned_ += nbrs_[i].size();
  }
}

template <class T>
bool Roadmap<T>::edge_valid(uint32_t a, uint32_t b) const {
  checks_.fetch_add(1, std::memory_order_relaxed);
  return prob_.validator->edge_valid(point_d(a), point_d(b), prob_.edge);
}

template class Roadmap<float>;
template class Roadmap<double>;

}  // namespace arborist
