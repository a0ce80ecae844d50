#include "arborist/rtl/reorder_buffer_rtl.hpp"

#include <algorithm>
#include <stdexcept>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vreorder_buffer.h"
#include "Vreorder_buffer_offbyone.h"
#include "Vreorder_buffer_small.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::accel::Slot;

// The chip's build or the OffByOne one, or the Small one (its pair's first), each in its own
// context with an optional FST trace.
struct ReorderBufferRtl::Model {
  std::unique_ptr<VerilatedPair<Vreorder_buffer, Vreorder_buffer_offbyone>> chip;
  std::unique_ptr<VerilatedPair<Vreorder_buffer_small, Vreorder_buffer_small>> small;

  explicit Model(Variant v) {
    if (v == Variant::Small)
      small = std::make_unique<VerilatedPair<Vreorder_buffer_small, Vreorder_buffer_small>>(true, "reorder_buffer");
    else
      chip = std::make_unique<VerilatedPair<Vreorder_buffer, Vreorder_buffer_offbyone>>(v == Variant::Chip,
                                                                                        "reorder_buffer");
  }
  template <class F>
  void with(F&& f) {
    if (chip)
      chip->with(f);
    else
      small->with(f);
  }
  void eval() {
    with([](auto& v) { v.eval(); });
  }
  void trace(const std::string& path) {
    if (chip)
      chip->trace(path);
    else
      small->trace(path);
  }
  // One clock edge at trace time `at`; then every request withdrawn.
  void tick(uint64_t at) {
    if (chip)
      chip->tick(at);
    else
      small->tick(at);
    with([](auto& v) {
      v.bg_valid = v.al_valid = v.mr_valid = v.cm_valid = v.vl_valid = v.fl_valid = 0;
      v.fo_ack = v.fo_abort = 0;
      v.eval();
    });
  }
};

unsigned ReorderBufferRtl::depth(Variant v) {
  return v == Variant::Small ? ARBORIST_RTL_ROB_SMALL_DEPTH : ARBORIST_RTL_ROB_DEPTH;
}
unsigned ReorderBufferRtl::validate_cycles(Variant v) {
  return v == Variant::Small ? ARBORIST_RTL_ROB_SMALL_VALIDATE_CYCLES : ARBORIST_RTL_ROB_VALIDATE_CYCLES;
}
unsigned ReorderBufferRtl::flush_cycles(Variant v) {
  return v == Variant::Small ? ARBORIST_RTL_ROB_SMALL_FLUSH_CYCLES : ARBORIST_RTL_ROB_FLUSH_CYCLES;
}

std::string ReorderBufferRtl::config_error(const Config& c, const std::string& prefix, Variant v) {
  const auto built = [](const std::string& what, uint64_t x, unsigned b) {
    return what + "=" + std::to_string(x) + ": the RTL reorder buffer is built with " + std::to_string(b);
  };
  if (capacity_of(c) != depth(v))
    return built(prefix + ".rob_bytes", c.rob_bytes, depth(v)) + " entries of " + prefix +
           ".entry_bytes=" + std::to_string(c.entry_bytes) + " (it holds " + std::to_string(capacity_of(c)) + ")";
  if (c.validate_cycles != validate_cycles(v))
    return built(prefix + ".validate_cycles", c.validate_cycles, validate_cycles(v));
  if (c.flush_cycles != flush_cycles(v)) return built(prefix + ".flush_cycles", c.flush_cycles, flush_cycles(v));
  return {};
}

ReorderBufferRtl::ReorderBufferRtl(sc_core::sc_module_name name, const Config& cfg, Variant variant)
    : ReorderBufferBase(name, cfg), variant_(variant) {
  const std::string e = config_error(cfg_, "accel.lpe", variant);
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant);
  issued_.resize(capacity());
  ready_.resize(capacity());
  m_->with([](auto& v) {
    v.rst = 1;
    v.bg_valid = v.al_valid = v.mr_valid = v.cm_valid = v.vl_valid = v.fl_valid = 0;
    v.fo_ack = v.fo_abort = 0;
  });
  tick();
  m_->with([](auto& v) { v.rst = 0; });
  m_->eval();
  cycle_ = 0;
}

ReorderBufferRtl::~ReorderBufferRtl() = default;

void ReorderBufferRtl::trace(const std::string& path) { m_->trace(path); }

// One clock edge, stamped at the current simulated cycle (two units a cycle), after the last one.
void ReorderBufferRtl::tick() {
  const uint64_t at = std::max(2 * cfg_.clock.cycle_of(sc_core::sc_time_stamp()), trace_last_);
  m_->tick(at);
  trace_last_ = at + 2;
  ++cycle_;
}

void ReorderBufferRtl::sideband(uint64_t seq, Entry& e) const {
  e.issued = issued_[seq % issued_.size()];
  e.ready = ready_[seq % ready_.size()];
}

void ReorderBufferRtl::begin(uint32_t lookahead) {
  m_->with([&](auto& v) {
    v.bg_valid = 1;
    v.bg_lookahead = lookahead;
  });
  tick();
  std::fill(issued_.begin(), issued_.end(), sc_core::SC_ZERO_TIME);
  std::fill(ready_.begin(), ready_.end(), sc_core::SC_ZERO_TIME);
  last_cycles_ = 1;
}

vp::lpe::ReorderBufferIf::Occupancy ReorderBufferRtl::occupancy() {
  Occupancy o;
  m_->with([&](auto& v) {
    o.head = v.h_seq;
    o.tail = v.t_seq;
    o.can_issue = v.can_issue;
  });
  return o;
}

bool ReorderBufferRtl::read(uint64_t seq, Entry& out) {
  bool hit = false;
  m_->with([&](auto& v) {
    v.rd_seq = seq;
    v.eval();
    hit = v.rd_hit;
    if (!hit) return;
    out.seq = seq;
    out.z = v.rd_z;
    out.g = bits_float(v.rd_g);
    out.state = v.rd_is_ready ? State::Ready : State::Issued;
  });
  if (hit) sideband(seq, out);
  return hit;
}

bool ReorderBufferRtl::allocate(Slot z, float g, const sc_time& at, uint64_t& seq) {
  bool ok = false, wrap = false;
  m_->with([&](auto& v) {
    v.al_valid = 1;
    v.al_z = z;
    v.al_g = float_bits(g);
    v.eval();
    ok = v.al_ok;
    wrap = v.al_wrap;
    seq = v.t_seq;
  });
  tick();
  last_cycles_ = 1;
  if (!ok) return false;
  issued_[seq % issued_.size()] = ready_[seq % ready_.size()] = at;
  ++c_.issued;
  if (wrap) ++c_.wraps;
  c_.peak_in_flight = std::max(c_.peak_in_flight, occupancy().in_flight());
  return true;
}

bool ReorderBufferRtl::mark_ready(uint64_t seq, const sc_time& at) {
  bool ok = false;
  m_->with([&](auto& v) {
    v.mr_valid = 1;
    v.mr_seq = seq;
    v.eval();
    ok = v.mr_ok;
  });
  tick();
  last_cycles_ = 1;
  if (ok) ready_[seq % ready_.size()] = at;
  return ok;
}

bool ReorderBufferRtl::validate(Entry& head, sc_time& t) {
  m_->with([](auto& v) { v.vl_valid = 1; });
  tick();
  uint64_t n = 1;
  const uint64_t limit = uint64_t(validate_cycles(variant_)) + 2;
  bool done = false, hit = false;
  for (;; ++n) {
    m_->with([&](auto& v) {
      done = v.vl_done;
      if (!done) return;
      hit = v.vl_hit;
      head.seq = v.vl_seq;
      head.z = v.vl_z;
      head.g = bits_float(v.vl_g);
      head.state = v.vl_is_ready ? State::Ready : State::Issued;
    });
    tick();
    if (done) break;
    if (n > limit) {
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL did not answer a head read").c_str());
      break;
    }
  }
  last_cycles_ = n;
  t += cfg_.clock.cycles(n);
  if (hit) sideband(head.seq, head);
  return hit;
}

bool ReorderBufferRtl::commit(uint64_t seq) {
  bool ok = false;
  m_->with([&](auto& v) {
    v.cm_valid = 1;
    v.cm_seq = seq;
    v.eval();
    ok = v.cm_ok;
  });
  tick();
  last_cycles_ = 1;
  if (ok) ++c_.committed;
  return ok;
}

vp::lpe::ReorderBufferIf::FlushResult ReorderBufferRtl::flush(uint64_t from, const HandBack& back, sc_time& t) {
  bool ok = false, none = false;
  uint64_t tail = 0;
  m_->with([&](auto& v) {
    v.fl_valid = 1;
    v.fl_seq = from;
    v.eval();
    ok = v.fl_ok;
    none = v.fl_none;
    tail = v.t_seq;
  });
  tick();
  last_cycles_ = 1;
  if (!ok) return FlushResult{};
  if (none) return FlushResult{true, 0};
  // Cycle k of the flush (0: the request); an entry out in cycle k is acknowledged in it, once the
  // scheduler's hand-back has ended: the cycles from the previous event are local time.
  uint64_t k = 1, last = 0, n = 0;
  const uint64_t limit = (tail - from) * (uint64_t(flush_cycles(variant_)) + 1) + 4;
  for (;; ++k) {
    bool out = false;
    Entry e;
    m_->with([&](auto& v) {
      out = v.fo_valid;
      if (!out) return;
      e.seq = v.fo_seq;
      e.z = v.fo_z;
      e.g = bits_float(v.fo_g);
      e.state = v.fo_is_ready ? State::Ready : State::Issued;
    });
    if (!out) {
      tick();
      if (k > limit) {
        SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL did not finish a flush").c_str());
        return FlushResult{};
      }
      continue;
    }
    t += cfg_.clock.cycles(k - last);
    last = k;
    sideband(e.seq, e);
    if (!back(e, t)) {
      m_->with([](auto& v) { v.fo_abort = 1; });
      tick();
      last_cycles_ = k + 1;
      return FlushResult{};
    }
    bool done = false;
    m_->with([&](auto& v) {
      v.fo_ack = 1;
      v.eval();
      done = v.fl_done;
    });
    tick();
    ++n;
    if (done) break;
  }
  last_cycles_ = k + 1;
  c_.flushed += n;
  return FlushResult{true, n};
}

void ReorderBufferRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  ReorderBufferBase::add_counters(c_, vp::lpe::ScheduleCounters{}, list, p);
}

}  // namespace arborist::rtl
