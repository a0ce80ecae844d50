#include "arborist/rtl/split_detector_rtl.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vsplit_detector.h"
#include "Vsplit_detector_offbyone.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::toolbox::SplitDecision;
using vp::toolbox::SplitDetector;
using vp::toolbox::SplitMode;
using vp::toolbox::SplitRequest;
using vp::toolbox::TrackUpdate;

namespace {

constexpr unsigned kBinBits = []() {
  unsigned b = 0;
  while ((1u << b) < ARBORIST_RTL_SPLIT_MAX_BINS) ++b;
  return b;
}();
constexpr unsigned kRtlDims = 7;  // the RTL's MAX_DIMS: vp::toolbox::kSplitMaxDims

uint64_t div_up(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

// Writes `width` bits of `v` at bit `pos` of a Verilated port (an integer or a VlWide).
template <class W>
void put(W& w, unsigned pos, unsigned width, uint64_t v) {
  if constexpr (std::is_integral_v<W>) {
    const uint64_t mask = (width >= 64 ? ~uint64_t(0) : (uint64_t(1) << width) - 1) << pos;
    w = static_cast<W>((uint64_t(w) & ~mask) | ((v << pos) & mask));
  } else {
    for (unsigned i = 0; i < width; ++i) {
      const unsigned b = pos + i;
      const uint32_t bit = uint32_t(1) << (b % 32);
      if ((v >> i) & 1)
        w[b / 32] |= bit;
      else
        w[b / 32] &= ~bit;
    }
  }
}

}  // namespace

// The chip's build or the LzrOffByOne one.
struct SplitDetectorRtl::Model : VerilatedPair<Vsplit_detector, Vsplit_detector_offbyone> {
  using VerilatedPair::VerilatedPair;
};

unsigned SplitDetectorRtl::max_bins() { return ARBORIST_RTL_SPLIT_MAX_BINS; }
unsigned SplitDetectorRtl::axis_pipelines() { return ARBORIST_RTL_SPLIT_AXIS_PIPELINES; }
unsigned SplitDetectorRtl::points_per_cycle() { return ARBORIST_RTL_SPLIT_POINTS_PER_CYCLE; }
unsigned SplitDetectorRtl::lzr_bits_per_cycle() { return ARBORIST_RTL_SPLIT_LZR_BITS; }
unsigned SplitDetectorRtl::units() { return ARBORIST_RTL_SPLIT_UNITS; }

std::string SplitDetectorRtl::config_error(const SplitDetector::Config& c, const std::string& prefix,
                                           unsigned tree_units) {
  const std::string e = SplitDetector::config_error(c);
  if (!e.empty()) return e;
  const auto built = [&](const char* name, unsigned v, unsigned rtl) {
    return prefix + "." + name + "=" + std::to_string(v) + ": the RTL Split Detector is built with " +
           std::to_string(rtl);
  };
  if (c.max_bins > max_bins()) return built("max_bins", c.max_bins, max_bins());
  if (c.axis_pipelines != axis_pipelines()) return built("axis_pipelines", c.axis_pipelines, axis_pipelines());
  if (c.points_per_cycle != points_per_cycle())
    return built("points_per_cycle", c.points_per_cycle, points_per_cycle());
  if (c.lzr_bits_per_cycle != lzr_bits_per_cycle())
    return built("lzr_bits_per_cycle", c.lzr_bits_per_cycle, lzr_bits_per_cycle());
  if (tree_units > units())
    return "accel.tree.units=" + std::to_string(tree_units) + ": the RTL Split Detector keeps histograms for " +
           std::to_string(units()) + " Tree Units";
  return {};
}

SplitDetectorRtl::SplitDetectorRtl(sc_core::sc_module_name name, const SplitDetector::Config& cfg, unsigned tree_units,
                                   Variant variant)
    : sc_module(name), point_port("point_port"), cfg_(cfg) {
  const std::string e = config_error(cfg_, "accel.split", tree_units);
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant == Variant::Chip, "split_detector");
  m_->with([](auto& v) {
    v.rst = 1;
    v.in_valid = 0;
    v.upd_valid = 0;
    v.clr_valid = 0;
    v.dec_start = 0;
    v.cfg_dims = 1;
    v.cfg_bins_log2 = 1;
  });
  tick(0);
  m_->with([](auto& v) { v.rst = 0; });
}

SplitDetectorRtl::~SplitDetectorRtl() = default;

void SplitDetectorRtl::trace(const std::string& path) { m_->trace(path); }

void SplitDetectorRtl::tick(uint64_t cycle) {
  // Trace time: two units a cycle; a call's cycles never stamped before the last call's.
  const uint64_t at = ticked_ ? std::max(2 * cycle, trace_last_ + 2) : 2 * cycle;
  m_->tick(at);
  trace_last_ = at;
  ticked_ = true;
}

void SplitDetectorRtl::tick_while_busy(uint64_t c0, uint64_t& cycles) {
  // A scan or a clear takes at most max_bins() cycles (the bound keeps a broken RTL from hanging).
  bool busy = true;
  for (unsigned guard = 0; busy && guard <= max_bins(); ++guard) {
    m_->with([&](auto& v) { busy = v.busy; });
    if (busy) tick(c0 + cycles++);
  }
}

void SplitDetectorRtl::set_registers(int dims, unsigned bins, const double* extent, float beta, float radius) {
  m_->with([&](auto& v) {
    v.cfg_dims = uint32_t(dims);
    v.cfg_bins_log2 = uint32_t(__builtin_ctz(bins));
    for (unsigned d = 0; d < kRtlDims; ++d) {
      const double w = int(d) < dims ? extent[d] / bins : 1.0;
      // The smallest run that qualifies: run >= T_h for an integer run is run >= ceil(T_h);
      // none (all ones) when T_h is beyond every run or not a number.
      const double th = SplitDetector::threshold_bins(beta, radius, w);
      const uint32_t thr = !(th <= 4294967294.0) ? 0xFFFFFFFFu : th <= 0.0 ? 0u : uint32_t(std::ceil(th));
      uint64_t wb;
      std::memcpy(&wb, &w, 8);
      put(v.cfg_thr, d * 32, 32, thr);
      put(v.cfg_wbin, d * 64, 32, wb & 0xFFFFFFFFu);
      put(v.cfg_wbin, d * 64 + 32, 32, wb >> 32);
    }
  });
}

uint64_t SplitDetectorRtl::run_scan(uint64_t c0, uint64_t cycles, const double* lo, const double* extent,
                                    unsigned bins, SplitDecision& best) {
  // Until the last pass's scan is done (a bound on the cycles keeps a broken RTL from hanging).
  bool busy = true, done = false;
  const uint64_t bound = cycles + 2 * (div_up(bins, lzr_bits_per_cycle()) + 1) * kRtlDims;
  m_->with([&](auto& v) {
    busy = v.busy;
    done = v.done;
  });
  while (busy && !done && cycles < bound) {
    tick(c0 + cycles++);
    m_->with([&](auto& v) {
      busy = v.busy;
      done = v.done;
    });
  }
  if (!done) SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL never raised done").c_str());
  best = SplitDecision{};
  m_->with([&](auto& v) {
    if (!v.best_valid) return;
    best.split = true;
    best.dim = int(v.best_dim);
    best.lzr = v.best_lzr;
    best.width = bits_float(v.best_width);
    best.cut = SplitDetector::cut_of(lo[best.dim], extent[best.dim] / bins, int(v.best_first), int(v.best_lzr));
  });
  return cycles;
}

SplitDecision SplitDetectorRtl::detect(const SplitRequest& req, sc_time& t, bool& ok) {
  ok = true;
  const std::string err = SplitDetector::request_error(req, cfg_);
  if (!err.empty()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": " + err).c_str());
    return {};
  }
  ++c_.requests;
  last_cycles_ = 0;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(now + t);
  const std::vector<vp::accel::Slot>& front = *req.front;
  const size_t count = front.size();
  const unsigned dims = unsigned(req.dims);
  SplitDecision best;
  if (count < 2) {  // nothing to split: answered at the first edge, no point read
    t = start - now;
    return best;
  }
  // Point reads: the model's, into the transactor's point buffer.
  sc_time done;
  const size_t read = SplitDetector::read_points(point_port, cfg_, front, dims, start - now, points_, done);
  c_.points += read;
  if (read < count) {
    ok = false;
    ++c_.read_errors;
    t = done;
    c_.busy_cycles += cfg_.clock.cycle_of(now + t) - cfg_.clock.cycle_of(start);
    return {};
  }
  const unsigned P = axis_pipelines(), K = points_per_cycle();
  const uint64_t passes = div_up(dims, P);
  c_.passes += passes;
  const sc_time compute_start = cfg_.clock.edge(now + done);
  uint64_t cycles = 0;
  if (req.mode == SplitMode::Gap) {
    if (!warned_gap_) {
      warned_gap_ = true;
      SC_REPORT_WARNING(kMsgType,
                        (std::string(name()) + ": Gap mode has no RTL: its requests run the TLM model's gap test "
                                               "(--split histogram, PLANNER_OPTS.SPLIT_HISTOGRAM=1, runs the RTL)")
                            .c_str());
    }
    const float thresh = req.beta * req.radius;
    for (int d = 0; d < req.dims; ++d) SplitDetector::gap_axis(points_.data(), count, dims, d, thresh, proj_, best);
    best.split = best.dim >= 0;
    cycles = SplitDetector::compute_cycles(cfg_, count, req.dims, req.mode, req.bins);
  } else {
    // The RTL: each pass, the points' bins on the pass's axes, K points a cycle; then its scan.
    set_registers(req.dims, req.bins, req.extent, req.beta, req.radius);
    const uint64_t c0 = cfg_.clock.cycle_of(compute_start);
    double w[kRtlDims];
    for (unsigned d = 0; d < dims; ++d) w[d] = req.extent[d] / req.bins;
    for (uint64_t p = 0; p < passes; ++p) {
      for (size_t k0 = 0; k0 < count; k0 += K) {
        m_->with([&](auto& v) {
          v.in_valid = 1;
          v.in_start = p == 0 && k0 == 0;
          v.in_first = k0 == 0;
          v.in_last = k0 + K >= count;
          for (unsigned k = 0; k < K; ++k) {
            const bool valid = k0 + k < count;
            put(v.in_point_valid, k, 1, valid);
            for (unsigned i = 0; i < P; ++i) {
              const unsigned d = unsigned(p) * P + i;
              const int b = valid && d < dims
                                ? SplitDetector::bin_of(points_[(k0 + k) * dims + d], req.lo[d], w[d], req.bins)
                                : 0;
              put(v.in_bin, (k * P + i) * kBinBits, kBinBits, uint64_t(b));
            }
          }
        });
        tick(c0 + cycles++);
      }
      m_->with([](auto& v) { v.in_valid = 0; });
      if (p + 1 < passes) tick_while_busy(c0, cycles);  // this pass's scan; the last one's runs in run_scan
    }
    cycles = run_scan(c0, cycles, req.lo, req.extent, req.bins, best);
  }
  last_cycles_ = cycles;
  c_.splits += best.split;
  const sc_time end = compute_start + cfg_.clock.cycles(cycles);
  c_.busy_cycles += cfg_.clock.cycle_of(end) - cfg_.clock.cycle_of(start);
  t = end - now;
  return best;
}

void SplitDetectorRtl::track_begin(unsigned units, const SplitRequest& shape) {
  if (units > this->units()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": " + std::to_string(units) +
                               " Tree Units tracked, the RTL keeps " + std::to_string(this->units()))
                                  .c_str());
    return;
  }
  shape_ = shape;
  shape_.front = nullptr;
  units_ = units;
  updates_done_ = sc_core::SC_ZERO_TIME;
  for (unsigned u = 0; u < units; ++u) track_clear(u);
}

void SplitDetectorRtl::track_clear(unsigned unit) {
  // A clear is off the timed path (the model's takes no time): stamped at the current time.
  const uint64_t c = cfg_.clock.cycle_of(sc_core::sc_time_stamp());
  m_->with([&](auto& v) {
    v.clr_valid = 1;
    v.clr_unit = unit;
  });
  tick(c);
  m_->with([](auto& v) { v.clr_valid = 0; });
  uint64_t cycles = 0;
  tick_while_busy(c, cycles);
}

uint64_t SplitDetectorRtl::tracked(unsigned unit) const {
  uint64_t n = 0;
  m_->with([&](auto& v) {
    v.rd_unit = unit;
    v.eval();
    n = v.rd_tracked;
  });
  return n;
}

bool SplitDetectorRtl::track(unsigned unit, vp::accel::Slot s, int delta, const sc_time& t) {
  const unsigned dims = unsigned(shape_.dims), bins = shape_.bins;
  float p[vp::toolbox::kSplitMaxDims];
  sc_time rt = t;
  if (point_port.read(cfg_.point_base + uint64_t(s) * dims * 4, p, dims * 4, rt) != tlm::TLM_OK_RESPONSE) {
    ++c_.read_errors;
    return false;
  }
  ++c_.tracked_updates;
  const sc_time arrived = sc_core::sc_time_stamp() + rt;
  updates_done_ = std::max(updates_done_, arrived);
  // The update: the node's bin on every axis, in the cycle its point arrives (off the timed path).
  m_->with([&](auto& v) {
    v.cfg_dims = uint32_t(dims);
    v.cfg_bins_log2 = uint32_t(__builtin_ctz(bins));
    v.upd_valid = 1;
    v.upd_unit = unit;
    v.upd_delta = static_cast<uint32_t>(delta);
    for (unsigned d = 0; d < dims; ++d)
      put(v.upd_bin, d * kBinBits, kBinBits,
          uint64_t(SplitDetector::bin_of(p[d], shape_.lo[d], shape_.extent[d] / bins, bins)));
  });
  tick(cfg_.clock.cycle_of(arrived));
  m_->with([](auto& v) { v.upd_valid = 0; });
  return true;
}

bool SplitDetectorRtl::track_batch(const std::vector<TrackUpdate>& updates) {
  return vp::toolbox::track_each(*this, updates);
}

SplitDecision SplitDetectorRtl::decide_tracked(unsigned unit, float beta, float radius, sc_time& t) {
  ++c_.requests;
  ++c_.tracked_decisions;
  last_cycles_ = 0;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(std::max(now + t, updates_done_));
  SplitDecision best;
  uint64_t cycles = 0;
  if (tracked(unit) >= 2) {
    set_registers(shape_.dims, shape_.bins, shape_.extent, beta, radius);
    const uint64_t c0 = cfg_.clock.cycle_of(start);
    m_->with([&](auto& v) {
      v.dec_start = 1;
      v.dec_unit = unit;
    });
    tick(c0 + cycles++);
    m_->with([](auto& v) { v.dec_start = 0; });
    cycles = run_scan(c0, cycles, shape_.lo, shape_.extent, shape_.bins, best);
    c_.passes += div_up(unsigned(shape_.dims), axis_pipelines());
  }
  last_cycles_ = cycles;
  c_.splits += best.split;
  const sc_time end = start + cfg_.clock.cycles(cycles);
  c_.busy_cycles += cfg_.clock.cycle_of(end) - cfg_.clock.cycle_of(start);
  t = end - now;
  return best;
}

void SplitDetectorRtl::add_counters(vp::CounterList& list, const std::string& p) const {
  vp::toolbox::SplitDetector::list_counters(list, p, c_);
}

void SplitDetectorRtl::reset_counters() { c_ = vp::toolbox::SplitDetector::Counters{}; }

}  // namespace arborist::rtl
