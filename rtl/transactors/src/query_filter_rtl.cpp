#include "arborist/rtl/query_filter_rtl.hpp"

#include <algorithm>
#include <stdexcept>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vquery_filter.h"
#include "Vquery_filter_evictflip.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::kdtree::QueryFilter;

namespace {
constexpr unsigned kEntries = ARBORIST_RTL_QF_ENTRIES;
constexpr unsigned kCycles = ARBORIST_RTL_QF_CYCLES;
constexpr unsigned kMaxSet = 0xFFFFu;  // lk_set / wr_set: 16 bits (HQD_CTRL.SETS)
}  // namespace

// The chip's build or the EvictFlip one.
struct QueryFilterRtl::Model : VerilatedPair<Vquery_filter, Vquery_filter_evictflip> {
  using VerilatedPair::VerilatedPair;
};

unsigned QueryFilterRtl::max_entries() { return kEntries; }
unsigned QueryFilterRtl::cycles() { return kCycles; }

std::string QueryFilterRtl::config_error(const QueryFilter::Config& c, const std::string& prefix) {
  if (!c.used) return {};
  if (c.entries > kEntries)
    return prefix + ".history_entries=" + std::to_string(c.entries) + ": the RTL Query Filter is built with " +
           std::to_string(kEntries) + " entries at most";
  if (c.cycles != kCycles)
    return prefix + ".filter_cycles=" + std::to_string(c.cycles) + ": the RTL Query Filter is built with " +
           std::to_string(kCycles);
  return {};
}

QueryFilterRtl::QueryFilterRtl(sc_core::sc_module_name name, const QueryFilter::Config& cfg, Variant variant)
    : sc_module(name), cfg_(cfg) {
  const std::string e = config_error(cfg_, "accel.kd.hqd");
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant == Variant::Chip, "query_filter");
  m_->with([](auto& v) {
    v.rst = 1;
    v.clr = 0;
    v.lk_valid = 0;
    v.wr_valid = 0;
  });
  tick(0);
  m_->with([](auto& v) { v.rst = 0; });
  configure(1);
  c_ = QueryFilter::Counters{};
}

QueryFilterRtl::~QueryFilterRtl() = default;

void QueryFilterRtl::trace(const std::string& path) { m_->trace(path); }

// Stamped in the chip's cycles (two units a cycle); calls that come earlier in time than the
// last are stamped after it.
void QueryFilterRtl::tick(uint64_t cycle) {
  const uint64_t at = std::max(2 * cycle, trace_last_);
  m_->tick(at);
  trace_last_ = at + 2;
}

void QueryFilterRtl::configure(unsigned sets) {
  sets_ = sets;
  per_set_ = sets ? cfg_.entries / sets : 0;
  m_->with([&](auto& v) { v.per_set = per_set_; });
  clear();
}

void QueryFilterRtl::clear() {
  m_->with([](auto& v) { v.clr = 1; });
  tick(trace_last_ / 2);
  m_->with([](auto& v) {
    v.clr = 0;
    v.eval();
  });
  ++c_.clears;
}

QueryFilterRtl::Lookup QueryFilterRtl::lookup(unsigned set, vp::accel::Slot key, const sc_time& at) {
  Lookup r;
  if (set > kMaxSet) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": set " + std::to_string(set) + " has no 16-bit index").c_str());
    return r;
  }
  const uint64_t c0 = cfg_.clock.cycle_of(at);
  m_->with([&](auto& v) {
    v.lk_valid = 1;
    v.lk_set = set;
    v.lk_key = key;
  });
  bool done = false;
  for (unsigned k = 0; !done; ++k) {
    if (k > kCycles + 1) {
      SC_REPORT_ERROR(
          kMsgType,
          (std::string(name()) + ": the RTL did not answer a lookup in " + std::to_string(k) + " cycles").c_str());
      break;
    }
    tick(c0 + k);
    m_->with([&](auto& v) {
      v.lk_valid = 0;
      v.eval();
      if (!v.lk_done) return;
      done = true;
      r.hit = v.lk_hit;
      r.entry = v.lk_entry;
    });
    r.cycles = k + 1;
  }
  ++c_.lookups;
  c_.hits += r.hit;
  return r;
}

unsigned QueryFilterRtl::record(unsigned set, vp::accel::Slot key, const sc_time& at) {
  if (per_set_ == 0 || set >= sets_) return 0;  // nothing to write (as the TLM model)
  unsigned entry = 0;
  bool evict = false;
  m_->with([&](auto& v) {
    v.wr_valid = 1;
    v.wr_set = set;
    v.wr_key = key;
    v.eval();
    entry = v.wr_entry;
    evict = v.wr_evict;
  });
  tick(cfg_.clock.cycle_of(at));
  m_->with([](auto& v) {
    v.wr_valid = 0;
    v.eval();
  });
  ++c_.records;
  c_.evictions += evict;
  return entry;
}

void QueryFilterRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  QueryFilter::list_counters(list, p, c_);
}

}  // namespace arborist::rtl
