#pragma once
// The Balance FIFO's interface: a neighbour list streamed in (in[i] at in_at[i], the list's
// end at `end`), the same entries out in bank-balanced order (out[j] at out_at[j]). Times are
// the caller's local time. The TLM model is BalanceFifo.
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp::pqr {

class BalanceFifoIf {
 public:
  virtual ~BalanceFifoIf() = default;
  virtual void set_dims(unsigned dims) = 0;
  virtual void balance(const std::vector<accel::NeighbourEntry>& in, const std::vector<sc_core::sc_time>& in_at,
                       const sc_core::sc_time& end, std::vector<accel::NeighbourEntry>& out,
                       std::vector<sc_core::sc_time>& out_at, sc_core::sc_time& t) = 0;
};

}  // namespace arborist::vp::pqr
