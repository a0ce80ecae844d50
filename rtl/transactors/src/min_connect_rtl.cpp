#include "arborist/rtl/min_connect_rtl.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/issue_order.hpp"

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vmin_connect.h"
#include "Vmin_connect_tieflip.h"
#include "Vmin_connect_slow.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::accel::NeighbourEntry;
using vp::accel::NodeState;
using vp::toolbox::MinConnect;

namespace {
static_assert(ARBORIST_RTL_MINC_LANES <= 64, "st_valid is read as one integer");
}  // namespace

// The chip's build or the TieFlip one; or the Slow one.
struct MinConnectRtl::Model : VerilatedVariants<Vmin_connect, Vmin_connect_tieflip, Vmin_connect_slow> {
  explicit Model(Variant v) : VerilatedVariants(v == Variant::Chip, v == Variant::Slow, "min_connect") {}
};

unsigned MinConnectRtl::ii(Variant v) { return v == Variant::Slow ? ARBORIST_RTL_MINC_SLOW_II : ARBORIST_RTL_MINC_II; }
unsigned MinConnectRtl::compare_cycles(Variant v) {
  return v == Variant::Slow ? ARBORIST_RTL_MINC_SLOW_COMPARE_CYCLES : ARBORIST_RTL_MINC_COMPARE_CYCLES;
}
unsigned MinConnectRtl::lanes() { return ARBORIST_RTL_MINC_LANES; }

std::string MinConnectRtl::config_error(const MinConnect::Config& c, const vp::MultiBankSram::Config& state_mem,
                                        const std::string& prefix, Variant v) {
  const auto built = [](const std::string& what, uint64_t got, uint64_t b) {
    return what + "=" + std::to_string(got) + ": the RTL Min-Connect Unit is built with " + std::to_string(b);
  };
  if (!c.costs_in_list)
    return "accel.pqr.ncache.enabled=false: the RTL Min-Connect Unit takes the edge costs from the list (the "
           "neighbour cache); it has no distance datapath to recompute them";
  if (c.ii != ii(v)) return built(prefix + ".ii", c.ii, ii(v));
  if (c.compare_cycles != compare_cycles(v))
    return built(prefix + ".compare_cycles", c.compare_cycles, compare_cycles(v));
  // At most one word a cycle completes on each port of each bank: the unit takes that many.
  const uint64_t per_cycle = uint64_t(state_mem.banks) * state_mem.ports_per_bank;
  if (per_cycle > lanes())
    return "accel.state_mem.banks=" + std::to_string(state_mem.banks) +
           " x accel.state_mem.ports=" + std::to_string(state_mem.ports_per_bank) + ": the state table can return " +
           std::to_string(per_cycle) + " words a cycle; the RTL Min-Connect Unit takes " + std::to_string(lanes());
  return {};
}

MinConnectRtl::MinConnectRtl(sc_core::sc_module_name name, const MinConnect::Config& cfg,
                             const vp::MultiBankSram::Config& state_mem, Variant variant)
    : sc_module(name), state_port("state_port"), cfg_(cfg), variant_(variant) {
  const std::string e = config_error(cfg_, state_mem, "accel.min_connect", variant);
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant);
  m_->with([](auto& v) {
    v.rst = 1;
    v.start = 0;
    v.rd_err = 0;
    v.st_valid = 0;
  });
  m_->tick(0);
  m_->with([](auto& v) { v.rst = 0; });
  begin();
}

MinConnectRtl::~MinConnectRtl() = default;

void MinConnectRtl::trace(const std::string& path) { m_->trace(path); }

void MinConnectRtl::begin() { free_.assign(std::max(1u, cfg_.units), sc_core::SC_ZERO_TIME); }

// The costs come in the lists: the metric and the dimension are not used.
void MinConnectRtl::configure(int, const Metric<float>&) {}

void MinConnectRtl::find_batch(const std::vector<Request>& in, std::vector<Response>& out) {
  out.resize(in.size());
  vp::accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].choice = find(*in[i].near_x, in[i].x, t, in[i].who);
    out[i].done = t;
  }
}

MinConnectRtl::Choice MinConnectRtl::find(const std::vector<NeighbourEntry>& near_x, const float*, sc_time& t,
                                          const Eligibility& who) {
  ++requests_;
  const vp::accel::Clock& clk = cfg_.clock;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time issue = clk.edge(now + t);
  size_t u = 0;
  for (size_t k = 1; k < free_.size(); ++k)
    if (free_[k] < free_[u]) u = k;
  const sc_time start = std::max(issue, free_[u]);
  stall_cycles_ += clk.cycle_of(start) - clk.cycle_of(issue);
  trace_base_ = clk.cycle_of(start);
  const sc_time base = start - now;  // the search's cycle 0, in local time
  const size_t n = near_x.size();
  const unsigned lanes_n = lanes();
  last_ = Observed{};
  flight_.clear();
  size_t issued = 0;
  Choice best;
  uint32_t entries = 0, open = 0;
  bool found = false, done = false;
  // The RTL completes once the issue is over (n slots of ii, or a refused read) and the last
  // word is in: more cycles than that is an RTL that hangs.
  uint64_t limit = (uint64_t(n) + 1) * ii(variant_) + compare_cycles(variant_) + 2;
  for (uint64_t c = 0; !done; ++c) {
    // This cycle's inputs: the start, the entry to issue next, the words that arrive now.
    unsigned m = 0;
    bool overflow = false;
    // The trace's time is the chip's cycle (two units a cycle); a search that overlaps an
    // earlier one in time (on another unit) is stamped after it, the trace's time never going back.
    const uint64_t at = std::max(2 * (trace_base_ + c), trace_last_);
    m_->low(at, [&](auto& v) {
      v.start = c == 0;
      v.count = uint32_t(n);
      v.own_tree_only = who.own_tree_only;
      v.tree = who.tree;
      v.state_base = state_base_;
      v.ent_slot = issued < n ? near_x[issued].slot : 0u;
      v.rd_err = 0;
      uint64_t valid = 0;
      for (size_t w = 0; w < flight_.size();) {
        const Word& x = flight_[w];
        if (x.at != c) {
          ++w;
          continue;
        }
        if (m == lanes_n) {
          overflow = true;
          break;
        }
        valid |= uint64_t(1) << m;
        set_word(v.st_index, m, x.index);
        set_word(v.st_slot, m, x.slot);
        set_word(v.st_cost, m, x.cost);
        set_word(v.st_g, m, x.g);
        set_word(v.st_id, m, x.id);
        set_word(v.st_flags, m, x.flags);
        ++m;
        flight_[w] = flight_.back();
        flight_.pop_back();
      }
      v.st_valid = std::remove_reference_t<decltype(v.st_valid)>(valid);
      v.eval();
      if (v.rd_valid) {
        // The state read of the entry the RTL names, at this cycle, through the platform's memory.
        if (v.ent_index != issued || issued >= n) {
          overflow = true;
          return;
        }
        NodeState st{};
        sc_time rt = base + clk.cycles(c);
        last_.issued.push_back(c);
        if (state_port.read(v.rd_addr, &st, sizeof st, rt) != tlm::TLM_OK_RESPONSE) {
          v.rd_err = 1;
          v.eval();
        } else {
          const uint64_t at = clk.cycles_between(base, rt);
          flight_.push_back({at, uint32_t(issued), near_x[issued].slot, float_bits(near_x[issued].cost),
                             float_bits(st.g), st.id, st.flags});
          last_.arrived.push_back(at);
          limit = std::max(limit, at + compare_cycles(variant_) + 2);
        }
        ++issued;
      }
      if (v.done) {
        done = true;
        found = v.found;
        best.parent = v.parent;
        best.cost = bits_float(v.cost);
        best.parent_id = v.parent_id;
        best.ok = v.ok;
        entries = v.n_entries;
        open = v.n_open;
        last_.done = c;
      }
    });
    if (overflow) {
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": more than " + std::to_string(lanes_n) +
                                 " state words in one cycle, or a read of an entry out of turn, in a search of " +
                                 std::to_string(n) + " entries")
                                    .c_str());
      break;
    }
    m_->high(at);
    trace_last_ = at + 2;
    if (c > limit) {
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL never raised done in a search of " +
                                 std::to_string(n) + " entries")
                                    .c_str());
      break;
    }
  }
  entries_ += entries;
  open_candidates_ += open;
  if (found) ++found_;
  const sc_time end = base + clk.cycles(last_.done);
  free_[u] = now + end;
  busy_cycles_ += clk.cycle_of(now + end) - clk.cycle_of(start);
  t = end;
  return best;
}

void MinConnectRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  list.add(p + ".requests", requests_);
  list.add(p + ".entries", entries_);
  list.add(p + ".open_candidates", open_candidates_);
  list.add(p + ".parents_found", found_);
  list.add(p + ".point_reads", 0);  // the costs come in the lists (config_error)
  list.add(p + ".costs_recomputed", 0);
  list.add(p + ".busy_cycles", busy_cycles_);
  list.add(p + ".stall_cycles", stall_cycles_);
}

void MinConnectRtl::reset_counters() {
  requests_ = entries_ = open_candidates_ = found_ = busy_cycles_ = stall_cycles_ = 0;
}

}  // namespace arborist::rtl
