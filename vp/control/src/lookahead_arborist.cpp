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
using Rob = lpe::ReorderBufferIf;

bool ControlUnit::lpe_before(unsigned unit, float ga, Slot a, float gb, Slot b, sc_time& t, bool& ok) {
  if (ga != gb) return ga < gb;
  if (a == b) return false;
  TU& tu = *b_.trees[unit];
  NodeState sa{}, sb{};
  ok = ok && tu.read_state(a, sa, t) == TU::Status::Ok && tu.read_state(b, sb, t) == TU::Status::Ok;
  return sa.id < sb.id;
}

Rob::Entry ControlUnit::rob_entry(unsigned unit, uint64_t seq) const {
  Rob::Entry e;
  robs_[unit]->read(seq, e);  // the callers keep to [h_seq, t_seq)
  return e;
}

// A transaction the buffer refused: the scheduler left the protocol (a model error).
uint32_t ControlUnit::rob_error(unsigned unit, const char* what) {
  SC_REPORT_ERROR("arborist/lpe",
                  (std::string(name()) + ": reorder buffer " + std::to_string(unit) + " refused " + what).c_str());
  return bus_error("a reorder buffer");
}

void ControlUnit::lpe_reset(unsigned unit) {
  const Rob::Occupancy o = rob_occ(unit);
  for (uint64_t s = o.head; s < o.tail; ++s) lpe_unpin(spec_of(unit, s));
  robs_[unit]->begin(q_.lookahead);
}

bool ControlUnit::lpe_empty(unsigned unit) const { return b_.trees[unit]->empty() && rob_occ(unit).empty(); }

SramHeap::Entry ControlUnit::lpe_top(unsigned unit, sc_time& t, bool& ok) {
  TU& tu = *b_.trees[unit];
  const Rob::Occupancy o = rob_occ(unit);
  if (o.empty()) return tu.top_entry(t);
  const Rob::Entry h = rob_entry(unit, o.head);
  bool first = true;
  for (uint64_t s = o.head + 1; first && s < o.tail; ++s) {
    const Rob::Entry e = rob_entry(unit, s);
    if (lpe_before(unit, e.g, e.z, h.g, h.z, t, ok)) first = false;
  }
  if (first && !tu.empty()) {
    const SramHeap::Entry top = tu.top_entry(t);
    if (lpe_before(unit, top.g, top.slot, h.g, h.z, t, ok)) first = false;
  }
  if (first) return SramHeap::Entry{h.g, h.z};
  ++lpe_c_[unit].order_mismatches;
  if (lpe_flush(unit, o.head, t) != 0) ok = false;
  return tu.top_entry(t);
}

bool ControlUnit::lpe_pop(unsigned unit, sc_time& t) {
  const Rob::Occupancy o = rob_occ(unit);
  if (o.empty()) return b_.trees[unit]->pop(t) == TU::Status::Ok;
  lpe_unpin(spec_of(unit, o.head));  // the round read its lists
  return robs_[unit]->commit(o.head);
}

bool ControlUnit::lpe_scan(unsigned unit, std::vector<SramHeap::Entry>& out, sc_time& t) {
  if (b_.trees[unit]->scan(out, t) != TU::Status::Ok) return false;
  const Rob::Occupancy o = rob_occ(unit);
  for (uint64_t s = o.head; s < o.tail; ++s) {
    const Rob::Entry e = rob_entry(unit, s);
    out.push_back({e.g, e.z});
  }
  return true;
}

uint32_t ControlUnit::lpe_flush(unsigned unit, uint64_t seq, sc_time& t) {
  TU& tu = *b_.trees[unit];
  uint32_t err = 0;
  // Each flushed entry's node back into its heap, its lists unpinned.
  const auto back = [&](const Rob::Entry& e, sc_time& te) {
    lpe_unpin(spec_of(unit, e.seq));
    const TU::Status ps = tu.push(e.g, e.z, te);
    if (ps == TU::Status::HeapFull)
      err = error(ErrorCode::CAPACITY_HEAP,
                  "a tree's open set outgrew its heap SRAM and its spill region (HEAP_SPILL_BYTES)");
    else if (ps != TU::Status::Ok)
      err = bus_error("a Tree Unit");
    return err == 0;
  };
  const Rob::FlushResult f = robs_[unit]->flush(seq, back, t);
  if (err) return err;
  return f.ok ? 0 : rob_error(unit, "a flush");
}

bool ControlUnit::lpe_adopt(unsigned unit, const SramHeap::Entry& z, sc_time& t, bool& ok) {
  const Rob::Occupancy o = rob_occ(unit);
  if (!o.empty() && rob_entry(unit, o.head).z == z.slot) return true;
  // lpe_top flushed the buffer unless its head was the minimum: it is empty here.
  if (b_.trees[unit]->pop(t) != TU::Status::Ok) ok = false;
  uint64_t seq = 0;
  if (!robs_[unit]->allocate(z.slot, z.g, sc_core::sc_time_stamp() + t, seq) ||
      !robs_[unit]->mark_ready(seq, sc_core::sc_time_stamp() + t))
    ok = false;
  spec_of(unit, seq).nx = 0;
  spec_of(unit, seq).chosen.clear();
  spec_of(unit, seq).pins.clear();
  return false;
}

bool ControlUnit::lpe_choices_hold(unsigned unit, uint32_t tree) const {
  const Spec& sp = spec_of(unit, rob_occ(unit).head);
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
  const sc_time now = sc_core::sc_time_stamp();
  sc_time tl = std::max(lpe_issue_free_[unit], start) - now;
  float qz[kMaxDims];
  while (rob_occ(unit).can_issue && !tu.empty() && lpe_pin_room(unit)) {
    tl += cfg_.clock.cycles(cfg_.issue_cycles);
    const SramHeap::Entry s = tu.top_entry(tl);
    if (tu.pop(tl) != TU::Status::Ok) return bus_error("a Tree Unit");
    uint64_t seq = 0;
    if (!robs_[unit]->allocate(s.slot, s.g, now + tl, seq)) return rob_error(unit, "an issue");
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
    if (!robs_[unit]->mark_ready(seq, now + step_end(te))) return rob_error(unit, "a completion");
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
