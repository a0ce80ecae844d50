#include "arborist/vp/toolbox/min_connect.hpp"

#include <algorithm>

#include "arborist/vp/common/issue_order.hpp"

namespace arborist::vp::toolbox {

using sc_core::sc_time;

MinConnect::MinConnect(sc_core::sc_module_name name, const Config& cfg)
    : sc_module(name), state_port("state_port"), point_port("point_port"), cfg_(cfg) {
  begin();
}

void MinConnect::begin() { free_.assign(std::max(1u, cfg_.units), sc_core::SC_ZERO_TIME); }

void MinConnect::find_batch(const std::vector<Request>& in, std::vector<Response>& out) {
  out.resize(in.size());
  accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].choice = find(*in[i].near_x, in[i].x, t, in[i].who);
    out[i].done = t;
  }
}

MinConnect::Choice MinConnect::find(const std::vector<accel::NeighbourEntry>& near_x, const float* x, sc_time& t,
                                    const Eligibility& who) {
  ++requests_;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time issue = cfg_.clock.edge(now + t);
  size_t u = 0;
  for (size_t k = 1; k < free_.size(); ++k)
    if (free_[k] < free_[u]) u = k;
  const sc_time start = std::max(issue, free_[u]);
  stall_cycles_ += cfg_.clock.cycle_of(start) - cfg_.clock.cycle_of(issue);
  Choice best;
  sc_time done = start - now;
  const sc_time ii = cfg_.clock.cycles(cfg_.ii);
  sc_time slot_t = start - now;
  for (const accel::NeighbourEntry& e : near_x) {
    ++entries_;
    accel::NodeState st{};
    sc_time rt = slot_t;
    const uint64_t addr = state_base_ + uint64_t(e.slot) * accel::kNodeStateBytes;
    if (state_port.read(addr, &st, sizeof st, rt) != tlm::TLM_OK_RESPONSE) {
      best.ok = false;
      break;
    }
    done = std::max(done, rt);
    slot_t += ii;
    if (st.set() != accel::NodeSet::Open || (who.own_tree_only && st.tree() != who.tree)) continue;
    ++open_candidates_;
    float edge = e.cost;
    if (!cfg_.costs_in_list) {
      // Fetch y's point and recompute the edge cost (the list holds the address only).
      float y[8];
      sc_time pt = rt;
      ++point_reads_;
      if (point_port.read(uint64_t(e.slot) * dims_ * 4, y, uint32_t(dims_) * 4, pt) != tlm::TLM_OK_RESPONSE) {
        best.ok = false;
        break;
      }
      const unsigned beats = (unsigned(dims_) + cfg_.dims_per_cycle - 1) / std::max(1u, cfg_.dims_per_cycle);
      pt += cfg_.clock.cycles(beats + cfg_.distance_cycles);
      done = std::max(done, pt);
      edge = metric_.dist(y, x);
      ++recomputed_;
    }
    const float c = st.g + edge;
    if (c < best.cost || (c == best.cost && best.parent != accel::kNoSlot && st.id < best.parent_id)) {
      best.cost = c;
      best.parent = e.slot;
      best.parent_id = st.id;
    }
  }
  done = std::max(done, slot_t) + cfg_.clock.cycles(cfg_.compare_cycles);
  free_[u] = now + done;
  busy_cycles_ += cfg_.clock.cycle_of(now + done) - cfg_.clock.cycle_of(start);
  if (tl_) tl_->slice(tracks_[u], start, now + done, "min-connect");
  if (best.parent != accel::kNoSlot) ++found_;
  t = done;
  return best;
}

void MinConnect::add_counters(CounterList& list, const std::string& p) const {
  list.add(p + ".requests", requests_);
  list.add(p + ".entries", entries_);
  list.add(p + ".open_candidates", open_candidates_);
  list.add(p + ".parents_found", found_);
  list.add(p + ".point_reads", point_reads_);
  list.add(p + ".costs_recomputed", recomputed_);
  list.add(p + ".busy_cycles", busy_cycles_);
  list.add(p + ".stall_cycles", stall_cycles_);
}

void MinConnect::reset_counters() {
  point_reads_ = recomputed_ = requests_ = entries_ = open_candidates_ = found_ = busy_cycles_ = stall_cycles_ = 0;
}

void MinConnect::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".units", std::to_string(d.units), "count", "Min-Connect Units");
  p.declare(n + ".ii", std::to_string(d.ii), "cycles", "min-connect: cycles between two state reads of one unit", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".compare_cycles", std::to_string(d.compare_cycles), "cycles",
            "min-connect: add-compare stage after the last read");
  p.declare(n + ".distance_cycles", std::to_string(d.distance_cycles), "cycles",
            "min-connect: distance pipeline (sqrt) after the last beat, when costs are recomputed "
            "(no neighbour cache)");
}

MinConnect::Config MinConnect::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.units = p.get_unsigned(n + ".units");
  c.ii = p.get_unsigned(n + ".ii");
  c.compare_cycles = p.get_unsigned(n + ".compare_cycles", 0);
  c.distance_cycles = p.get_unsigned(n + ".distance_cycles", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::toolbox
