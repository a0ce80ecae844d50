#include <algorithm>
#include <limits>

#include "arborist/vp/control/control_unit.hpp"

// BFMT* (the swap variant) on the shared datapath; the golden twin is host/src/bfmt.cpp with
// the expansion of host/include/arborist/host/fmt_tree.hpp, and this file follows it step for
// step:
//  - Two trees: F from the start on Tree Unit 0, B from the goal on Tree Unit 1. Each has its
//    own node state table (g, parent, set per node): F's at 0 in the state memory, B's right
//    after it (nodes * 16); the build initialises both. Each unit holds its tree's heap, and
//    the heap spill region is halved between them.
//  - Stop, checked before each expansion: either heap empty; or a meeting exists and
//    top(F).g + top(B).g >= gF(m) + gB(m) (float32), the two tops from the Tree Units.
//  - One expansion of the current tree (F first, then alternating) is one FMT* step: the query
//    identifier and the min-connect units read that tree's table (their state base is set to
//    it), so "unvisited" and "open" are that tree's; Near() and the neighbour cache serve both
//    trees alike (a neighbourhood is the roadmap's, not a tree's). The collision check runs in
//    the direction the path runs: y -> x in F, x -> y in B. The step runs as FMT*'s stages.
//  - Commit: z closes, each new node opens and is pushed on its tree's heap, and its entry in
//    the other tree's table is read: reached there (open or closed), it is a meeting of cost
//    gF + gB; the best meeting has the lowest cost, ties to the lower id.
//  - The result (writeback): start .. m along F's parents, then m .. goal along B's parents;
//    the cost is the sum of the path's edges in float32 in path order, as the golden's.
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;

uint32_t ControlUnit::search_bfmt(sc_time& t) {
  if (q_.lookahead > 0) return search_lpe(true, t);
  constexpr int kF = 0, kB = 1;
  TreeUnitIf* const tree[2] = {b_.trees[0], b_.trees[1]};
  const uint64_t state_base[2] = {tree[kF]->state_base(), tree[kB]->state_base()};
  const Slot root[2] = {start_slot_, goal_slot_};
  const auto bus = [this] { return bus_error("a Tree Unit"); };
  const auto flags = [](NodeSet s, int k) { return NodeState::make_flags(s, uint32_t(k)); };
  const uint64_t spill_bytes = q_.heap_spill_addr ? q_.heap_spill_bytes : 0;
  const uint64_t spill_share = spill_bytes / 2 / 8 * 8;
  for (int k : {kF, kB}) {
    tree[k]->begin_heap(spill_share ? q_.heap_spill_addr + uint64_t(k) * spill_share : 0, spill_share);
    const NodeState st{0.0f, accel::kNoSlot, 0, flags(NodeSet::Open, k)};
    if (tree[k]->write_fields(root[k], st, TreeUnitIf::kG | TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok ||
        tree[k]->push(0.0f, root[k], t) != TreeUnitIf::Status::Ok)
      return bus();
  }
  float best = std::numeric_limits<float>::infinity();
  Slot meet = accel::kNoSlot;
  uint32_t meet_id = 0;
  meet_slot_ = accel::kNoSlot;
  float qz[kMaxDims];
  int k = kF;
  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    // An exhausted tree can grow no further: success iff the trees have met.
    if (tree[kF]->empty() || tree[kB]->empty()) break;
    t += cfg_.clock.cycles(cfg_.issue_cycles);
    SramHeap::Entry top[2];
    top[k] = tree[k]->top_entry(t);
    if (meet != accel::kNoSlot) {
      top[1 - k] = tree[1 - k]->top_entry(t);
      if (!(top[kF].g + top[kB].g < best)) break;  // the bidirectional Dijkstra stop rule
    }
    const Slot z = top[k].slot;
    ++expansions_;
    b_.qid->set_state_base(state_base[k]);
    b_.min_connect->set_state_base(state_base[k]);
    // The other tree may still expand z: its list is kept.
    if (const uint32_t e = identify_z(z, qz, true, t)) return e;
    // Issue, execute, complete as in FMT*; B's edges run x -> y.
    begin_step();
    for (const auto& v : valid_) add_x(v, MinConnectIf::Eligibility{0, false});
    if (const uint32_t e = execute_step(k == kB, false)) return e;
    Meeting mt{best, meet, meet_id};
    if (const uint32_t e = commit_bfmt_step(k, z, true, mt, t)) return e;
    best = mt.best;
    meet = mt.slot;
    meet_id = mt.id;
    k = 1 - k;  // the swap strategy: the trees alternate every expansion
    sync(t);
  }
  meet_slot_ = meet;
  sum_.found = meet != accel::kNoSlot;
  return 0;
}

uint32_t ControlUnit::commit_bfmt_step(int k, Slot z, bool pop, Meeting& mt, sc_time& t) {
  TreeUnitIf* const tree[2] = {b_.trees[0], b_.trees[1]};
  TreeUnitIf& u = *tree[k];
  const auto bus = [this] { return bus_error("a Tree Unit"); };
  const auto flags = [](NodeSet s, int kk) { return NodeState::make_flags(s, uint32_t(kk)); };
  NodeState st{};
  fresh_.clear();
  for (size_t i = 0; i < nx_; ++i) {
    StepX& x = xs_[i];
    if (!x.edge_free) continue;
    st = NodeState{x.ch.cost, x.ch.parent, 0, flags(NodeSet::New, k)};
    const unsigned fields = TreeUnitIf::kG | TreeUnitIf::kParent | TreeUnitIf::kFlags;
    if (u.write_fields(x.v->slot, st, fields, x.t) != TreeUnitIf::Status::Ok) return bus();
    fresh_.push_back({x.v->slot, x.ch.cost, x.ch.parent});
  }
  t = step_end(t);
  // z leaves the open set, the new nodes enter it; each is a meeting if the other tree has it.
  if (pop && u.pop(t) != TreeUnitIf::Status::Ok) return bus();
  st = NodeState{0.0f, accel::kNoSlot, 0, flags(NodeSet::Closed, k)};
  if (u.write_fields(z, st, TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok) return bus();
  for (const Fresh& f : fresh_) {
    t += cfg_.clock.cycles(cfg_.commit_cycles);
    st = NodeState{0.0f, accel::kNoSlot, 0, flags(NodeSet::Open, k)};
    if (u.write_fields(f.slot, st, TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok) return bus();
    const TreeUnitIf::Status ps = u.push(f.g, f.slot, t);
    if (ps == TreeUnitIf::Status::HeapFull)
      return error(ErrorCode::CAPACITY_HEAP,
                   "a tree's open set outgrew its heap SRAM and its spill region (HEAP_SPILL_BYTES)");
    if (ps != TreeUnitIf::Status::Ok) return bus();
    if (tree[1 - k]->read_state(f.slot, st, t) != TreeUnitIf::Status::Ok) return bus();
    if (st.set() == NodeSet::Unvisited) continue;
    const float c = k == 0 ? f.g + st.g : st.g + f.g;  // gF(m) + gB(m)
    if (c < mt.best || (c == mt.best && mt.slot != accel::kNoSlot && st.id < mt.id)) {
      mt.best = c;
      mt.slot = f.slot;
      mt.id = st.id;
    }
  }
  return 0;
}

}  // namespace arborist::vp
