#pragma once
// Point Memory's control interface (its data goes through TLM sockets): the on-chip capacity,
// the query's record size and its spill region in system RAM. The TLM model is PointMemory.
//
// No batch read here: Point Memory is a target shared by every block that reads points, each
// through its own socket with its own issue times, so one initiator's batch would not order the
// memory's requests among them; a step's reads are batched on the blocks that issue them (the
// Query Identifier's identify_batch, Min-Connect's find_batch). This interface is set once per
// query.
#include <cstdint>

namespace arborist::vp {

class PointMemoryIf {
 public:
  virtual ~PointMemoryIf() = default;
  virtual uint64_t capacity() const = 0;
  virtual void set_dims(unsigned dims) = 0;
  virtual void set_spill(uint64_t base, uint64_t bytes) = 0;  // bytes 0: no spill
};

}  // namespace arborist::vp
