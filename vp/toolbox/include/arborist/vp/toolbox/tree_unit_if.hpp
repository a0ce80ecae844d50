#pragma once
// A Tree Unit's interface: its tree's open-set heap and its node state table. Times are the
// caller's local time. The TLM model is TreeUnit.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/toolbox/sram_heap.hpp"

namespace arborist::vp::toolbox {

class TreeUnitIf {
 public:
  enum class Status { Ok, HeapFull, BusError };
  enum Field : unsigned { kG = 1, kParent = 2, kId = 4, kFlags = 8 };  // write_fields' byte enables
  struct ReadRequest {
    accel::Slot slot;
    sc_core::sc_time issue;
  };
  struct ReadResponse {
    accel::NodeState state{};
    Status status = Status::Ok;
    sc_core::sc_time done;
  };

  virtual ~TreeUnitIf() = default;
  virtual void set_state_base(uint64_t base) = 0;
  virtual uint64_t state_base() const = 0;
  // A query over n nodes: an empty heap with its spill region, every state entry Unvisited.
  virtual Status begin(uint32_t n, uint64_t spill_base, uint64_t spill_bytes, sc_core::sc_time& t) = 0;
  virtual void begin_heap(uint64_t spill_base, uint64_t spill_bytes) = 0;  // the heap only
  virtual bool empty() const = 0;
  virtual uint32_t size() const = 0;  // open nodes (heap and spill)
  virtual accel::Slot top(sc_core::sc_time& t) = 0;
  virtual SramHeap::Entry top_entry(sc_core::sc_time& t) = 0;
  virtual Status scan(std::vector<SramHeap::Entry>& out, sc_core::sc_time& t) = 0;
  virtual Status push(float g, accel::Slot s, sc_core::sc_time& t) = 0;
  virtual Status pop(sc_core::sc_time& t) = 0;
  virtual Status read_state(accel::Slot s, accel::NodeState& st, sc_core::sc_time& t) = 0;
  virtual void read_state_batch(const std::vector<ReadRequest>& in, std::vector<ReadResponse>& out) = 0;
  virtual Status write_fields(accel::Slot s, const accel::NodeState& st, unsigned fields, sc_core::sc_time& t) = 0;
};

}  // namespace arborist::vp::toolbox
