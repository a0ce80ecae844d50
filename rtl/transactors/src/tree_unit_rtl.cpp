#include "arborist/rtl/tree_unit_rtl.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vtree_unit_heap.h"
#include "Vtree_unit_heap_tieflip.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::accel::Slot;
using vp::toolbox::SramHeap;

namespace {
// tree_unit_heap.sv's commands.
enum Op : unsigned { kClear = 0, kPush = 1, kPop = 2, kTop = 3, kScan = 4 };
}  // namespace

// The chip's build or the TieFlip one.
struct TreeUnitRtl::Model : VerilatedPair<Vtree_unit_heap, Vtree_unit_heap_tieflip> {
  using VerilatedPair::VerilatedPair;
};

unsigned TreeUnitRtl::depth() { return ARBORIST_RTL_HEAP_DEPTH; }
unsigned TreeUnitRtl::compare_cycles() { return ARBORIST_RTL_HEAP_COMPARE_CYCLES; }

std::string TreeUnitRtl::config_error(const Config& c, const std::string& prefix) {
  if (c.heap_bytes != depth() * sizeof(SramHeap::Entry))
    return "accel.heap_mem.size=" + std::to_string(c.heap_bytes) + ": the RTL Tree Unit heap is built for " +
           std::to_string(depth()) + " entries (" + std::to_string(depth() * sizeof(SramHeap::Entry)) + " bytes)";
  if (c.compare_cycles != compare_cycles())
    return prefix + ".compare_cycles=" + std::to_string(c.compare_cycles) + ": the RTL Tree Unit heap is built with " +
           std::to_string(compare_cycles());
  if (c.scan_burst < 1 || c.scan_burst > 65536)
    return prefix + ".scan_burst=" + std::to_string(c.scan_burst) + ": the RTL Tree Unit heap takes 1..65536";
  return {};
}

TreeUnitRtl::TreeUnitRtl(sc_core::sc_module_name name, const Config& cfg, Variant variant) : TreeUnitBase(name, cfg) {
  const std::string e = config_error(cfg_, "accel.tree");
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant == Variant::Chip, "tree_unit_heap");
  m_->with([](auto& v) {
    v.rst = 1;
    v.cmd_valid = 0;
    v.mem_rsp_valid = 0;
    v.id_rsp_valid = 0;
  });
  tick();
  m_->with([](auto& v) { v.rst = 0; });
}

TreeUnitRtl::~TreeUnitRtl() = default;

void TreeUnitRtl::trace(const std::string& path) { m_->trace(path); }

void TreeUnitRtl::tick() {
  // The trace's time: the cycle the unit is at, in the clock's periods from time 0, never
  // going back (a call may start before the end of the one before it in simulated time).
  m_->tick(2 * (trace_base_ + cycle_));
  ++cycle_;
}

TreeUnitRtl::Outcome TreeUnitRtl::run(unsigned op, float g, Slot slot, sc_time& t, std::vector<SramHeap::Entry>* out) {
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(now + t);
  trace_base_ = std::max(cfg_.clock.cycle_of(start), trace_next_);
  cycle_ = 0;
  m_->with([&](auto& v) {
    v.cmd_valid = 1;
    v.cmd_op = op;
    v.cmd_g = float_bits(g);
    v.cmd_slot = slot;
    v.cmd_spill_base = spill_base_;
    v.cmd_spill_cap = static_cast<uint32_t>(spill_cap_);
    v.cmd_scan_burst = cfg_.scan_burst;
  });
  // The response in flight (one at a time): a memory access or an id read, due at `due`.
  enum class Wait { None, Mem, Id } wait = Wait::None;
  sc_time due;
  SramHeap::Entry rsp[2]{};
  bool rsp_err = false;
  uint32_t rsp_id = 0;
  size_t level_first = 0;  // a scan: where the level's entries start in `out`
  Outcome o;
  bool served = false;  // a request was served
  const unsigned idle_limit = compare_cycles() + 2;
  unsigned idle = 0;  // cycles without a response in flight
  for (uint64_t k = 0;; ++k) {
    const sc_time tk = start + cfg_.clock.cycles(k);
    const bool mem_in = wait == Wait::Mem && due <= tk, id_in = wait == Wait::Id && due <= tk;
    if (mem_in || id_in) wait = Wait::None;
    bool done = false;
    m_->with([&](auto& v) {
      v.mem_rsp_valid = mem_in;
      v.mem_rsp_err = rsp_err;
      v.mem_rsp_g0 = float_bits(rsp[0].g);
      v.mem_rsp_slot0 = rsp[0].slot;
      v.mem_rsp_g1 = float_bits(rsp[1].g);
      v.mem_rsp_slot1 = rsp[1].slot;
      v.id_rsp_valid = id_in;
      v.id_rsp_id = rsp_id;
      v.eval();
      // A request raised now is served at this cycle's edge; before any response, at the call's
      // local time plus the cycles so far (the memory takes it at the edge either way).
      sc_time at = served ? tk - now : t + cfg_.clock.cycles(k);
      if (v.mem_req_valid) {
        const bool spill = v.mem_req_spill, write = v.mem_req_write;
        vp::accel::MemPort& port = spill ? spill_port : heap_port;
        const uint64_t addr = v.mem_req_addr;
        const uint32_t n = v.mem_req_entries;
        tlm::tlm_response_status r;
        if (write) {
          const SramHeap::Entry e{bits_float(v.mem_req_g), v.mem_req_slot};
          ++(spill ? acc_.spill_writes : acc_.heap_writes);
          r = port.write(addr, &e, sizeof e, at);
        } else if (out) {  // a scan: the level's entries go to the caller, in array order
          const uint64_t base = spill ? spill_base_ : 0;
          const uint64_t i = (addr - base) / sizeof(SramHeap::Entry);
          if (i == 0) {
            level_first = out->size();
            out->resize(level_first + (spill ? v.spill_size : v.heap_size));
          }
          ++(spill ? acc_.spill_reads : acc_.heap_reads);
          r = port.read(addr, out->data() + level_first + i, n * sizeof(SramHeap::Entry), at);
        } else {
          ++(spill ? acc_.spill_reads : acc_.heap_reads);
          r = port.read(addr, rsp, n * sizeof(SramHeap::Entry), at);
        }
        rsp_err = r != tlm::TLM_OK_RESPONSE;
        served = true;
        wait = Wait::Mem;
        due = now + at;
      } else if (v.id_req_valid) {
        rsp_id = id_of(v.id_req_slot, at);
        served = true;
        wait = Wait::Id;
        due = now + at;
      }
      done = v.done;
      if (done) {
        o.full = v.done_full;
        o.err = v.done_err;
        o.spill = v.done_spill;
      }
    });
    tick();
    m_->with([](auto& v) { v.cmd_valid = 0; });
    if (done) {
      last_cycles_ = k;
      // After a request: its last response's completion (the cycle of done, but for an access
      // the memory refuses at once, which the RTL sees a cycle later); without one, the
      // command's cycles from the local time it was issued at (the compare stage of a top), as
      // the TLM model counts them.
      t = served ? due - now : t + cfg_.clock.cycles(k);
      break;
    }
    idle = wait == Wait::None ? idle + 1 : 0;
    if (idle > idle_limit) {
      SC_REPORT_ERROR(
          kMsgType,
          (std::string(name()) + ": the RTL never raised done (command " + std::to_string(op) + ")").c_str());
      break;
    }
  }
  trace_next_ = trace_base_ + cycle_;
  return o;
}

void TreeUnitRtl::begin_heap(uint64_t spill_base, uint64_t spill_bytes) {
  spill_base_ = spill_base;
  spill_cap_ = std::min<uint64_t>(spill_bytes / sizeof(SramHeap::Entry), std::numeric_limits<uint32_t>::max());
  sc_time t = sc_core::SC_ZERO_TIME;
  run(kClear, 0.0f, 0, t);
}

bool TreeUnitRtl::empty() const { return size() == 0; }

uint32_t TreeUnitRtl::size() const {
  uint32_t n = 0;
  m_->with([&](auto& v) { n = v.heap_size + v.spill_size; });
  return n;
}

SramHeap::Entry TreeUnitRtl::top_entry(sc_time& t) {
  const bool spill = run(kTop, 0.0f, 0, t).spill;
  SramHeap::Entry e{};
  m_->with([&](auto& v) {
    e = spill ? SramHeap::Entry{bits_float(v.spill_top_g), v.spill_top_slot}
              : SramHeap::Entry{bits_float(v.heap_top_g), v.heap_top_slot};
  });
  return e;
}

Slot TreeUnitRtl::top(sc_time& t) { return top_entry(t).slot; }

TreeUnitRtl::Status TreeUnitRtl::scan(std::vector<SramHeap::Entry>& out, sc_time& t) {
  const sc_time t0 = t;
  out.clear();
  ++scans_;
  const bool err = run(kScan, 0.0f, 0, t, &out).err;
  scanned_ += out.size();
  account(t0, t, "scan");
  return err ? Status::BusError : Status::Ok;
}

TreeUnitRtl::Status TreeUnitRtl::push(float g, Slot s, sc_time& t) {
  const sc_time t0 = t;
  ++pushes_;
  id_error_ = false;
  const Outcome o = run(kPush, g, s, t);
  if (o.full) return Status::HeapFull;
  if (o.spill) ++spill_pushes_;
  max_size_ = std::max<uint64_t>(max_size_, size());
  account(t0, t, "push");
  return !o.err && !id_error_ ? Status::Ok : Status::BusError;
}

TreeUnitRtl::Status TreeUnitRtl::pop(sc_time& t) {
  const sc_time t0 = t;
  ++pops_;
  id_error_ = false;
  const Outcome o = run(kPop, 0.0f, 0, t);
  if (o.spill) ++spill_pops_;
  account(t0, t, "pop");
  return !o.err && !id_error_ ? Status::Ok : Status::BusError;
}

}  // namespace arborist::rtl
