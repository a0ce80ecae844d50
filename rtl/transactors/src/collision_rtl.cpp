#include "arborist/rtl/collision_rtl.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/issue_order.hpp"

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vcollision_unit_2d.h"
#include "Vcollision_unit_2d_nosc.h"
#include "Vcollision_unit_2d_slow.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::toolbox::CollisionDetector;
using vp::toolbox::EdgeRequest;
using vp::toolbox::EdgeResponse;
using vp::toolbox::MapGeometry;

namespace {
// Sets byte k of a row port (an integer or a VlWide of 32-bit words).
template <class T>
void set_row(T& v, const uint8_t* bytes, unsigned n) {
  for (unsigned w = 0; w < (n + 3) / 4; ++w) {
    uint32_t x = 0;
    for (unsigned k = 0; k < 4 && 4 * w + k < n; ++k) x |= uint32_t(bytes[4 * w + k]) << (8 * k);
    set_word(v, w, x);
  }
}
}  // namespace

// One unit: the chip's build or the NoSupercover one; or the Slow one.
struct CollisionRtl::Model : VerilatedTrio<Vcollision_unit_2d, Vcollision_unit_2d_nosc, Vcollision_unit_2d_slow> {
  explicit Model(Variant v)
      : VerilatedTrio(v == Variant::Slow   ? kSlow
                      : v == Variant::Chip ? kChip
                                           : kBroken,
                      "collision") {}
};

CollisionDetector::Config CollisionRtl::built(Variant v) {
  CollisionDetector::Config c;
  const bool s = v == Variant::Slow;
  c.line_bytes = s ? ARBORIST_RTL_CDU_SLOW_LINE_BYTES : ARBORIST_RTL_CDU_LINE_BYTES;
  c.request_cycles = s ? ARBORIST_RTL_CDU_SLOW_REQUEST_CYCLES : ARBORIST_RTL_CDU_REQUEST_CYCLES;
  c.response_cycles = s ? ARBORIST_RTL_CDU_SLOW_RESPONSE_CYCLES : ARBORIST_RTL_CDU_RESPONSE_CYCLES;
  c.state_check_cycles = s ? ARBORIST_RTL_CDU_SLOW_STATE_CHECK_CYCLES : ARBORIST_RTL_CDU_STATE_CHECK_CYCLES;
  c.traversal_setup_cycles = s ? ARBORIST_RTL_CDU_SLOW_SETUP_CYCLES : ARBORIST_RTL_CDU_SETUP_CYCLES;
  c.cell_step_cycles = s ? ARBORIST_RTL_CDU_SLOW_STEP_CYCLES : ARBORIST_RTL_CDU_STEP_CYCLES;
  return c;
}

std::string CollisionRtl::config_error(const CollisionDetector::Config& c, const std::string& prefix, Variant v) {
  const CollisionDetector::Config b = built(v);
  const std::pair<const char*, std::pair<unsigned, unsigned>> fields[] = {
      {"line_bytes", {c.line_bytes, b.line_bytes}},
      {"request_cycles", {c.request_cycles, b.request_cycles}},
      {"response_cycles", {c.response_cycles, b.response_cycles}},
      {"state_check_cycles", {c.state_check_cycles, b.state_check_cycles}},
      {"traversal_setup_cycles", {c.traversal_setup_cycles, b.traversal_setup_cycles}},
      {"cell_step_cycles", {c.cell_step_cycles, b.cell_step_cycles}},
  };
  for (const auto& [name, values] : fields)
    if (values.first != values.second)
      return prefix + "." + name + "=" + std::to_string(values.first) +
             ": the RTL Collision Detection Unit is built with " + std::to_string(values.second);
  return {};
}

CollisionRtl::CollisionRtl(sc_core::sc_module_name name, const CollisionDetector::Config& cfg, CollisionDetector& tlm,
                           Variant variant)
    : sc_module(name), map_port("map_port"), cfg_(cfg), tlm_(tlm), variant_(variant) {
  const std::string e = config_error(cfg_, "accel.collision", variant);
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  if (cfg_.units == 0) throw std::invalid_argument(std::string(this->name()) + ": units must be at least 1");
  for (unsigned u = 0; u < cfg_.units; ++u) {
    units_.push_back(std::make_unique<Model>(variant));
    units_.back()->with([](auto& v) {
      v.rst = 1;
      v.clear = 0;
      v.start = 0;
      v.rsp_valid = 0;
    });
    units_.back()->tick(0);
    units_.back()->with([](auto& v) { v.rst = 0; });
  }
  free_.assign(cfg_.units, 0);
  unit_ctr_.assign(cfg_.units, {});
  row_.assign(cfg_.line_bytes, 0);
}

CollisionRtl::~CollisionRtl() = default;

void CollisionRtl::trace(const std::string& path) { units_[0]->trace(path); }

void CollisionRtl::configure(const MapGeometry& g) {
  geom_ = g;
  tlm_.configure(g);  // the space, its status and warnings; the other maps' model
  on_rtl_ = tlm_.status() == CollisionDetector::Status::Ok && g.kind == regmap::MapKind::GRID2D &&
            g.edge_mode == regmap::EdgeMode::TRAVERSAL;
  status_ = on_rtl_ ? CollisionDetector::Status::Ok : tlm_.status();
  error_address_ = 0;
  std::fill(free_.begin(), free_.end(), 0);
  // Every unit's line buffer emptied (unit 0's trace stamped after its last cycle).
  for (size_t u = 0; u < units_.size(); ++u) {
    const uint64_t at = u == 0 ? trace_last_ : 0;
    units_[u]->low(at, [](auto& v) {
      v.clear = 1;
      v.start = 0;
      v.rsp_valid = 0;
      v.eval();
    });
    units_[u]->high(at);
    units_[u]->with([](auto& v) { v.clear = 0; });
    if (u == 0) trace_last_ = at + 2;
  }
  if (!on_rtl_ && tlm_.status() == CollisionDetector::Status::Ok && !warned_) {
    warned_ = true;
    SC_REPORT_WARNING(kMsgType, (std::string(name()) +
                                 ": the RTL Collision Detection Unit checks 2D grids with "
                                 "EDGE_MODE=TRAVERSAL; this map (MAP_KIND=" +
                                 regmap::to_string(g.kind) + ", EDGE_MODE=" + regmap::to_string(g.edge_mode) +
                                 ") and every other such map run on the TLM model's rules and cycles")
                                    .c_str());
  }
}

bool CollisionRtl::inside_space(const float* q) const { return tlm_.inside_space(q); }

bool CollisionRtl::read_error() const {
  return on_rtl_ ? status_ == CollisionDetector::Status::MapReadError : tlm_.read_error();
}

CollisionDetector::Status CollisionRtl::status() const { return on_rtl_ ? status_ : tlm_.status(); }

uint64_t CollisionRtl::error_address() const { return on_rtl_ ? error_address_ : tlm_.error_address(); }

bool CollisionRtl::state_valid(const float* q, sc_time& t) {
  if (!on_rtl_) return tlm_.state_valid(q, t);
  return run(q, q, false, t);
}

bool CollisionRtl::edge_valid(const float* a, const float* b, sc_time& t) {
  if (!on_rtl_) return tlm_.edge_valid(a, b, t);
  return run(a, b, true, t);
}

void CollisionRtl::edge_valid_batch(const std::vector<EdgeRequest>& in, std::vector<EdgeResponse>& out) {
  if (!on_rtl_) return tlm_.edge_valid_batch(in, out);
  out.resize(in.size());
  vp::accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].valid = edge_valid(in[i].a, in[i].b, t);
    out[i].error = read_error();
    out[i].done = t;
  }
}

bool CollisionRtl::run(const float* a, const float* b, bool is_edge, sc_time& t) {
  const vp::accel::Clock& clk = cfg_.clock;
  const sc_time now = sc_core::sc_time_stamp();
  const uint64_t issue = clk.cycle_of(now + t);
  size_t u = 0;
  for (size_t k = 1; k < free_.size(); ++k)
    if (free_[k] < free_[u]) u = k;
  const uint64_t start = std::max(issue, free_[u]);
  ctr_.stall_cycles += start - issue;
  ++unit_ctr_[u].checks;
  const sc_time base = clk.cycles(start) - now;  // the request's cycle 0, in local time
  Model& m = *units_[u];
  last_ = Observed{};
  last_.unit = unsigned(u);
  const unsigned lb = cfg_.line_bytes;
  const bool map_ok = status_ == CollisionDetector::Status::Ok;
  // A cycle without a test, a read or its row back, beyond the longest stage, is an RTL that hangs.
  const uint64_t stall_limit = uint64_t(cfg_.request_cycles) + cfg_.state_check_cycles + cfg_.traversal_setup_cycles +
                               cfg_.cell_step_cycles + cfg_.response_cycles + 2;
  bool pending = false, pend_err = false, done = false, valid = false, hung = false;
  uint64_t pend_at = 0, progress = 0;
  uint32_t n_in = 0, n_out = 0, n_hits = 0;
  for (uint64_t c = 0; !done; ++c) {
    // Unit 0's trace time is the chip's cycle (two units a cycle), never going back.
    const uint64_t at = u == 0 ? std::max(2 * (start + c), trace_last_) : 0;
    m.low(at, [&](auto& v) {
      v.start = c == 0;
      v.is_edge = is_edge;
      v.map_ok = map_ok;
      v.a_x = float_bits(a[0]);
      v.a_y = float_bits(a[1]);
      v.b_x = float_bits(b[0]);
      v.b_y = float_bits(b[1]);
      v.dim_x = geom_.dim[0];
      v.dim_y = geom_.dim[1];
      v.clear = 0;
      v.rsp_valid = pending && pend_at == c;
      v.rsp_err = pend_err;
      if (v.rsp_valid) {
        pending = false;
        progress = c;
      }
      v.eval();
      if (v.rd_valid) {
        // The row read the RTL issues, at this cycle, through the platform's map memory.
        progress = c;
        ++ctr_.map_reads;
        const uint64_t addr = v.rd_addr;
        sc_time rt = base + clk.cycles(c);
        const tlm::tlm_response_status rs = map_port.read(addr, row_.data(), lb, rt);
        const uint64_t back = clk.cycles_between(base, rt);
        last_.reads.push_back({c, back});
        pend_err = rs != tlm::TLM_OK_RESPONSE;
        if (pend_err) {
          ++ctr_.map_read_errors;
          status_ = CollisionDetector::Status::MapReadError;
          error_address_ = addr;
          SC_REPORT_WARNING(CollisionDetector::kMsgType,
                            CollisionDetector::read_error_message(name(), lb, addr, rs).c_str());
        } else {
          set_row(v.rsp_data, row_.data(), lb);
        }
        v.rsp_err = pend_err;
        if (back <= c) {  // answered at once (an error): the test is decided in this cycle
          v.rsp_valid = 1;
          v.eval();
        } else {
          pending = true;
          pend_at = back;
        }
      }
      if (v.test_valid) {
        progress = c;
        last_.cells.push_back({c, int64_t(v.test_x), int64_t(v.test_y)});
      }
      if (v.done) {
        done = true;
        valid = v.valid;
        n_in = v.n_inside;
        n_out = v.n_outside;
        n_hits = v.n_hits;
        last_.done = c;
      }
    });
    m.high(at);
    if (u == 0) trace_last_ = at + 2;
    if (!done && !pending && c > progress + stall_limit) {
      hung = true;
      break;
    }
  }
  if (hung)
    SC_REPORT_ERROR(kMsgType,
                    (std::string(name()) + ": unit " + std::to_string(u) +
                     " never raised done (the RTL hangs) in a request taken at cycle " + std::to_string(start))
                        .c_str());
  const uint64_t end = start + last_.done;
  free_[u] = end;
  unit_ctr_[u].busy_cycles += last_.done;
  ctr_.busy_cycles += last_.done;
  ctr_.cells_read += n_in;
  ctr_.cells_outside += n_out;
  ctr_.line_hits += n_hits;
  if (is_edge) {
    ++ctr_.edge_checks;
    ++(valid ? ctr_.edges_valid : ctr_.edges_invalid);
  } else {
    ++ctr_.state_checks;
    ++(valid ? ctr_.states_valid : ctr_.states_invalid);
  }
  t = clk.cycles(end) - now;
  return valid;
}

void CollisionRtl::add_counters(vp::CounterList& list, const std::string& prefix) const {
  CollisionDetector::Counters c = tlm_.counters();
  c.edge_checks += ctr_.edge_checks;
  c.edges_valid += ctr_.edges_valid;
  c.edges_invalid += ctr_.edges_invalid;
  c.state_checks += ctr_.state_checks;
  c.states_valid += ctr_.states_valid;
  c.states_invalid += ctr_.states_invalid;
  c.cells_read += ctr_.cells_read;
  c.cells_outside += ctr_.cells_outside;
  c.line_hits += ctr_.line_hits;
  c.map_reads += ctr_.map_reads;
  c.map_read_errors += ctr_.map_read_errors;
  c.busy_cycles += ctr_.busy_cycles;
  c.stall_cycles += ctr_.stall_cycles;
  std::vector<CollisionDetector::UnitCounters> units = tlm_.unit_counters();
  units.resize(std::max(units.size(), unit_ctr_.size()));
  for (size_t i = 0; i < unit_ctr_.size(); ++i) {
    units[i].checks += unit_ctr_[i].checks;
    units[i].busy_cycles += unit_ctr_[i].busy_cycles;
  }
  CollisionDetector::list_counters(list, prefix, c, units);
}

void CollisionRtl::reset_counters() {
  tlm_.reset_counters();
  ctr_ = CollisionDetector::Counters{};
  unit_ctr_.assign(unit_ctr_.size(), {});
}

}  // namespace arborist::rtl
