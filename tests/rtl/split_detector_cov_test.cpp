// Co-verification of the Split Detector (histogram mode): the same seeded transaction stream
// (requests over wavefronts, tracked-histogram updates, clears and decisions) through the TLM
// model and the Verilated RTL behind the same interface, each on its own Point Memory with the
// same contents; decisions are compared bit for bit, each transaction's completion exactly. The
// test-only LzrOffByOne build must be caught, with the block, the transaction and the cycle
// named. The model's timing parameters are measured on the RTL.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/sram_config.hpp"

#include "arborist/rtl/split_detector_rtl.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/split_detector.hpp"

namespace {

using arborist::rtl::SplitDetectorRtl;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::Slot;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using arborist::vp::toolbox::kSplitMaxDims;
using arborist::vp::toolbox::SplitDecision;
using arborist::vp::toolbox::SplitDetector;
using arborist::vp::toolbox::SplitDetectorIf;
using arborist::vp::toolbox::SplitMode;
using arborist::vp::toolbox::SplitRequest;
using sc_core::sc_time;

constexpr Slot kSlots = 2048;
constexpr unsigned kUnits = 8;

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

std::string show(const SplitDecision& d) {
  std::ostringstream o;
  o << "{split " << d.split << ", dim " << d.dim << ", cut " << d.cut << " (0x" << std::hex << bits(d.cut)
    << "), width " << std::dec << d.width << " (0x" << std::hex << bits(d.width) << std::dec << "), lzr " << d.lzr
    << "}";
  return o.str();
}

bool same(const SplitDecision& a, const SplitDecision& b) {
  return a.split == b.split && a.dim == b.dim && bits(a.cut) == bits(b.cut) && bits(a.width) == bits(b.width) &&
         a.lzr == b.lzr;
}

// One implementation on its own Point Memory.
template <class Sd>
struct Side {
  MultiBankSram points;
  Sd sd;
  template <class... A>
  Side(const std::string& p, A&&... a)
      : points((p + "_points").c_str(), arborist::vp::test::point_memory_config(uint64_t(kSlots) * kSplitMaxDims * 4)),
        sd((p + "_sd").c_str(), std::forward<A>(a)...) {
    sd.point_port.socket.bind(points.socket);
  }
};

// A transaction: a request over a wavefront, or on the tracked histograms a begin (new shape),
// an update, a clear or a decision.
struct Tx {
  enum Kind { Detect, Begin, Update, Clear, Decide } kind = Detect;
  const char* what = "";
  SplitRequest shape{};              // Detect and Begin: dims, bins, box, beta, radius
  std::vector<Slot> front;           // Detect
  std::vector<float> pts;            // the points to store first (slot-major, dims floats each), for `front`/`slot`
  unsigned unit = 0;                 // Update, Clear, Decide
  Slot slot = 0;                     // Update
  int delta = 1;                     // Update
  float beta = 1.0f, radius = 1.0f;  // Decide
  double issue_ns = 0;
};

// Extreme finite floats the chip may hold.
const float kExtreme[] = {
    0.0f, -0.0f, FLT_MAX, -FLT_MAX, FLT_MIN, -FLT_MIN, std::numeric_limits<float>::denorm_min(), 1e30f, -1e30f, 1.0f};

struct Stream {
  std::mt19937 gen;
  explicit Stream(uint32_t seed) : gen(seed) {}
  uint32_t r() { return uint32_t(gen()); }
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }

  // A box: per axis lo and extent, now and then extreme (tiny, huge, beyond float).
  void box(SplitRequest& s) {
    for (int d = 0; d < s.dims; ++d) {
      const unsigned k = r() % 16;
      s.lo[d] = k == 0 ? -1e30 : uni(-50.0, 10.0);
      s.extent[d] = k == 1 ? 1e-30 : k == 2 ? 1e30 : k == 3 ? 1e300 : k == 4 ? 1e-300 : uni(1.0, 100.0);
    }
  }
  void shape(SplitRequest& s) {
    s.dims = 1 + int(r() % kSplitMaxDims);
    s.bins = 2u << (r() % 10);
    s.mode = SplitMode::Histogram;
    box(s);
    const unsigned k = r() % 12;
    s.beta = k == 0 ? 0.0f : k == 1 ? FLT_MAX : k == 2 ? -1.0f : float(uni(0.05, 2.0));
    s.radius = k == 3 ? FLT_MAX : k == 4 ? std::numeric_limits<float>::denorm_min() : float(uni(0.001, 5.0));
  }
  // A coordinate in bin b of axis d (its middle), as a float.
  static float in_bin(const SplitRequest& s, int d, unsigned b) {
    return float(s.lo[d] + (b + 0.5) * (s.extent[d] / s.bins));
  }
  // One point of `s` by pattern: uniform, one bin, the two edge bins, every bin in turn, a few
  // bins, extreme coordinates.
  void point(const SplitRequest& s, unsigned pattern, size_t i, float* p) {
    for (int d = 0; d < s.dims; ++d) {
      const unsigned B = s.bins;
      switch (pattern) {
        case 0:
          p[d] = float(s.lo[d] + uni(0.0, 1.0) * s.extent[d]);
          break;
        case 1:
          p[d] = in_bin(s, d, B / 3);
          break;  // one occupied bin
        case 2:
          p[d] = in_bin(s, d, i % 2 ? B - 1 : 0);
          break;  // runs end at the edges
        case 3:
          p[d] = in_bin(s, d, unsigned(i % B));
          break;  // all bins full
        case 4:
          p[d] = in_bin(s, d, d % 2 ? 1 + unsigned(i % 2) * (B - 3) : unsigned(i % 3) * (B / 4));
          break;
        case 5:
          p[d] = in_bin(s, d, unsigned(r() % 4) * (B / 4));
          break;  // equal runs: ties
        default:
          p[d] = r() % 2 ? kExtreme[r() % (sizeof kExtreme / sizeof kExtreme[0])]
                         : float(s.lo[d] + uni(0.0, 1.0) * s.extent[d]);
      }
      if (!std::isfinite(p[d])) p[d] = std::signbit(p[d]) ? -FLT_MAX : FLT_MAX;  // a box beyond float
      // The binning converts (p - lo) / w_bin to int: beyond int's range that is undefined in
      // C++ (the model's and the golden's), so such a coordinate moves to the box's low edge.
      const double q = (double(p[d]) - s.lo[d]) / (s.extent[d] / s.bins);
      if (!(std::fabs(q) < 2147483647.0)) p[d] = float(s.lo[d]);
    }
  }

  std::vector<Tx> make(size_t n) {
    std::vector<Tx> out;
    SplitRequest tracked{};  // the tracked histograms' shape
    bool begun = false;
    std::vector<std::vector<Slot>> open(kUnits);
    while (out.size() < n) {
      const unsigned k = r() % 100;
      Tx x;
      x.issue_ns = double(r() % 7);
      if (!begun || k < 2) {  // a new shape for the tracked histograms
        x.kind = Tx::Begin;
        x.what = "begin";
        shape(x.shape);
        tracked = x.shape;
        begun = true;
        for (auto& o : open) o.clear();
      } else if (k < 30) {  // a request over a wavefront
        x.kind = Tx::Detect;
        shape(x.shape);
        const unsigned pattern = r() % 8;
        static const char* const kWhat[] = {"uniform",  "one bin", "edge bins", "all bins full",
                                            "two runs", "ties",    "extreme",   "uniform"};
        x.what = kWhat[pattern];
        const unsigned sz = r() % 10;
        size_t count = sz == 0 ? r() % 3 : sz < 8 ? 2 + r() % 60 : 60 + r() % 600;
        if (pattern == 3) count = std::max<size_t>(count, x.shape.bins);
        count = std::min<size_t>(count, kSlots);
        std::vector<Slot> slots(kSlots);
        std::iota(slots.begin(), slots.end(), Slot(0));
        for (size_t i = 0; i < count; ++i) std::swap(slots[i], slots[i + r() % (kSlots - i)]);
        x.front.assign(slots.begin(), slots.begin() + count);
        x.pts.resize(count * x.shape.dims);
        for (size_t i = 0; i < count; ++i) point(x.shape, pattern, i, &x.pts[i * x.shape.dims]);
      } else if (k < 80) {  // a node enters or leaves a unit's wavefront
        x.kind = Tx::Update;
        x.what = "update";
        x.unit = r() % kUnits;
        std::vector<Slot>& o = open[x.unit];
        if (!o.empty() && r() % 3 == 0) {
          const size_t i = r() % o.size();
          x.slot = o[i];
          x.delta = -1;
          o.erase(o.begin() + long(i));
        } else {
          x.slot = Slot(r() % kSlots);
          x.delta = 1;
          o.push_back(x.slot);
          x.pts.resize(size_t(tracked.dims));
          point(tracked, r() % 8, o.size(), x.pts.data());
        }
      } else if (k < 82) {
        x.kind = Tx::Clear;
        x.what = "clear";
        x.unit = r() % kUnits;
        open[x.unit].clear();
      } else {
        x.kind = Tx::Decide;
        x.what = "decide";
        x.unit = r() % kUnits;
        const unsigned b = r() % 10;
        x.beta = b == 0 ? 0.0f : b == 1 ? FLT_MAX : float(uni(0.05, 2.0));
        x.radius = float(uni(0.001, 5.0));
      }
      out.push_back(std::move(x));
    }
    return out;
  }
};

const char* const kKinds[] = {"detect", "begin", "update", "clear", "decide"};

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction and the cycle it starts on.
template <class A, class B>
std::string coverify(Side<A>& tlm, Side<B>& rtl, const SplitDetector::Config& cfg, const std::vector<Tx>& txs,
                     uint64_t* scanned) {
  SplitRequest tracked{};
  for (size_t i = 0; i < txs.size(); ++i) {
    const Tx& x = txs[i];
    const sc_time issue = ns(x.issue_ns);
    const uint64_t cycle = cfg.clock.cycle_of(cfg.clock.edge(sc_core::sc_time_stamp() + issue));
    std::ostringstream where;
    where << "split_detector: transaction " << i << " (" << kKinds[x.kind] << ", " << x.what;
    if (x.kind == Tx::Detect)
      where << ", " << x.front.size() << " nodes, " << x.shape.dims << " axes, " << x.shape.bins << " bins";
    if (x.kind != Tx::Detect && x.kind != Tx::Begin) where << ", unit " << x.unit;
    where << ") starting at cycle " << cycle << ": ";
    const auto store = [&](Slot s, const float* p, int dims) {
      for (MultiBankSram* m : {&tlm.points, &rtl.points})
        std::memcpy(m->data() + uint64_t(s) * dims * 4, p, size_t(dims) * 4);
    };
    sc_time tt = issue, tr = issue;
    SplitDecision dt, dr;
    bool decided = false;
    switch (x.kind) {
      case Tx::Detect: {
        for (size_t k = 0; k < x.front.size(); ++k) store(x.front[k], &x.pts[k * x.shape.dims], x.shape.dims);
        SplitRequest q = x.shape;
        q.front = &x.front;
        bool okt = false, okr = false;
        dt = tlm.sd.detect(q, tt, okt);
        dr = rtl.sd.detect(q, tr, okr);
        if (okt != okr) return where.str() + "read ok differs";
        decided = true;
        *scanned += rtl.sd.last_cycles();
        break;
      }
      case Tx::Begin:
        tracked = x.shape;
        tlm.sd.track_begin(kUnits, x.shape);
        rtl.sd.track_begin(kUnits, x.shape);
        break;
      case Tx::Update: {
        if (!x.pts.empty()) store(x.slot, x.pts.data(), tracked.dims);
        const bool a = tlm.sd.track(x.unit, x.slot, x.delta, tt);
        const bool b = rtl.sd.track(x.unit, x.slot, x.delta, tr);
        if (a != b) return where.str() + "update result differs";
        break;
      }
      case Tx::Clear:
        tlm.sd.track_clear(x.unit);
        rtl.sd.track_clear(x.unit);
        break;
      case Tx::Decide:
        dt = tlm.sd.decide_tracked(x.unit, x.beta, x.radius, tt);
        dr = rtl.sd.decide_tracked(x.unit, x.beta, x.radius, tr);
        decided = true;
        *scanned += rtl.sd.last_cycles();
        break;
    }
    for (unsigned u = 0; u < kUnits; ++u)
      if (tlm.sd.tracked(u) != rtl.sd.tracked(u))
        return where.str() + "unit " + std::to_string(u) + " tracks " + std::to_string(rtl.sd.tracked(u)) +
               " nodes in RTL, " + std::to_string(tlm.sd.tracked(u)) + " in the TLM model";
    if (tt != tr)
      return where.str() + "completion " + tr.to_string() + " in RTL, " + tt.to_string() + " in the TLM model";
    if (decided && !same(dt, dr))
      return where.str() + "decision " + show(dr) + " in RTL, " + show(dt) + " in the TLM model";
    sc_core::wait(std::max(tt, ns(2)));  // the next transaction issues after this one, in simulated time
  }
  return "";
}

const char* const kCounters[] = {"x.requests",    "x.points",      "x.passes",          "x.splits",
                                 "x.busy_cycles", "x.read_errors", "x.tracked_updates", "x.tracked_decisions"};

TEST(SplitDetectorRtl, EqualsTheTlmModelOnASeededStream) {
  const SplitDetector::Config cfg;
  Side<SplitDetector> tlm("tlm", cfg);
  Side<SplitDetectorRtl> rtl("rtl", cfg, kUnits);
  const std::vector<Tx> txs = Stream(2026).make(10000);
  std::string diff;
  uint64_t scanned = 0;
  run_in_thread([&] { diff = coverify(tlm, rtl, cfg, txs, &scanned); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(txs.size(), 10000u);
  CounterList a, b;
  tlm.sd.add_counters(a, "x");
  rtl.sd.add_counters(b, "x");
  EXPECT_EQ(a.entries().size(), b.entries().size());
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), b.find(n).value_or(2)) << n;
  std::cout << "[ split detector RTL ] " << txs.size() << " transactions, " << a.find("x.requests").value_or(0)
            << " requests and decisions (" << a.find("x.splits").value_or(0) << " splits), "
            << a.find("x.tracked_updates").value_or(0) << " updates, " << scanned << " RTL compute cycles\n";
  // The stream reaches splits and non-splits, both sources, several passes.
  EXPECT_GT(a.find("x.splits").value_or(0), 100u);
  EXPECT_GT(a.find("x.requests").value_or(0) - a.find("x.splits").value_or(0), 100u);
  EXPECT_GT(a.find("x.tracked_decisions").value_or(0), 500u);
  EXPECT_GT(a.find("x.passes").value_or(0), a.find("x.requests").value_or(0) / 2);
}

// The stream's corners, each decision checked against a value computed here.
TEST(SplitDetectorRtl, CornerHistogramsGiveTheirRuns) {
  const SplitDetector::Config cfg;
  Side<SplitDetectorRtl> rtl("rtl", cfg, kUnits);
  run_in_thread([&] {
    const auto run = [&](unsigned bins, const std::vector<unsigned>& occupied, float beta) {
      SplitRequest s{};
      s.dims = 1;
      s.bins = bins;
      s.mode = SplitMode::Histogram;
      s.lo[0] = 0.0;
      s.extent[0] = double(bins);  // bins of width 1
      s.beta = beta;
      s.radius = 1.0f;
      std::vector<Slot> front;
      for (size_t i = 0; i < occupied.size(); ++i) {
        const float p = float(occupied[i]) + 0.5f;
        std::memcpy(rtl.points.data() + i * 4, &p, 4);
        front.push_back(Slot(i));
      }
      s.front = &front;
      sc_time t = sc_core::SC_ZERO_TIME;
      bool ok = false;
      return rtl.sd.detect(s, t, ok);
    };
    // all bins full, one bin, the two edge bins (the longest run: bins - 2), two equal runs
    // (the first), a run that misses the threshold by one and one that meets it.
    std::vector<unsigned> all(64);
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_FALSE(run(64, all, 0.0f).split);
    EXPECT_FALSE(run(64, {5, 5, 5}, 0.0f).split);
    SplitDecision d = run(1024, {0, 1023}, 0.0f);
    EXPECT_TRUE(d.split);
    EXPECT_EQ(d.lzr, 1022u);
    EXPECT_EQ(d.cut, 512.0f);
    d = run(64, {2, 10, 18}, 0.0f);
    EXPECT_EQ(d.lzr, 7u);
    EXPECT_EQ(d.cut, 3.0f + 3.5f);
    EXPECT_FALSE(run(64, {2, 10}, 7.5f).split);
    EXPECT_TRUE(run(64, {2, 10}, 7.0f).split);
    // The same on a tracked histogram (unit 3), and after the unit's clear.
    SplitRequest s{};
    s.dims = 2;
    s.bins = 1024;
    s.mode = SplitMode::Histogram;
    s.extent[0] = s.extent[1] = 1024.0;
    rtl.sd.track_begin(kUnits, s);
    for (Slot k = 0; k < 3; ++k) {
      const float p[2] = {float(2 + 8 * k) + 0.5f, 1.5f};
      std::memcpy(rtl.points.data() + (100 + k) * 8, p, 8);
      rtl.sd.track(3, 100 + k, 1, sc_core::SC_ZERO_TIME);
    }
    sc_core::wait(ns(100));
    sc_time t = sc_core::SC_ZERO_TIME;
    d = rtl.sd.decide_tracked(3, 0.0f, 1.0f, t);
    EXPECT_TRUE(d.split);
    EXPECT_EQ(d.dim, 0);
    EXPECT_EQ(d.lzr, 7u);
    EXPECT_EQ(d.cut, 6.5f);
    EXPECT_EQ(d.width, 7.0f);
    rtl.sd.track_clear(3);
    EXPECT_EQ(rtl.sd.tracked(3), 0u);
    rtl.sd.track(3, 100, 1, sc_core::SC_ZERO_TIME);
    rtl.sd.track(3, 100, 1, sc_core::SC_ZERO_TIME);
    d = rtl.sd.decide_tracked(3, 0.0f, 1.0f, t);
    EXPECT_FALSE(d.split) << d.lzr;  // one bin occupied
  });
}

TEST(SplitDetectorRtl, TheOffByOneBuildIsCaughtWithBlockTransactionAndCycle) {
  const SplitDetector::Config cfg;
  Side<SplitDetector> tlm("tlm", cfg);
  Side<SplitDetectorRtl> broken("rtl", cfg, kUnits, SplitDetectorRtl::Variant::LzrOffByOne);
  const std::vector<Tx> txs = Stream(2026).make(10000);
  std::string diff;
  uint64_t scanned = 0;
  run_in_thread([&] { diff = coverify(tlm, broken, cfg, txs, &scanned); });
  ASSERT_NE(diff, "");
  std::cout << "[ split detector RTL, LZR off by one ] " << diff << "\n";
  EXPECT_NE(diff.find("split_detector: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
  EXPECT_NE(diff.find("decision "), std::string::npos) << diff;
}

// The model's timing parameters are what the RTL does: per pass, one binning cycle per
// points_per_cycle points, one scan cycle per lzr_bits_per_cycle bins, axis_pipelines axes a
// pass; a tracked decision scans only. Measured on the RTL, then compared shape by shape.
TEST(SplitDetectorRtl, TimingParametersAreWhatTheRtlDoes) {
  const SplitDetector::Config cfg;
  Side<SplitDetector> tlm("tlm", cfg);
  Side<SplitDetectorRtl> rtl("rtl", cfg, kUnits);
  run_in_thread([&] {
    std::vector<Slot> front(kSlots);
    std::iota(front.begin(), front.end(), Slot(0));
    for (Slot s = 0; s < kSlots * kSplitMaxDims; ++s) {
      const float p = float(s % 997) * 0.1f;
      std::memcpy(rtl.points.data() + uint64_t(s) * 4, &p, 4);
      std::memcpy(tlm.points.data() + uint64_t(s) * 4, &p, 4);
    }
    const auto cycles = [&](size_t count, int dims, unsigned bins) {
      std::vector<Slot> f(front.begin(), front.begin() + long(count));
      SplitRequest s{};
      s.front = &f;
      s.dims = dims;
      s.bins = bins;
      s.mode = SplitMode::Histogram;
      for (int d = 0; d < dims; ++d) s.extent[d] = 100.0;
      s.beta = 0.5f;
      s.radius = 1.0f;
      sc_time t = sc_core::SC_ZERO_TIME;
      bool ok = false;
      rtl.sd.detect(s, t, ok);
      sc_core::wait(t + ns(2));
      return rtl.sd.last_cycles();
    };
    // Binning: cycles per point (the initiation interval of a pipeline), from two counts.
    const uint64_t a = cycles(100, 1, 64), b = cycles(1100, 1, 64);
    EXPECT_EQ(b - a, 1000u / cfg.points_per_cycle) << "points_per_cycle";
    // Scanning: bins per cycle, from two bin counts.
    const uint64_t c = cycles(100, 1, 1024);
    EXPECT_EQ(c - a, (1024u - 64u) / cfg.lzr_bits_per_cycle) << "lzr_bits_per_cycle";
    // Axes per pass: the axes that cost no more than one.
    unsigned per_pass = 1;
    while (per_pass < unsigned(kSplitMaxDims) && cycles(100, int(per_pass) + 1, 64) == a) ++per_pass;
    EXPECT_EQ(per_pass, cfg.axis_pipelines) << "axis_pipelines";
    // Every shape: the RTL's cycles are the model's compute cycles.
    for (size_t n : {2, 3, 64, 65, 500})
      for (int d = 1; d <= kSplitMaxDims; ++d)
        for (unsigned bins : {2u, 64u, 128u, 1024u})
          EXPECT_EQ(cycles(n, d, bins), SplitDetector::compute_cycles(cfg, n, d, SplitMode::Histogram, bins))
              << n << " nodes, " << d << " axes, " << bins << " bins";
    // A tracked decision: the scans only.
    for (int d = 1; d <= kSplitMaxDims; ++d)
      for (unsigned bins : {2u, 256u, 1024u}) {
        SplitRequest s{};
        s.dims = d;
        s.bins = bins;
        for (int k = 0; k < d; ++k) s.extent[k] = 100.0;
        rtl.sd.track_begin(kUnits, s);
        for (Slot k = 0; k < 3; ++k) rtl.sd.track(1, k, 1, sc_core::SC_ZERO_TIME);
        sc_core::wait(ns(100));
        sc_time t = sc_core::SC_ZERO_TIME;
        rtl.sd.decide_tracked(1, 0.5f, 1.0f, t);
        const uint64_t passes = (uint64_t(d) + cfg.axis_pipelines - 1) / cfg.axis_pipelines;
        EXPECT_EQ(rtl.sd.last_cycles(), passes * ((bins + cfg.lzr_bits_per_cycle - 1) / cfg.lzr_bits_per_cycle))
            << d << " axes, " << bins << " bins";
        EXPECT_EQ(t, cfg.clock.cycles(rtl.sd.last_cycles())) << "the scan starts at the call's edge";
      }
  });
}

TEST(SplitDetectorRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  SplitDetector::Config c;
  EXPECT_EQ(SplitDetectorRtl::config_error(c, "accel.split", 8), "");
  const auto named = [](const SplitDetector::Config& k, unsigned units, const std::string& what) {
    const std::string e = SplitDetectorRtl::config_error(k, "accel.split", units);
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  c.axis_pipelines = 2;
  named(c, 8, "accel.split.axis_pipelines=2");
  EXPECT_THROW(SplitDetectorRtl("bad", c, 8), std::invalid_argument);
  c = SplitDetector::Config{};
  c.points_per_cycle = 2;
  named(c, 8, "accel.split.points_per_cycle=2");
  c = SplitDetector::Config{};
  c.lzr_bits_per_cycle = 32;
  named(c, 8, "accel.split.lzr_bits_per_cycle=32");
  c = SplitDetector::Config{};
  c.max_bins = 2048;
  named(c, 8, "accel.split.max_bins=2048");
  c = SplitDetector::Config{};
  c.max_bins = 256;  // fewer bins than the RTL has: served
  EXPECT_EQ(SplitDetectorRtl::config_error(c, "accel.split", 8), "");
  named(SplitDetector::Config{}, 9, "accel.tree.units=9");
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
