#pragma once
// The Min-Connect Units' interface: x's neighbour list in, the open neighbour y with the lowest
// g(y) + c(y, x) out (ties to the lower id). Times are the caller's local time. The TLM model
// is MinConnect.
#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::toolbox {

class MinConnectIf {
 public:
  struct Choice {
    accel::Slot parent = accel::kNoSlot;
    float cost = std::numeric_limits<float>::infinity();
    uint32_t parent_id = 0;
    bool ok = true;  // false: a state read got a bus error
  };
  // Which open neighbours may be x's parent: any (FMT*), or only those of the expanding tree.
  struct Eligibility {
    uint32_t tree;       // the expanding tree's id
    bool own_tree_only;  // Arborist's default candidate-parent mode
  };
  struct Request {
    const std::vector<accel::NeighbourEntry>* near_x;
    const float* x;  // x's point (used when the costs are recomputed)
    Eligibility who;
    sc_core::sc_time issue;  // when x's list is available
  };
  struct Response {
    Choice choice;
    sc_core::sc_time done;
  };

  virtual ~MinConnectIf() = default;
  virtual void begin() = 0;  // a new query: all units free
  virtual void configure(int dims, const Metric<float>& metric) = 0;
  virtual void set_state_base(uint64_t base) = 0;
  virtual Choice find(const std::vector<accel::NeighbourEntry>& near_x, const float* x, sc_core::sc_time& t,
                      const Eligibility& who) = 0;
  virtual void find_batch(const std::vector<Request>& in, std::vector<Response>& out) = 0;
};

}  // namespace arborist::vp::toolbox
