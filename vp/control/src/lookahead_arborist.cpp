#include <algorithm>

#include "arborist/vp/control/control_unit.hpp"

// Arborist on the Look-ahead Planning Engine (docs/accel/lpe.md). Each Tree Unit's reorder
// buffer holds its tree's round top (the head, committed at the round's end) and up to L
// nodes popped from its heap ahead of their rounds. Those run at once, from the round's start
// and beside its expansion: Near(s), the query identifier, Near(x) and min-connect, the lists
// into the neighbour cache, on the state table as the commits before them left it. The tree's
// open set is its heap and its buffer: the Manager reads, pops and scans that union
// (lpe_top/lpe_pop/lpe_scan), so every decision it takes is the sequential Arborist's.
//   hit       the round's top is the buffer's head: its expansion in the round reads the
//             lists the speculation left in the cache (a read waits for a list in flight) and
//             recomputes the identification and Eq. 1 on the current state table;
//   order     the heap's top or a younger entry comes before the head: the buffer is flushed
//             back into the heap and the round takes the heap's top;
//   choice    a hit whose round choices differ from the speculation's: the younger entries are
//             flushed back at the commit.
namespace arborist::vp {

using accel::NodeState;
using accel::Slot;
using regmap::ErrorCode;
using sc_core::sc_time;
using TU = TreeUnitIf;
using Rob = lpe::ReorderBuffer;

bool ControlUnit::lpe_before(unsigned unit, float ga, Slot a, float gb, Slot b, sc_time& t, bool& ok) {
  if (ga != gb) return ga < gb;
  if (a == b) return false;
  TU& tu = *b_.trees[unit];
  NodeState sa{}, sb{};
  ok = ok && tu.read_state(a, sa, t) == TU::Status::Ok && tu.read_state(b, sb, t) == TU::Status::Ok;
  return sa.id < sb.id;
}

void ControlUnit::lpe_reset(unsigned unit) {
  lpe::ReorderBuffer& rob = robs_[unit];
  for (uint64_t s = rob.head_seq(); s < rob.tail_seq(); ++s) lpe_unpin(spec_of(unit, s));
  rob.begin(q_.lookahead);
}

bool ControlUnit::lpe_empty(unsigned unit) const { return b_.trees[unit]->empty() && robs_[unit].empty(); }

SramHeap::Entry ControlUnit::lpe_top(unsigned unit, sc_time& t, bool& ok) {
  TU& tu = *b_.trees[unit];
  Rob& rob = robs_[unit];
  if (rob.empty()) return tu.top_entry(t);
  const Rob::Entry& h = rob.head();
  bool first = true;
  for (uint64_t s = rob.head_seq() + 1; first && s < rob.tail_seq(); ++s)
    if (lpe_before(unit, rob.at(s).g, rob.at(s).z, h.g, h.z, t, ok)) first = false;
  if (first && !tu.empty()) {
    const SramHeap::Entry top = tu.top_entry(t);
    if (lpe_before(unit, top.g, top.slot, h.g, h.z, t, ok)) first = false;
  }
  if (first) return SramHeap::Entry{h.g, h.z};
  ++rob.counters().order_mismatches;
  if (lpe_flush(unit, rob.head_seq(), t) != 0) ok = false;
  return tu.top_entry(t);
}

bool ControlUnit::lpe_pop(unsigned unit, sc_time& t) {
  Rob& rob = robs_[unit];
  if (rob.empty()) return b_.trees[unit]->pop(t) == TU::Status::Ok;
  lpe_unpin(spec_of(unit, rob.head_seq()));  // the round read its lists
  rob.retire();
  return true;
}

bool ControlUnit::lpe_scan(unsigned unit, std::vector<SramHeap::Entry>& out, sc_time& t) {
  if (b_.trees[unit]->scan(out, t) != TU::Status::Ok) return false;
  const Rob& rob = robs_[unit];
  for (uint64_t s = rob.head_seq(); s < rob.tail_seq(); ++s) out.push_back({rob.at(s).g, rob.at(s).z});
  return true;
}

uint32_t ControlUnit::lpe_flush(unsigned unit, uint64_t seq, sc_time& t) {
  Rob& rob = robs_[unit];
  TU& tu = *b_.trees[unit];
  for (uint64_t s = seq; s < rob.tail_seq(); ++s) {
    lpe_unpin(spec_of(unit, s));
    t += cfg_.clock.cycles(cfg_.lpe.flush_cycles);
    const TU::Status ps = tu.push(rob.at(s).g, rob.at(s).z, t);
    if (ps == TU::Status::HeapFull)
      return error(ErrorCode::CAPACITY_HEAP,
                   "a tree's open set outgrew its heap SRAM and its spill region (HEAP_SPILL_BYTES)");
    if (ps != TU::Status::Ok) return bus_error("a Tree Unit");
  }
  rob.flush_from(seq);
  return 0;
}

bool ControlUnit::lpe_adopt(unsigned unit, const SramHeap::Entry& z, sc_time& t, bool& ok) {
  Rob& rob = robs_[unit];
  if (!rob.empty() && rob.head().z == z.slot) return true;
  // lpe_top flushed the buffer unless its head was the minimum: it is empty here.
  if (b_.trees[unit]->pop(t) != TU::Status::Ok) ok = false;
  const uint64_t seq = rob.tail_seq();
  rob.allocate(z.slot, z.g, sc_core::sc_time_stamp() + t);
  rob.mark_ready(seq, sc_core::sc_time_stamp() + t);
  spec_of(unit, seq).nx = 0;
  spec_of(unit, seq).chosen.clear();
  spec_of(unit, seq).pins.clear();
  return false;
}

bool ControlUnit::lpe_choices_hold(unsigned unit, uint32_t tree) const {
  const Rob& rob = robs_[unit];
  const Spec& sp = spec_of(unit, rob.head_seq());
  for (size_t i = 0; i < nx_; ++i) {
    const StepX& x = xs_[i];
    if (x.who.tree != tree) continue;
    size_t k = 0;
    while (k < sp.nx && sp.xs[k].v->slot != x.v->slot) ++k;
    if (k == sp.nx) return false;  // an x the speculation did not see
    if (sp.chosen[k].parent != x.ch.parent || !(sp.chosen[k].cost == x.ch.cost)) return false;
  }
  return true;
}

uint32_t ControlUnit::lpe_issue_ahead(unsigned unit, uint32_t tree, const sc_time& start) {
  TU& tu = *b_.trees[unit];
  Rob& rob = robs_[unit];
  const sc_time now = sc_core::sc_time_stamp();
  sc_time tl = std::max(lpe_issue_free_[unit], start) - now;
  float qz[kMaxDims];
  while (rob.can_issue() && !tu.empty() && lpe_pin_room(rob)) {
    tl += cfg_.clock.cycles(cfg_.issue_cycles);
    const SramHeap::Entry s = tu.top_entry(tl);
    if (tu.pop(tl) != TU::Status::Ok) return bus_error("a Tree Unit");
    const uint64_t seq = rob.tail_seq();
    rob.allocate(s.slot, s.g, now + tl);
    lpe_issue_free_[unit] = now + tl;
    Spec& sp = spec_of(unit, seq);
    sp.nx = 0;
    sc_time te = tl;
    if (!read_point(s.slot, qz, te)) return bus_error("Point Memory");
    const sc_time tq = te;
    if (!near(s.slot, qz, near_z_, near_z_at_, true, te)) return bus_error("the KD-tree search");
    const pqr::Origin origin{tree, s.g, q_.overriding};
    id_req_.assign(1, pqr::IdentifyRequest{&near_z_, &near_z_at_, &origin, tq});
    b_.qid->identify_batch(id_req_, int(q_.dims), id_resp_);
    if (!id_resp_[0].ok) return bus_error("the query identifier");
    te = std::max(te, id_resp_[0].done);
    valid_queries_ += id_resp_[0].valid.size();
    sp.valid.swap(id_resp_[0].valid);  // the entry's x records live in its slot
    begin_step();
    for (const auto& v : sp.valid) add_x(v, MinConnectIf::Eligibility{tree, !q_.parents_all_trees});
    if (const uint32_t e = execute_step(false, true, false)) return e;
    rob.mark_ready(seq, now + step_end(te));
    xs_.swap(sp.xs);
    sp.nx = nx_;
    sp.chosen.resize(nx_);
    for (size_t i = 0; i < nx_; ++i) sp.chosen[i] = sp.xs[i].ch;
    nx_ = 0;
    lpe_pin(sp, s.slot);
  }
  return 0;
}

}  // namespace arborist::vp
