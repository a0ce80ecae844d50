// Co-verification of the Bucket Unit's distance datapath: the same seeded transaction stream
// (buckets: a query, its points, the bucket-cache lines they come in with and when, the slot
// range and the excluded slot; every few buckets a new query configuration: D, periodic axes,
// r2) through the TLM model and the Verilated RTL behind the same interface; the neighbours
// must be equal bit for bit (slot and distance) and each bucket's completion exactly. The
// test-only LeFlip build must be caught, with the block, the transaction and the cycle named;
// the RTL's cycles a point and pipeline depth, measured on the stream, are the TLM model's
// parameters (the chip's build and the Slow one).
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/run_in_thread.hpp"

#include "arborist/rtl/bucket_datapath_rtl.hpp"
#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/kdtree/bucket_datapath.hpp"

namespace {

using arborist::Metric;
using arborist::rtl::BucketDatapathRtl;
using arborist::vp::accel::kNoSlot;
using arborist::vp::accel::NeighbourEntry;
using arborist::vp::accel::Slot;
using arborist::vp::kdtree::BucketDatapath;
using arborist::vp::kdtree::BucketLine;
using arborist::vp::kdtree::BucketScan;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using sc_core::sc_time;

constexpr int kMaxDims = arborist::vp::kMaxDims;
constexpr float kPi2 = 6.2831855f;  // float(2 pi): the arms' joint period

// A query's configuration.
struct Cfg {
  int dims = 2;
  Metric<float> metric;
  float r2 = 1.0f;
};
// One transaction: a bucket (with a new configuration before it, or not).
struct Tx {
  bool reconfigure = false;
  Cfg cfg;
  std::vector<float> q, points;
  Slot begin = 0, exclude = kNoSlot;
  std::vector<BucketLine> lines;
  sc_time start;
  bool timing_only = false;  // a bucket whose read failed: the datapath times the lines it got
  const char* kind = "";
};

Metric<float> metric_of(int dims, const std::vector<bool>& wrap, const std::vector<float>& period) {
  Metric<float> m;
  m.dims = dims;
  for (int d = 0; d < dims; ++d) {
    m.wrap.push_back(wrap[d] ? 1 : 0);
    m.period.push_back(period[d]);
    m.half_period.push_back(period[d] / 2.0f);
  }
  return m;
}

std::vector<Tx> make_stream(uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  const auto uni = [&gen](float a, float b) { return std::uniform_real_distribution<float>(a, b)(gen); };
  const float sub = std::numeric_limits<float>::denorm_min();
  const float kExtreme[] = {0.0f,     -0.0f, sub,    -sub,  FLT_MIN, -FLT_MIN, 1e-40f, FLT_MAX,
                            -FLT_MAX, 1e38f, -3e38f, 1e19f, 1e-21f,  -3e-20f,  1.0f,   -1.0f};
  std::vector<Tx> out;
  Cfg cfg;
  unsigned cfg_kind = 0;
  for (size_t r = 0; r < count; ++r) {
    Tx x;
    const unsigned kind = rng() % 20;  // 5% each of the corner cases 0..6
    if (r == 0 || rng() % 8 == 0) {
      // A new query: D = 1..7, no, some or every axis periodic (the arms: 2 pi on every joint).
      x.reconfigure = true;
      cfg.dims = 1 + int(rng() % kMaxDims);
      cfg_kind = rng() % 4;
      std::vector<bool> wrap(cfg.dims);
      std::vector<float> period(cfg.dims);
      for (int d = 0; d < cfg.dims; ++d) {
        wrap[d] = cfg_kind == 1 || (cfg_kind == 2 && rng() % 2);
        period[d] = cfg_kind == 1 ? kPi2 : uni(0.5f, 200.0f);
      }
      cfg.metric = metric_of(cfg.dims, wrap, period);
      cfg.r2 = cfg_kind == 3 ? FLT_MAX : uni(0.0f, 4.0f) * uni(0.0f, 4.0f) * (cfg_kind == 1 ? 1.0f : 30.0f);
    }
    const int D = cfg.dims;
    // The query and the points: near the query (hits), at random in the space, extreme floats.
    x.q.resize(D);
    const bool extreme = kind == 3;
    const auto coord = [&](int d) {
      if (extreme && rng() % 2) return kExtreme[rng() % (sizeof kExtreme / sizeof kExtreme[0])];
      return cfg.metric.wrap[d] ? uni(0.0f, cfg.metric.period[d]) : uni(-20.0f, 20.0f);
    };
    for (int d = 0; d < D; ++d) x.q[d] = coord(d);
    size_t n = rng() % 40;
    if (kind == 0) n = 0;                  // an empty bucket
    if (kind == 5) n = 100 + rng() % 100;  // a long one
    x.points.resize(n * D);
    for (size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) {
        float& p = x.points[i * D + d];
        const unsigned near = rng() % 4;
        p = near == 0 ? coord(d) : x.q[d] + uni(-2.0f, 2.0f);
        if (cfg.metric.wrap[d] && near == 1) {  // across the period's seam, or a half period away
          p = rng() % 2 ? x.q[d] + cfg.metric.half_period[d] : x.q[d] - cfg.metric.period[d] + uni(0.0f, 1.0f);
          p = std::min(std::max(p, 0.0f), std::nextafter(cfg.metric.period[d], 0.0f));
        }
        if (near == 2 && rng() % 3 == 0) p = x.q[d];  // on an axis of the query
      }
    if (kind == 1 && n > 0) {  // a point exactly at the radius: r2 its dist2
      const size_t k = rng() % n;
      x.reconfigure = true;
      cfg.r2 = cfg.metric.dist2(x.q.data(), &x.points[k * D]);
    }
    x.cfg = cfg;
    x.begin = rng() % 4 == 0 ? 0xFFFFFF00u - uint32_t(n) : rng() % 100000;
    x.exclude = kind == 2 && n > 0 ? x.begin + rng() % n : rng() % 2 ? kNoSlot : x.begin + rng() % 60;
    // The lines as KdSearch reads them (line_bytes 16..128, the records from the bucket's own
    // offset), each in some cycles after its issue: hits, misses, late lines out of order.
    const uint64_t L = 16u << (rng() % 4), rec = 4u * uint64_t(D);
    const uint64_t a0 = uint64_t(x.begin) * rec, a1 = a0 + n * rec;
    x.start = ns(2.0 * (rng() % 50) + (rng() % 4 == 0 ? 1.0 : 0.0));  // mid-cycle starts too
    const unsigned issue = 1 + rng() % 2;
    for (uint64_t c = a0 / L, k = 0; n > 0 && c <= (a1 - 1) / L; ++c, ++k) {
      const uint64_t ce = std::min(a1, (c + 1) * L);
      const unsigned lat = kind == 4 ? rng() % 60 : rng() % 5 == 0 ? 8 + rng() % 30 : 2 + rng() % 2;
      x.lines.push_back({x.start + ns(2.0 * (k * issue + lat)), uint32_t((ce - a0) / rec)});
    }
    if (kind == 6 && !x.lines.empty()) {  // a read failed: the lines before it, timed only
      x.timing_only = true;
      x.lines.resize(rng() % x.lines.size());
    }
    x.kind = kind == 0       ? "empty bucket"
             : kind == 1     ? "a point at the radius"
             : kind == 2     ? "excluded slot in the bucket"
             : kind == 3     ? "extreme floats"
             : kind == 4     ? "lines out of order"
             : kind == 5     ? "long bucket"
             : kind == 6     ? "failed read"
             : cfg_kind == 1 ? "periodic axes"
                             : "random";
    out.push_back(std::move(x));
  }
  return out;
}

struct Seen {
  uint64_t buckets = 0, points = 0, neighbours = 0, at_radius = 0, excluded = 0, empty = 0, wide = 0, periodic = 0,
           infinite = 0, subnormal = 0, timing_only = 0;
};

std::string show(const std::vector<NeighbourEntry>& v, size_t k) {
  std::ostringstream o;
  if (k >= v.size()) return "none";
  uint32_t b;
  std::memcpy(&b, &v[k].cost, 4);
  o << "{slot " << v[k].slot << ", distance " << v[k].cost << " (0x" << std::hex << b << std::dec << ")}";
  return o.str();
}

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction and the cycle its bucket starts at. `each` sees the RTL after every
// bucket.
std::string coverify(BucketDatapath& tlm, BucketDatapathRtl& rtl, const std::vector<Tx>& stream, Seen* seen,
                     const std::function<void(const Tx&)>& each = nullptr) {
  const arborist::vp::accel::Clock clk;
  std::vector<NeighbourEntry> ot, orr;
  for (size_t r = 0; r < stream.size(); ++r) {
    const Tx& x = stream[r];
    if (x.reconfigure) {
      tlm.configure(x.cfg.dims, x.cfg.metric, x.cfg.r2);
      rtl.configure(x.cfg.dims, x.cfg.metric, x.cfg.r2);
    }
    const BucketScan b{x.q.data(),     x.points.data(),          x.begin, x.exclude,
                       x.lines.data(), uint32_t(x.lines.size()), x.start};
    ot.clear();
    orr.clear();
    const sc_time dt = tlm.scan(b, x.timing_only ? nullptr : &ot);
    const sc_time dr = rtl.scan(b, x.timing_only ? nullptr : &orr);
    if (each) each(x);
    const uint32_t n = x.lines.empty() ? 0 : x.lines.back().ready;
    std::ostringstream where;
    where << "bucket_datapath: transaction " << r << " (" << x.kind << ", D = " << x.cfg.dims << ", " << n
          << " points) starting at cycle " << clk.cycle_of(x.start) << ": ";
    if (dt != dr)
      return where.str() + "completion at cycle " + std::to_string(clk.cycle_of(dr)) + " in RTL, " +
             std::to_string(clk.cycle_of(dt)) + " in the TLM model";
    for (size_t k = 0; k < std::max(ot.size(), orr.size()); ++k)
      if (k >= ot.size() || k >= orr.size() || ot[k].slot != orr[k].slot ||
          std::memcmp(&ot[k].cost, &orr[k].cost, 4) != 0)
        return where.str() + "neighbour " + std::to_string(k) + " " + show(orr, k) + " in RTL, " + show(ot, k) +
               " in the TLM model";
    ++seen->buckets;
    seen->points += n;
    seen->neighbours += ot.size();
    seen->empty += n == 0;
    seen->wide += n > 0 && x.cfg.dims > 4;
    seen->timing_only += x.timing_only;
    const bool periodic = std::any_of(x.cfg.metric.wrap.begin(), x.cfg.metric.wrap.end(), [](auto w) { return w; });
    for (uint32_t i = 0; i < n && !x.timing_only; ++i) {
      const float d2 = x.cfg.metric.dist2(x.q.data(), &x.points[size_t(i) * x.cfg.dims]);
      seen->at_radius += d2 == x.cfg.r2;
      seen->excluded += x.begin + i == x.exclude && d2 <= x.cfg.r2;
      seen->infinite += std::isinf(d2);
      seen->subnormal += d2 != 0.0f && std::fabs(d2) < FLT_MIN;
      seen->periodic += periodic && d2 <= x.cfg.r2;
    }
  }
  return "";
}

struct Bench {
  BucketDatapath tlm;
  BucketDatapathRtl rtl;
  Bench(const BucketDatapath::Config& c, BucketDatapathRtl::Variant v) : tlm(c), rtl("rtl", c, v) {}
};

BucketDatapath::Config config_of(BucketDatapathRtl::Variant v) {
  BucketDatapath::Config c;
  c.dims_per_cycle = BucketDatapathRtl::dims_per_cycle(v);
  c.point_ii = BucketDatapathRtl::point_ii(v);
  c.pipeline_cycles = BucketDatapathRtl::pipeline_cycles(v);
  return c;
}

TEST(BucketDatapathRtl, EqualsTheTlmModelOnASeededStream) {
  Bench b(config_of(BucketDatapathRtl::Variant::Chip), BucketDatapathRtl::Variant::Chip);
  const auto stream = make_stream(2026, 10000);
  std::string diff;
  Seen s;
  run_in_thread([&] { diff = coverify(b.tlm, b.rtl, stream, &s); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(s.buckets, 10000u);
  EXPECT_GT(s.empty, 100u);
  EXPECT_GT(s.at_radius, 100u);
  EXPECT_GT(s.excluded, 100u);
  EXPECT_GT(s.wide, 1000u);
  EXPECT_GT(s.periodic, 1000u);
  EXPECT_GT(s.infinite, 100u);
  EXPECT_GT(s.subnormal, 0u);
  EXPECT_GT(s.timing_only, 100u);
  EXPECT_GT(s.neighbours, 10000u);
  std::cout << "[ bucket datapath RTL ] " << s.buckets << " buckets, " << s.points << " points, " << s.neighbours
            << " neighbours (" << s.periodic << " with periodic axes), " << s.at_radius << " points at the radius, "
            << s.excluded << " excluded within it, " << s.wide << " buckets of D > 4, " << s.empty << " empty, "
            << s.infinite << " infinite and " << s.subnormal << " subnormal dist2, " << s.timing_only
            << " failed reads\n";
}

TEST(BucketDatapathRtl, TheLeFlipBuildIsCaughtWithBlockTransactionAndCycle) {
  Bench b(config_of(BucketDatapathRtl::Variant::Chip), BucketDatapathRtl::Variant::LeFlip);
  const auto stream = make_stream(2026, 10000);
  std::string diff;
  Seen s;
  run_in_thread([&] { diff = coverify(b.tlm, b.rtl, stream, &s); });
  ASSERT_NE(diff, "");
  std::cout << "[ bucket datapath RTL, d2 < r2 ] " << diff << "\n";
  EXPECT_NE(diff.find("bucket_datapath: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find("a point at the radius"), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
  EXPECT_NE(diff.find("neighbour "), std::string::npos) << diff;
}

// The RTL's cycles a point (between two points it takes back to back: one waited for the
// datapath) and its pipeline (from the end of a point's beats to its result), measured from
// what it did on the stream, for every D, are the TLM model's ceil(D / dims_per_cycle) *
// point_ii and pipeline_cycles; and the two agree on the stream.
void calibrate(BucketDatapathRtl::Variant v) {
  const BucketDatapath::Config cfg = config_of(v);
  Bench b(cfg, v);
  const auto stream = make_stream(9, 3000);
  std::string diff;
  Seen s;
  // Per D: the cycles between two points taken back to back, and from a point's take to the
  // end of the cycle its result is out in (its beats and the pipeline).
  std::vector<std::vector<uint64_t>> spacing(kMaxDims + 1), latency(kMaxDims + 1);
  uint64_t waited_free = 0, done_with_last = 0, empty_done = 0;  // done as measured below
  run_in_thread([&] {
    diff = coverify(b.tlm, b.rtl, stream, &s, [&](const Tx& x) {
      const BucketDatapathRtl::Observed& o = b.rtl.last();
      const int D = x.cfg.dims;
      std::vector<uint64_t> in;  // the cycle each point was in
      uint64_t at = 0;
      for (const BucketLine& l : x.lines) {
        at = std::max(at, arborist::vp::accel::Clock{}.cycles_between(x.start, l.at));
        while (in.size() < l.ready) in.push_back(at);
      }
      ASSERT_EQ(o.taken.size(), in.size());
      ASSERT_EQ(o.out.size(), in.size());
      for (size_t i = 0; i < in.size(); ++i) {
        ASSERT_GE(o.taken[i], in[i]);
        // A point not taken the cycle it is in waited for the one before it to leave its beats.
        if (o.taken[i] > in[i]) {
          if (i == 0)
            ++waited_free;
          else
            spacing[D].push_back(o.taken[i] - o.taken[i - 1]);
        }
        latency[D].push_back(o.out[i] + 1 - o.taken[i]);
      }
      // Done with the last result, or the pipeline's cycles after the last line (which may bring
      // no point) is in.
      const uint64_t end = std::max(in.empty() ? 0 : o.out.back() + 1, at + cfg.pipeline_cycles);
      if (in.empty())
        empty_done += o.done + 1 == end;
      else
        done_with_last += o.done + 1 == end;
    });
  });
  EXPECT_EQ(diff, "");
  EXPECT_EQ(waited_free, 0u);
  for (int D = 1; D <= kMaxDims; ++D) {
    const uint64_t want = BucketDatapath::point_cycles(cfg, D);
    ASSERT_GT(spacing[D].size(), 100u) << "D = " << D;
    for (uint64_t x : spacing[D]) ASSERT_EQ(x, want) << "cycles a point at D = " << D;
    for (uint64_t x : latency[D]) ASSERT_EQ(x - spacing[D][0], cfg.pipeline_cycles) << "pipeline at D = " << D;
  }
  EXPECT_EQ(done_with_last + empty_done, s.buckets);
  EXPECT_GT(empty_done, 10u);
  std::cout << "[ bucket datapath RTL calibration ] dims_per_cycle " << cfg.dims_per_cycle << ", point_ii "
            << cfg.point_ii << " (cycles a point at D = 1..7:";
  for (int D = 1; D <= kMaxDims; ++D) std::cout << " " << spacing[D][0];
  std::cout << "), pipeline_cycles " << cfg.pipeline_cycles << " (" << s.points << " points)\n";
}

TEST(BucketDatapathRtl, CyclesAPointAndPipelineAreTheTlmParameters) { calibrate(BucketDatapathRtl::Variant::Chip); }

TEST(BucketDatapathRtl, TheSlowBuildsCyclesAndPipelineAreItsTlmParameters) {
  calibrate(BucketDatapathRtl::Variant::Slow);
}

TEST(BucketDatapathRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  BucketDatapath::Config c;
  const std::string p = "accel.kd.search";
  EXPECT_EQ(BucketDatapathRtl::config_error(c, p), "");
  c.dims_per_cycle = 2;
  EXPECT_NE(BucketDatapathRtl::config_error(c, p).find("accel.kd.search.dims_per_cycle=2"), std::string::npos);
  EXPECT_THROW(BucketDatapathRtl("bad", c), std::invalid_argument);
  c.dims_per_cycle = 4;
  c.point_ii = 3;
  EXPECT_NE(BucketDatapathRtl::config_error(c, p).find("accel.kd.search.bucket_unit_point_ii=3"), std::string::npos);
  c.point_ii = 1;
  c.pipeline_cycles = 0;
  EXPECT_NE(BucketDatapathRtl::config_error(c, p).find("accel.kd.search.bucket_unit_pipeline_cycles=0"),
            std::string::npos);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
