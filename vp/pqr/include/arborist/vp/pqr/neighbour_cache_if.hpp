#pragma once
// The Neighbour Cache's interface: lists by owner slot, streamed in and out with a time per
// entry. Times are the caller's local time. The TLM model is NeighbourCache.
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp::pqr {

class NeighbourCacheIf {
 public:
  virtual ~NeighbourCacheIf() = default;
  virtual bool enabled() const = 0;
  virtual bool lookup(accel::Slot owner, sc_core::sc_time& t) = 0;  // true: owner's list is resident
  // After a hit: the list, at[i] when out[i] is out of the ring.
  virtual void read_list(accel::Slot owner, std::vector<accel::NeighbourEntry>& out,
                         std::vector<sc_core::sc_time>& at, sc_core::sc_time& t) = 0;
  // list[i] arrives at at[i]; written[i] is when it is in the ring. False: not cached (a spill).
  virtual bool write_list(accel::Slot owner, const std::vector<accel::NeighbourEntry>& list,
                          const std::vector<sc_core::sc_time>& at, std::vector<sc_core::sc_time>& written,
                          sc_core::sc_time& t) = 0;
  virtual void release(accel::Slot owner) = 0;  // owner's list is never read again
  virtual void invalidate_all() = 0;
};

}  // namespace arborist::vp::pqr
