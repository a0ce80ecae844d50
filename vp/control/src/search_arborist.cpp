#include <algorithm>
#include <limits>

#include "arborist/vp/control/control_unit.hpp"

// Arborist (the paper's Algorithm 1) on the shared datapath; the golden twin is
// host/src/arborist.cpp, and this file follows it step for step. The Arborist Manager takes
// the decisions on its state table (reactivation, selection, goal detection, waking a tree,
// the cross-tree check against g(goal), hibernation, split grants and migrations), reading
// and writing the trees through the Tree Units; this policy runs the stages around them. Each round:
//  1. the Manager reactivates hibernating trees whose wavefront cost fell below their
//     overrider's, and selects the top of every active tree (lazy deletion of stale tops);
//  2. once the goal has been a top, the Manager's cross-tree check prunes every tree whose
//     wavefront cannot beat g(goal) (g + the l2 heuristic, over a scan of its heap);
//  3. each top z expands with its own local time from the round's start: Near(z), the query
//     identifier's PropagatingPoints(z), Near(x), the min-connect units (the tree's own open
//     nodes, or every tree's), the collision units; a valid edge is a claim. Nothing is written
//     while the round expands, so every tree reads the same state table. The round runs as
//     the control unit's stages: Near(z) for every top, the identifications in one batch,
//     then every x of every tree through one execute stage (the blocks' batches);
//  4. the z's close, the Commit Arbiter keeps the minimum claim per node, and each winner that
//     improves g(x) is written and pushed on its tree's heap; a victim tree still active
//     hibernates (the Manager arbitrates);
//  5. each expanded tree may split (the Split Detector on the front the Manager reads) while
//     fewer than NUM_TREES trees live; the Manager grants a new tree and migrates the nodes
//     beyond the cut into it (state rewrites, heap pushes, the Split Detector's tracking).
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;
using toolbox::ArboristManagerIf;
using toolbox::ManagerFault;
using toolbox::ManagerSplit;

uint32_t ControlUnit::search_arborist(sc_time& t) {
  ArboristManagerIf& m = *b_.manager;
  auto& c = m.counters();
  const auto bus = [this] { return bus_error("a Tree Unit (or the Split Detector's tracking)"); };
  const auto heap_full = [this] {
    return error(ErrorCode::CAPACITY_HEAP,
                 "a tree's open set outgrew its heap SRAM and its spill region (HEAP_SPILL_BYTES)");
  };
  const uint32_t trees_max = q_.num_trees;
  const uint64_t spill_bytes = q_.heap_spill_addr ? q_.heap_spill_bytes : 0;
  // The heap spill region is shared out evenly between the trees a query may run at once.
  const uint64_t spill_share = spill_bytes / trees_max / 8 * 8;
  const auto unit_of = [&](uint32_t tree) -> TreeUnitIf& { return *b_.trees[m.tree(tree).unit]; };
  // The Manager's reads and writes: the Tree Units' heaps and state tables, Point Memory.
  struct Ports : toolbox::ManagerReadIf, toolbox::ManagerWriteIf {
    ControlUnit& cu;
    const uint64_t spill_share;
    Ports(ControlUnit& c, uint64_t share) : cu(c), spill_share(share) {}
    // With the LPE a tree's open set is its heap and its reorder buffer (lookahead_arborist.cpp).
    bool lpe() const { return cu.q_.lookahead > 0; }
    bool heap_empty(int unit) const override {
      return lpe() ? cu.lpe_empty(unsigned(unit)) : cu.b_.trees[unit]->empty();
    }
    SramHeap::Entry heap_top(int unit, sc_time& t) override {
      if (!lpe()) return cu.b_.trees[unit]->top_entry(t);
      bool ok = true;
      const SramHeap::Entry e = cu.lpe_top(unsigned(unit), t, ok);
      if (!ok) faults = true;
      return e;
    }
    bool heap_pop(int unit, sc_time& t) override {
      return lpe() ? cu.lpe_pop(unsigned(unit), t) : cu.b_.trees[unit]->pop(t) == TreeUnitIf::Status::Ok;
    }
    bool heap_scan(int unit, std::vector<SramHeap::Entry>& out, sc_time& t) override {
      return lpe() ? cu.lpe_scan(unsigned(unit), out, t) : cu.b_.trees[unit]->scan(out, t) == TreeUnitIf::Status::Ok;
    }
    bool faults = false;  // a flush or an id read behind heap_top failed
    bool read_state(int unit, Slot s, NodeState& st, sc_time& t) override {
      return cu.b_.trees[unit]->read_state(s, st, t) == TreeUnitIf::Status::Ok;
    }
    bool read_point(Slot s, float* p, sc_time& t) override { return cu.read_point(s, p, t); }
    bool write_flags(int unit, Slot s, uint32_t flags, sc_time& t) override {
      const NodeState st{0.0f, accel::kNoSlot, 0, flags};
      return cu.b_.trees[unit]->write_fields(s, st, TreeUnitIf::kFlags, t) == TreeUnitIf::Status::Ok;
    }
    void heap_begin(int unit) override {
      const uint64_t base = spill_share ? cu.q_.heap_spill_addr + uint64_t(unit) * spill_share : 0;
      cu.b_.trees[unit]->begin_heap(base, spill_share);
      cu.lpe_reset(unsigned(unit));
    }
    Push heap_push(int unit, float g, Slot s, sc_time& t) override {
      const TreeUnitIf::Status ps = cu.b_.trees[unit]->push(g, s, t);
      return ps == TreeUnitIf::Status::Ok         ? Push::Ok
             : ps == TreeUnitIf::Status::HeapFull ? Push::HeapFull
                                                  : Push::Error;
    }
  } ports(*this, spill_share);
  toolbox::ManagerQuery mq;
  mq.units = static_cast<unsigned>(b_.trees.size());
  mq.max_trees = trees_max;
  mq.goal = goal_slot_;
  mq.heuristic = q_.heuristic;
  mq.metric = metric_;
  mq.goal_point = q_.goal;
  mq.reads = &ports;
  mq.writes = &ports;
  // Histogram mode: the Split Detector keeps each unit's wavefront histogram as nodes enter
  // and leave ({owner t, open} is exactly the golden's valid front), so an attempt scans no heap.
  const bool tracking = q_.split_histogram;
  mq.tracker = tracking ? b_.split : nullptr;
  m.begin(mq);
  for (lpe::ReorderBufferIf* r : robs_) r->begin(q_.lookahead);
  for (Spec& sp : spec_) sp.pins.clear();  // the cache was emptied for this search
  std::fill(lpe_issue_free_.begin(), lpe_issue_free_.end(), sc_core::SC_ZERO_TIME);
  const bool lpe = q_.lookahead > 0;
  std::vector<char> lpe_hit(b_.trees.size(), 0), lpe_mismatch(b_.trees.size(), 0);
  for (size_t u = 0; u < b_.trees.size(); ++u)
    if (u < trees_max) ports.heap_begin(int(u));
  NodeState st{};
  bool status_ok = true;
  // The split attempts' request: the wavefront's shape (the tracked histograms' too).
  toolbox::SplitRequest req{};
  req.front = &front_.slots;
  req.dims = int(q_.dims);
  req.beta = q_.beta;
  req.radius = q_.radius;
  req.mode = tracking ? toolbox::SplitMode::Histogram : toolbox::SplitMode::Gap;
  req.bins = q_.hist_bins;
  for (uint32_t d = 0; d < q_.dims; ++d) {
    req.lo[d] = space_lo_[d];
    req.extent[d] = space_extent_[d];
  }
  if (tracking) b_.split->track_begin(static_cast<unsigned>(b_.trees.size()), req);
  // A node enters or leaves a tree's wavefront (the Manager's count, the tracked histogram).
  const auto track = [&](uint32_t tree, Slot s, int delta) {
    if (!m.track(tree, s, delta, t)) status_ok = false;
  };
  toolbox::ManagerSelection sel;
  const std::vector<toolbox::ManagerTop>& Z = sel.tops;

  // The root tree: the start node, open at cost 0.
  const int64_t root = m.create_root(t);
  st = NodeState{0.0f, accel::kNoSlot, 0, NodeState::make_flags(NodeSet::Open, uint32_t(root))};
  if (b_.trees[0]->write_fields(start_slot_, st, TreeUnitIf::kG | TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok ||
      b_.trees[0]->push(0.0f, start_slot_, t) != TreeUnitIf::Status::Ok)
    return bus();
  track(uint32_t(root), start_slot_, +1);
  float qz[7];
  // Cycles between two local times of this query (the round's phases).
  const auto cycles = [this](const sc_time& a, const sc_time& b) { return cfg_.clock.cycles_between(a, b); };
  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    const sc_time round_start = t;
    // Step 3: reactivation, then the active trees' tops (the goal among them: reached).
    const bool reactivated_ok = m.reactivate(t);
    m.select(sel, t);
    if (!reactivated_ok || !sel.ok) return bus();
    if (Z.empty()) {
      // No active tree can expand: the Manager wakes the hibernating tree with the lowest wavefront.
      bool ok = true;
      const int64_t woke = m.wake(t, ok);
      if (!ok) return bus();
      if (woke < 0) break;
      continue;
    }
    if (m.reached()) {
      if (!q_.termination_check) break;
      // Step 4: the cross-tree optimality check against g(goal).
      const toolbox::ManagerCheck chk = m.check(t);
      if (chk.fault == ManagerFault::PointMemory) return bus_error("Point Memory");
      if (chk.fault == ManagerFault::TreeUnit) return bus();
      bool live_ok = true;
      const uint32_t live = m.live(t, live_ok);
      if (!live_ok) status_ok = false;
      if (live == 0) break;
      m.select(sel, t);
      if (!status_ok || !sel.ok) return bus();
      if (Z.empty()) continue;
    }
    if (lpe) {
      // Each top becomes its buffer's head (a hit: it was issued ahead in an earlier round).
      bool ok = !ports.faults;
      for (const toolbox::ManagerTop& z : Z) {
        const unsigned u = unsigned(m.tree(z.tree).unit);
        lpe_hit[u] = lpe_adopt(u, SramHeap::Entry{z.g, z.z}, t, ok) ? 1 : 0;
        if (lpe_hit[u]) ++lpe_c_[u].hits;
      }
      if (!ok) return bus();
    }
    m.record_round(Z, cycles(round_start, t));
    if (tl_) tl_->counter(track_, "trees in round", sc_core::sc_time_stamp() + t, Z.size());
    expansions_ += Z.size();

    // Expansion: every tree from the round's start, read-only on the state table. Issue:
    // Near(z) of every top (z's list streams into the query identifier; a closed node can
    // come back only by being overridden, so without overriding its list is not kept).
    const sc_time issue = t;
    sc_time end = t;
    if (near_zs_.size() < Z.size()) {
      near_zs_.resize(Z.size());
      near_zs_at_.resize(Z.size());
    }
    origins_.resize(Z.size());
    id_req_.clear();
    for (size_t k = 0; k < Z.size(); ++k) {
      sc_time tz = issue;
      if (!read_point(Z[k].z, qz, tz)) return bus_error("Point Memory");
      const sc_time tq = tz;
      if (!near(Z[k].z, qz, near_zs_[k], near_zs_at_[k], q_.overriding, tz)) return bus_error("the KD-tree search");
      end = std::max(end, tz);
      origins_[k] = pqr::Origin{Z[k].tree, Z[k].g, q_.overriding};
      id_req_.push_back({&near_zs_[k], &near_zs_at_[k], &origins_[k], tq});
    }
    // PropagatingPoints(z) of every top in one batch, then every valid x of every tree.
    b_.qid->identify_batch(id_req_, int(q_.dims), id_resp_);
    begin_step();
    for (size_t k = 0; k < Z.size(); ++k) {
      if (!id_resp_[k].ok) return bus_error("the query identifier");
      end = std::max(end, id_resp_[k].done);
      valid_queries_ += id_resp_[k].valid.size();
      for (const auto& v : id_resp_[k].valid) add_x(v, MinConnectIf::Eligibility{Z[k].tree, !q_.parents_all_trees});
    }
    if (const uint32_t e = execute_step(false, true)) return e;
    // Complete: a valid edge is a claim of its tree (z order, then x order).
    claims_.clear();
    for (size_t i = 0; i < nx_; ++i) {
      const StepX& x = xs_[i];
      if (x.edge_free)
        claims_.push_back({x.v->slot, x.v->state.id, x.ch.cost, x.who.tree, x.ch.parent, x.ch.parent_id});
    }
    t = step_end(end);
    if (lpe) {
      // Validation of the hits (Eq. 1 as the round computed it), then the issue ahead of every
      // expanded tree from the round's start: beside this round's expansion.
      for (const toolbox::ManagerTop& z : Z) {
        const unsigned u = unsigned(m.tree(z.tree).unit);
        lpe_mismatch[u] = lpe_hit[u] && !lpe_choices_hold(u, z.tree) ? 1 : 0;
      }
      for (const toolbox::ManagerTop& z : Z)
        if (const uint32_t e =
                lpe_issue_ahead(unsigned(m.tree(z.tree).unit), z.tree, sc_core::sc_time_stamp() + issue))
          return e;
    }
    c.expand_cycles += cycles(issue, t);
    const sc_time commit_start = t;

    // The expanded nodes leave the wavefront before the claims commit, so a node expanded in
    // this round and overridden in the same round reopens in the winner's tree.
    for (const toolbox::ManagerTop& z : Z) {
      TreeUnitIf& u = unit_of(z.tree);
      if (lpe ? !lpe_pop(unsigned(m.tree(z.tree).unit), t) : u.pop(t) != TreeUnitIf::Status::Ok) return bus();
      st = NodeState{0.0f, accel::kNoSlot, 0, NodeState::make_flags(NodeSet::Closed, z.tree)};
      if (u.write_fields(z.z, st, TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok) return bus();
      track(z.tree, z.z, -1);
    }
    b_.arbiter->resolve(claims_, winners_, t);
    for (const toolbox::Claim& w : winners_) {
      t += cfg_.clock.cycles(cfg_.commit_cycles);
      TreeUnitIf& u = unit_of(w.tree);
      if (u.read_state(w.x, st, t) != TreeUnitIf::Status::Ok) return bus();
      if (!(w.cost < st.g)) continue;
      // ResolveClaim: an override, arbitrated by the Manager (the victim may hibernate).
      if (st.set() != NodeSet::Unvisited && st.tree() != w.tree) m.override_claim(w.tree, st.tree(), t);
      if (st.set() == NodeSet::Open) track(st.tree(), w.x, -1);
      track(w.tree, w.x, +1);
      const NodeState claim{w.cost, w.parent, 0, NodeState::make_flags(NodeSet::Open, w.tree)};
      if (u.write_fields(w.x, claim, TreeUnitIf::kG | TreeUnitIf::kParent | TreeUnitIf::kFlags, t) !=
          TreeUnitIf::Status::Ok)
        return bus();
      const TreeUnitIf::Status ps = u.push(w.cost, w.x, t);
      if (ps == TreeUnitIf::Status::HeapFull) return heap_full();
      if (ps != TreeUnitIf::Status::Ok) return bus();
    }

    if (lpe) {
      // A hit whose choices moved: the entries issued after it go back into the heap.
      for (const toolbox::ManagerTop& z : Z) {
        const unsigned u = unsigned(m.tree(z.tree).unit);
        if (!lpe_mismatch[u]) continue;
        ++lpe_c_[u].choice_mismatches;
        if (const uint32_t e = lpe_flush(u, rob_occ(u).head, t)) return e;
      }
    }
    // Step 1: each expanded tree tries a split while fewer than NUM_TREES trees live. The
    // Manager counts the live trees once per round: within the splits no tree dies (a split
    // leaves nodes on both sides of its cut) and each split adds one.
    c.commit_cycles += cycles(commit_start, t);
    const sc_time split_start = t;
    if (!m.begin_splits(t)) status_ok = false;
    for (const toolbox::ManagerTop& z : Z) {
      // Not while NUM_TREES trees live, nor for a pruned tree or one whose wavefront emptied.
      if (!m.may_split(z.tree)) continue;
      if (!status_ok) return bus();
      toolbox::SplitDecision dec{};
      if (tracking) {
        if (b_.split->tracked(unsigned(m.tree(z.tree).unit)) < 2) continue;
        dec = b_.split->decide_tracked(unsigned(m.tree(z.tree).unit), q_.beta, q_.radius, t);
        if (!dec.split) continue;
      }
      if (!m.front(z.tree, front_, t)) return bus();
      if (front_.slots.size() < 2) continue;
      if (!tracking) {
        bool read_ok = true;
        dec = b_.split->detect(req, t, read_ok);
        if (!read_ok) return bus_error("the Split Detector");
        if (!dec.split) continue;
      }
      const ManagerSplit grant = m.split(z.tree, t);
      if (grant.status == ManagerSplit::Status::NoFreeUnit)
        return error(ErrorCode::BAD_CONFIG, "a split found no free Tree Unit (NUM_TREES exceeds the Tree Units)");
      if (grant.status == ManagerSplit::Status::TooManyTrees)
        return error(ErrorCode::BAD_CONFIG, "the query created more trees than the state table's tree field holds");
      // The nodes beyond the cut move to the new tree (the Manager's migration).
      const toolbox::ManagerMigration mig = m.migrate(z.tree, grant, front_, dec, t);
      if (!mig.tracked) status_ok = false;
      if (mig.fault == ManagerFault::PointMemory) return bus_error("Point Memory");
      if (mig.fault == ManagerFault::HeapFull) return heap_full();
      if (mig.fault != ManagerFault::None) return bus();
    }
    if (!status_ok) return bus();
    c.split_cycles += cycles(split_start, t);
    sync(t);
  }
  if (!status_ok) return bus();
  float g_goal = 0.0f;
  if (!m.goal_cost(g_goal, t)) return bus();
  sum_.found = m.reached() && g_goal < std::numeric_limits<float>::infinity();
  return 0;
}

}  // namespace arborist::vp
