#include <algorithm>

#include "arborist/vp/control/control_unit.hpp"

// Arborist's exact mode (VARIANT = ARBORIST_EXACT, docs/accel/lpe.md): FMT*'s expansions in
// FMT*'s global (g, id) order, so FMT*'s path, cost and expansion sequence (the golden twin is
// host/src/fmt.cpp), on the multi-tree hardware. The open set is split over NUM_TREES Tree Units,
// one slab of the space's longest axis each (a node joins its slab's heap when it opens); all
// share one state table. Each tree issues its own heap's top into its own reorder buffer and
// executes it at once (Near, identification, Near(x), min-connect), as FMT* on the LPE does. The
// commit stage takes the global minimum over every tree's open set (heap and buffer): the head of
// that tree's buffer (a tree whose head is not its own minimum is flushed back first), or, when
// the minimum is still in its heap, issues it; then validates and commits it as FMT*'s step,
// each new node pushed into its slab's heap. A choice that differs from the speculation's
// flushes that tree's younger entries.
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;
using TU = TreeUnitIf;
using Rob = lpe::ReorderBufferIf;

uint32_t ControlUnit::search_exact(sc_time& t) {
  const unsigned K = q_.num_trees;
  const auto now = [] { return sc_core::sc_time_stamp(); };
  const auto bus = [this] { return bus_error("a Tree Unit"); };
  const auto heap_full = [this] {
    return error(ErrorCode::CAPACITY_HEAP,
                 "a tree's open set outgrew its heap SRAM and its spill region (HEAP_SPILL_BYTES)");
  };
  // The slabs: K equal parts of the space box's longest axis.
  unsigned axis = 0;
  for (unsigned d = 1; d < q_.dims; ++d)
    if (space_extent_[d] > space_extent_[axis]) axis = d;
  const double lo = space_lo_[axis], extent = space_extent_[axis] > 0 ? space_extent_[axis] : 1.0;
  const auto slab = [&](const float* p) {
    const double f = (double(p[axis]) - lo) / extent * double(K);
    return f <= 0 ? 0u : std::min(K - 1, unsigned(f));
  };
  const uint64_t spill_bytes = q_.heap_spill_addr ? q_.heap_spill_bytes : 0;
  const uint64_t spill_share = spill_bytes / K / 8 * 8;
  for (unsigned u = 0; u < K; ++u) {
    b_.trees[u]->begin_heap(spill_share ? q_.heap_spill_addr + uint64_t(u) * spill_share : 0, spill_share);
    robs_[u]->begin(q_.lookahead);
    lpe_issue_free_[u] = now() + t;
  }
  for (Spec& sp : spec_) sp.pins.clear();  // the cache was emptied for this search
  const auto set_flags = [](NodeSet s) { return NodeState{0.0f, accel::kNoSlot, 0, static_cast<uint32_t>(s)}; };
  float qs[kMaxDims];
  if (!read_point(start_slot_, qs, t)) return bus_error("Point Memory");
  if (b_.trees[0]->write_fields(start_slot_, set_flags(NodeSet::Open), TU::kG | TU::kFlags, t) != TU::Status::Ok ||
      b_.trees[slab(qs)]->push(0.0f, start_slot_, t) != TU::Status::Ok)
    return bus();
  const auto goal_in = [&](unsigned u) {
    const Rob::Occupancy o = rob_occ(u);
    for (uint64_t s = o.head; s < o.tail; ++s)
      if (rob_entry(u, s).z == goal_slot_) return true;
    return false;
  };
  const auto may_issue = [&](unsigned u) {
    const Rob::Occupancy o = rob_occ(u);
    if (b_.trees[u]->empty() || !o.can_issue || goal_in(u)) return false;
    return o.empty() || lpe_pin_room(u);
  };
  sc_time commit_free = now() + t;
  std::vector<unsigned> fresh_slab;  // each new node's slab (its heap)
  int decided = -1;                  // the tree whose head is the global minimum (an issue never moves it)
  unsigned last = K;
  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    if (decided < 0) {
      // ---- the commit stage picks the global minimum of the trees' open sets
      bool any = false;
      for (unsigned u = 0; u < K; ++u) any = any || !lpe_empty(u);
      if (!any) break;  // no path: a result, not an error
      sc_time tl = commit_free - now();
      sync(tl);
      const sc_time base = now();
      // Every tree's head read at once (a buffer without one takes the same cycles).
      sc_time tv = tl;
      for (unsigned u = 0; u < K; ++u) {
        sc_time tu = tl;
        Rob::Entry h;
        robs_[u]->validate(h, tu);
        tv = std::max(tv, tu);
      }
      tl = tv;
      bool ok = true;
      SramHeap::Entry best{};
      for (unsigned u = 0; u < K; ++u) {
        if (lpe_empty(u)) continue;
        const SramHeap::Entry e = lpe_top(u, tl, ok);  // a head out of its tree's order is flushed
        if (decided < 0 || lpe_before(u, e.g, e.slot, best.g, best.slot, tl, ok)) {
          decided = int(u);
          best = e;
        }
      }
      if (!ok) return bus();
      commit_free = base + tl;
      if (rob_occ(unsigned(decided)).empty()) {  // the minimum is still in its heap: issue it now
        lpe_issue_free_[decided] = std::max(lpe_issue_free_[decided], commit_free);
        if (const uint32_t e = lpe_issue(unsigned(decided), false, true)) return e;
      }
      continue;
    }
    const unsigned k = unsigned(decided);
    Rob& rob = *robs_[k];
    const sc_time tc = std::max(rob_entry(k, rob.occupancy().head).ready, commit_free);
    // ---- issues due before the commit (they only move nodes from a heap into its buffer)
    int j = -1;
    for (unsigned u = 0; u < K; ++u)
      if (may_issue(u) && (j < 0 || lpe_issue_free_[u] < lpe_issue_free_[j])) j = int(u);
    if (j >= 0 && lpe_issue_free_[j] <= tc) {
      if (const uint32_t e = lpe_issue(unsigned(j), false, true)) return e;
      continue;
    }
    // ---- commit the head of tree k
    sc_time tl = tc - now();
    sync(tl);
    const sc_time base = now();
    const uint64_t hseq = rob.occupancy().head;
    const Rob::Entry head = rob_entry(k, hseq);
    Spec& sp = spec_of(k, hseq);
    for (unsigned u = 0; u < K; ++u) lpe_exact_in_flight_sum_ += rob_occ(u).empty() ? 0 : 1;
    if (head.z == goal_slot_) {
      for (unsigned u = 0; u < K; ++u) {
        const Rob::Occupancy o = rob_occ(u);
        lpe_goal_squashed_ += o.in_flight() - (u == k ? 1 : 0);
        for (uint64_t s = o.head; s < o.tail; ++s) lpe_unpin(spec_of(u, s));
      }
      if (!rob.commit(hseq)) return rob_error(k, "the goal's commit");
      sum_.found = true;
      t = tl;
      return 0;
    }
    ++expansions_;
    if (last != k && last != K) ++lpe_exact_switches_;
    last = k;
    bool differs = false;
    if (const uint32_t e = lpe_validate(k, sp, false, tl, differs)) return e;
    lpe_unpin(sp);
    // FMT*'s commit: the connected x's New, z closed, the new nodes open in their slabs' heaps.
    TU& tu = *b_.trees[k];
    fresh_.clear();
    fresh_slab.clear();
    for (size_t i = 0; i < nx_; ++i) {
      StepX& x = xs_[i];
      if (!x.edge_free) continue;
      const NodeState st{x.ch.cost, x.ch.parent, 0, static_cast<uint32_t>(NodeSet::New)};
      if (tu.write_fields(x.v->slot, st, TU::kG | TU::kParent | TU::kFlags, x.t) != TU::Status::Ok) return bus();
      fresh_.push_back({x.v->slot, x.ch.cost, x.ch.parent});
      fresh_slab.push_back(slab(x.v->point.data()));
    }
    tl = step_end(tl);
    if (tu.write_fields(head.z, set_flags(NodeSet::Closed), TU::kFlags, tl) != TU::Status::Ok) return bus();
    b_.ncache->release(head.z);  // z's list is never read again
    for (size_t f = 0; f < fresh_.size(); ++f) {
      const Fresh& fr = fresh_[f];
      tl += cfg_.clock.cycles(cfg_.commit_cycles);
      if (tu.write_fields(fr.slot, set_flags(NodeSet::Open), TU::kFlags, tl) != TU::Status::Ok) return bus();
      const TU::Status ps = b_.trees[fresh_slab[f]]->push(fr.g, fr.slot, tl);
      if (ps == TU::Status::HeapFull) return heap_full();
      if (ps != TU::Status::Ok) return bus();
    }
    // The entry's storage back to its slot.
    valid_.swap(sp.valid);
    xs_.swap(sp.xs);
    if (!rob.commit(hseq)) return rob_error(k, "a commit");
    if (differs) {
      ++lpe_c_[k].choice_mismatches;
      if (const uint32_t e = lpe_flush(k, rob.occupancy().head, tl)) return e;
    }
    commit_free = base + tl;
    // A commit may push into any tree's heap: every tree's next issue goes at its end.
    for (unsigned u = 0; u < K; ++u) lpe_issue_free_[u] = std::max(lpe_issue_free_[u], commit_free);
    decided = -1;
    t = tl;
  }
  sc_time end = commit_free;
  for (unsigned u = 0; u < K; ++u) end = std::max(end, lpe_issue_free_[u]);
  t = end - now();
  return 0;
}

}  // namespace arborist::vp
