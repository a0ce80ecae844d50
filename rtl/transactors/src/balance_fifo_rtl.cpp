#include "arborist/rtl/balance_fifo_rtl.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vbalance_fifo.h"
#include "Vbalance_fifo_reversed.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::accel::NeighbourEntry;
using vp::pqr::BalanceFifo;
using vp::pqr::BalanceRequest;
using vp::pqr::BalanceResponse;

namespace {
static_assert(ARBORIST_RTL_BFIFO_IN_PER_CYCLE <= 64, "in_valid / in_ready are read as one integer");

constexpr unsigned kLaneBits = ARBORIST_RTL_BFIFO_LANES > 1 ? 64 - __builtin_clzll(ARBORIST_RTL_BFIFO_LANES - 1) : 1;

// A port's 32-bit word j and a bit field, whether Verilator made it an integer or a VlWide
// (set_word: verilated_pair.hpp).
template <class T>
uint32_t word(const T& v, unsigned j) {
  if constexpr (std::is_integral_v<T>)
    return uint32_t(uint64_t(v) >> (32 * j));
  else
    return v[j];
}
template <class T>
unsigned field(const T& v, unsigned lo, unsigned w) {
  uint64_t x;
  if constexpr (std::is_integral_v<T>) {
    x = uint64_t(v) >> lo;
  } else {
    x = uint64_t(v[lo / 32]) >> (lo % 32);
    if (lo % 32 + w > 32) x |= uint64_t(v[lo / 32 + 1]) << (32 - lo % 32);
  }
  return unsigned(x & ((uint64_t(1) << w) - 1));
}
}  // namespace

// The chip's build or the Reversed one.
struct BalanceFifoRtl::Model : VerilatedPair<Vbalance_fifo, Vbalance_fifo_reversed> {
  using VerilatedPair::VerilatedPair;
};

unsigned BalanceFifoRtl::lanes() { return ARBORIST_RTL_BFIFO_LANES; }
unsigned BalanceFifoRtl::threshold() { return ARBORIST_RTL_BFIFO_THRESHOLD; }
unsigned BalanceFifoRtl::in_per_cycle() { return ARBORIST_RTL_BFIFO_IN_PER_CYCLE; }
unsigned BalanceFifoRtl::min_round_lanes() { return ARBORIST_RTL_BFIFO_MIN_ROUND_LANES; }

std::string BalanceFifoRtl::config_error(const BalanceFifo::Config& c, const std::string& prefix) {
  const std::string e = BalanceFifo::config_error(c);
  if (!e.empty()) return e;
  if (!c.enabled) return {};
  const auto built = [](const std::string& what, uint64_t v, unsigned b) {
    return what + "=" + std::to_string(v) + ": the RTL Balance FIFO is built with " + std::to_string(b);
  };
  if (c.banks != lanes()) return built("accel.point_mem.banks", c.banks, lanes()) + " lanes (one per bank)";
  if (c.interleave != vp::MultiBankSram::Config::Word)
    return "interleave=Block: the RTL Balance FIFO decodes the lanes of a word-interleaved Point Memory";
  if (c.bank_width_bytes != 4) return built("accel.point_mem.bank_width", c.bank_width_bytes, 4) + "-byte bank rows";
  if (c.point_base != 0) return built("point_base", c.point_base, 0) + " (records from byte 0)";
  if (c.threshold != threshold()) return built(prefix + ".threshold", c.threshold, threshold());
  if (c.in_per_cycle != in_per_cycle()) return built(prefix + ".in_per_cycle", c.in_per_cycle, in_per_cycle());
  if (c.min_round_lanes != min_round_lanes())
    return built(prefix + ".min_round_lanes", c.min_round_lanes, min_round_lanes());
  return {};
}

BalanceFifoRtl::BalanceFifoRtl(sc_core::sc_module_name name, const BalanceFifo::Config& cfg, Variant variant)
    : sc_module(name), cfg_(cfg), lane_entries_(cfg_.banks, 0) {
  const std::string e = config_error(cfg_, "accel.pqr.bfifo");
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant == Variant::Chip, "balance_fifo");
  m_->with([&](auto& v) {
    v.rst = 1;
    v.in_valid = 0;
    v.in_end = 0;
    v.dims = cfg_.dims;
  });
  tick(0);
  m_->with([](auto& v) { v.rst = 0; });
  trace_last_ = 0;
}

BalanceFifoRtl::~BalanceFifoRtl() = default;

void BalanceFifoRtl::trace(const std::string& path) { m_->trace(path); }

// One clock edge at `cycle` of the current list. The trace's time is the chip's cycle (two
// units a cycle); a list that overlaps an earlier one in time (the lists of one step are
// independent streams) is stamped after it, the trace's time never going back.
void BalanceFifoRtl::tick(uint64_t cycle) {
  const uint64_t at = std::max(2 * (trace_base_ + cycle), trace_last_);
  m_->tick(at);
  trace_last_ = at + 2;
}

void BalanceFifoRtl::set_dims(unsigned dims) {
  if (dims == 0) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": set_dims(0)").c_str());
    return;
  }
  cfg_.dims = dims;
  m_->with([dims](auto& v) { v.dims = dims; });
}

void BalanceFifoRtl::balance(const std::vector<NeighbourEntry>& in, const std::vector<sc_time>& in_at,
                             const sc_time& end, std::vector<NeighbourEntry>& out, std::vector<sc_time>& out_at,
                             sc_time& t) {
  out.clear();
  out_at.clear();
  last_cycles_ = 0;
  if (in_at.size() != in.size()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": balance: " + std::to_string(in_at.size()) +
                               " arrival times for " + std::to_string(in.size()) + " entries")
                                  .c_str());
    return;
  }
  c_.entries += in.size();
  if (!cfg_.enabled) {  // pass-through, no RTL
    out = in;
    out_at = in_at;
    t = std::max(t, end);
    return;
  }
  if (in.empty()) return;
  out.reserve(in.size());
  out_at.reserve(in.size());
  const vp::accel::Clock& clk = cfg_.clock;
  const sc_time begin = t, base = clk.edge_offset(t);
  trace_base_ = clk.cycle_of(sc_core::sc_time_stamp() + base);
  const auto arrival = [&](size_t i) { return clk.cycles_between(base, in_at[i]); };
  const uint64_t end_cycle = clk.cycles_between(base, end);
  const uint64_t addr_limit = cfg_.entry_bytes >= 8 ? 0 : (uint64_t(1) << (8 * cfg_.entry_bytes));
  const unsigned ipc = in_per_cycle();
  const size_t n = in.size();
  size_t i = 0, emitted = 0;
  uint64_t k = 0, busy = 0;  // the cycle (from base); the cycles the RTL was clocked
  while (emitted < n) {
    // Offer the entries that have arrived by cycle k (at most in_per_cycle, in order).
    unsigned m = 0;
    while (i + m < n && m < ipc && arrival(i + m) <= k) ++m;
    const bool end_now = k >= end_cycle && i + m == n;
    unsigned ready = 0, count = 0;
    bool stall = false, valid = false, full = false;
    m_->with([&](auto& v) {
      v.in_valid = std::remove_reference_t<decltype(v.in_valid)>((uint64_t(1) << m) - 1);
      for (unsigned j = 0; j < ipc; ++j) {
        set_word(v.in_slot, j, j < m ? in[i + j].slot : 0u);
        set_word(v.in_cost, j, j < m ? float_bits(in[i + j].cost) : 0u);
      }
      v.in_end = end_now;
      v.eval();
      ready = unsigned(v.in_ready);
      stall = v.stall;
      valid = v.out_valid;
      full = v.out_full;
      count = v.out_count;
      c_.peak_lane_occupancy = std::max<uint64_t>(c_.peak_lane_occupancy, v.occ_max);
      unsigned accepted = 0;
      while (accepted < m && (ready >> accepted & 1u)) {
        ++lane_entries_[field(v.in_lane, accepted * kLaneBits, kLaneBits)];
        ++accepted;
      }
      ready = accepted;
      if (valid) {
        const sc_time leave = base + clk.cycles(k + 1);
        for (unsigned j = 0; j < count; ++j) {
          out.push_back({word(v.out_slot, j), bits_float(word(v.out_cost, j))});
          out_at.push_back(leave);
        }
      }
    });
    for (unsigned j = 0; j < ready; ++j) {
      if (addr_limit == 0 || in[i + j].slot < addr_limit) continue;
      ++c_.wide_addresses;
      if (!warned_wide_) {
        warned_wide_ = true;
        SC_REPORT_WARNING(kMsgType,
                          (std::string(name()) + ": slot " + std::to_string(in[i + j].slot) + " does not fit a " +
                           std::to_string(cfg_.entry_bytes) + "-byte Balance FIFO entry")
                              .c_str());
      }
    }
    if (stall) ++c_.full_lane_stalls;
    if (valid) {
      ++c_.rounds;
      if (full) ++c_.full_rounds;
      if (stall && !full) ++c_.pressure_rounds;
      emitted += count;
    }
    tick(k);
    ++busy;
    i += ready;
    // A cycle that offers entries takes one or stalls (and emits a round); an idle cycle is
    // followed by one that offers or flushes: more cycles than that is an RTL that hangs.
    if (emitted > n || busy > 4 * uint64_t(n) + 2) {
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL " +
                                 (emitted > n ? "emitted more entries than it was given"
                                              : "did not drain a list of " + std::to_string(n) + " entries"))
                                    .c_str());
      break;
    }
    // Nothing offered and no round: the state holds until the next arrival or the list's end.
    if (m == 0 && !valid)
      k = std::max(k + 1, i < n ? arrival(i) : end_cycle);
    else
      ++k;
  }
  last_cycles_ = k;
  t = base + clk.cycles(k);
  c_.cycles += clk.cycles_between(begin, t);
}

void BalanceFifoRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  // The reachable lanes, as the RTL decodes them from dims (a disabled FIFO's loads are 0).
  std::vector<bool> reach(cfg_.banks, false);
  m_->with([&](auto& v) {
    v.eval();
    for (unsigned l = 0; l < lanes() && l < cfg_.banks; ++l) reach[l] = field(v.reach_mask, l, 1);
  });
  BalanceFifo::list_counters(list, p, cfg_, c_, lane_entries_, reach);
}

void BalanceFifoRtl::reset_counters() {
  c_ = BalanceFifo::Counters{};
  std::fill(lane_entries_.begin(), lane_entries_.end(), uint64_t(0));
}

}  // namespace arborist::rtl
