#include <algorithm>
#include <limits>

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
using Rob = lpe::ReorderBufferIf;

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

bool ControlUnit::lpe_pin_room(unsigned unit) {
  const uint64_t cap = b_.ncache->capacity_entries();
  if (cap == 0 || b_.ncache->pinned_entries() * 100 < cap * cfg_.lpe.pin_share_pct) return true;
  ++lpe_c_[unit].pin_stalls;
  return false;
}

uint32_t ControlUnit::lpe_issue(unsigned j, bool reverse, bool goal_stops) {
  TreeUnitIf& tree = *b_.trees[j];
  Rob& r = *robs_[j];
  const sc_time now = sc_core::sc_time_stamp();
  // (Another tree's issue time may lie before a synchronisation its commit did not wait for.)
  sc_time tl = lpe_issue_free_[j] > now ? lpe_issue_free_[j] - now : sc_core::SC_ZERO_TIME;
  tl += cfg_.clock.cycles(cfg_.issue_cycles);
  const SramHeap::Entry top = tree.top_entry(tl);
  if (tree.pop(tl) != TU::Status::Ok) return bus_error("a Tree Unit");
  uint64_t seq = 0;
  if (!r.allocate(top.slot, top.g, now + tl, seq)) return rob_error(j, "an issue");
  lpe_issue_free_[j] = now + tl;  // the next issue: after this one's pop
  Spec& sp = spec_of(j, seq);
  sp.nx = 0;
  sp.pins.clear();
  if (goal_stops && top.slot == goal_slot_) return r.mark_ready(seq, now + tl) ? 0 : rob_error(j, "a completion");
  float qz[kMaxDims];
  // z's list is kept: a flushed z is expanded again (and BFMT*'s other tree may expand it).
  if (const uint32_t e = identify_z(top.slot, qz, true, tl)) return e;
  begin_step();
  for (const auto& v : valid_) add_x(v, MinConnectIf::Eligibility{0, false});
  if (const uint32_t e = execute_step(reverse, false, false)) return e;
  if (!r.mark_ready(seq, now + step_end(tl))) return rob_error(j, "a completion");
  // The entry's x's (and their ValidQuery records) move into its slot.
  valid_.swap(sp.valid);
  xs_.swap(sp.xs);
  sp.nx = nx_;
  sp.chosen.resize(nx_);
  for (size_t i = 0; i < nx_; ++i) sp.chosen[i] = sp.xs[i].ch;
  lpe_pin(sp, top.slot);
  return 0;
}

uint32_t ControlUnit::lpe_validate(unsigned k, Spec& sp, bool reverse, sc_time& tl, bool& differs) {
  TreeUnitIf& tree = *b_.trees[k];
  const auto tree_error = [this] { return bus_error("a Tree Unit"); };
  // The x's back from the entry; those an earlier commit connected drop out.
  valid_.swap(sp.valid);
  xs_.swap(sp.xs);
  nx_ = sp.nx;
  {
    std::vector<TU::ReadResponse>& rs = state_rd_resp_;
    state_rd_req_.clear();
    for (size_t i = 0; i < nx_; ++i) state_rd_req_.push_back({xs_[i].v->slot, tl});
    tree.read_state_batch(state_rd_req_, rs);
    size_t n = 0;
    for (size_t i = 0; i < nx_; ++i) {
      if (rs[i].status != TU::Status::Ok) return tree_error();
      if (rs[i].state.set() != NodeSet::Unvisited) {
        ++lpe_dropped_x_;
        continue;
      }
      if (n != i) {
        std::swap(xs_[n], xs_[i]);
        std::swap(sp.chosen[n], sp.chosen[i]);
      }
      xs_[n].t = rs[i].done;
      ++n;
    }
    nx_ = n;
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
    for (size_t m = 0; m < misses_.size(); ++m) {
      if (!near_resp_[m].ok) return bus_error("the KD-tree search");
      StepX& x = xs_[misses_[m]];
      ++lpe_validation_refetches_;
      ++neighbour_queries_;
      x.t = near_resp_[m].done;
      x.near_at.assign(x.near.size(), x.t);
    }
  }
  min_connect_window(0, nx_);
  differs = false;
  for (size_t i = 0; i < nx_; ++i) {
    if (!xs_[i].ch.ok) return bus_error("the min-connect units");
    const MinConnectIf::Choice& a = xs_[i].ch;
    const MinConnectIf::Choice& c = sp.chosen[i];
    if (a.parent != c.parent || !(a.cost == c.cost)) differs = true;
  }
  return check_edges(0, nx_, reverse, false);
}

uint32_t ControlUnit::search_lpe(bool two, sc_time& t) {
  const int K = two ? 2 : 1;
  constexpr int kB = 1;
  TreeUnitIf* const tree[2] = {b_.trees[0], two ? b_.trees[1] : nullptr};
  const uint64_t state_base[2] = {tree[0]->state_base(), two ? tree[1]->state_base() : 0};
  const Slot root[2] = {start_slot_, goal_slot_};
  const auto tree_error = [this] { return bus_error("a Tree Unit"); };
  const auto now = [] { return sc_core::sc_time_stamp(); };
  // The roots, open at cost 0 (BFMT*: each tree in its own table, with half the spill region).
  const uint64_t spill_bytes = q_.heap_spill_addr ? q_.heap_spill_bytes : 0;
  const uint64_t spill_share = spill_bytes / 2 / 8 * 8;
  for (int k = 0; k < K; ++k) {
    if (two) tree[k]->begin_heap(spill_share ? q_.heap_spill_addr + uint64_t(k) * spill_share : 0, spill_share);
    const NodeState st{0.0f, accel::kNoSlot, 0, NodeState::make_flags(NodeSet::Open, uint32_t(k))};
    if (tree[k]->write_fields(root[k], st, TU::kG | TU::kFlags, t) != TU::Status::Ok ||
        tree[k]->push(0.0f, root[k], t) != TU::Status::Ok)
      return tree_error();
  }
  for (int k = 0; k < K; ++k) {
    robs_[k]->begin(q_.lookahead);
    lpe_issue_free_[k] = now() + t;  // absolute: the scheduler's clocks survive synchronisation
  }
  for (Spec& sp : spec_) sp.pins.clear();  // the cache was emptied for this search
  sc_time commit_free = now() + t;
  Meeting mt{std::numeric_limits<float>::infinity(), accel::kNoSlot, 0};
  meet_slot_ = accel::kNoSlot;
  // FMT*: no issue beyond the goal (while it waits in the buffer; a flush hands it back).
  const auto goal_in_flight = [&] {
    if (two) return false;
    const Rob::Occupancy o = rob_occ(0);
    for (uint64_t s = o.head; s < o.tail; ++s)
      if (rob_entry(0, s).z == goal_slot_) return true;
    return false;
  };
  const auto use_table = [&](int k) {
    if (!two) return;
    b_.qid->set_state_base(state_base[k]);
    b_.min_connect->set_state_base(state_base[k]);
  };
  // Whether tree k may issue: its heap has a node, its window room, and (beyond the head) the
  // neighbour cache's pins leave room.
  const auto may_issue = [&](int k) {
    const Rob::Occupancy o = rob_occ(unsigned(k));
    if (tree[k]->empty() || !o.can_issue || goal_in_flight()) return false;
    return o.empty() || lpe_pin_room(unsigned(k));
  };
  int turn = 0;  // the tree whose head commits next (BFMT*: F and B alternate)
  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    Rob& rob = *robs_[turn];
    int j = -1;  // the issue due first
    for (int k = 0; k < K; ++k)
      if (may_issue(k) && (j < 0 || lpe_issue_free_[k] < lpe_issue_free_[j])) j = k;
    const Rob::Occupancy occ = rob.occupancy();
    const bool commit_due = !occ.empty();
    const sc_time tc =
        commit_due ? std::max(rob_entry(unsigned(turn), occ.head).ready, commit_free) : sc_core::SC_ZERO_TIME;
    if (j >= 0 && (!commit_due || lpe_issue_free_[j] <= tc)) {
      // ---- issue and execute on tree j
      use_table(j);
      if (const uint32_t e = lpe_issue(unsigned(j), two && j == kB, !two)) return e;
      continue;
    }
    // The turn's tree has nothing to commit and cannot issue: its open set is empty (FMT*: no
    // path; BFMT*: success iff the trees have met).
    if (!commit_due) break;
    const bool window_full = !tree[turn]->empty() && !occ.can_issue;
    lpe::ScheduleCounters& sc = lpe_c_[unsigned(turn)];
    if (window_full) ++sc.window_full;
    // ---- commit the head of the turn's tree
    sc_time tl = tc - now();
    sync(tl);
    const sc_time base = now();
    Rob::Entry validated;
    rob.validate(validated, tl);  // the head's read (the buffer holds one: commit_due)
    // The sequential loop's checks before an expansion: an exhausted tree, the order check
    // (the head must be its open set's minimum, else the buffer goes back into the heap),
    // BFMT*'s stop rule on both trees' minima.
    if (two && lpe_empty(unsigned(1 - turn))) break;
    bool ok = true;
    const SramHeap::Entry top = lpe_top(unsigned(turn), tl, ok);
    if (!ok) return tree_error();
    if (rob.occupancy().empty()) {  // flushed: issue restarts from the heap
      commit_free = base + tl;
      lpe_issue_free_[turn] = std::max(lpe_issue_free_[turn], commit_free);
      continue;
    }
    if (two && mt.slot != accel::kNoSlot) {
      const SramHeap::Entry other = lpe_top(unsigned(1 - turn), tl, ok);
      if (!ok) return tree_error();
      if (!(top.g + other.g < mt.best)) break;  // the bidirectional Dijkstra stop rule
    }
    const Rob::Occupancy ho = rob.occupancy();
    const uint64_t hseq = ho.head;
    const Rob::Entry head = rob_entry(unsigned(turn), hseq);
    Spec& sp = spec_of(unsigned(turn), hseq);
    if (!two && head.z == goal_slot_) {
      lpe_goal_squashed_ += ho.tail - hseq - 1;
      for (uint64_t s = hseq; s < ho.tail; ++s) lpe_unpin(spec_of(0, s));
      // The younger entries are dropped, not handed back: the search ends here.
      const Rob::HandBack drop = [](const Rob::Entry&, sc_time&) { return true; };
      sc_time tf = sc_core::SC_ZERO_TIME;
      if (!rob.flush(hseq + 1, drop, tf).ok || !rob.commit(hseq)) return rob_error(0, "the goal's commit");
      sum_.found = true;
      t = tl;
      return 0;
    }
    ++expansions_;
    use_table(turn);
    bool differs = false;
    if (const uint32_t e = lpe_validate(unsigned(turn), sp, two && turn == kB, tl, differs)) return e;
    lpe_unpin(sp);
    // The sequential step's commit: the connected x's New, z closed, the new nodes open (BFMT*:
    // each a meeting when the other tree has it).
    if (two) {
      if (const uint32_t e = commit_bfmt_step(turn, head.z, false, mt, tl)) return e;
    } else {
      if (const uint32_t e = commit_fmt_step(*tree[0], head.z, false, tl)) return e;
      b_.ncache->release(head.z);  // z's list is never read again
    }
    // The entry's storage back to its slot.
    valid_.swap(sp.valid);
    xs_.swap(sp.xs);
    if (!rob.commit(hseq)) return rob_error(unsigned(turn), "a commit");
    if (differs) {
      ++sc.choice_mismatches;
      if (const uint32_t e = lpe_flush(unsigned(turn), rob.occupancy().head, tl)) return e;
    }
    commit_free = base + tl;
    // The tree's next issue goes at the commit's end: every issue due before the commit's start
    // ran before it, and a later one waits for the heap the commit pushes into.
    if (window_full && lpe_issue_free_[turn] < commit_free)
      sc.window_full_cycles += cfg_.clock.cycles_between(lpe_issue_free_[turn], commit_free);
    lpe_issue_free_[turn] = std::max(lpe_issue_free_[turn], commit_free);
    t = tl;
    if (two) turn = 1 - turn;  // the swap strategy: the trees alternate every expansion
  }
  if (two) {
    meet_slot_ = mt.slot;
    sum_.found = mt.slot != accel::kNoSlot;
  }
  sc_time end = commit_free;
  for (int k = 0; k < K; ++k) end = std::max(end, lpe_issue_free_[k]);
  t = end - now();
  return 0;
}

}  // namespace arborist::vp
