#include "arborist/rtl/query_identifier_rtl.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <type_traits>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vquery_identifier.h"
#include "Vquery_identifier_treeflip.h"
// clang-format on

#include "arborist/vp/common/issue_order.hpp"
#include "arborist/vp/common/limits.hpp"

namespace arborist::rtl {

using sc_core::sc_time;
using vp::accel::NeighbourEntry;
using vp::accel::NodeState;
using vp::pqr::IdentifyRequest;
using vp::pqr::IdentifyResponse;
using vp::pqr::Origin;
using vp::pqr::QueryIdentifier;
using vp::pqr::ValidQuery;

namespace {
constexpr unsigned kWidth = ARBORIST_RTL_QID_WIDTH;
constexpr unsigned kRecordWords = ARBORIST_RTL_QID_MAX_DIMS;
// The lane ports are Verilated as VlWide (more than 64 bits), the masks as one integer.
static_assert(kWidth >= 3 && kWidth <= 64, "the transactor drives WIDTH 3..64");
static_assert(kRecordWords == unsigned(vp::kMaxDims), "the RTL's record is the chip's largest (kMaxDims words)");

uint64_t lane_mask(unsigned m) { return m >= 64 ? ~uint64_t(0) : (uint64_t(1) << m) - 1; }
template <class W>
uint64_t addr64(const W& w, unsigned j) {
  return uint64_t(w[2 * j]) | uint64_t(w[2 * j + 1]) << 32;
}
}  // namespace

// The chip's build or the TreeFlip one.
struct QueryIdentifierRtl::Model : VerilatedPair<Vquery_identifier, Vquery_identifier_treeflip> {
  using VerilatedPair::VerilatedPair;
};

unsigned QueryIdentifierRtl::width() { return kWidth; }
unsigned QueryIdentifierRtl::check_cycles() { return ARBORIST_RTL_QID_CHECK_CYCLES; }

std::string QueryIdentifierRtl::config_error(const QueryIdentifier::Config& c, const std::string& prefix) {
  const std::string e = QueryIdentifier::config_error(c);
  if (!e.empty()) return e;
  const auto built = [](const std::string& what, uint64_t v, unsigned b) {
    return what + "=" + std::to_string(v) + ": the RTL Query Identifier is built with " + std::to_string(b);
  };
  if (c.enabled && c.width != width()) return built(prefix + ".width", c.width, width()) + " lanes";
  if (c.check_cycles != check_cycles()) return built(prefix + ".check_cycles", c.check_cycles, check_cycles());
  return {};
}

QueryIdentifierRtl::QueryIdentifierRtl(sc_core::sc_module_name name, const QueryIdentifier::Config& cfg,
                                       Variant variant)
    : sc_module(name),
      points("points"),
      states("states"),
      cfg_(cfg),
      list_fifo_(vp::pqr::BoundedFifo::Config{std::max(1u, cfg.list_entries), cfg.clock}) {
  const std::string e = config_error(cfg_, "accel.pqr.qid");
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant == Variant::Chip, "query_identifier");
  m_->with([](auto& v) {
    v.rst = 1;
    v.in_valid = 0;
    v.rsp_valid = 0;
  });
  tick(0);
  m_->with([](auto& v) { v.rst = 0; });
}

QueryIdentifierRtl::~QueryIdentifierRtl() = default;

void QueryIdentifierRtl::trace(const std::string& path) { m_->trace(path); }

// One clock edge at `cycle` of the current list, stamped in the chip's cycles (two units a
// cycle); a list that overlaps an earlier one in time is stamped after it.
void QueryIdentifierRtl::tick(uint64_t cycle) {
  const uint64_t at = std::max(2 * (trace_base_ + cycle), trace_last_);
  m_->tick(at);
  trace_last_ = at + 2;
}

bool QueryIdentifierRtl::identify(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at, int dims,
                                  std::vector<ValidQuery>& out, sc_time& t) {
  return run(list, at, dims, nullptr, out, t);
}

bool QueryIdentifierRtl::identify(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at, int dims,
                                  const Origin& z, std::vector<ValidQuery>& out, sc_time& t) {
  return run(list, at, dims, &z, out, t);
}

void QueryIdentifierRtl::identify_batch(const std::vector<IdentifyRequest>& in, int dims,
                                        std::vector<IdentifyResponse>& out) {
  out.resize(in.size());
  vp::accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].valid.clear();
    out[i].ok = run(*in[i].list, *in[i].at, dims, in[i].origin, out[i].valid, t);
    out[i].done = t;
  }
}

bool QueryIdentifierRtl::run(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at, int dims,
                             const Origin* z, std::vector<ValidQuery>& out, sc_time& t) {
  out.clear();
  groups_.clear();
  last_cycles_ = 0;
  if (at.size() != list.size()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": identify: " + std::to_string(at.size()) +
                               " arrival times for " + std::to_string(list.size()) + " entries")
                                  .c_str());
    return false;
  }
  if (dims < 1 || dims > vp::kMaxDims) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": dims " + std::to_string(dims) + " outside 1.." +
                               std::to_string(vp::kMaxDims))
                                  .c_str());
    return true;
  }
  if (list.empty()) return true;
  const uint64_t errors0 = c_.errors;
  const vp::accel::Clock& clk = cfg_.clock;
  const size_t n = list.size();
  // The entries a group can take: the lanes (one in the baseline), and no more than the list
  // storage holds.
  const bool bounded = cfg_.list_entries > 0;
  const size_t lanes = cfg_.enabled ? width() : 1;
  const size_t cap = bounded ? std::min<size_t>(lanes, cfg_.list_entries) : lanes;
  const sc_time begin = t, base = clk.edge_offset(t);
  trace_base_ = clk.cycle_of(sc_core::sc_time_stamp() + base);
  const vp::pqr::BoundedFifo::Counters f0 = list_fifo_.counters();
  if (bounded) {
    list_fifo_.begin();
    in_at_.resize(n);
  }
  const auto arrival = [&](size_t i) { return clk.cycles_between(base, bounded ? in_at_[i] : at[i]); };
  m_->with([&](auto& v) {
    v.dims = unsigned(dims);
    v.point_base = cfg_.point_base;
    v.state_base = cfg_.state_base;
    v.multi = z != nullptr;
    v.overriding = z != nullptr && z->overriding;
    v.z_tree = z ? z->tree : 0u;
    v.z_g = z ? float_bits(z->g) : 0u;
  });

  // The group whose reads are out: its data, the cycle it is back, the cycle it issued.
  std::array<uint32_t, kWidth * kRecordWords> rec{};
  std::array<uint32_t, kWidth * 4> st{};
  uint64_t ok = 0, back = 0;
  bool pending = false;
  size_t next_out = 0;  // the next group to leave
  size_t g = 0, pushed = 0;
  uint64_t k = 0, last_out = 0, steps = 0;
  bool draining = false;
  const uint64_t max_steps = (uint64_t(n) + 2) * (uint64_t(check_cycles()) + 3);
  for (;;) {
    if (bounded)
      for (; pushed < std::min(n, g + cap); ++pushed) in_at_[pushed] = list_fifo_.push(at[pushed]);
    // Nothing moves until the data is back, or (nothing out) until the next entry is there.
    if (!draining) {
      if (pending)
        k = std::max(k, back);
      else if (g < n)
        k = std::max(k, arrival(g));
    }
    unsigned m = 0;
    while (g + m < n && m < cap && arrival(g + m) <= k) ++m;
    const bool rsp_now = pending && back == k;
    if (rsp_now) pending = false;
    unsigned taken = 0;
    m_->with([&](auto& v) {
      v.in_valid = std::remove_reference_t<decltype(v.in_valid)>(lane_mask(m));
      for (unsigned j = 0; j < kWidth; ++j) {
        v.in_slot[j] = j < m ? list[g + j].slot : 0u;
        v.in_cost[j] = j < m ? float_bits(list[g + j].cost) : 0u;
      }
      v.rsp_valid = rsp_now;
      if (rsp_now) {
        v.rsp_ok = std::remove_reference_t<decltype(v.rsp_ok)>(ok);
        for (unsigned w = 0; w < rec.size(); ++w) v.rsp_point[w] = rec[w];
        for (unsigned w = 0; w < st.size(); ++w) v.rsp_state[w] = st[w];
      }
      v.eval();
      // The valid queries of a group whose compare ends this cycle leave at its end.
      if (v.out_valid) {
        const uint64_t mask = uint64_t(v.out_mask);
        for (unsigned j = 0; j < kWidth; ++j) {
          if (!(mask >> j & 1u)) continue;
          ValidQuery q;
          q.slot = v.out_slot[j];
          q.cost = bits_float(v.out_cost[j]);
          for (unsigned w = 0; w < kRecordWords; ++w) q.point[w] = bits_float(v.out_point[j * kRecordWords + w]);
          uint32_t words[4];
          for (unsigned w = 0; w < 4; ++w) words[w] = v.out_state[j * 4 + w];
          std::memcpy(&q.state, words, sizeof q.state);
          q.at = base + clk.cycles(k + 1);
          out.push_back(q);
        }
        last_out = k + 1;
        if (next_out < groups_.size()) groups_[next_out++].leave = k + 1;
      }
      if (!v.rd_valid) return;
      // The group's reads, issued this cycle, lane by lane: the record, then the state.
      const uint64_t lanes_on = uint64_t(v.rd_mask);
      taken = unsigned(__builtin_popcountll(uint64_t(v.in_ready)));
      const uint32_t record = v.rd_point_bytes;
      const sc_time issue = base + clk.cycles(k);
      sc_time done = issue, fastest = sc_core::sc_max_time();
      ok = 0;
      rec.fill(0);
      for (unsigned j = 0; j < kWidth; ++j) {
        if (!(lanes_on >> j & 1u)) continue;
        sc_time tp = issue, ts = issue;
        const auto rp = points.read(addr64(v.rd_point_addr, j), &rec[j * kRecordWords], record, tp);
        const auto rs = states.read(addr64(v.rd_state_addr, j), &st[j * 4], vp::accel::kNodeStateBytes, ts);
        const bool good = rp == tlm::TLM_OK_RESPONSE && rs == tlm::TLM_OK_RESPONSE;
        if (good) ok |= uint64_t(1) << j;
        if (!good && c_.errors++ == 0)
          SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": read of slot " + std::to_string(v.in_slot[j]) +
                                       " failed (entry not valid; later failures are only counted)")
                                          .c_str());
        done = std::max({done, tp, ts});
        fastest = std::min({fastest, tp, ts});
      }
      const unsigned reads = unsigned(__builtin_popcountll(lanes_on));
      c_.point_reads += reads;
      c_.state_reads += reads;
      ++c_.groups;
      c_.stall_cycles += clk.cycles_between(fastest, done);
      // The RTL takes a group's data a cycle after its issue at the earliest (as the TLM
      // model: a group whose reads all fail at once still takes that cycle).
      back = std::max(clk.cycles_between(base, done), k + 1);
      groups_.push_back({k, back, 0, reads});
      pending = true;
    });
    if (taken != 0 && taken != m)
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL took " + std::to_string(taken) + " of the " +
                                 std::to_string(m) + " entries offered")
                                    .c_str());
    if (bounded)
      for (unsigned j = 0; j < taken; ++j) list_fifo_.pop(base + clk.cycles(k));
    g += taken;
    c_.entries += taken;
    tick(k);
    bool waiting = false;
    m_->with([&](auto& v) {
      waiting = v.waiting;
      draining = v.draining;
    });
    ++k;
    if (g == n && !waiting && !draining && !pending) break;
    if (++steps > max_steps) {
      SC_REPORT_ERROR(
          kMsgType,
          (std::string(name()) + ": the RTL did not finish a list of " + std::to_string(n) + " entries").c_str());
      break;
    }
  }
  last_cycles_ = last_out;
  t = base + clk.cycles(last_out);
  c_.valid += out.size();
  c_.busy_cycles += clk.cycles_between(begin, t);
  c_.list_stalled += list_fifo_.counters().stalled - f0.stalled;
  c_.list_stall_cycles += list_fifo_.counters().stall_cycles - f0.stall_cycles;
  return c_.errors == errors0;
}

void QueryIdentifierRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  QueryIdentifier::list_counters(list, p, c_);
}

void QueryIdentifierRtl::reset_counters() { c_ = QueryIdentifier::Counters{}; }

}  // namespace arborist::rtl
