// The Split Detector against the golden Arborist's split rule (host/.../split_rule.hpp), bit
// for bit in float32 in both modes, on random wavefronts; its cycle model; a bus error on a
// point read; configuration and request errors.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <systemc>

#include "../support/sram_config.hpp"

#include "arborist/host/split_rule.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/split_detector.hpp"
#include "arborist/workloads/space.hpp"

namespace {

using arborist::Space;
using arborist::SplitChoice;
using arborist::SplitMethod;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::Slot;
using arborist::vp::toolbox::SplitDecision;
using arborist::vp::toolbox::SplitDetector;
using arborist::vp::toolbox::SplitMode;
using arborist::vp::toolbox::SplitRequest;
using sc_core::sc_time;
using sc_core::SC_ZERO_TIME;

using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;

constexpr Slot kSlots = 4096;
constexpr double kPi = 3.14159265358979323846;

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// One wavefront: its nodes' slots (any order), their points (front order), the space box.
struct Wavefront {
  int dims = 2;
  Space space;
  std::vector<Slot> front;
  std::vector<float> pts;  // front.size() * dims
  double beta = 0.75;
  float radius = 1.0f;
  unsigned bins = 256;
  bool clustered = false;
  size_t count() const { return front.size(); }
};

// Point Memory laid out as the accelerator's (32 banks of 4-byte rows) and the detector.
struct SdBench {
  MultiBankSram points;
  SplitDetector sd;

  static SplitDetector::Config default_config() { return SplitDetector::Config{}; }
  SdBench(const std::string& p, const SplitDetector::Config& c = default_config())
      : points((p + "_points").c_str(), arborist::vp::test::point_memory_config(uint64_t(kSlots) * 7 * 4)),
        sd((p + "_sd").c_str(), c) {
    sd.point_port.socket.bind(points.socket);
  }
  void load(const Wavefront& w) {
    for (size_t i = 0; i < w.count(); ++i)
      std::memcpy(points.data() + uint64_t(w.front[i]) * w.dims * 4, &w.pts[i * w.dims], size_t(w.dims) * 4);
  }
  uint64_t counter(const std::string& name) const {
    CounterList l;
    sd.add_counters(l, "sd");
    const auto v = l.find("sd." + name);
    EXPECT_TRUE(v.has_value()) << name;
    return v.value_or(0);
  }
};

SplitRequest request(const Wavefront& w, SplitMode mode) {
  SplitRequest r{};
  r.front = &w.front;
  r.dims = w.dims;
  r.beta = static_cast<float>(w.beta);
  r.radius = w.radius;
  r.mode = mode;
  r.bins = w.bins;
  for (int d = 0; d < w.dims; ++d) {
    r.lo[d] = w.space.lo[d];
    r.extent[d] = w.space.extent(d);
  }
  return r;
}

SplitChoice<float> golden(const Wavefront& w, SplitMode mode) {
  return arborist::split_rule<float>(
      w.count(), w.dims, [&](size_t i) { return &w.pts[i * w.dims]; }, w.space,
      mode == SplitMode::Gap ? SplitMethod::Gap : SplitMethod::Histogram, w.beta, w.radius, int(w.bins));
}

// A random wavefront: 2..7 axes, some periodic (extent 2 pi), 0..3000 nodes, uniform or in
// 2..4 clusters along one axis, sometimes on a coordinate grid (equal gaps) or with one axis
// a copy of another (equal axes: the first must win).
Wavefront random_wavefront(std::mt19937& rng) {
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Wavefront w;
  w.dims = 2 + int(rng() % 6);
  w.space.dims = w.dims;
  for (int d = 0; d < w.dims; ++d) {
    const bool wrap = rng() % 3 == 0;
    const double lo = wrap ? (rng() % 2 ? 0.0 : -kPi) : uni(-50.0, 10.0);
    const double hi = wrap ? lo + 2.0 * kPi : lo + uni(1.0, 100.0);
    w.space.lo.push_back(lo);
    w.space.hi.push_back(hi);
    w.space.wrap.push_back(wrap);
  }
  int copy_from = -1, copy_to = -1;
  if (rng() % 5 == 0) {
    copy_from = int(rng() % (w.dims - 1));
    copy_to = copy_from + 1 + int(rng() % (w.dims - copy_from - 1));
    w.space.lo[copy_to] = w.space.lo[copy_from];
    w.space.hi[copy_to] = w.space.hi[copy_from];
    w.space.wrap[copy_to] = w.space.wrap[copy_from];
  }
  size_t count;
  switch (rng() % 6) {
    case 0: count = rng() % 4; break;
    case 1: count = 4 + rng() % 50; break;
    case 2: count = 50 + rng() % 450; break;
    case 3: count = 500 + rng() % 2501; break;
    default: count = 8 + rng() % 800; break;
  }
  w.clustered = count >= 8 && rng() % 2 == 0;
  // The clustered axis; a copied axis copies it or another one.
  int axis = int(rng() % w.dims);
  if (axis == copy_to) axis = copy_from;
  const int clusters = 2 + int(rng() % 3);
  const bool grid = rng() % 4 == 0;
  double ext_min = 1e300;
  for (int d = 0; d < w.dims; ++d) ext_min = std::min(ext_min, w.space.extent(d));
  // Clustered: beta * r_n <= 0.1 of any extent; uniform: sometimes a wide r_n (few splits).
  w.radius = static_cast<float>(ext_min * (!w.clustered && rng() % 2 ? uni(0.05, 0.2) : uni(0.005, 0.05)));
  w.beta = uni(0.1, 2.0);
  w.bins = 2u << (rng() % 10);
  std::vector<Slot> slots(kSlots);
  std::iota(slots.begin(), slots.end(), Slot(0));
  std::shuffle(slots.begin(), slots.end(), rng);
  w.front.assign(slots.begin(), slots.begin() + count);
  w.pts.resize(count * w.dims);
  for (size_t i = 0; i < count; ++i)
    for (int d = 0; d < w.dims; ++d) {
      const double lo = w.space.lo[d], ext = w.space.extent(d);
      double u = uni(0.0, 1.0);
      if (grid) u = double(rng() % 97) / 97.0;
      if (w.clustered && d == axis) {
        // Cluster c in the middle 30% of its 1/clusters of the axis (every cluster used).
        const int c = int(i % clusters);
        u = (c + 0.35 + 0.3 * u) / clusters;
      }
      w.pts[i * w.dims + d] = static_cast<float>(lo + u * ext);
    }
  if (copy_to >= 0)
    for (size_t i = 0; i < count; ++i) w.pts[i * w.dims + copy_to] = w.pts[i * w.dims + copy_from];
  return w;
}

bool same(const SplitDecision& chip, const SplitChoice<float>& gold) {
  return chip.split == gold.split() && chip.dim == gold.dim && bits(chip.cut) == bits(gold.cut) &&
         bits(chip.width) == bits(gold.width);
}

TEST(SplitDetector, MatchesTheGoldenRuleOnRandomWavefronts) {
  SdBench b("b");
  std::mt19937 rng(2026);
  std::vector<Wavefront> cases;
  for (int i = 0; i < 400; ++i) cases.push_back(random_wavefront(rng));
  size_t mismatches = 0, splits[2] = {0, 0}, no_split[2] = {0, 0}, clustered_checked = 0, later_axis = 0;
  uint64_t points = 0, requests = 0;
  run_in_thread([&] {
    for (const Wavefront& w : cases) {
      b.load(w);
      for (SplitMode mode : {SplitMode::Gap, SplitMode::Histogram}) {
        const SplitChoice<float> want = golden(w, mode);
        const SplitRequest req = request(w, mode);
        sc_time t = ns(1);
        bool ok = false;
        const SplitDecision got = b.sd.detect(req, t, ok);
        ++requests;
        points += w.count() >= 2 ? w.count() : 0;
        EXPECT_TRUE(ok);
        EXPECT_GE(t, ns(1));
        const int m = mode == SplitMode::Histogram;
        if (!same(got, want) && ++mismatches <= 5)
          ADD_FAILURE() << (m ? "histogram" : "gap") << ", " << w.count() << " nodes, " << w.dims << " axes, bins "
                        << w.bins << ": chip (" << got.split << ", dim " << got.dim << ", cut " << got.cut << ", width "
                        << got.width << "), golden (" << want.split() << ", dim " << want.dim << ", cut " << want.cut
                        << ", width " << want.width << ")";
        (want.split() ? splits : no_split)[m]++;
        later_axis += want.dim > 0;
        if (m && got.split) {
          EXPECT_EQ(bits(got.width), bits(static_cast<float>(got.lzr * (req.extent[got.dim] / w.bins))));
        } else if (!m) {
          EXPECT_EQ(got.lzr, 0u);
        }
        // Clusters 0.7 / clusters of the axis apart are wider than beta * r_n (<= 0.1 extent)
        // and, from 64 bins, than T_h bins.
        if (w.clustered && (!m || w.bins >= 64)) {
          ++clustered_checked;
          EXPECT_TRUE(want.split()) << (m ? "histogram" : "gap") << " clustered wavefront of " << w.count();
        }
      }
    }
  });
  EXPECT_EQ(mismatches, 0u);
  for (int m = 0; m < 2; ++m) {
    EXPECT_GT(splits[m], 100u) << m;
    EXPECT_GT(no_split[m], 40u) << m;
  }
  EXPECT_GT(clustered_checked, 150u);
  EXPECT_GT(later_axis, 50u);
  EXPECT_EQ(b.counter("requests"), requests);
  EXPECT_EQ(b.counter("points"), points);
  EXPECT_EQ(b.counter("splits"), splits[0] + splits[1]);
  EXPECT_EQ(b.counter("read_errors"), 0u);
  std::cout << "[ split detector ] " << cases.size() << " wavefronts: gap " << splits[0] << " splits / " << no_split[0]
            << " none, histogram " << splits[1] << " splits / " << no_split[1] << " none\n";
}

// Equal gaps: the first axis wins a tie between axes, the lowest gap a tie within an axis.
TEST(SplitDetector, TiesGoToTheFirstAxisAndTheLowestGap) {
  SdBench b("b");
  Wavefront w;
  w.dims = 3;
  w.space.dims = 3;
  w.space.lo = {0.0, 0.0, 0.0};
  w.space.hi = {16.0, 16.0, 16.0};
  w.space.wrap = {false, false, false};
  w.radius = 1.0f;
  w.beta = 1.0;
  w.bins = 16;
  // Axis 0: all in [0, 1); axes 1 and 2: 1, 5, 9 (gaps of 4 at 3 and 7: the first, cut 3).
  const float ys[] = {1.0f, 5.0f, 9.0f, 9.5f};
  for (Slot s = 0; s < 4; ++s) {
    w.front.push_back(100 + 7 * s);
    w.pts.insert(w.pts.end(), {0.25f * float(s), ys[s], ys[s]});
  }
  b.load(w);
  run_in_thread([&] {
    for (SplitMode mode : {SplitMode::Gap, SplitMode::Histogram}) {
      sc_time t = SC_ZERO_TIME;
      bool ok = false;
      const SplitDecision d = b.sd.detect(request(w, mode), t, ok);
      EXPECT_TRUE(ok);
      EXPECT_TRUE(d.split);
      EXPECT_EQ(d.dim, 1);
      // Gap: 1 + 4 / 2; Histogram: bins 2..4 empty (and 6..8), 0 + (2 + 3 / 2) * 1.
      EXPECT_EQ(d.cut, mode == SplitMode::Gap ? 3.0f : 3.5f);
      EXPECT_TRUE(same(d, golden(w, mode)));
      EXPECT_EQ(d.lzr, mode == SplitMode::Histogram ? 3u : 0u);
    }
  });
}

// Histogram mode compares LZR with T_h computed from beta as float32 holds it (the chip's BETA
// register; golden change G3): beta = 0.1 with r_n = 20 and w_bin = 1 gives T_h = 2 in double
// but 2.0000000298 in float32, so a run of 2 empty bins splits only with the double beta.
TEST(SplitDetector, HistogramThresholdUsesTheFloat32Beta) {
  SdBench b("b");
  Wavefront w;
  w.dims = 2;
  w.space.dims = 2;
  w.space.lo = {0.0, 0.0};
  w.space.hi = {64.0, 64.0};
  w.space.wrap = {false, false};
  w.radius = 20.0f;
  w.beta = 0.1;
  w.bins = 64;
  // Axis 0 occupies bins 10, 11, 14 (a run of 2); axis 1 is all in bin 0.
  for (float x : {10.5f, 11.5f, 14.5f}) {
    w.front.push_back(Slot(w.front.size()));
    w.pts.insert(w.pts.end(), {x, 0.5f});
  }
  b.load(w);
  const auto in_double = arborist::split_rule<double>(
      w.count(), 2, [&](size_t i) { return std::vector<double>{w.pts[i * 2], w.pts[i * 2 + 1]}; }, w.space,
      SplitMethod::Histogram, w.beta, 20.0, 64);
  EXPECT_TRUE(in_double.split());
  EXPECT_EQ(in_double.cut, 13.0);
  EXPECT_FALSE(golden(w, SplitMode::Histogram).split());
  run_in_thread([&] {
    sc_time t = SC_ZERO_TIME;
    bool ok = false;
    const SplitDecision d = b.sd.detect(request(w, SplitMode::Histogram), t, ok);
    EXPECT_TRUE(ok);
    EXPECT_FALSE(d.split);
  });
}

// Cycles: the point reads (one a cycle) plus the passes; more nodes cost more, more axis
// pipelines fewer passes. The decisions do not change.
TEST(SplitDetector, CyclesGrowWithCountAndFallWithAxisPipelines) {
  const unsigned pipes[] = {1, 2, 4, 7};
  std::vector<std::unique_ptr<SdBench>> benches;
  for (unsigned p : pipes) {
    SplitDetector::Config c;
    c.axis_pipelines = p;
    benches.push_back(std::make_unique<SdBench>("p" + std::to_string(p), c));
  }
  std::mt19937 rng(5);
  const size_t counts[] = {2, 10, 100, 1000, 3000};
  std::vector<Wavefront> ws;
  for (size_t n : counts) {
    Wavefront w;
    w.dims = 7;
    w.space.dims = 7;
    w.space.lo.assign(7, 0.0);
    w.space.hi.assign(7, 10.0);
    w.space.wrap.assign(7, false);
    w.radius = 0.5f;
    w.beta = 0.75;
    w.bins = 1024;
    for (size_t i = 0; i < n; ++i) {
      w.front.push_back(Slot(i * 3 % kSlots));
      for (int d = 0; d < 7; ++d) w.pts.push_back(std::uniform_real_distribution<float>(0.0f, 10.0f)(rng));
    }
    ws.push_back(w);
  }
  run_in_thread([&] {
    for (SplitMode mode : {SplitMode::Gap, SplitMode::Histogram}) {
      std::vector<sc_time> prev(4, SC_ZERO_TIME);
      for (const Wavefront& w : ws) {
        std::vector<sc_time> took;
        std::vector<SplitDecision> ds;
        for (auto& b : benches) {
          b->load(w);
          sc_time t = SC_ZERO_TIME;
          bool ok = false;
          ds.push_back(b->sd.detect(request(w, mode), t, ok));
          EXPECT_TRUE(ok);
          // At least one cycle per point read, then the passes.
          const uint64_t compute = b->sd.compute_cycles(w.count(), 7, mode, w.bins);
          EXPECT_GE(t, ns(2) * double(w.count() + compute));
          took.push_back(t);
          sc_core::wait(t);
        }
        const char* m = mode == SplitMode::Gap ? "gap" : "histogram";
        for (size_t k = 0; k < took.size(); ++k) {
          EXPECT_GT(took[k], prev[k]) << m << " " << w.count() << " nodes, " << pipes[k] << " pipelines";
          if (k > 0) {
            EXPECT_LT(took[k], took[k - 1]) << m << " " << w.count() << " nodes, " << pipes[k] << " pipelines";
          }
          EXPECT_TRUE(ds[k].split == ds[0].split && ds[k].dim == ds[0].dim && bits(ds[k].cut) == bits(ds[0].cut));
          EXPECT_TRUE(same(ds[k], golden(w, mode)));
        }
        prev = took;
        if (w.count() == 3000)
          std::cout << "[ split detector ] " << m << ", 3000 nodes, 7 axes: " << took[0] << " (1 pipeline), " << took[3]
                    << " (7 pipelines)\n";
      }
    }
  });
  // 1 pipeline: 7 passes a request; 7 pipelines: 1.
  EXPECT_EQ(benches[0]->counter("passes"), 7u * 2 * ws.size());
  EXPECT_EQ(benches[3]->counter("passes"), 2u * ws.size());
}

TEST(SplitDetector, BusErrorOnAPointReadGivesNotOk) {
  SdBench b("b");
  Wavefront w;
  w.dims = 2;
  w.space.dims = 2;
  w.space.lo = {0.0, 0.0};
  w.space.hi = {10.0, 10.0};
  w.space.wrap = {false, false};
  w.radius = 0.5f;
  for (Slot s = 0; s < 8; ++s) {
    w.front.push_back(s);
    w.pts.insert(w.pts.end(), {s < 4 ? 1.0f : 9.0f, 5.0f});
  }
  b.load(w);
  run_in_thread([&] {
    for (SplitMode mode : {SplitMode::Gap, SplitMode::Histogram}) {
      sc_time t = SC_ZERO_TIME;
      bool ok = false;
      SplitDecision d = b.sd.detect(request(w, mode), t, ok);
      EXPECT_TRUE(ok);
      EXPECT_TRUE(d.split);
      Wavefront bad = w;
      bad.front[5] = kSlots * 8;  // beyond Point Memory
      t = SC_ZERO_TIME;
      d = b.sd.detect(request(bad, mode), t, ok);
      EXPECT_FALSE(ok);
      EXPECT_FALSE(d.split);
      EXPECT_GT(t, SC_ZERO_TIME);
      bad.front[5] = arborist::vp::accel::kNoSlot;
      d = b.sd.detect(request(bad, mode), t, ok);
      EXPECT_FALSE(ok);
      // The next request is served normally.
      d = b.sd.detect(request(w, mode), t, ok);
      EXPECT_TRUE(ok);
      EXPECT_TRUE(d.split);
    }
  });
  EXPECT_EQ(b.counter("read_errors"), 4u);
  EXPECT_EQ(b.counter("splits"), 4u);
}

// Histogram tracking: a batch of updates (a migration's front) gives what the same updates
// give as sequential track() calls: the return, the counts and decisions of every unit, the
// decision times, the detector's and Point Memory's counters. Random streams of steps, each a
// burst of updates at clustered issue times (bank conflicts), some on a slot beyond Point
// Memory (read errors); between steps every unit's decision is taken on both.
TEST(SplitDetector, TrackBatchEqualsSequentialTracksOnRandomStreams) {
  SdBench seq("seq"), bat("bat");
  constexpr unsigned kUnits = 4;
  std::mt19937 rng(77);
  Wavefront w;
  w.dims = 3;
  w.space.dims = 3;
  w.space.lo = {0.0, -1.0, 0.0};
  w.space.hi = {10.0, 1.0, 2 * kPi};
  w.space.wrap = {false, false, true};
  w.bins = 64;
  for (Slot s = 0; s < 600; ++s) {
    w.front.push_back(s);
    for (int d = 0; d < w.dims; ++d)
      w.pts.push_back(float(std::uniform_real_distribution<double>(w.space.lo[d], w.space.hi[d])(rng)));
  }
  seq.load(w);
  bat.load(w);
  const SplitRequest shape = request(w, SplitMode::Histogram);
  seq.sd.track_begin(kUnits, shape);
  bat.sd.track_begin(kUnits, shape);
  std::vector<std::vector<Slot>> open(kUnits);  // per unit: the slots it tracks
  size_t updates = 0, failed_steps = 0, splits = 0;
  run_in_thread([&] {
    for (int step = 0; step < 300; ++step) {
      const sc_time base = ns(40.0 * step);
      std::vector<arborist::vp::toolbox::TrackUpdate> batch;
      const size_t n = rng() % 40;
      for (size_t i = 0; i < n; ++i) {
        const unsigned u = rng() % kUnits;
        const sc_time issue = base + ns(double(rng() % 8));  // not in order, often equal
        std::vector<Slot>& o = open[u];
        if (rng() % 50 == 0) {
          batch.push_back({u, kSlots * 8, +1, issue});  // beyond Point Memory
        } else if (!o.empty() && rng() % 3 == 0) {
          const size_t k = rng() % o.size();
          batch.push_back({u, o[k], -1, issue});
          o.erase(o.begin() + long(k));
        } else {
          const Slot s = Slot(rng() % 600);
          batch.push_back({u, s, +1, issue});
          o.push_back(s);
        }
      }
      bool seq_ok = true;
      for (const auto& up : batch) seq_ok = seq.sd.track(up.unit, up.slot, up.delta, up.issue) && seq_ok;
      const bool bat_ok = bat.sd.track_batch(batch);
      EXPECT_EQ(bat_ok, seq_ok) << "step " << step;
      failed_steps += !seq_ok;
      updates += batch.size();
      if (step % 14 == 0) {  // a unit handed to a new tree starts empty
        const unsigned u = rng() % kUnits;
        seq.sd.track_clear(u);
        bat.sd.track_clear(u);
        open[u].clear();
      }
      for (unsigned u = 0; u < kUnits; ++u) {
        ASSERT_EQ(bat.sd.tracked(u), seq.sd.tracked(u)) << "step " << step << " unit " << u;
        ASSERT_EQ(seq.sd.tracked(u), open[u].size());
        sc_time ts = base + ns(3), tb = ts;
        const SplitDecision a = seq.sd.decide_tracked(u, 0.5f, 0.2f, ts);
        const SplitDecision b = bat.sd.decide_tracked(u, 0.5f, 0.2f, tb);
        EXPECT_EQ(tb, ts) << "step " << step << " unit " << u;
        EXPECT_EQ(b.split, a.split);
        EXPECT_EQ(b.dim, a.dim);
        EXPECT_EQ(bits(b.cut), bits(a.cut));
        EXPECT_EQ(bits(b.width), bits(a.width));
        EXPECT_EQ(b.lzr, a.lzr);
        splits += a.split;
      }
    }
  });
  for (const char* c : {"requests", "splits", "busy_cycles", "read_errors", "tracked_updates", "tracked_decisions"})
    EXPECT_EQ(bat.counter(c), seq.counter(c)) << c;
  CounterList ms, mb;
  add_counters(ms, "mem", seq.points);
  add_counters(mb, "mem", bat.points);
  EXPECT_EQ(mb.entries(), ms.entries());
  EXPECT_EQ(bat.sd.point_port.transactions(), seq.sd.point_port.transactions());
  // The streams exercised what they are for.
  EXPECT_GT(updates, 4000u);
  EXPECT_GT(failed_steps, 20u);
  EXPECT_GT(splits, 50u);
  EXPECT_GT(seq.counter("busy_cycles"), 0u);
  EXPECT_GT(ms.find("mem.conflicts").value_or(0), 100u);
}

TEST(SplitDetector, FewerThanTwoNodesNeverSplitAndReadNothing) {
  SdBench b("b");
  Wavefront w;
  w.dims = 2;
  w.space.dims = 2;
  w.space.lo = {0.0, 0.0};
  w.space.hi = {10.0, 10.0};
  w.space.wrap = {false, false};
  run_in_thread([&] {
    for (size_t n : {0, 1}) {
      w.front.assign(n, 3);
      w.pts.assign(n * 2, 1.0f);
      for (SplitMode mode : {SplitMode::Gap, SplitMode::Histogram}) {
        sc_time t = ns(3);
        bool ok = false;
        const SplitDecision d = b.sd.detect(request(w, mode), t, ok);
        EXPECT_TRUE(ok);
        EXPECT_FALSE(d.split);
        EXPECT_EQ(d.dim, -1);
        EXPECT_EQ(t, ns(4));  // the next clock edge
        EXPECT_FALSE(golden(w, mode).split());
      }
    }
  });
  EXPECT_EQ(b.counter("requests"), 4u);
  EXPECT_EQ(b.counter("points"), 0u);
  EXPECT_EQ(b.sd.point_port.transactions(), 0u);
}

TEST(SplitDetector, ConfigAndRequestErrorsAreNamed) {
  SplitDetector::Config c;
  EXPECT_EQ(SplitDetector::config_error(c), "");
  auto bad = [&](auto edit, const std::string& word) {
    SplitDetector::Config e;
    edit(e);
    const std::string msg = SplitDetector::config_error(e);
    EXPECT_NE(msg.find(word), std::string::npos) << "'" << msg << "' should name " << word;
  };
  bad([](auto& e) { e.max_bins = 1000; }, "max_bins");
  bad([](auto& e) { e.max_bins = 1; }, "max_bins");
  bad([](auto& e) { e.max_bins = 1u << 17; }, "max_bins");
  bad([](auto& e) { e.axis_pipelines = 0; }, "axis_pipelines");
  bad([](auto& e) { e.points_per_cycle = 0; }, "points_per_cycle");
  bad([](auto& e) { e.lzr_bits_per_cycle = 0; }, "lzr_bits_per_cycle");
  bad([](auto& e) { e.sort_cycles_per_point = 0; }, "sort_cycles_per_point");
  bad([](auto& e) { e.clock.period = SC_ZERO_TIME; }, "clock");
  SplitDetector::Config zero;
  zero.axis_pipelines = 0;
  EXPECT_THROW(SplitDetector("zero", zero), std::invalid_argument);

  const std::vector<Slot> front{1, 2, 3};
  SplitRequest r{};
  r.front = &front;
  r.dims = 3;
  r.mode = SplitMode::Histogram;
  r.bins = 256;
  for (int d = 0; d < 7; ++d) r.extent[d] = 1.0;
  EXPECT_EQ(SplitDetector::request_error(r, c), "");
  auto bad_req = [&](auto edit, const std::string& word) {
    SplitRequest e = r;
    edit(e);
    const std::string msg = SplitDetector::request_error(e, c);
    EXPECT_NE(msg.find(word), std::string::npos) << "'" << msg << "' should name " << word;
  };
  bad_req([](auto& e) { e.bins = 3; }, "bins");
  bad_req([](auto& e) { e.bins = 1; }, "bins");
  bad_req([](auto& e) { e.bins = 2048; }, "bins");
  bad_req([](auto& e) { e.dims = 0; }, "dims");
  bad_req([](auto& e) { e.dims = 8; }, "dims");
  bad_req([](auto& e) { e.front = nullptr; }, "wavefront");
  bad_req([](auto& e) { e.extent[2] = 0.0; }, "extent");
  // Gap mode has no bins.
  r.mode = SplitMode::Gap;
  r.bins = 0;
  EXPECT_EQ(SplitDetector::request_error(r, c), "");
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
