#pragma once
// The Balance FIFO's interface: a neighbour list streamed in (in[i] at in_at[i], the list's
// end at `end`), the same entries out in bank-balanced order (out[j] at out_at[j]). Times are
// the caller's local time. The TLM model is BalanceFifo.
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp::pqr {

// One list of a wavefront step: list[i] arrives at at[i] (none before issue), the list ends at
// `end` (no earlier than its last arrival).
struct BalanceRequest {
  const std::vector<accel::NeighbourEntry>* list;
  const std::vector<sc_core::sc_time>* at;
  sc_core::sc_time end;
  sc_core::sc_time issue;
};
struct BalanceResponse {
  std::vector<accel::NeighbourEntry> list;  // the same entries, bank-balanced
  std::vector<sc_core::sc_time> at;         // at[j]: when list[j] leaves
  sc_core::sc_time done;                    // the last round's end
};

class BalanceFifoIf {
 public:
  virtual ~BalanceFifoIf() = default;
  virtual void set_dims(unsigned dims) = 0;
  virtual void balance(const std::vector<accel::NeighbourEntry>& in, const std::vector<sc_core::sc_time>& in_at,
                       const sc_core::sc_time& end, std::vector<accel::NeighbourEntry>& out,
                       std::vector<sc_core::sc_time>& out_at, sc_core::sc_time& t) = 0;
  // A step's lists, out[i] answering in[i], in index order: the same as balance per request in
  // that order (which is what this does; a model that takes a step's lists otherwise overrides it).
  virtual void balance_batch(const std::vector<BalanceRequest>& in, std::vector<BalanceResponse>& out) {
    out.resize(in.size());
    for (size_t i = 0; i < in.size(); ++i) {
      BalanceResponse& r = out[i];
      r.list.clear();
      r.at.clear();
      r.done = in[i].issue;
      balance(*in[i].list, *in[i].at, in[i].end, r.list, r.at, r.done);
    }
  }
};

}  // namespace arborist::vp::pqr
