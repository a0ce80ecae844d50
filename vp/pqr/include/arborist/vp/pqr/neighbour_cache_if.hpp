#pragma once
// The Neighbour Cache's interface: lists by owner slot, streamed in and out with a time per
// entry. Times are the caller's local time. The TLM model is NeighbourCache.
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"

namespace arborist::vp::pqr {

// One owner's probe of a wavefront step: the lookup, and on a hit the list read.
struct ListReadRequest {
  accel::Slot owner;
  sc_core::sc_time issue;
};
struct ListReadResponse {
  bool hit = false;
  std::vector<accel::NeighbourEntry> list;  // a hit: owner's list (a miss: empty)
  std::vector<sc_core::sc_time> at;         // at[i]: when list[i] is out of the ring
  sc_core::sc_time done;                    // the lookup's completion, or the read's after a hit
};

// One list of a wavefront step into the cache: list[i] arrives at at[i] (none before issue).
struct ListWriteRequest {
  accel::Slot owner;
  const std::vector<accel::NeighbourEntry>* list;
  const std::vector<sc_core::sc_time>* at;
  sc_core::sc_time issue;
};
struct ListWriteResponse {
  bool cached = false;                    // false: not cached (a spill, or the cache is off)
  std::vector<sc_core::sc_time> written;  // written[i]: when list[i] is in the ring (passed through if not cached)
  sc_core::sc_time done;
};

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
  // A step's probes, out[i] answering in[i]. Served in index order (the order fixes which lists
  // are resident and the ring's bookings), each from its issue time: the same as lookup and,
  // on a hit, read_list per request in that order.
  virtual void lookup_read_batch(const std::vector<ListReadRequest>& in, std::vector<ListReadResponse>& out) = 0;
  // A step's lists, out[i] answering in[i], written in index order (the order fixes their ring
  // positions and evictions): the same as write_list per request in that order.
  virtual void write_list_batch(const std::vector<ListWriteRequest>& in, std::vector<ListWriteResponse>& out) = 0;
  virtual void release(accel::Slot owner) = 0;  // owner's list is never read again
  // The Look-ahead Planning Engine's pins: a pinned list is never evicted; a write that would
  // overwrite one is not cached (it streams on). False: owner's list is not resident.
  virtual bool pin(accel::Slot owner) = 0;
  virtual void unpin(accel::Slot owner) = 0;
  virtual uint64_t pinned_entries() const = 0;   // entries of the pinned lists
  virtual uint64_t capacity_entries() const = 0;  // the ring's entries (0: the cache is off)
  virtual void invalidate_all() = 0;
};

}  // namespace arborist::vp::pqr
