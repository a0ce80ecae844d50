#pragma once
// A pool of identical units (the KD-tree's Top-Tree and Bucket Units, ...), each busy until its
// own free time: a job goes to the unit that frees up first, ties to the lowest index, as an
// arbiter with a fixed priority would pick. A tournament tree keeps the winner, so picking is
// one read and handing a unit its new free time is log2(units) comparisons instead of a scan
// of every unit per job.
#include <cstddef>
#include <vector>

#include <systemc>

namespace arborist::vp::accel {

class UnitPool {
 public:
  explicit UnitPool(size_t units = 1) { reset(units); }

  // Every unit free at time 0.
  void reset(size_t units) {
    n_ = units == 0 ? 1 : units;
    leaves_ = 1;
    while (leaves_ < n_) leaves_ *= 2;
    free_.assign(n_, sc_core::SC_ZERO_TIME);
    win_.assign(2 * leaves_, n_);
    for (size_t i = 0; i < n_; ++i) win_[leaves_ + i] = i;
    for (size_t p = leaves_ - 1; p >= 1; --p) win_[p] = better(win_[2 * p], win_[2 * p + 1]);
  }

  size_t size() const { return n_; }
  // The unit that is free first (the lowest index among equals).
  size_t earliest() const { return win_[1]; }
  const sc_core::sc_time& free_at(size_t unit) const { return free_[unit]; }
  void set_free_at(size_t unit, const sc_core::sc_time& t) {
    free_[unit] = t;
    for (size_t p = (leaves_ + unit) / 2; p >= 1; p /= 2) win_[p] = better(win_[2 * p], win_[2 * p + 1]);
  }

 private:
  // The left subtree holds the lower indices, so it wins ties. Index n_ is an empty leaf.
  size_t better(size_t a, size_t b) const {
    if (b == n_) return a;
    if (a == n_) return b;
    return free_[b] < free_[a] ? b : a;
  }

  size_t n_ = 1, leaves_ = 1;
  std::vector<sc_core::sc_time> free_;
  std::vector<size_t> win_;  // [1, leaves_): winners of the subtrees; [leaves_, 2 leaves_): the units
};

}  // namespace arborist::vp::accel
