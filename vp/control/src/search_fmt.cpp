#include "arborist/vp/control/control_unit.hpp"

#include <algorithm>

#include "arborist/vp/pqr/query_identifier.hpp"
#include "arborist/vp/toolbox/collision_detector.hpp"
#include "arborist/vp/toolbox/min_connect.hpp"
#include "arborist/vp/toolbox/tree_unit.hpp"

// FMT* on the shared datapath (the golden twin: host/src/fmt.cpp): one tree on the first Tree
// Unit; each step pops z, finds its unvisited neighbours, connects each to its cheapest open
// neighbour through a collision-free edge, and commits them to the open set.
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;

uint32_t ControlUnit::search_fmt(sc_time& t) {
  TreeUnit& tree = *b_.trees[0];
  const auto bus = [this] { return error(ErrorCode::BUS_ERROR, "an on-chip memory access got an error response"); };
  // State writes carry only the fields they change (byte enables): no read-modify-write.
  // One tree here: a node's flags are its set, owner tree 0.
  const auto set_flags = [](NodeSet s) { return NodeState{0.0f, accel::kNoSlot, 0, static_cast<uint32_t>(s)}; };
  NodeState st = set_flags(NodeSet::Open);
  if (tree.write_fields(start_slot_, st, TreeUnit::kG | TreeUnit::kFlags, t) != TreeUnit::Status::Ok ||
      tree.push(0.0f, start_slot_, t) != TreeUnit::Status::Ok)
    return bus();
  float qz[7], py[7];
  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    if (tree.empty()) break;  // no path: a result, not an error
    t += cfg_.clock.cycles(cfg_.issue_cycles);
    const Slot z = tree.top(t);
    if (z == goal_slot_) {
      sum_.found = true;
      break;
    }
    ++expansions_;
    if (!read_point(z, qz, t)) return bus();
    // z's list streams into the query identifier; z closes for good, so its list is not kept.
    sc_time tq = t;
    if (!near(z, qz, near_z_, near_z_at_, false, t)) return bus();
    valid_.clear();
    if (!b_.qid->identify(near_z_, near_z_at_, int(q_.dims), valid_, tq)) return bus();
    t = std::max(t, tq);
    valid_queries_ += valid_.size();
    // Every valid x proceeds in parallel from when it is identified: its own neighbourhood
    // (cache or TTUs), a min-connect unit, a collision unit; the step ends when the last one has.
    sc_time end = t;
    fresh_.clear();
    for (const auto& v : valid_) {
      sc_time tx = v.at;
      if (!near(v.slot, v.point.data(), near_x_, near_x_at_, true, tx)) return bus();
      const MinConnect::Choice ch = b_.minconn->find(near_x_, v.point.data(), tx);
      if (!ch.ok) return bus();
      if (ch.parent != accel::kNoSlot) {
        if (!read_point(ch.parent, py, tx)) return bus();
        ++collision_checks_;
        if (b_.collision->edge_valid(py, v.point.data(), tx)) {
          st = NodeState{ch.cost, ch.parent, 0, static_cast<uint32_t>(NodeSet::New)};
          if (tree.write_fields(v.slot, st, TreeUnit::kG | TreeUnit::kParent | TreeUnit::kFlags, tx) != TreeUnit::Status::Ok)
            return bus();
          fresh_.push_back({v.slot, ch.cost, ch.parent});
        }
      }
      end = std::max(end, tx);
    }
    t = end;
    // z leaves the open set, the new nodes enter it.
    if (tree.pop(t) != TreeUnit::Status::Ok) return bus();
    if (tree.write_fields(z, set_flags(NodeSet::Closed), TreeUnit::kFlags, t) != TreeUnit::Status::Ok) return bus();
    for (const Fresh& f : fresh_) {
      t += cfg_.clock.cycles(cfg_.commit_cycles);
      if (tree.write_fields(f.slot, set_flags(NodeSet::Open), TreeUnit::kFlags, t) != TreeUnit::Status::Ok) return bus();
      const TreeUnit::Status ps = tree.push(f.g, f.slot, t);
      if (ps == TreeUnit::Status::HeapFull)
        return error(ErrorCode::CAPACITY_HEAP, "the open set outgrew the heap SRAM and its spill region (HEAP_SPILL_BYTES)");
      if (ps != TreeUnit::Status::Ok) return bus();
    }
    sync(t);
  }
  return 0;
}

}  // namespace arborist::vp
