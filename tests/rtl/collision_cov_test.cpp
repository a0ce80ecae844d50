// Co-verification of the 2D Collision Detection Unit: the same seeded transaction stream (2D
// grid maps, and on each a state request, an edge request or a batch of edges, with their issue
// times) through the TLM model (CollisionDetector) and the Verilated RTL behind the same
// interface (CollisionRtl), each on its own copy of the map memory (the chip's layout, with the
// same background reads booked on both, so rows meet the same bank conflicts). The answer and
// its error flag must be equal and each completion time exact; the cells the RTL tests, in
// order, must be those the golden rule (grid_state_valid, traverse_cells<2>) inspects; the
// counters must be equal at the end. The test-only NoSupercover build must be caught, with the
// block, the transaction and the cycle named; the RTL's stage cycles, measured on the stream,
// are the TLM model's parameters (the chip's build and the Slow one). Other maps run on the
// TLM model with one warning. Each TEST runs in its own process (gtest_discover_tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/run_in_thread.hpp"
#include "../vp/support/sram_config.hpp"

#include "arborist/rtl/collision_rtl.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/collision_detector.hpp"
#include "arborist/workloads/collision_semantics.hpp"

namespace {

using arborist::rtl::CollisionRtl;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using arborist::vp::toolbox::CollisionDetector;
using arborist::vp::toolbox::CollisionIf;
using arborist::vp::toolbox::EdgeRequest;
using arborist::vp::toolbox::EdgeResponse;
using arborist::vp::toolbox::MapGeometry;
using sc_core::sc_time;

constexpr uint64_t kMapMemBytes = 2u << 20;  // 2 MiB: a map past it reads errors
constexpr float kInf = std::numeric_limits<float>::infinity();

// The chip's map memory: 8 banks of 8-byte rows, word-interleaved, one port each.
MultiBankSram::Config map_config(unsigned latency) {
  return arborist::vp::test::sram_config(kMapMemBytes, 8, 8, latency);
}

struct Req {
  float a[2], b[2];
  bool edge = true;
  sc_time issue;
};
// One transaction: a request or a batch of edges (one wavefront step), on the current map; a
// new map first when `map` is set; background reads booked on both memories before it.
struct Tx {
  bool new_map = false;
  uint32_t w = 0, h = 0;
  std::vector<uint8_t> bytes;  // w * h, or what fits the memory of a map past it
  std::vector<Req> reqs;
  bool batch = false;
  std::vector<std::pair<uint64_t, sc_time>> noise;  // (address, local time) of 8-byte reads
  const char* kind = "";
};

std::vector<Tx> make_stream(uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  const auto unit = [&] { return std::uniform_real_distribution<float>(0.0f, 1.0f)(gen); };
  const uint32_t sizes[] = {1, 2, 3, 5, 8, 16, 33, 64, 100, 257, 1000};
  std::vector<Tx> out;
  uint32_t w = 0, h = 0;
  std::vector<uint8_t> map;
  for (size_t r = 0; r < count; ++r) {
    Tx x;
    if (r == 0 || rng() % 40 == 0) {
      // A new map: sizes from one cell to 1000 x 1000, obstacle densities from none to most; or
      // one past the map memory (its rows beyond the memory answer errors).
      const bool too_big = rng() % 25 == 0;
      w = too_big ? 2048 : sizes[rng() % 11];
      h = too_big ? 1100 : sizes[rng() % 11];
      static const unsigned kDensity[] = {0, 5, 30, 70};  // percent blocked
      const unsigned density = kDensity[rng() % 4];
      map.assign(uint64_t(w) * h, 0);
      for (uint8_t& c : map) c = rng() % 100 < density ? uint8_t(1 + rng() % 255) : 0;
      x.new_map = true;
      x.w = w;
      x.h = h;
      x.bytes = map;
      if (x.bytes.size() > kMapMemBytes) x.bytes.resize(kMapMemBytes);
      x.kind = too_big ? "map past the memory" : "";
    }
    const float W = float(w), H = float(h);
    // A point of the map: anywhere, on the lattice, at a cell's centre.
    const auto any = [&](float* p) {
      p[0] = std::min(std::nextafter(W, 0.0f), unit() * W);
      p[1] = std::min(std::nextafter(H, 0.0f), unit() * H);
    };
    const auto lattice = [&](float* p) {
      p[0] = float(rng() % w);
      p[1] = float(rng() % h);
    };
    const unsigned kind = rng() % 24;
    const unsigned n = kind == 20 ? 2 + rng() % 11 : 1;  // batches: the units' pool
    x.batch = n > 1;
    for (unsigned k = 0; k < n; ++k) {
      Req q;
      q.issue = ns(0.5 * (rng() % 16));  // quarter cycles: mid-cycle issues too
      const char* name = "random";
      switch (x.batch ? rng() % 6 : kind) {
        case 0:  // along grid lines: a row or a column boundary
          name = "along a grid line";
          any(q.a);
          any(q.b);
          if (rng() % 2)
            q.a[1] = q.b[1] = float(rng() % h);
          else
            q.a[0] = q.b[0] = float(rng() % w);
          break;
        case 1:  // through cell corners: lattice points, slopes of small integers
        case 2: {
          name = "through corners";
          lattice(q.a);
          const int dx = int(rng() % 7) - 3, dy = rng() % 3 == 0 ? dx : int(rng() % 7) - 3;
          const int m = 1 + rng() % 40;
          const float off = rng() % 2 ? 0.5f : (rng() % 2 ? 0.25f : 0.0f);
          q.a[0] += off;
          q.a[1] += off;
          q.b[0] = q.a[0] + float(dx * m);
          q.b[1] = q.a[1] + float((rng() % 4 == 0 ? -dy : dy) * m);
          break;
        }
        case 3:  // zero length
          name = "zero length";
          rng() % 2 ? any(q.a) : lattice(q.a);
          q.b[0] = q.a[0];
          q.b[1] = q.a[1];
          break;
        case 4:  // axis-parallel, off the lattice
          name = "axis parallel";
          any(q.a);
          any(q.b);
          if (rng() % 2)
            q.b[1] = q.a[1];
          else
            q.b[0] = q.a[0];
          break;
        case 5: {  // endpoints outside the map, on its border or just inside; not numbers
          name = "outside";
          any(q.a);
          any(q.b);
          const float v[] = {-0.0f,
                             0.0f,
                             -1.0f,
                             W,
                             H,
                             std::nextafter(W, 0.0f),
                             std::nextafter(H, 0.0f),
                             W + 0.5f,
                             -FLT_MIN,
                             kInf,
                             -kInf,
                             std::numeric_limits<float>::quiet_NaN(),
                             1e30f,
                             -1e30f,
                             FLT_MAX};
          float* p = rng() % 2 ? q.a : q.b;
          p[rng() % 2] = v[rng() % (sizeof v / sizeof v[0])];
          break;
        }
        case 6:  // endpoints on cell boundaries
        case 7:
          name = "on cell boundaries";
          lattice(q.a);
          rng() % 2 ? lattice(q.b) : any(q.b);
          break;
        case 8: {  // very long: corner to corner and across
          name = "very long";
          q.a[0] = unit() * std::min(W, 2.0f);
          q.a[1] = unit() * H;
          q.b[0] = std::nextafter(W, 0.0f) - unit() * std::min(W, 2.0f);
          q.b[1] = unit() * H;
          if (rng() % 2) std::swap(q.a, q.b);
          if (rng() % 3 == 0) {
            q.a[1] = 0.0f;
            q.b[1] = std::nextafter(H, 0.0f);
          }
          break;
        }
        case 9: {  // a blocked start or end cell
          name = "blocked end";
          any(q.a);
          any(q.b);
          for (int tries = 0; tries < 50; ++tries) {
            const uint32_t c = rng() % (w * h);
            if (c < kMapMemBytes && map[c]) {
              float* p = rng() % 2 ? q.a : q.b;
              p[0] = float(c % w) + unit() * 0.99f;
              p[1] = float(c / w) + unit() * 0.99f;
              break;
            }
          }
          break;
        }
        case 10:  // tiny: an ulp or a few apart (huge 1 / delta)
          name = "tiny";
          any(q.a);
          q.b[0] = std::nextafter(q.a[0], rng() % 2 ? W : -1.0f);
          q.b[1] = rng() % 2 ? q.a[1] : std::nextafter(q.a[1], rng() % 2 ? H : -1.0f);
          break;
        case 11:  // states: anywhere, on the lattice, outside
        case 12:
          name = "state";
          q.edge = false;
          rng() % 3 == 0 ? lattice(q.a) : any(q.a);
          if (rng() % 6 == 0) q.a[rng() % 2] = rng() % 2 ? -0.5f : W;
          q.b[0] = q.a[0];
          q.b[1] = q.a[1];
          break;
        default:
          any(q.a);
          if (rng() % 2) {
            any(q.b);
          } else {  // short edges, as a roadmap's
            q.b[0] = q.a[0] + (unit() - 0.5f) * 8.0f;
            q.b[1] = q.a[1] + (unit() - 0.5f) * 8.0f;
          }
      }
      if (!*x.kind) x.kind = x.batch ? "batch" : name;
      x.reqs.push_back(q);
    }
    // Background traffic on the map memory (another block's reads): bank conflicts.
    const unsigned busy = rng() % 3 == 0 ? rng() % 40 : 0;
    for (unsigned k = 0; k < busy; ++k)
      x.noise.push_back({uint64_t(rng() % (kMapMemBytes / 8)) * 8, ns(2.0 * (rng() % 30))});
    out.push_back(std::move(x));
  }
  return out;
}

// The two sides, each on its own copy of the map memory; the RTL's TLM model for other maps on
// the RTL's memory.
struct Bench : sc_core::sc_module {
  MultiBankSram mem_t, mem_r;
  arborist::vp::accel::MemPort noise_t, noise_r;
  CollisionDetector tlm, tlm_r;
  CollisionRtl rtl;
  Bench(sc_core::sc_module_name name, const CollisionDetector::Config& cfg, unsigned latency, CollisionRtl::Variant v)
      : sc_module(name),
        mem_t("mem_t", map_config(latency)),
        mem_r("mem_r", map_config(latency)),
        noise_t("noise_t"),
        noise_r("noise_r"),
        tlm("tlm", cfg),
        tlm_r("tlm_r", cfg),
        rtl("rtl", cfg, tlm_r, v) {
    tlm.map_port.socket.bind(mem_t.socket);
    tlm_r.map_port.socket.bind(mem_r.socket);
    rtl.map_port.socket.bind(mem_r.socket);
    noise_t.socket.bind(mem_t.socket);
    noise_r.socket.bind(mem_r.socket);
  }
};

MapGeometry grid(uint32_t w, uint32_t h) {
  MapGeometry g;
  g.kind = arborist::regmap::MapKind::GRID2D;
  g.dims = 2;
  g.dim = {w, h, 1};
  return g;
}

// The cells the golden rule inspects for q (a state) or a -> b (an edge), in order, up to the
// first blocked one (a cell outside the map is blocked; a cell beyond the memory too: its read
// is an error).
std::vector<std::pair<int64_t, int64_t>> golden_cells(const Tx& map, const Req& q) {
  std::vector<std::pair<int64_t, int64_t>> v;
  const arborist::Space s = arborist::grid_space(int(map.w), int(map.h));
  const auto blocked = [&](const arborist::Cell2& c) {
    v.push_back({c[0], c[1]});
    if (c[0] < 0 || c[1] < 0 || c[0] >= long(map.w) || c[1] >= long(map.h)) return true;
    const uint64_t i = uint64_t(c[1]) * map.w + uint64_t(c[0]);
    return i >= map.bytes.size() || map.bytes[i] != 0;
  };
  double a[2] = {q.a[0], q.a[1]}, b[2] = {q.b[0], q.b[1]};
  if (!arborist::grid_state_valid(s, a, blocked)) return v;
  if (!q.edge) return v;
  if (!arborist::grid_state_valid(s, b, blocked)) return v;
  arborist::grid_traversal_valid(a, b, blocked);
  return v;
}

std::string show(const Req& q) {
  std::ostringstream o;
  o.precision(9);
  if (q.edge)
    o << "edge (" << q.a[0] << ", " << q.a[1] << ") -> (" << q.b[0] << ", " << q.b[1] << ")";
  else
    o << "state (" << q.a[0] << ", " << q.a[1] << ")";
  return o.str();
}

struct Seen {
  uint64_t requests = 0, cells = 0, valid = 0, invalid = 0, errors = 0, batches = 0, maps = 0, ties = 0;
  std::map<std::string, uint64_t> kinds;
};

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction (and its request) and the cycle the request was issued at. `each`
// sees the RTL after every single request (not in batches), with its answer.
std::string coverify(Bench& bn, const CollisionDetector::Config& cfg, const std::vector<Tx>& stream, Seen* seen,
                     const std::function<void(const Req&, bool)>& each = nullptr) {
  std::vector<EdgeRequest> in;
  std::vector<EdgeResponse> ot, orr;
  const Tx* map = nullptr;
  for (size_t r = 0; r < stream.size(); ++r) {
    const Tx& x = stream[r];
    if (x.new_map) {
      map = &x;
      std::fill(bn.mem_t.data(), bn.mem_t.data() + kMapMemBytes, 0);
      std::fill(bn.mem_r.data(), bn.mem_r.data() + kMapMemBytes, 0);
      std::copy(x.bytes.begin(), x.bytes.end(), bn.mem_t.data());
      std::copy(x.bytes.begin(), x.bytes.end(), bn.mem_r.data());
      bn.tlm.configure(grid(x.w, x.h));
      bn.rtl.configure(grid(x.w, x.h));
      if (!bn.rtl.on_rtl()) return "collision: transaction " + std::to_string(r) + ": a 2D grid not on the RTL";
      ++seen->maps;
    }
    uint64_t scratch;
    for (const auto& [a, at] : x.noise) {
      sc_time t1 = at, t2 = at;
      bn.noise_t.read(a, &scratch, 8, t1);
      bn.noise_r.read(a, &scratch, 8, t2);
    }
    ot.assign(x.reqs.size(), {});
    orr.assign(x.reqs.size(), {});
    const bool sticky = bn.rtl.read_error();  // a read failed before: answers without reads
    if (x.batch) {
      in.clear();
      for (const Req& q : x.reqs) in.push_back({q.a, q.b, q.issue});
      bn.tlm.edge_valid_batch(in, ot);
      bn.rtl.edge_valid_batch(in, orr);
      ++seen->batches;
    } else {
      const Req& q = x.reqs[0];
      sc_time tt = q.issue, tr = q.issue;
      ot[0].valid = q.edge ? bn.tlm.edge_valid(q.a, q.b, tt) : bn.tlm.state_valid(q.a, tt);
      orr[0].valid = q.edge ? bn.rtl.edge_valid(q.a, q.b, tr) : bn.rtl.state_valid(q.a, tr);
      ot[0].error = bn.tlm.read_error();
      orr[0].error = bn.rtl.read_error();
      ot[0].done = tt;
      orr[0].done = tr;
    }
    sc_time end = sc_core::SC_ZERO_TIME;
    for (size_t k = 0; k < x.reqs.size(); ++k) {
      const Req& q = x.reqs[k];
      const uint64_t cycle = cfg.clock.cycle_of(sc_core::sc_time_stamp() + q.issue);
      std::ostringstream where;
      where << "collision: transaction " << r << " (" << x.kind << "), request " << k << " (" << show(q) << ", map "
            << map->w << " x " << map->h << ") issued at cycle " << cycle << ": ";
      if (ot[k].done != orr[k].done)
        return where.str() + "completion at cycle " +
               std::to_string(cfg.clock.cycle_of(sc_core::sc_time_stamp() + orr[k].done)) + " in RTL, " +
               std::to_string(cfg.clock.cycle_of(sc_core::sc_time_stamp() + ot[k].done)) + " in the TLM model";
      if (ot[k].valid != orr[k].valid || ot[k].error != orr[k].error)
        return where.str() + "valid " + std::to_string(orr[k].valid) + " error " + std::to_string(orr[k].error) +
               " in RTL, valid " + std::to_string(ot[k].valid) + " error " + std::to_string(ot[k].error) +
               " in the TLM model";
      if (!x.batch) {
        // The cells the RTL tested are the golden rule's, up to the first blocked one (a row that
        // fails to read is one; after it, every check answers invalid without a test).
        const auto want = sticky ? std::vector<std::pair<int64_t, int64_t>>{} : golden_cells(*map, q);
        std::vector<std::pair<int64_t, int64_t>> got;
        for (const auto& c : bn.rtl.last().cells) got.push_back({c.x, c.y});
        if (got != want) {
          size_t i = 0;
          while (i < got.size() && i < want.size() && got[i] == want[i]) ++i;
          std::ostringstream o;
          o << "the RTL tested " << got.size() << " cells, the golden rule " << want.size() << ", first apart at "
            << i;
          if (i < got.size()) o << ": RTL (" << got[i].first << ", " << got[i].second << ")";
          if (i < want.size()) o << ", golden (" << want[i].first << ", " << want[i].second << ")";
          return where.str() + o.str();
        }
        seen->cells += got.size();
        if (each) each(q, ot[k].valid);
      }
      ++seen->requests;
      ++seen->kinds[x.kind];
      ++(ot[k].valid ? seen->valid : seen->invalid);
      seen->errors += ot[k].error;
      end = std::max(end, ot[k].done);
    }
    sc_core::wait(end + ns(2.0 * (r % 3)));  // the next transaction after this one, in simulated time
  }
  return "";
}

const char* const kCounters[] = {"x.checks",        "x.edge_checks",  "x.edges_valid",    "x.edges_invalid",
                                 "x.state_checks",  "x.states_valid", "x.states_invalid", "x.cells_read",
                                 "x.cells_outside", "x.line_hits",    "x.map_reads",      "x.map_read_errors",
                                 "x.busy_cycles",   "x.stall_cycles", "x.unit0.checks",   "x.unit7.busy_cycles"};

void equal_on_stream(unsigned latency, uint32_t seed) {
  const CollisionDetector::Config cfg;
  Bench b("bench", cfg, latency, CollisionRtl::Variant::Chip);
  const auto stream = make_stream(seed, 10000);
  std::string diff;
  Seen seen;
  run_in_thread([&] { diff = coverify(b, cfg, stream, &seen); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(stream.size(), 10000u);
  for (const char* k : {"along a grid line", "through corners", "zero length", "axis parallel", "outside",
                        "on cell boundaries", "very long", "blocked end", "tiny", "state", "batch", "random"})
    EXPECT_GT(seen.kinds[k], 100u) << k;
  EXPECT_GT(seen.kinds["map past the memory"], 0u);
  EXPECT_GT(seen.valid, 1000u);
  EXPECT_GT(seen.invalid, 1000u);
  EXPECT_GT(seen.errors, 10u);
  std::cout << "[ collision RTL, read latency " << latency << " ] " << stream.size() << " transactions, "
            << seen.requests << " requests (" << seen.batches << " batches), " << seen.maps << " maps, " << seen.cells
            << " cells tested, " << seen.valid << " valid, " << seen.invalid << " invalid, " << seen.errors
            << " after a map read error\n";
  CounterList a, c;
  b.tlm.add_counters(a, "x");
  b.rtl.add_counters(c, "x");
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), c.find(n).value_or(2)) << n;
  EXPECT_GT(a.find("x.stall_cycles").value_or(0), 0u);
  EXPECT_GT(a.find("x.line_hits").value_or(0), 0u);
  // The supercover's side cells lie between two endpoints inside the map: a 2D traversal never
  // tests a cell outside it (an edge leaving the map is an endpoint outside, its state invalid).
  EXPECT_EQ(a.find("x.cells_outside").value_or(1), 0u);
  EXPECT_GT(a.find("x.map_read_errors").value_or(0), 0u);
  // The background traffic and the units made the rows meet conflicts.
  EXPECT_GT(b.mem_r.total().conflicts, 0u);
  EXPECT_EQ(b.mem_r.total().conflicts, b.mem_t.total().conflicts);
}

TEST(CollisionRtl, EqualsTheTlmModelOnASeededStream) { equal_on_stream(1, 2026); }

TEST(CollisionRtl, EqualsTheTlmModelWithAThreeCycleMapMemory) { equal_on_stream(3, 77); }

TEST(CollisionRtl, TheNoSupercoverBuildIsCaughtWithBlockTransactionAndCycle) {
  const CollisionDetector::Config cfg;
  Bench b("bench", cfg, 1, CollisionRtl::Variant::NoSupercover);
  const auto stream = make_stream(2026, 10000);
  std::string diff;
  Seen seen;
  run_in_thread([&] { diff = coverify(b, cfg, stream, &seen); });
  ASSERT_NE(diff, "");
  std::cout << "[ collision RTL, no supercover ] " << diff << "\n";
  EXPECT_NE(diff.find("collision: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" cycle "), std::string::npos) << diff;
}

// The RTL's stage cycles, measured from the cells it tested and the rows it read on a stream,
// are the TLM model's parameters: the first cell's test R + C + S cycles after the request is
// taken, the second state's C + S after the first's byte, the traversal's first cell E + S
// after the second state's, each further cell S after the one before, done P after the last
// byte of a valid request (R request, C state check, S cell step, E traversal setup, P response
// cycles).
void calibrate(CollisionRtl::Variant v) {
  const CollisionDetector::Config cfg = CollisionRtl::built(v);
  Bench b("bench", cfg, 1, v);
  const auto stream = make_stream(9, 3000);
  std::string diff;
  Seen seen;
  std::map<std::string, std::map<uint64_t, uint64_t>> got;  // stage -> cycles -> times seen
  uint64_t misses = 0;
  run_in_thread([&] {
    diff = coverify(b, cfg, stream, &seen, [&](const Req&, bool valid) {
      const CollisionRtl::Observed& o = b.rtl.last();
      std::map<uint64_t, uint64_t> back;  // a read's issue cycle -> its row's cycle
      for (const auto& [at, in] : o.reads) back[at] = in;
      misses += o.reads.size();
      const auto byte = [&](size_t k) { return back.count(o.cells[k].at) ? back[o.cells[k].at] : o.cells[k].at; };
      if (o.cells.empty()) return;
      if (!o.reads.empty() && o.reads.back().second == o.reads.back().first) return;  // an error answered at once
      ++got["request + state check + step"][o.cells[0].at];
      for (size_t k = 1; k < o.cells.size(); ++k) {
        const uint64_t gap = o.cells[k].at - byte(k - 1);
        ++got[k == 1 ? "state check + step" : k == 2 ? "setup + step" : "step"][gap];
      }
      if (valid) ++got["response"][o.done - byte(o.cells.size() - 1)];  // after the last cell's byte
    });
  });
  EXPECT_EQ(diff, "");
  const std::map<std::string, uint64_t> want = {
      {"request + state check + step", cfg.request_cycles + cfg.state_check_cycles + cfg.cell_step_cycles},
      {"state check + step", cfg.state_check_cycles + cfg.cell_step_cycles},
      {"setup + step", cfg.traversal_setup_cycles + cfg.cell_step_cycles},
      {"step", cfg.cell_step_cycles},
      {"response", cfg.response_cycles}};
  for (const auto& [stage, cycles] : want) {
    ASSERT_EQ(got[stage].size(), 1u) << stage << ": more than one value measured";
    EXPECT_EQ(got[stage].begin()->first, cycles) << stage;
    EXPECT_GT(got[stage].begin()->second, 100u) << stage;
  }
  EXPECT_GT(misses, 1000u);
  std::cout << "[ collision RTL calibration ] request " << cfg.request_cycles << ", state check "
            << cfg.state_check_cycles << ", setup " << cfg.traversal_setup_cycles << ", step " << cfg.cell_step_cycles
            << ", response " << cfg.response_cycles << " cycles (line " << cfg.line_bytes
            << " bytes): " << got["step"].begin()->second << " steps, " << got["setup + step"].begin()->second
            << " setups, " << misses << " row reads measured\n";
}

TEST(CollisionRtl, StageCyclesAreTheTlmParameters) { calibrate(CollisionRtl::Variant::Chip); }

TEST(CollisionRtl, TheSlowBuildsStageCyclesAreItsTlmParameters) { calibrate(CollisionRtl::Variant::Slow); }

TEST(CollisionRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  CollisionDetector::Config c;
  EXPECT_EQ(CollisionRtl::config_error(c, "accel.collision"), "");
  c.line_bytes = 16;
  EXPECT_NE(CollisionRtl::config_error(c, "accel.collision").find("accel.collision.line_bytes=16"), std::string::npos);
  c.line_bytes = 8;
  c.traversal_setup_cycles = 5;
  EXPECT_NE(CollisionRtl::config_error(c, "accel.collision").find("accel.collision.traversal_setup_cycles=5"),
            std::string::npos);
  c.traversal_setup_cycles = 4;
  c.cell_step_cycles = 2;
  EXPECT_NE(CollisionRtl::config_error(c, "accel.collision").find("accel.collision.cell_step_cycles=2"),
            std::string::npos);
  CollisionDetector tlm("tlm", c);
  EXPECT_THROW(CollisionRtl("bad", c, tlm), std::invalid_argument);
  // The delegated modes' cycles are the TLM model's own: any value is served.
  CollisionDetector::Config d;
  d.edge_setup_cycles = 3;
  d.sincos_cycles = 9;
  d.units = 3;
  EXPECT_EQ(CollisionRtl::config_error(d, "accel.collision"), "");
}

// A voxel map, an arm map and the discrete edge mode run on the TLM model, with one warning;
// a 2D grid after them runs on the RTL again.
TEST(CollisionRtl, OtherMapsRunOnTheTlmModelWithOneWarning) {
  const CollisionDetector::Config cfg;
  Bench b("bench", cfg, 1, CollisionRtl::Variant::Chip);
  std::string diff;
  run_in_thread([&] {
    std::fill(b.mem_t.data(), b.mem_t.data() + 4096, 0);
    std::fill(b.mem_r.data(), b.mem_r.data() + 4096, 0);
    b.mem_t.data()[5] = b.mem_r.data()[5] = 1;
    MapGeometry vox;
    vox.kind = arborist::regmap::MapKind::VOXEL3D;
    vox.dims = 3;
    vox.dim = {8, 8, 8};
    MapGeometry arm;
    arm.kind = arborist::regmap::MapKind::ARM;
    arm.dims = 2;
    arm.dim = {64, 64, 1};
    arm.link_length = 10;
    arm.base_x = arm.base_y = 32;
    MapGeometry disc = grid(16, 16);
    disc.edge_mode = arborist::regmap::EdgeMode::DISCRETE;
    disc.edge_res = 0.25;
    const int warnings = sc_core::sc_report_handler::get_count(CollisionRtl::kMsgType);
    for (const MapGeometry& g : {vox, arm, disc, vox}) {
      b.tlm.configure(g);
      b.rtl.configure(g);
      if (b.rtl.on_rtl()) diff = "a map other than a 2D traversal grid on the RTL";
      const float a[3] = {0.5f, 0.5f, 0.5f}, q[3] = {5.5f, 3.25f, 1.0f};
      sc_time tt = ns(1), tr = ns(1);
      const bool vt = b.tlm.edge_valid(a, q, tt), vr = b.rtl.edge_valid(a, q, tr);
      if (vt != vr || tt != tr) diff = "a delegated edge differs";
      sc_core::wait(tt + ns(2));
    }
    if (sc_core::sc_report_handler::get_count(CollisionRtl::kMsgType) != warnings + 1) diff = "not one warning";
    b.tlm.configure(grid(16, 16));
    b.rtl.configure(grid(16, 16));
    if (!b.rtl.on_rtl()) diff = "a 2D grid after them not on the RTL";
  });
  EXPECT_EQ(diff, "");
  CounterList a, c;
  b.tlm.add_counters(a, "x");
  b.rtl.add_counters(c, "x");
  for (const char* n : kCounters) EXPECT_EQ(a.find(n).value_or(1), c.find(n).value_or(2)) << n;
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
