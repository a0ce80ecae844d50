#include "arborist/vp/toolbox/tree_unit.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include "arborist/vp/common/issue_order.hpp"

namespace arborist::vp::toolbox {

using accel::NodeState;
using accel::Slot;
using sc_core::sc_time;

TreeUnitBase::TreeUnitBase(sc_core::sc_module_name name, const Config& cfg)
    : sc_module(name),
      heap_port("heap_port"),
      spill_port("spill_port"),
      state_port("state_port"),
      index_port("index_port"),
      cfg_(cfg) {}

TreeUnit::TreeUnit(sc_core::sc_module_name name, const Config& cfg)
    : TreeUnitBase(name, cfg), heap_(heap_port, "heap"), spill_(spill_port, "heap spill") {
  id_fn_ = [this](Slot s, sc_time& t) { return id_of(s, t); };
}

void TreeUnitBase::account(const sc_time& t0, const sc_time& t, const char* what) {
  busy_cycles_ += cfg_.clock.cycle_of(t) - cfg_.clock.cycle_of(t0);
  if (tl_) tl_->slice(track_, sc_core::sc_time_stamp() + t0, sc_core::sc_time_stamp() + t, what);
}

uint32_t TreeUnitBase::id_of(Slot s, sc_time& t) {
  ++tie_reads_;
  NodeState st{};
  if (read_state(s, st, t) != Status::Ok) id_error_ = true;
  return st.id;
}

TreeUnitBase::Status TreeUnitBase::begin(uint32_t n, uint64_t spill_base, uint64_t spill_bytes, sc_time& t) {
  const sc_time t0 = t;
  n_ = n;
  begin_heap(spill_base, spill_bytes);
  // Initialise the table in bursts: read the ids, write the entries.
  const uint32_t burst = std::max(1u, cfg_.init_burst_entries);
  std::vector<uint32_t> ids(burst);
  std::vector<NodeState> st(burst);
  for (uint32_t s = 0; s < n; s += burst) {
    const uint32_t k = std::min(burst, n - s);
    if (index_port.read(uint64_t(s) * 4, ids.data(), k * 4, t) != tlm::TLM_OK_RESPONSE) return Status::BusError;
    for (uint32_t i = 0; i < k; ++i) st[i] = NodeState{std::numeric_limits<float>::infinity(), accel::kNoSlot, ids[i], 0};
    const uint64_t addr = state_base_ + uint64_t(s) * accel::kNodeStateBytes;
    if (state_port.write(addr, st.data(), k * accel::kNodeStateBytes, t) != tlm::TLM_OK_RESPONSE)
      return Status::BusError;
    state_writes_ += k;
  }
  account(t0, t, "begin");
  return Status::Ok;
}

void TreeUnit::begin_heap(uint64_t spill_base, uint64_t spill_bytes) {
  heap_.reset(0, cfg_.heap_bytes / sizeof(SramHeap::Entry));
  spill_.reset(spill_base, static_cast<uint32_t>(std::min<uint64_t>(spill_bytes / sizeof(SramHeap::Entry), UINT32_MAX)));
}

SramHeap::Entry TreeUnit::top_entry(sc_time& t) { return top_in_spill(t) ? spill_.top() : heap_.top(); }

TreeUnit::Status TreeUnit::scan(std::vector<SramHeap::Entry>& out, sc_time& t) {
  const sc_time t0 = t;
  out.clear();
  ++scans_;
  const bool ok = heap_.read_all(out, cfg_.scan_burst, t) && spill_.read_all(out, cfg_.scan_burst, t);
  scanned_ += out.size();
  account(t0, t, "scan");
  return ok ? Status::Ok : Status::BusError;
}

bool TreeUnit::top_in_spill(sc_time& t) {
  if (spill_.empty()) return false;
  if (heap_.empty()) return true;
  t += cfg_.clock.cycles(cfg_.compare_cycles);
  return SramHeap::less(spill_.top(), heap_.top(), id_fn_, t);
}

Slot TreeUnit::top(sc_time& t) { return top_in_spill(t) ? spill_.top().slot : heap_.top().slot; }

TreeUnit::Status TreeUnit::push(float g, Slot s, sc_time& t) {
  const sc_time t0 = t;
  ++pushes_;
  id_error_ = false;
  bool ok;
  if (!heap_.full()) {
    ok = heap_.push({g, s}, id_fn_, t);
  } else if (!spill_.full()) {
    ++spill_pushes_;
    ok = spill_.push({g, s}, id_fn_, t);
  } else {
    return Status::HeapFull;
  }
  max_size_ = std::max<uint64_t>(max_size_, heap_.size() + spill_.size());
  account(t0, t, "push");
  return ok && !id_error_ ? Status::Ok : Status::BusError;
}

TreeUnit::Status TreeUnit::pop(sc_time& t) {
  const sc_time t0 = t;
  ++pops_;
  id_error_ = false;
  bool ok;
  if (top_in_spill(t)) {
    ++spill_pops_;
    ok = spill_.pop(id_fn_, t);
  } else {
    ok = heap_.pop(id_fn_, t);
  }
  account(t0, t, "pop");
  return ok && !id_error_ ? Status::Ok : Status::BusError;
}

void TreeUnitBase::read_state_batch(const std::vector<ReadRequest>& in, std::vector<ReadResponse>& out) {
  out.resize(in.size());
  accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].status = read_state(in[i].slot, out[i].state, t);
    out[i].done = t;
  }
}

TreeUnitBase::Status TreeUnitBase::read_state(Slot s, NodeState& st, sc_time& t) {
  ++state_reads_;
  return state_port.read(state_base_ + uint64_t(s) * accel::kNodeStateBytes, &st, sizeof st, t) == tlm::TLM_OK_RESPONSE
             ? Status::Ok
             : Status::BusError;
}

TreeUnitBase::Status TreeUnitBase::write_state(Slot s, const NodeState& st, sc_time& t) {
  ++state_writes_;
  return state_port.write(state_base_ + uint64_t(s) * accel::kNodeStateBytes, &st, sizeof st, t) == tlm::TLM_OK_RESPONSE
             ? Status::Ok
             : Status::BusError;
}

TreeUnitBase::Status TreeUnitBase::write_fields(Slot s, const NodeState& st, unsigned fields, sc_time& t) {
  static_assert(offsetof(NodeState, g) == 0 && offsetof(NodeState, parent) == 4 && offsetof(NodeState, id) == 8 &&
                offsetof(NodeState, flags) == 12);
  unsigned char en[accel::kNodeStateBytes];
  for (unsigned f = 0; f < 4; ++f)
    std::memset(en + 4 * f, (fields >> f) & 1u ? TLM_BYTE_ENABLED : TLM_BYTE_DISABLED, 4);
  ++state_writes_;
  const uint64_t addr = state_base_ + uint64_t(s) * accel::kNodeStateBytes;
  return state_port.write_enabled(addr, &st, sizeof st, en, sizeof en, t) == tlm::TLM_OK_RESPONSE
             ? Status::Ok
             : Status::BusError;
}

void TreeUnitBase::add_counters(CounterList& list, const std::string& p) const {
  list.add(p + ".pushes", pushes_);
  list.add(p + ".pops", pops_);
  list.add(p + ".spill_pushes", spill_pushes_);
  list.add(p + ".spill_pops", spill_pops_);
  list.add(p + ".max_open", max_size_);
  const Accesses a = accesses();
  list.add(p + ".heap_reads", a.heap_reads);
  list.add(p + ".heap_writes", a.heap_writes);
  list.add(p + ".spill_reads", a.spill_reads);
  list.add(p + ".spill_writes", a.spill_writes);
  list.add(p + ".state_reads", state_reads_);
  list.add(p + ".state_writes", state_writes_);
  list.add(p + ".tie_id_reads", tie_reads_);
  list.add(p + ".busy_cycles", busy_cycles_);
  list.add(p + ".scans", scans_);
  list.add(p + ".scanned_entries", scanned_);
}

void TreeUnitBase::reset_counters() {
  pushes_ = pops_ = spill_pushes_ = spill_pops_ = max_size_ = state_reads_ = state_writes_ = tie_reads_ = 0;
  busy_cycles_ = scans_ = scanned_ = 0;
  reset_accesses();
}

void TreeUnitBase::add_total_counters(CounterList& list, const std::string& prefix,
                                      const std::vector<const TreeUnitBase*>& units) {
  CounterList sum;
  for (size_t u = 0; u < units.size(); ++u) {
    CounterList one;
    units[u]->add_counters(one, prefix);
    if (u == 0) {
      sum = one;
      continue;
    }
    CounterList merged;
    for (size_t k = 0; k < one.entries().size(); ++k) {
      const auto& [name, v] = one.entries()[k];
      const uint64_t a = sum.entries()[k].second;
      merged.add(name, name == prefix + ".max_open" ? std::max(a, v) : a + v);
    }
    sum = merged;
  }
  for (const auto& e : sum.entries()) list.add(e.first, e.second);
}

void TreeUnitBase::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".scan_burst", std::to_string(d.scan_burst), "entries",
            "heap entries a wavefront scan reads per access (split, cross-tree check)", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".compare_cycles", std::to_string(d.compare_cycles), "cycles", "heap comparator");
  p.declare(n + ".init_burst_entries", std::to_string(d.init_burst_entries), "entries",
            "state entries written per access when the table is initialised", ParamSet::Range::integer(1, 65536));
}

TreeUnitBase::Config TreeUnitBase::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.compare_cycles = p.get_unsigned(n + ".compare_cycles", 0);
  c.init_burst_entries = p.get_unsigned(n + ".init_burst_entries");
  c.scan_burst = p.get_unsigned(n + ".scan_burst");
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::toolbox
