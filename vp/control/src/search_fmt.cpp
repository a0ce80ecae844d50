#include "arborist/vp/control/control_unit.hpp"

#include <algorithm>

// FMT* on the shared datapath (the golden twin: host/src/fmt.cpp): one tree on the first Tree
// Unit; each step pops z, finds its unvisited neighbours, connects each to its cheapest open
// neighbour through a collision-free edge, and commits them to the open set. The step runs
// as the control unit's stages: issue (the valid x's), execute (the blocks' batches),
// complete (the last x's time), commit (z closes, the new nodes open).
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;
using TU = TreeUnitIf;

uint32_t ControlUnit::search_fmt(sc_time& t) {
  if (q_.lookahead > 0) return search_lpe(false, t);
  TU& tree = *b_.trees[0];
  const auto tree_error = [this] { return bus_error("the Tree Unit"); };
  // State writes carry only the fields they change (byte enables): no read-modify-write.
  // One tree here: a node's flags are its set, owner tree 0.
  const auto set_flags = [](NodeSet s) { return NodeState{0.0f, accel::kNoSlot, 0, static_cast<uint32_t>(s)}; };
  NodeState st = set_flags(NodeSet::Open);
  if (tree.write_fields(start_slot_, st, TU::kG | TU::kFlags, t) != TU::Status::Ok ||
      tree.push(0.0f, start_slot_, t) != TU::Status::Ok)
    return tree_error();
  float qz[kMaxDims];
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
    // z closes for good: its list is not kept.
    if (const uint32_t e = identify_z(z, qz, false, t)) return e;
    // Issue: every valid x from when it is identified. Execute: Near, min-connect and the
    // collision checks, each block's requests in one batch. Complete: the last x.
    begin_step();
    for (const auto& v : valid_) add_x(v, MinConnectIf::Eligibility{0, false});
    if (const uint32_t e = execute_step(false, false)) return e;
    // Commit: each connected x becomes New (at its own completion), z leaves the open set,
    // the new nodes enter it.
    if (const uint32_t e = commit_fmt_step(tree, z, true, t)) return e;
    sync(t);
  }
  return 0;
}

uint32_t ControlUnit::commit_fmt_step(TreeUnitIf& tree, Slot z, bool pop, sc_time& t) {
  const auto tree_error = [this] { return bus_error("the Tree Unit"); };
  const auto set_flags = [](NodeSet s) { return NodeState{0.0f, accel::kNoSlot, 0, static_cast<uint32_t>(s)}; };
  fresh_.clear();
  for (size_t i = 0; i < nx_; ++i) {
    StepX& x = xs_[i];
    if (!x.edge_free) continue;
    const NodeState st{x.ch.cost, x.ch.parent, 0, static_cast<uint32_t>(NodeSet::New)};
    if (tree.write_fields(x.v->slot, st, TU::kG | TU::kParent | TU::kFlags, x.t) != TU::Status::Ok)
      return tree_error();
    fresh_.push_back({x.v->slot, x.ch.cost, x.ch.parent});
  }
  t = step_end(t);
  if (pop && tree.pop(t) != TU::Status::Ok) return tree_error();
  if (tree.write_fields(z, set_flags(NodeSet::Closed), TU::kFlags, t) != TU::Status::Ok) return tree_error();
  for (const Fresh& f : fresh_) {
    t += cfg_.clock.cycles(cfg_.commit_cycles);
    if (tree.write_fields(f.slot, set_flags(NodeSet::Open), TU::kFlags, t) != TU::Status::Ok) return tree_error();
    const TU::Status ps = tree.push(f.g, f.slot, t);
    if (ps == TU::Status::HeapFull)
      return error(ErrorCode::CAPACITY_HEAP, "the open set outgrew the heap SRAM and its spill region (HEAP_SPILL_BYTES)");
    if (ps != TU::Status::Ok) return tree_error();
  }
  return 0;
}

uint32_t ControlUnit::identify_z(Slot z, float* qz, bool keep, sc_time& t) {
  if (!read_point(z, qz, t)) return bus_error("Point Memory");
  // z's list streams into the query identifier.
  sc_time tq = t;
  if (!near(z, qz, near_z_, near_z_at_, keep, t)) return bus_error("the KD-tree search");
  valid_.clear();
  if (!b_.qid->identify(near_z_, near_z_at_, int(q_.dims), valid_, tq)) return bus_error("the query identifier");
  t = std::max(t, tq);
  valid_queries_ += valid_.size();
  return 0;
}

}  // namespace arborist::vp
