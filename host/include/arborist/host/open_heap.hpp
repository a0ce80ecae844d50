#pragma once
// The open set (wavefront) of one tree: a binary min-heap on (cost-to-come, node id). The id
// breaks ties, so the order of expansion is fully determined by the costs, as the tree
// unit's heap in hardware orders it. Entries are not removed when a node leaves the tree;
// the owner validates the top against the node table (lazy deletion).
#include <algorithm>
#include <cstdint>
#include <vector>

namespace arborist {

template <class T>
class OpenHeap {
 public:
  struct Entry {
    T g;
    uint32_t id;
  };
  bool empty() const { return h_.empty(); }
  size_t size() const { return h_.size(); }
  const Entry& top() const { return h_.front(); }
  void push(T g, uint32_t id) {
    h_.push_back({g, id});
    std::push_heap(h_.begin(), h_.end(), greater);
  }
  void pop() {
    std::pop_heap(h_.begin(), h_.end(), greater);
    h_.pop_back();
  }
  const std::vector<Entry>& entries() const { return h_; }
  void clear() { h_.clear(); }

  static bool less(const Entry& a, const Entry& b) { return a.g < b.g || (a.g == b.g && a.id < b.id); }

 private:
  static bool greater(const Entry& a, const Entry& b) { return less(b, a); }
  std::vector<Entry> h_;
};

}  // namespace arborist
