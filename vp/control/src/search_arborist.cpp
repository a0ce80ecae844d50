#include <algorithm>
#include <limits>

#include "arborist/vp/control/control_unit.hpp"

// Arborist (the paper's Algorithm 1) on the shared datapath; the golden twin is
// host/src/arborist.cpp, and this file follows it step for step. Each round:
//  1. the Manager reactivates hibernating trees whose wavefront minimum fell below their
//     overrider's, and takes the top of every active tree's Tree Unit (a top whose state entry
//     no longer names that tree, open, at that cost is stale and is popped: lazy deletion);
//  2. once the goal has been a top, the cross-tree check prunes every tree whose wavefront
//     cannot beat g(goal) (g + the l2 heuristic, over a scan of its heap);
//  3. each top z expands with its own local time from the round's start: Near(z), the query
//     identifier's PropagatingPoints(z), Near(x), the min-connect units (the tree's own open
//     nodes, or every tree's), the collision units; a valid edge is a claim. Nothing is written
//     while the round expands, so every tree reads the same state table. The round runs as
//     the control unit's stages: Near(z) for every top, the identifications in one batch,
//     then every x of every tree through one execute stage (the blocks' batches);
//  4. the z's close, the Commit Arbiter keeps the minimum claim per node, and each winner that
//     improves g(x) is written and pushed on its tree's heap; a victim tree still active
//     hibernates;
//  5. each expanded tree may split (the Split Detector on its wavefront) while fewer than
//     NUM_TREES trees live; the nodes beyond the cut move to a new tree on a free Tree Unit.
namespace arborist::vp {

using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;
using toolbox::ArboristManagerIf;
using Life = toolbox::ArboristManagerIf::Lifecycle;

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}  // namespace

uint32_t ControlUnit::search_arborist(sc_time& t) {
  ArboristManagerIf& m = *b_.manager;
  auto& c = m.counters();
  const auto bus = [this] { return bus_error("a Tree Unit (or the Split Detector's tracking)"); };
  const auto heap_full = [this] {
    return error(ErrorCode::CAPACITY_HEAP, "a tree's open set outgrew its heap SRAM and its spill region (HEAP_SPILL_BYTES)");
  };
  const uint32_t trees_max = q_.num_trees;
  const uint64_t spill_bytes = q_.heap_spill_addr ? q_.heap_spill_bytes : 0;
  // The heap spill region is shared out evenly between the trees a query may run at once.
  const uint64_t spill_share = spill_bytes / trees_max / 8 * 8;
  const auto give_heap = [&](int unit) {
    b_.trees[unit]->begin_heap(spill_share ? q_.heap_spill_addr + uint64_t(unit) * spill_share : 0, spill_share);
  };
  const auto unit_of = [&](uint32_t tree) -> TreeUnitIf& { return *b_.trees[m.tree(tree).unit]; };
  m.begin(static_cast<unsigned>(b_.trees.size()));
  for (size_t u = 0; u < b_.trees.size(); ++u)
    if (u < trees_max) give_heap(int(u));
  NodeState st{};
  bool status_ok = true;
  // Histogram mode: the Split Detector keeps each unit's wavefront histogram as nodes enter
  // and leave ({owner t, open} is exactly the golden's valid front), so an attempt scans no heap.
  const bool tracking = q_.split_histogram;
  toolbox::SplitRequest shape{};
  shape.dims = int(q_.dims);
  shape.mode = toolbox::SplitMode::Histogram;
  shape.bins = q_.hist_bins;
  for (uint32_t d = 0; d < q_.dims; ++d) {
    shape.lo[d] = space_lo_[d];
    shape.extent[d] = space_extent_[d];
  }
  if (tracking) b_.split->track_begin(static_cast<unsigned>(b_.trees.size()), shape);
  const auto track = [&](int64_t tree, Slot s, int delta) {
    if (!tracking || tree < 0 || m.tree(uint32_t(tree)).unit == ArboristManagerIf::kNoUnit) return;
    if (!b_.split->track(unsigned(m.tree(uint32_t(tree)).unit), s, delta, t)) status_ok = false;
  };

  // A tree's wavefront top, validated against the state table (false: none, the tree is dead).
  const auto clean_top = [&](uint32_t tree, SramHeap::Entry& top) -> bool {
    if (m.tree(tree).unit == ArboristManagerIf::kNoUnit) return false;
    TreeUnitIf& u = unit_of(tree);
    while (!u.empty()) {
      top = u.top_entry(t);
      if (u.read_state(top.slot, st, t) != TreeUnitIf::Status::Ok) {
        status_ok = false;
        return false;
      }
      if (st.tree() == tree && st.set() == NodeSet::Open && st.g == top.g) return true;
      if (u.pop(t) != TreeUnitIf::Status::Ok) {
        status_ok = false;
        return false;
      }
    }
    m.release(tree);  // its wavefront emptied: it can never grow again
    return false;
  };
  const auto wavefront_min = [&](int64_t tree) -> float {
    SramHeap::Entry top{};
    if (tree < 0 || m.tree(uint32_t(tree)).state == Life::Pruned || !clean_top(uint32_t(tree), top)) return kInf;
    return top.g;
  };
  const auto live_trees = [&]() -> uint32_t {
    uint32_t n = 0;
    const std::vector<uint32_t> holders = m.holders();
    SramHeap::Entry top{};
    for (uint32_t tree : holders) n += m.tree(tree).state != Life::Pruned && clean_top(tree, top);
    return n;
  };
  struct Top {
    uint32_t tree;
    Slot z;
    float g;
  };
  std::vector<Top> Z;
  const auto tops = [&]() {
    Z.clear();
    m.charge_round(t);
    const std::vector<uint32_t> holders = m.holders();
    SramHeap::Entry top{};
    for (uint32_t tree : holders)
      if (m.tree(tree).state == Life::Active && clean_top(tree, top)) Z.push_back({tree, top.slot, top.g});
  };

  // The root tree: the start node, open at cost 0.
  const int64_t root = m.create(t);
  st = NodeState{0.0f, accel::kNoSlot, 0, NodeState::make_flags(NodeSet::Open, uint32_t(root))};
  if (b_.trees[0]->write_fields(start_slot_, st, TreeUnitIf::kG | TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok ||
      b_.trees[0]->push(0.0f, start_slot_, t) != TreeUnitIf::Status::Ok)
    return bus();
  track(root, start_slot_, +1);
  bool reached = false;
  float qz[7], p[7];
  // Cycles between two local times of this query (the round's phases).
  const auto cycles = [this](const sc_time& a, const sc_time& b) { return cfg_.clock.cycles_between(a, b); };
  for (;;) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    const sc_time round_start = t;
    // Step 3: reactivation (an empty or pruned overrider counts as +inf).
    for (uint32_t tree : std::vector<uint32_t>(m.holders())) {
      ArboristManagerIf::Tree& tr = m.tree(tree);
      if (tr.state != Life::Hibernating) continue;
      m.charge_table(t);
      if (wavefront_min(tree) < wavefront_min(tr.overrider)) {
        m.tree(tree).state = Life::Active;
        ++m.tree(tree).reactivations;
        ++c.reactivations;
      }
    }
    tops();
    if (!status_ok) return bus();
    if (Z.empty()) {
      // No active tree can expand: wake the hibernating tree with the lowest wavefront.
      int64_t best = -1;
      float best_g = kInf;
      for (uint32_t tree : std::vector<uint32_t>(m.holders())) {
        if (m.tree(tree).state != Life::Hibernating) continue;
        const float g = wavefront_min(tree);
        if (g < best_g) {
          best_g = g;
          best = tree;
        }
      }
      if (!status_ok) return bus();
      if (best < 0) break;
      m.tree(uint32_t(best)).state = Life::Active;
      ++m.tree(uint32_t(best)).reactivations;
      ++c.reactivations;
      continue;
    }
    for (const Top& z : Z)
      if (z.z == goal_slot_) reached = true;
    if (reached) {
      if (!q_.termination_check) break;
      // Step 4: the cross-tree optimality check.
      if (b_.trees[0]->read_state(goal_slot_, st, t) != TreeUnitIf::Status::Ok) return bus();
      const float g_goal = st.g;
      for (uint32_t tree = 0; tree < m.trees(); ++tree) {
        ArboristManagerIf::Tree& tr = m.tree(tree);
        if (tr.state == Life::Pruned) continue;
        float bound = kInf;
        SramHeap::Entry top{};
        // The top alone already beats g(goal): the tree stays, no scan needed (same decision).
        if (clean_top(tree, top)) {
          float h = 0.0f;
          if (q_.heuristic) {
            if (!read_point(top.slot, p, t)) return bus_error("Point Memory");
            h = metric_.dist(p, q_.goal.data());
          }
          bound = top.g + h;
        }
        if (!status_ok) return bus();
        if (!(bound < g_goal) && m.tree(tree).unit != ArboristManagerIf::kNoUnit) {
          bound = kInf;
          TreeUnitIf& u = unit_of(tree);
          if (u.scan(scan_, t) != TreeUnitIf::Status::Ok) return bus();
          for (const auto& e : scan_) {
            if (u.read_state(e.slot, st, t) != TreeUnitIf::Status::Ok) return bus();
            if (st.tree() != tree || st.set() != NodeSet::Open || st.g != e.g) continue;
            float h = 0.0f;
            if (q_.heuristic) {
              if (!read_point(e.slot, p, t)) return bus_error("Point Memory");
              h = metric_.dist(p, q_.goal.data());
            }
            bound = std::min(bound, e.g + h);
          }
        }
        m.charge_table(t);
        if (!(bound < g_goal)) {
          tr.state = Life::Pruned;
          ++c.trees_pruned;
          m.release(tree);
        }
      }
      if (live_trees() == 0) break;
      tops();
      if (!status_ok) return bus();
      if (Z.empty()) continue;
    }
    c.manage_cycles += cycles(round_start, t);
    ++c.rounds;
    c.expansions += Z.size();
    c.active_sum += Z.size();
    c.peak_active = std::max<uint64_t>(c.peak_active, Z.size());
    for (const Top& z : Z) ++m.tree(z.tree).expansions;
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
      if (x.edge_free) claims_.push_back({x.v->slot, x.v->state.id, x.ch.cost, x.who.tree, x.ch.parent, x.ch.parent_id});
    }
    t = step_end(end);
    c.expand_cycles += cycles(issue, t);
    const sc_time commit_start = t;

    // The expanded nodes leave the wavefront before the claims commit, so a node expanded in
    // this round and overridden in the same round reopens in the winner's tree.
    for (const Top& z : Z) {
      TreeUnitIf& u = unit_of(z.tree);
      if (u.pop(t) != TreeUnitIf::Status::Ok) return bus();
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
      if (st.set() != NodeSet::Unvisited && st.tree() != w.tree) {
        ++c.overrides;
        ++m.tree(w.tree).overrides;
        ArboristManagerIf::Tree& victim = m.tree(st.tree());
        ++victim.overridden;
        m.charge_table(t);
        if (victim.state == Life::Active) {
          victim.state = Life::Hibernating;
          victim.overrider = w.tree;
          ++victim.hibernations;
          ++c.hibernations;
        }
      }
      if (st.set() == NodeSet::Open) track(st.tree(), w.x, -1);
      track(w.tree, w.x, +1);
      const NodeState claim{w.cost, w.parent, 0, NodeState::make_flags(NodeSet::Open, w.tree)};
      if (u.write_fields(w.x, claim, TreeUnitIf::kG | TreeUnitIf::kParent | TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok)
        return bus();
      const TreeUnitIf::Status ps = u.push(w.cost, w.x, t);
      if (ps == TreeUnitIf::Status::HeapFull) return heap_full();
      if (ps != TreeUnitIf::Status::Ok) return bus();
    }

    // Step 1: each expanded tree tries a split while fewer than NUM_TREES trees live. The
    // Manager counts the live trees once per round: within the splits no tree dies (a split
    // leaves nodes on both sides of its cut) and each split adds one.
    c.commit_cycles += cycles(commit_start, t);
    const sc_time split_start = t;
    uint32_t live = live_trees();
    for (const Top& z : Z) {
      if (!(live < trees_max) || m.tree(z.tree).state == Life::Pruned) continue;
      if (!status_ok) return bus();
      if (m.tree(z.tree).unit == ArboristManagerIf::kNoUnit) continue;  // its wavefront emptied: nothing to split
      TreeUnitIf& u = unit_of(z.tree);
      toolbox::SplitDecision dec{};
      if (tracking) {
        if (b_.split->tracked(unsigned(m.tree(z.tree).unit)) < 2) continue;
        dec = b_.split->decide_tracked(unsigned(m.tree(z.tree).unit), q_.beta, q_.radius, t);
        if (!dec.split) continue;
      }
      if (u.scan(scan_, t) != TreeUnitIf::Status::Ok) return bus();
      front_.clear();
      front_g_.clear();
      for (const auto& e : scan_) {
        if (u.read_state(e.slot, st, t) != TreeUnitIf::Status::Ok) return bus();
        if (st.tree() == z.tree && st.set() == NodeSet::Open && st.g == e.g) {
          front_.push_back(e.slot);
          front_g_.push_back(e.g);
        }
      }
      if (front_.size() < 2) continue;
      toolbox::SplitRequest req{};
      req.front = &front_;
      req.dims = int(q_.dims);
      req.beta = q_.beta;
      req.radius = q_.radius;
      req.mode = q_.split_histogram ? toolbox::SplitMode::Histogram : toolbox::SplitMode::Gap;
      req.bins = q_.hist_bins;
      for (uint32_t d = 0; d < q_.dims; ++d) {
        req.lo[d] = space_lo_[d];
        req.extent[d] = space_extent_[d];
      }
      if (!tracking) {
        bool read_ok = true;
        dec = b_.split->detect(req, t, read_ok);
        if (!read_ok) return bus_error("the Split Detector");
        if (!dec.split) continue;
      }
      const int64_t nt = m.create(t);
      if (nt < 0)
        return error(ErrorCode::BAD_CONFIG, "a split found no free Tree Unit (NUM_TREES exceeds the Tree Units)");
      if (uint64_t(nt) > NodeState::kMaxTreeId)
        return error(ErrorCode::BAD_CONFIG, "the query created more trees than the state table's tree field holds");
      give_heap(m.tree(uint32_t(nt)).unit);
      if (tracking) b_.split->track_clear(unsigned(m.tree(uint32_t(nt)).unit));
      TreeUnitIf& nu = unit_of(uint32_t(nt));
      ++c.splits;
      ++m.tree(z.tree).splits;
      m.tree(uint32_t(nt)).born_from = z.tree;
      ++live;
      for (size_t k = 0; k < front_.size(); ++k) {
        if (!read_point(front_[k], p, t)) return bus_error("Point Memory");
        if (!(p[dec.dim] > dec.cut)) continue;
        st = NodeState{0.0f, accel::kNoSlot, 0, NodeState::make_flags(NodeSet::Open, uint32_t(nt))};
        if (nu.write_fields(front_[k], st, TreeUnitIf::kFlags, t) != TreeUnitIf::Status::Ok) return bus();
        track(z.tree, front_[k], -1);
        track(nt, front_[k], +1);
        const TreeUnitIf::Status ps = nu.push(front_g_[k], front_[k], t);
        if (ps == TreeUnitIf::Status::HeapFull) return heap_full();
        if (ps != TreeUnitIf::Status::Ok) return bus();
      }
    }
    if (!status_ok) return bus();
    c.split_cycles += cycles(split_start, t);
    sync(t);
  }
  if (!status_ok) return bus();
  if (b_.trees[0]->read_state(goal_slot_, st, t) != TreeUnitIf::Status::Ok) return bus();
  sum_.found = reached && st.g < kInf;
  return 0;
}

}  // namespace arborist::vp
