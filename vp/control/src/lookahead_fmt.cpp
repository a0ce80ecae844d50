#include <algorithm>

#include "arborist/vp/control/control_unit.hpp"

// FMT* on the Look-ahead Planning Engine (docs/accel/lpe.md; the golden twin is still
// host/src/fmt.cpp: the commits are its steps, in its order). The first Tree Unit's reorder
// buffer holds up to L + 1 wavefront nodes: the head and L issued ahead of its commit.
//   issue     the heap's top z is popped into the tail entry; its Near(z), the query
//             identifier, Near(x) of each valid x and min-connect run at once, through the
//             same blocks and batches as a sequential step (the lists enter the neighbour
//             cache), reading the state table as the commits before the issue left it;
//   complete  the entry is READY when its last x's choice is;
//   commit    the head, once READY and the previous commit is done: the order check (z must
//             still come first in the open set's (g, id) order: before the heap's top and
//             every younger entry), the x's states read again (an x an earlier commit
//             connected drops out), Eq. 1 recomputed by the min-connect units over each x's
//             list read back from the neighbour cache, the collision checks of the chosen
//             edges, and the state writes and heap pushes of a sequential step.
//   mismatch  the head out of order: it and every younger entry are flushed and their z's
//             pushed back; a choice that differs from the speculation's: the head commits
//             what the validation computed and the younger entries are flushed.
// A scheduler orders the stages in simulated time: an issue due at or before the head's
// commit runs first (its reads never see that commit, which is in its future); an issue due
// later waits for the commit's end (the heap and the state table are the commit's until then).
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;
using TU = TreeUnitIf;
using Rob = lpe::ReorderBuffer;

// Shared by both policies: an entry's lists stay in the neighbour cache until it commits.
void ControlUnit::lpe_pin(Spec& sp, Slot z) {
  sp.pins.clear();
  if (b_.ncache->pin(z)) sp.pins.push_back(z);
  for (size_t i = 0; i < sp.nx; ++i)
    if (b_.ncache->pin(sp.xs[i].v->slot)) sp.pins.push_back(sp.xs[i].v->slot);
}

void ControlUnit::lpe_unpin(Spec& sp) {
  for (const Slot s : sp.pins) b_.ncache->unpin(s);
  sp.pins.clear();
}

bool ControlUnit::lpe_pin_room(lpe::ReorderBuffer& rob) {
  const uint64_t cap = b_.ncache->capacity_entries();
  if (cap == 0 || b_.ncache->pinned_entries() * 100 < cap * cfg_.lpe.pin_share_pct) return true;
  ++rob.counters().pin_stalls;
  return false;
}

uint32_t ControlUnit::search_fmt_lpe(sc_time& t) {
  TU& tree = *b_.trees[0];
  Rob& rob = robs_[0];
  rob.begin(q_.lookahead);
  for (Spec& sp : spec_) sp.pins.clear();  // the cache was emptied for this search
  const auto tree_error = [this] { return bus_error("the Tree Unit"); };
  const auto set_flags = [](NodeSet s) { return NodeState{0.0f, accel::kNoSlot, 0, static_cast<uint32_t>(s)}; };
  const auto now = [] { return sc_core::sc_time_stamp(); };
  NodeState st = set_flags(NodeSet::Open);
  if (tree.write_fields(start_slot_, st, TU::kG | TU::kFlags, t) != TU::Status::Ok ||
      tree.push(0.0f, start_slot_, t) != TU::Status::Ok)
    return tree_error();
  // Absolute times: the scheduler's clocks survive the thread's synchronisations.
  sc_time issue_free = now() + t, commit_free = issue_free;
  bool goal_in_flight = false;
  float qz[kMaxDims];
  // (g, id) order of two wavefront nodes; ids are read (timed) only on a tie of g.
  const auto before = [&](float ga, Slot a, float gb, Slot b, sc_time& tl, bool& ok) {
    if (ga != gb) return ga < gb;
    NodeState sa{}, sb{};
    ok = ok && tree.read_state(a, sa, tl) == TU::Status::Ok && tree.read_state(b, sb, tl) == TU::Status::Ok;
    return sa.id < sb.id;
  };
  // Flushed entries from `seq` to the tail: their z's back into the heap.
  const auto flush = [&](uint64_t seq, sc_time& tl) -> uint32_t {
    for (uint64_t s = seq; s < rob.tail_seq(); ++s) {
      const Rob::Entry& e = rob.at(s);
      tl += cfg_.clock.cycles(cfg_.lpe.flush_cycles);
      if (e.z == goal_slot_) goal_in_flight = false;
      lpe_unpin(spec_of(0, s));
      const TU::Status ps = tree.push(e.g, e.z, tl);
      if (ps == TU::Status::HeapFull)
        return error(ErrorCode::CAPACITY_HEAP, "the open set outgrew the heap SRAM and its spill region (HEAP_SPILL_BYTES)");
      if (ps != TU::Status::Ok) return tree_error();
    }
    rob.flush_from(seq);
    return 0;
  };

  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    const bool can_issue = !goal_in_flight && !tree.empty() && rob.can_issue() && lpe_pin_room(rob);
    const bool commit_due = !rob.empty();
    const sc_time tc = commit_due ? std::max(rob.head().ready, commit_free) : sc_core::SC_ZERO_TIME;
    if (!commit_due && !can_issue) break;  // no path: a result, not an error
    if (can_issue && (!commit_due || issue_free <= tc)) {
      // ---- issue and execute
      sc_time tl = issue_free - now();
      tl += cfg_.clock.cycles(cfg_.issue_cycles);
      const SramHeap::Entry top = tree.top_entry(tl);
      if (tree.pop(tl) != TU::Status::Ok) return tree_error();
      const uint64_t seq = rob.tail_seq();
      rob.allocate(top.slot, top.g, now() + tl);
      issue_free = now() + tl;  // the next issue: after this one's pop
      Spec& sp = spec_of(0, seq);
      sp.nx = 0;
      if (top.slot == goal_slot_) {
        goal_in_flight = true;
        rob.mark_ready(seq, now() + tl);
        continue;
      }
      // z's list is kept: a flushed z is expanded again.
      if (const uint32_t e = identify_z(top.slot, qz, true, tl)) return e;
      begin_step();
      for (const auto& v : valid_) add_x(v, MinConnectIf::Eligibility{0, false});
      defer_edges_ = true;
      const uint32_t e = execute_step(false, false);
      defer_edges_ = false;
      if (e) return e;
      rob.mark_ready(seq, now() + step_end(tl));
      // The entry's x's (and their ValidQuery records) move into its slot.
      valid_.swap(sp.valid);
      xs_.swap(sp.xs);
      sp.nx = nx_;
      sp.chosen.resize(nx_);
      for (size_t i = 0; i < nx_; ++i) sp.chosen[i] = sp.xs[i].ch;
      lpe_pin(sp, top.slot);
      continue;
    }
    const bool window_full = !goal_in_flight && !tree.empty() && !rob.can_issue();
    if (window_full) ++rob.counters().window_full;
    // ---- commit the head
    sc_time tl = tc - now();
    sync(tl);
    const sc_time base = now();
    const uint64_t hseq = rob.head_seq();
    const Rob::Entry head = rob.head();
    Spec& sp = spec_of(0, hseq);
    tl += cfg_.clock.cycles(cfg_.lpe.validate_cycles);
    bool ok = true, in_order = true;
    if (!tree.empty()) {
      const SramHeap::Entry top = tree.top_entry(tl);
      if (before(top.g, top.slot, head.g, head.z, tl, ok)) in_order = false;
    }
    for (uint64_t s = hseq + 1; in_order && s < rob.tail_seq(); ++s)
      if (before(rob.at(s).g, rob.at(s).z, head.g, head.z, tl, ok)) in_order = false;
    if (!ok) return tree_error();
    if (!in_order) {
      ++rob.counters().order_mismatches;
      if (const uint32_t e = flush(hseq, tl)) return e;
      commit_free = base + tl;
      issue_free = std::max(issue_free, commit_free);
      continue;
    }
    if (head.z == goal_slot_) {
      lpe_goal_squashed_ += rob.tail_seq() - hseq - 1;
      for (uint64_t s = hseq; s < rob.tail_seq(); ++s) lpe_unpin(spec_of(0, s));
      rob.flush_from(hseq + 1);
      rob.retire();
      sum_.found = true;
      t = tl;
      return 0;
    }
    ++expansions_;
    // The x's back from the entry; those an earlier commit connected drop out.
    valid_.swap(sp.valid);
    xs_.swap(sp.xs);
    nx_ = sp.nx;
    {
      std::vector<TU::ReadRequest> rq;
      std::vector<TU::ReadResponse> rs;
      rq.reserve(nx_);
      for (size_t i = 0; i < nx_; ++i) rq.push_back({xs_[i].v->slot, tl});
      tree.read_state_batch(rq, rs);
      size_t k = 0;
      for (size_t i = 0; i < nx_; ++i) {
        if (rs[i].status != TU::Status::Ok) return tree_error();
        if (rs[i].state.set() != NodeSet::Unvisited) {
          ++lpe_dropped_x_;
          continue;
        }
        if (k != i) {
          std::swap(xs_[k], xs_[i]);
          std::swap(sp.chosen[k], sp.chosen[i]);
        }
        xs_[k].t = rs[i].done;
        ++k;
      }
      nx_ = k;
    }
    lpe_validated_x_ += nx_;
    // Eq. 1 again: each list read back from the neighbour cache (a list evicted since the issue
    // is searched again), then the min-connect units on the current state table.
    cache_rd_req_.clear();
    for (size_t i = 0; i < nx_; ++i) cache_rd_req_.push_back({xs_[i].v->slot, xs_[i].t});
    b_.ncache->lookup_read_batch(cache_rd_req_, cache_rd_resp_);
    near_req_.clear();
    misses_.clear();
    for (size_t i = 0; i < nx_; ++i) {
      pqr::ListReadResponse& c = cache_rd_resp_[i];
      xs_[i].t = c.done;
      if (c.hit) {
        xs_[i].near_at.swap(c.at);
        continue;
      }
      near_req_.push_back({xs_[i].v->point.data(), xs_[i].v->slot, xs_[i].t});
      misses_.push_back(uint32_t(i));
    }
    if (!near_req_.empty()) {
      b_.kd->radius_search_batch(near_req_, near_resp_);
      for (size_t k = 0; k < misses_.size(); ++k) {
        if (!near_resp_[k].ok) return bus_error("the KD-tree search");
        StepX& x = xs_[misses_[k]];
        ++lpe_validation_refetches_;
        ++neighbour_queries_;
        x.t = near_resp_[k].done;
        x.near_at.assign(x.near.size(), x.t);
      }
    }
    min_connect_window(0, nx_);
    bool differs = false;
    for (size_t i = 0; i < nx_; ++i) {
      if (!xs_[i].ch.ok) return bus_error("the min-connect units");
      const MinConnectIf::Choice& a = xs_[i].ch;
      const MinConnectIf::Choice& s = sp.chosen[i];
      if (a.parent != s.parent || !(a.cost == s.cost)) differs = true;
    }
    if (const uint32_t e = check_edges(0, nx_, false, false)) return e;
    lpe_unpin(sp);
    // The sequential step's commit: the connected x's New, z closed, the new nodes open.
    if (const uint32_t e = commit_fmt_step(tree, head.z, false, tl)) return e;
    b_.ncache->release(head.z);  // z's list is never read again
    // The entry's storage back to its slot.
    valid_.swap(sp.valid);
    xs_.swap(sp.xs);
    rob.retire();
    if (differs) {
      ++rob.counters().choice_mismatches;
      if (const uint32_t e = flush(hseq + 1, tl)) return e;
    }
    commit_free = base + tl;
    // An issue due during the commit, or one it blocked (a full window, an empty heap, the
    // goal in flight), goes at its end.
    if (!can_issue || issue_free > tc) {
      if (window_full && issue_free < commit_free)
        rob.counters().window_full_cycles += cfg_.clock.cycles_between(issue_free, commit_free);
      issue_free = std::max(issue_free, commit_free);
    }
    t = tl;
  }
  t = std::max(issue_free, commit_free) - now();
  return 0;
}

}  // namespace arborist::vp
