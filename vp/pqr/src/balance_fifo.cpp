#include "arborist/vp/pqr/balance_fifo.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp::pqr {

using accel::NeighbourEntry;
using accel::Slot;
using sc_core::sc_time;

namespace {

const BalanceFifo::Config& checked(const char* name, const BalanceFifo::Config& c) {
  const std::string e = BalanceFifo::config_error(c);
  if (!e.empty()) throw std::invalid_argument(std::string(name) + ": " + e);
  return c;
}

}  // namespace

std::string BalanceFifo::config_error(const Config& c) {
  if (c.banks == 0) return "banks is 0";
  if (c.bank_width_bytes == 0) return "bank_width_bytes is 0";
  if (c.interleave == MultiBankSram::Config::Block && (c.point_memory_bytes == 0 || c.point_memory_bytes % c.banks != 0))
    return "point_memory_bytes is not a non-zero multiple of banks (Block interleave)";
  if (c.dims == 0) return "dims is 0";
  if (c.threshold == 0) return "threshold is 0";
  if (c.entry_bytes == 0) return "entry_bytes is 0";
  if (c.in_per_cycle == 0) return "in_per_cycle is 0";
  if (uint64_t(c.banks) * c.threshold * c.entry_bytes != c.storage_bytes)
    return "storage_bytes (" + std::to_string(c.storage_bytes) + ") != banks * threshold * entry_bytes (" +
           std::to_string(uint64_t(c.banks) * c.threshold * c.entry_bytes) + ")";
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period is 0";
  return {};
}

BalanceFifo::BalanceFifo(sc_core::sc_module_name name) : BalanceFifo(name, Config()) {}

BalanceFifo::BalanceFifo(sc_core::sc_module_name name, const Config& config)
    : sc_module(name), cfg_(checked(name, config)), lane_entries_(cfg_.banks, 0),
      ring_(size_t(cfg_.banks) * cfg_.threshold),
      head_(cfg_.banks, 0),
      count_(cfg_.banks, 0) {
  // The usual geometry (powers of two) decodes a lane without a division per entry.
  const unsigned w = cfg_.bank_width_bytes, b = cfg_.banks;
  if ((w & (w - 1)) == 0 && (b & (b - 1)) == 0) width_shift_ = __builtin_ctz(w);
  reachable_ = count_reachable();
}

// Lanes the layout can reach: with word interleave a record starts on a multiple of dims * 4
// bytes, so e.g. even dims never start a record in an odd bank.
std::vector<bool> BalanceFifo::reachable_lanes() const {
  std::vector<bool> r(cfg_.banks, cfg_.interleave == MultiBankSram::Config::Block);
  if (cfg_.interleave == MultiBankSram::Config::Word)
    for (uint64_t s = 0; s < uint64_t(cfg_.banks) * cfg_.bank_width_bytes; ++s) r[lane_of(Slot(s))] = true;
  return r;
}

unsigned BalanceFifo::count_reachable() const {
  unsigned n = 0;
  for (bool b : reachable_lanes()) n += b;
  return n;
}

void BalanceFifo::set_dims(unsigned dims) {
  if (dims == 0) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": set_dims(0)").c_str());
    return;
  }
  cfg_.dims = dims;
  reachable_ = count_reachable();
}

unsigned BalanceFifo::lane_of(Slot slot) const {
  const uint64_t addr = cfg_.point_base + uint64_t(slot) * cfg_.dims * 4u;
  if (cfg_.interleave == MultiBankSram::Config::Block)
    return unsigned((addr / (cfg_.point_memory_bytes / cfg_.banks)) % cfg_.banks);
  if (width_shift_ >= 0) return unsigned((addr >> width_shift_) & (cfg_.banks - 1));
  return unsigned((addr / cfg_.bank_width_bytes) % cfg_.banks);
}

void BalanceFifo::balance(const std::vector<NeighbourEntry>& in, std::vector<NeighbourEntry>& out, sc_time& t) {
  run(in, nullptr, t, out, nullptr, t);
}

void BalanceFifo::balance(const std::vector<NeighbourEntry>& in, const std::vector<sc_time>& in_at, const sc_time& end,
                          std::vector<NeighbourEntry>& out, std::vector<sc_time>& out_at, sc_time& t) {
  if (in_at.size() != in.size()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": balance: " + std::to_string(in_at.size()) +
                               " arrival times for " + std::to_string(in.size()) + " entries").c_str());
    return;
  }
  run(in, &in_at, end, out, &out_at, t);
}

void BalanceFifo::run(const std::vector<NeighbourEntry>& in, const std::vector<sc_time>* in_at, const sc_time& end,
                      std::vector<NeighbourEntry>& out, std::vector<sc_time>* out_at, sc_time& t) {
  out.clear();
  if (out_at) out_at->clear();
  c_.entries += in.size();
  if (!cfg_.enabled) {
    out = in;
    if (out_at) *out_at = *in_at;
    if (in_at) t = std::max(t, end);
    return;
  }
  if (in.empty()) return;
  const size_t n = in.size();
  const unsigned L = cfg_.banks, depth = cfg_.threshold, per_cycle = cfg_.in_per_cycle;
  const sc_time begin = t, base = cfg_.clock.edge_offset(t);
  // One pass over the input: each entry's lane and the cycle (from base) it can first be
  // accepted in (Clock::cycles_between, in ticks). Every entry is accepted once: its lane's
  // load and the wide-address check are counted here.
  const uint64_t period = cfg_.clock.period.value(), base_v = base.value();
  const auto cycles_from_base = [&](const sc_time& x) -> uint64_t {
    const uint64_t v = x.value();
    if (v <= base_v) return 0;
    const uint64_t d = v - base_v;
    return d / period + (d % period != 0);
  };
  const uint64_t addr_limit = cfg_.entry_bytes >= 8 ? 0 : (uint64_t(1) << (8 * cfg_.entry_bytes));
  // The usual layout (word interleave, powers of two) decodes a lane with a shift and a mask.
  const bool fast_lane = cfg_.interleave == MultiBankSram::Config::Word && width_shift_ >= 0;
  const uint64_t point_base = cfg_.point_base, record = uint64_t(cfg_.dims) * 4u;
  const unsigned shift = fast_lane ? unsigned(width_shift_) : 0, lane_mask = L - 1;
  uint64_t* const lane_entries = lane_entries_.data();
  arrival_.resize(n);
  lane_.resize(n);
  uint64_t* const arrival = arrival_.data();
  unsigned* const lane = lane_.data();
  for (size_t j = 0; j < n; ++j) {
    const Slot slot = in[j].slot;
    arrival[j] = in_at ? cycles_from_base((*in_at)[j]) : 0;
    const unsigned l = fast_lane ? unsigned(((point_base + uint64_t(slot) * record) >> shift) & lane_mask) : lane_of(slot);
    lane[j] = l;
    ++lane_entries[l];
    if (addr_limit != 0 && slot >= addr_limit) {
      ++c_.wide_addresses;
      if (!warned_wide_) {
        warned_wide_ = true;
        SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": slot " + std::to_string(slot) + " does not fit a " +
                                     std::to_string(cfg_.entry_bytes) + "-byte Balance FIFO entry")
                                        .c_str());
      }
    }
  }
  const unsigned want = cfg_.min_round_lanes == 0 ? reachable_ : std::min(cfg_.min_round_lanes, reachable_);
  const uint64_t end_cycle = in_at ? cycles_from_base(end) : 0;  // the flush's first cycle

  // Each lane is a FIFO: ring_[l * depth ...] holds its entries, head_[l] the next one out;
  // mask_ has bit l set while lane l holds an entry.
  std::fill(head_.begin(), head_.end(), 0u);
  std::fill(count_.begin(), count_.end(), 0u);
  mask_.assign((L + 63) / 64, 0);
  NeighbourEntry* const ring = ring_.data();
  unsigned* const head = head_.data();
  unsigned* const count = count_.data();
  uint64_t* const mask = mask_.data();
  const size_t words = mask_.size();
  out.assign(in.begin(), in.end());  // sized by a copy; every entry is overwritten in output order
  NeighbourEntry* const o = out.data();
  if (out_at) out_at->resize(n);
  sc_time* const o_at = out_at ? out_at->data() : nullptr;
  unsigned peak = unsigned(std::min<uint64_t>(c_.peak_lane_occupancy, depth));
  uint64_t full_lane_stalls = 0, rounds = 0, full_rounds = 0, pressure_rounds = 0;

  size_t i = 0, held = 0, emitted = 0;
  unsigned nonempty = 0;
  uint64_t k = 0;  // the current cycle, from base
  while (i < n || held > 0) {
    // Nothing can leave before the next entry arrives: skip the idle cycles.
    if (nonempty < want) k = std::max(k, i < n ? arrival[i] : end_cycle);
    // Accept up to per_cycle arrived entries, in order, until one meets a full lane.
    const size_t stop = std::min<size_t>(n, i + per_cycle);
    bool stalled = false;
    for (; i < stop && arrival[i] <= k; ++i) {
      const unsigned l = lane[i];
      const unsigned c = count[l];
      if (c >= depth) {
        stalled = true;
        ++full_lane_stalls;
        break;
      }
      if (c == 0) {
        ++nonempty;
        mask[l >> 6] |= uint64_t(1) << (l & 63);
      }
      unsigned tail = head[l] + c;
      if (tail >= depth) tail -= depth;
      ring[size_t(l) * depth + tail] = in[i];
      count[l] = c + 1;
      peak = std::max(peak, c + 1);
      ++held;
    }
    // Emit a round when it is complete (every lane the layout can reach has an entry), when
    // the input stalled on a full lane, or once the input has ended (flush).
    const bool full = nonempty >= want;
    if (full || stalled || (i == n && k >= end_cycle)) {
      const size_t first = emitted;
      // The head of every non-empty lane, in ascending lane order.
      for (size_t w = 0; w < words; ++w) {
        for (uint64_t m = mask[w]; m != 0; m &= m - 1) {
          const unsigned l = unsigned(w * 64) + unsigned(__builtin_ctzll(m));
          o[emitted++] = ring[size_t(l) * depth + head[l]];
          if (++head[l] == depth) head[l] = 0;
          if (--count[l] == 0) {
            --nonempty;
            mask[w] &= ~(uint64_t(1) << (l & 63));
          }
        }
      }
      if (o_at) std::fill(o_at + first, o_at + emitted, base + cfg_.clock.cycles(k + 1));
      held -= emitted - first;
      ++rounds;
      if (full) ++full_rounds;
      if (stalled && !full) ++pressure_rounds;
    }
    ++k;
  }
  c_.peak_lane_occupancy = std::max<uint64_t>(c_.peak_lane_occupancy, peak);
  c_.full_lane_stalls += full_lane_stalls;
  c_.rounds += rounds;
  c_.full_rounds += full_rounds;
  c_.pressure_rounds += pressure_rounds;
  t = base + cfg_.clock.cycles(k);
  c_.cycles += cfg_.clock.cycles_between(begin, t);
}

void BalanceFifo::add_counters(CounterList& list, const std::string& prefix) const {
  list_counters(list, prefix, cfg_, c_, lane_entries_, reachable_lanes());
}

void BalanceFifo::list_counters(CounterList& list, const std::string& prefix, const Config& cfg, const Counters& c,
                                const std::vector<uint64_t>& lane_entries, const std::vector<bool>& reachable) {
  uint64_t mx = 0, mn = UINT64_MAX;
  for (unsigned l = 0; l < cfg.banks; ++l) {
    mx = std::max(mx, lane_entries[l]);
    if (reachable[l]) mn = std::min(mn, lane_entries[l]);
  }
  if (mn == UINT64_MAX) mn = 0;
  list.add(prefix + ".entries", c.entries);
  list.add(prefix + ".rounds", c.rounds);
  list.add(prefix + ".full_rounds", c.full_rounds);
  list.add(prefix + ".pressure_rounds", c.pressure_rounds);
  list.add(prefix + ".full_lane_stalls", c.full_lane_stalls);
  list.add(prefix + ".peak_lane_occupancy", c.peak_lane_occupancy);
  list.add(prefix + ".cycles", c.cycles);
  list.add(prefix + ".wide_addresses", c.wide_addresses);
  list.add(prefix + ".lane_entries_max", mx);
  list.add(prefix + ".lane_entries_min", mn);
  list.add(prefix + ".storage_bytes", cfg.storage_bytes);
  list.add(prefix + ".side_bytes", uint64_t(cfg.banks) * cfg.threshold * sizeof(float));
}

void BalanceFifo::reset_counters() {
  c_ = Counters{};
  std::fill(lane_entries_.begin(), lane_entries_.end(), uint64_t(0));
}

void BalanceFifo::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".enabled", d.enabled ? "true" : "false", "bool",
            "PQR Balance FIFO (off: addresses enter the cache in search order)");
  p.declare(n + ".threshold", std::to_string(d.threshold), "entries", "Balance FIFO lane depth", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".in_per_cycle", std::to_string(d.in_per_cycle), "entries", "Balance FIFO: entries accepted per cycle", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".min_round_lanes", std::to_string(d.min_round_lanes), "count",
            "Balance FIFO: a drain round goes once this many lanes hold entries (0: every reachable lane)",
            ParamSet::Range::integer(0, 1024));
}

BalanceFifo::Config BalanceFifo::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.enabled = p.get_bool(n + ".enabled");
  c.threshold = p.get_unsigned(n + ".threshold");
  c.in_per_cycle = p.get_unsigned(n + ".in_per_cycle");
  c.min_round_lanes = p.get_unsigned(n + ".min_round_lanes", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::pqr
