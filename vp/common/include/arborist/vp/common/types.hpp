#pragma once
// The ground floor (vp/common): data formats shared by the accelerator's blocks: what a neighbour-cache entry and a node
// state entry are, and how the accelerator's clock turns cycles into time. Everything the
// blocks exchange is in the datapath's number format: float32 coordinates, edge costs and
// costs-to-come (docs/accelerator.md, "Number formats").
#include <cstdint>

#include <systemc>

namespace arborist::vp::accel {

// A node is named inside the chip by its slot: its position in Point Memory after the KD-tree
// constructor has put the points in bucket order. The node's id (0 start, 1..N samples, N+1
// goal: the golden planners' numbering) is kept in its state entry and in the KD index memory.
using Slot = uint32_t;
constexpr Slot kNoSlot = 0xFFFFFFFFu;

// One entry of a neighbour list, as the KD-tree's bucket units produce it and the neighbour
// cache stores it (8 bytes): the neighbour's slot and the edge cost sqrt(dist2) in float32.
struct NeighbourEntry {
  Slot slot;
  float cost;
};
static_assert(sizeof(NeighbourEntry) == 8, "neighbour cache entries are 8 bytes");

// The FMT* sets of a node (bits 1:0 of NodeState::flags).
enum class NodeSet : uint32_t { Unvisited = 0, New = 1, Open = 2, Closed = 3 };

// One entry of the node state table (16 bytes at byte slot * 16 of the state memory).
struct NodeState {
  float g;          // cost-to-come (float32; +inf while unvisited)
  Slot parent;      // parent's slot (kNoSlot: none)
  uint32_t id;      // the node's id (golden numbering): ties break to the lower id
  uint32_t flags;   // bits 1:0 NodeSet; bits 31:8 the owning tree's id (its creation order in the query)
  NodeSet set() const { return static_cast<NodeSet>(flags & 3u); }
  uint32_t tree() const { return flags >> kTreeShift; }
  static constexpr unsigned kTreeShift = 8;
  static constexpr uint32_t kMaxTreeId = (1u << (32 - kTreeShift)) - 1;
  static constexpr uint32_t make_flags(NodeSet s, uint32_t tree) { return static_cast<uint32_t>(s) | tree << kTreeShift; }
};
static_assert(sizeof(NodeState) == 16, "node state entries are 16 bytes");
constexpr uint32_t kNodeStateBytes = sizeof(NodeState);

// The accelerator's clock: cycles to time and back, on its own period.
struct Clock {
  sc_core::sc_time period{2, sc_core::SC_NS};  // 500 MHz
  sc_core::sc_time cycles(uint64_t n) const { return period * static_cast<double>(n); }
  // Whole cycles from 0 to t, rounded up (the edge an event is seen at).
  uint64_t cycle_of(const sc_core::sc_time& t) const {
    const uint64_t p = period.value(), v = t.value();
    return v / p + (v % p != 0);
  }
  // The absolute time of the first clock edge at or after t.
  sc_core::sc_time edge(const sc_core::sc_time& t) const { return sc_core::sc_time::from_value(cycle_of(t) * period.value()); }
  // The local time (offset from sc_time_stamp()) of the first clock edge at or after local time t.
  sc_core::sc_time edge_offset(const sc_core::sc_time& t) const {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    return edge(now + t) - now;
  }
  // Whole cycles between two local times (b >= a), rounded up.
  uint64_t cycles_between(const sc_core::sc_time& a, const sc_core::sc_time& b) const {
    if (b <= a) return 0;
    const uint64_t p = period.value(), d = (b - a).value();
    return d / p + (d % p != 0);
  }
};

}  // namespace arborist::vp::accel
