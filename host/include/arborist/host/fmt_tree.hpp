#pragma once
// One FMT* tree over a roadmap: its node labels, parents, sets and open heap, and the FMT*
// expansion step. FMT* runs one of these, BFMT* two (forward and backward).
#include <cstdint>
#include <vector>

#include "arborist/host/open_heap.hpp"
#include "arborist/host/roadmap.hpp"

namespace arborist {

template <class T>
class FmtTree {
 public:
  enum : uint8_t { kUnvisited, kNew, kOpen, kClosed };

  FmtTree(uint32_t n, uint32_t root) : g(n, Roadmap<T>::kInf), set(n, kUnvisited), parent(n, -1) {
    g[root] = T(0);
    set[root] = kOpen;
    open.push(T(0), root);
  }

  bool reached(uint32_t i) const { return set[i] != kUnvisited; }

  // Expands z = the top of the open set: each unvisited neighbour x of z connects to its best
  // open neighbour y (lowest g(y) + c(y, x), ties to the lower id) if that one edge is valid
  // (checked x -> y when `reverse`, as the backward tree of BFMT* needs); z is closed and the
  // new nodes enter the open set after the whole expansion. Returns them in `fresh`.
  void expand(Roadmap<T>& rm, bool reverse, std::vector<uint32_t>& fresh) {
    const uint32_t z = open.top().id;
    fresh.clear();
    for (const auto& nz : rm.neighbours(z)) {
      const uint32_t x = nz.id;
      if (set[x] != kUnvisited) continue;
      T best = Roadmap<T>::kInf;
      int64_t y_best = -1;
      for (const auto& nx : rm.neighbours(x)) {
        if (set[nx.id] != kOpen) continue;
        const T c = g[nx.id] + nx.cost;
        if (c < best || (c == best && nx.id < y_best)) {
          best = c;
          y_best = nx.id;
        }
      }
      if (y_best < 0) continue;
      const uint32_t y = static_cast<uint32_t>(y_best);
      if (reverse ? rm.edge_valid(x, y) : rm.edge_valid(y, x)) {
        g[x] = best;
        parent[x] = static_cast<int32_t>(y);
        set[x] = kNew;
        fresh.push_back(x);
      }
    }
    open.pop();
    set[z] = kClosed;
    for (uint32_t x : fresh) {
      set[x] = kOpen;
      open.push(g[x], x);
    }
  }

  std::vector<T> g;
  std::vector<uint8_t> set;
  std::vector<int32_t> parent;
  OpenHeap<T> open;
};

}  // namespace arborist
