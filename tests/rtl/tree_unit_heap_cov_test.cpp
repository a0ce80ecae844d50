// Co-verification of the Tree Unit heap: the same seeded transaction stream through the TLM
// model (TreeUnit) and the Verilated RTL (TreeUnitRtl), each on its own copy of the memories
// (heap SRAM, system RAM for the spill level, state and index memory); every result, size and
// completion time must be equal, and the counters and the heap SRAM's bank counters at the
// end. The test-only TieFlip build must be caught, with the block, the transaction and the
// cycle named. The calibration test checks that the TLM model's timing parameters (its
// compare stage, the memories' latencies) are what the RTL's cycles are made of.
// Each TEST runs in its own process (gtest_discover_tests) and builds its own hierarchy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "../vp/support/sram_config.hpp"

#include "arborist/rtl/tree_unit_rtl.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/toolbox/tree_unit.hpp"

namespace {

using arborist::rtl::TreeUnitRtl;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::accel::Slot;
using arborist::vp::test::ns;
using arborist::vp::test::run_in_thread;
using arborist::vp::test::sram_config;
using arborist::vp::test::state_table_config;
using arborist::vp::toolbox::SramHeap;
using arborist::vp::toolbox::TreeUnit;
using arborist::vp::toolbox::TreeUnitBase;
using sc_core::sc_time;
using Status = TreeUnitBase::Status;

constexpr uint32_t kSlots = 1024;
constexpr uint64_t kRamBytes = 64 * 1024, kSpillBase = 0x1000;

// One implementation with its four memories; the ids are the same shuffled numbering in both.
struct Bench {
  MultiBankSram heap, ram, state, index;
  std::unique_ptr<TreeUnitBase> tu;
  TreeUnitRtl* rtl = nullptr;  // tu, when it is the RTL
  Bench(const std::string& p, bool use_rtl, TreeUnitRtl::Variant variant, const MultiBankSram::Config& heap_cfg,
        const MultiBankSram::Config& ram_cfg)
      : heap((p + "_heap").c_str(), heap_cfg),
        ram((p + "_ram").c_str(), ram_cfg),
        state((p + "_state").c_str(), state_table_config(kSlots)),
        index((p + "_index").c_str(), sram_config(kSlots * 4, 8, 4)) {
    const TreeUnit::Config c;
    if (use_rtl) {
      auto r = std::make_unique<TreeUnitRtl>((p + "_tu").c_str(), c, variant);
      rtl = r.get();
      tu = std::move(r);
    } else {
      tu = std::make_unique<TreeUnit>((p + "_tu").c_str(), c);
    }
    tu->heap_port.socket.bind(heap.socket);
    tu->spill_port.socket.bind(ram.socket);
    tu->state_port.socket.bind(state.socket);
    tu->index_port.socket.bind(index.socket);
    for (MultiBankSram* m : {&heap, &ram, &state, &index}) m->set_dmi_enabled(false);
    std::vector<uint32_t> ids(kSlots);
    for (uint32_t s = 0; s < kSlots; ++s) ids[s] = 5 * s + 2;
    std::mt19937 g(7);
    std::shuffle(ids.begin(), ids.end(), g);
    std::memcpy(index.data(), ids.data(), ids.size() * 4);
  }
};

// The chip's heap SRAM (2 banks of 8 B) and system RAM (1 bank of 4 B: an entry is two rows).
MultiBankSram::Config chip_heap() { return sram_config(2048, 2, 8); }
MultiBankSram::Config chip_ram() { return sram_config(kRamBytes, 1, 4); }

enum class Kind { Begin, BeginHeap, Push, Pop, Top, TopEntry, Scan };
struct Txn {
  Kind kind;
  float g = 0.0f;
  Slot slot = 0;
  uint64_t spill_bytes = 0;  // Begin, BeginHeap: the spill region (from kSpillBase)
  double issue_ns = 0;       // local time of the call (mid-cycle too)
  uint64_t spill_base = kSpillBase;
};

std::string show(const Txn& x) {
  std::ostringstream o;
  switch (x.kind) {
    case Kind::Begin:
      o << "begin(spill " << x.spill_bytes << " B at " << x.spill_base << ")";
      break;
    case Kind::BeginHeap:
      o << "begin_heap(spill " << x.spill_bytes << " B at " << x.spill_base << ")";
      break;
    case Kind::Push:
      o << "push(g " << x.g << ", slot " << x.slot << ")";
      break;
    case Kind::Pop:
      o << "pop";
      break;
    case Kind::Top:
      o << "top";
      break;
    case Kind::TopEntry:
      o << "top_entry";
      break;
    case Kind::Scan:
      o << "scan";
      break;
  }
  return o.str();
}

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

// Finite corner-case costs (no NaN): zeros of both signs, the smallest and largest magnitudes.
const float kCosts[] = {
    0.0f,    -0.0f,    FLT_MIN, std::numeric_limits<float>::denorm_min(), -FLT_MIN, 1.0f, 1.0f + FLT_EPSILON, 1e30f,
    FLT_MAX, -FLT_MAX, 3.5f};

// Episodes, each from an empty heap: fill past the heap SRAM into the spill level and up to a
// full heap (HeapFull), drain past empty (pops of an empty heap), or a random walk; costs on a
// coarse grid (ties decided by the ids), corner floats, repeated slots (ties on one slot).
std::vector<Txn> make_stream(uint32_t seed, size_t count) {
  std::mt19937 gen(seed);
  const auto rng = [&gen] { return uint32_t(gen()); };
  std::vector<Txn> v;
  const auto cost = [&] {
    const unsigned k = rng() % 8;
    if (k == 0) return kCosts[rng() % (sizeof kCosts / sizeof kCosts[0])];
    if (k < 5) return 0.5f * float(rng() % 6);  // exact ties
    return float(rng() % 100000) * 0.001f;
  };
  const auto at = [&] { return double(rng() % 9); };  // ns: mid-cycle issue times (2 ns clock)
  unsigned episode = 0;
  while (v.size() < count) {
    // 0, 5: fill past the heap SRAM into the spill level (5: a spill region running past the
    // end of system RAM: its accesses answer a bus error); 1: fill to HeapFull (no spill level,
    // or a few entries), then drain past empty; 2..4: a random walk.
    const unsigned kind = episode < 6 ? episode : rng() % 6;  // each kind once, then at random
    ++episode;
    uint64_t spill = rng() % 3 == 0 ? 0 : 8 * (1 + rng() % 600);
    if (kind == 0) spill = 8 * (40 + rng() % 600);
    if (kind == 1) spill = rng() % 2 ? 0 : 8 * (1 + rng() % 20);
    if (kind == 5) spill = 8 * 200;
    // 5: the region's first 4 entries in system RAM, the rest past its end.
    v.push_back({rng() % 4 == 0 ? Kind::Begin : Kind::BeginHeap, 0, 0, spill, at(),
                 kind == 5 ? kRamBytes - 4 * 8 : kSpillBase});
    const unsigned steps = kind == 1 ? 800 : kind == 0 || kind == 5 ? 500 + rng() % 600 : 100 + rng() % 500;
    for (unsigned s = 0; s < steps; ++s) {
      unsigned r = rng() % 100;
      if ((kind == 0 || kind == 5) && s < steps * 3 / 4) r = r % 58;  // mostly pushes
      if (kind == 1) r = s < steps / 2 ? r % 53 : 50 + r % 40;        // pushes, then pops
      const Slot slot = rng() % 8 == 0 ? rng() % 4 : rng() % kSlots;  // repeated slots
      if (r < 50)
        v.push_back({Kind::Push, cost(), slot, 0, at()});
      else if (r < 85)
        v.push_back({Kind::Pop, 0, 0, 0, at()});
      else if (r < 91)
        v.push_back({Kind::Top, 0, 0, 0, at()});
      else if (r < 97)
        v.push_back({Kind::TopEntry, 0, 0, 0, at()});
      else
        v.push_back({Kind::Scan, 0, 0, 0, at()});
    }
  }
  return v;
}

struct Result {
  Status status = Status::Ok;
  Slot slot = 0;
  SramHeap::Entry entry{};
  std::vector<SramHeap::Entry> scan;
  sc_time done;
  uint32_t size = 0;
  bool empty = false;
};

Result apply(TreeUnitBase& tu, const Txn& x) {
  Result r;
  sc_time t = ns(x.issue_ns);
  switch (x.kind) {
    case Kind::Begin:
      r.status = tu.begin(kSlots, x.spill_base, x.spill_bytes, t);
      break;
    case Kind::BeginHeap:
      tu.begin_heap(x.spill_base, x.spill_bytes);
      break;
    case Kind::Push:
      r.status = tu.push(x.g, x.slot, t);
      break;
    case Kind::Pop:
      r.status = tu.pop(t);
      break;
    case Kind::Top:
      r.slot = tu.top(t);
      break;
    case Kind::TopEntry:
      r.entry = tu.top_entry(t);
      break;
    case Kind::Scan:
      r.status = tu.scan(r.scan, t);
      break;
  }
  r.done = t;
  r.size = tu.size();
  r.empty = tu.empty();
  return r;
}

std::string show(const SramHeap::Entry& e) {
  std::ostringstream o;
  o << "{g " << e.g << " (0x" << std::hex << bits(e.g) << std::dec << "), slot " << e.slot << "}";
  return o.str();
}

// The first difference between the two results, or "".
std::string differ(const Result& a, const Result& b) {
  const auto st = [](Status s) { return std::to_string(static_cast<int>(s)); };
  const auto sv = [](const std::vector<SramHeap::Entry>& v) { return std::to_string(v.size()) + " entries"; };
  if (a.status != b.status) return "status " + st(b.status) + " in RTL, " + st(a.status) + " in the TLM model";
  if (a.done != b.done)
    return "completion " + b.done.to_string() + " in RTL, " + a.done.to_string() + " in the TLM model";
  if (a.size != b.size || a.empty != b.empty)
    return "size " + std::to_string(b.size) + " in RTL, " + std::to_string(a.size) + " in the TLM model";
  if (a.slot != b.slot)
    return "top " + std::to_string(b.slot) + " in RTL, " + std::to_string(a.slot) + " in the TLM model";
  if (bits(a.entry.g) != bits(b.entry.g) || a.entry.slot != b.entry.slot)
    return "top entry " + show(b.entry) + " in RTL, " + show(a.entry) + " in the TLM model";
  if (a.scan.size() != b.scan.size()) return "scan of " + sv(b.scan) + " in RTL, " + sv(a.scan) + " in the TLM model";
  for (size_t k = 0; k < a.scan.size(); ++k)
    if (bits(a.scan[k].g) != bits(b.scan[k].g) || a.scan[k].slot != b.scan[k].slot)
      return "scan entry " + std::to_string(k) + " " + show(b.scan[k]) + " in RTL, " + show(a.scan[k]) +
             " in the TLM model";
  return "";
}

// Runs the stream through both; "" when they agree, else the first difference, naming the
// block, the transaction and the cycle it started on.
// The corners a stream reached: HeapFull pushes, bus errors, pops of an empty heap.
struct Corners {
  uint64_t full = 0, bus_errors = 0, empty_pops = 0;
};

std::string coverify(Bench& tlm, Bench& rtl, const std::vector<Txn>& stream, uint64_t* ties, Corners* seen = nullptr) {
  const TreeUnit::Config cfg;
  for (size_t i = 0; i < stream.size(); ++i) {
    const Txn& x = stream[i];
    const bool was_empty = tlm.tu->empty();
    const uint64_t cycle = cfg.clock.cycle_of(cfg.clock.edge(sc_core::sc_time_stamp() + ns(x.issue_ns)));
    const Result a = apply(*tlm.tu, x), b = apply(*rtl.tu, x);
    const std::string d = differ(a, b);
    if (!d.empty())
      return "tree_unit_heap: transaction " + std::to_string(i) + " (" + show(x) + ") starting at cycle " +
             std::to_string(cycle) + ": " + d;
    if (seen) {
      seen->full += a.status == Status::HeapFull;
      seen->bus_errors += a.status == Status::BusError;
      seen->empty_pops += x.kind == Kind::Pop && was_empty;
    }
    sc_core::wait(a.done);  // the next transaction issues after this one, in simulated time
  }
  CounterList c;
  tlm.tu->add_counters(c, "t");
  *ties = c.find("t.tie_id_reads").value_or(0);
  return "";
}

std::vector<std::pair<std::string, uint64_t>> counters(const Bench& b) {
  CounterList l;
  b.tu->add_counters(l, "accel.tree");
  arborist::vp::add_counters(l, "accel.heap_mem", b.heap);
  arborist::vp::add_counters(l, "platform.ram", b.ram);
  arborist::vp::add_counters(l, "accel.state_mem", b.state);
  return l.entries();
}

TEST(TreeUnitHeapRtl, EqualsTheTlmModelOnASeededStream) {
  Bench tlm("tlm", false, TreeUnitRtl::Variant::Chip, chip_heap(), chip_ram());
  Bench rtl("rtl", true, TreeUnitRtl::Variant::Chip, chip_heap(), chip_ram());
  const auto stream = make_stream(2026, 12000);
  std::string diff;
  uint64_t ties = 0;
  Corners seen;
  run_in_thread([&] { diff = coverify(tlm, rtl, stream, &ties, &seen); });
  EXPECT_EQ(diff, "");
  EXPECT_GE(stream.size(), 10000u);
  EXPECT_GT(seen.full, 0u);
  EXPECT_GT(seen.bus_errors, 0u);
  EXPECT_GT(seen.empty_pops, 0u);
  const auto a = counters(tlm), b = counters(rtl);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]) << a[k].first;
  // The stream reaches its corners: the spill level, a full heap, pops of an empty one, ties.
  CounterList l;
  tlm.tu->add_counters(l, "t");
  EXPECT_GT(l.find("t.spill_pushes").value_or(0), 0u);
  EXPECT_GT(l.find("t.spill_pops").value_or(0), 0u);
  EXPECT_GE(l.find("t.max_open").value_or(0), TreeUnitRtl::depth() + 40);
  EXPECT_GT(ties, 1000u);
  std::cout << "[ tree unit heap RTL ] " << stream.size() << " transactions, " << ties << " tie id reads, "
            << l.find("t.pushes").value_or(0) << " pushes, " << l.find("t.pops").value_or(0) << " pops, "
            << l.find("t.spill_pushes").value_or(0) << " into the spill level, " << seen.full << " HeapFull, "
            << seen.bus_errors << " bus errors, " << seen.empty_pops << " pops of an empty heap\n";
}

TEST(TreeUnitHeapRtl, FullAndEmptyHeapsAtTheirLimits) {
  Bench tlm("tlm", false, TreeUnitRtl::Variant::Chip, chip_heap(), chip_ram());
  Bench rtl("rtl", true, TreeUnitRtl::Variant::Chip, chip_heap(), chip_ram());
  // Exactly full (no spill: the next push is HeapFull), then one spill entry past it, then
  // drained to empty and popped twice more; all at one cost (every compare a tie).
  std::vector<Txn> s;
  s.push_back({Kind::BeginHeap, 0, 0, 0, 0});
  for (unsigned k = 0; k <= TreeUnitRtl::depth(); ++k) s.push_back({Kind::Push, 1.0f, k, 0, 0});
  s.push_back({Kind::BeginHeap, 0, 0, 8, 0});
  for (unsigned k = 0; k <= TreeUnitRtl::depth() + 1; ++k) s.push_back({Kind::Push, -0.0f, 1000 - k, 0, 1});
  for (unsigned k = 0; k < TreeUnitRtl::depth() + 3; ++k) {
    s.push_back({Kind::TopEntry, 0, 0, 0, 0});
    s.push_back({Kind::Pop, 0, 0, 0, 1});
  }
  std::string diff;
  uint64_t ties = 0;
  run_in_thread([&] { diff = coverify(tlm, rtl, s, &ties); });
  EXPECT_EQ(diff, "");
  EXPECT_EQ(counters(tlm), counters(rtl));
}

TEST(TreeUnitHeapRtl, TheTieFlipBuildIsCaughtWithBlockTransactionAndCycle) {
  Bench tlm("tlm", false, TreeUnitRtl::Variant::Chip, chip_heap(), chip_ram());
  Bench broken("rtl", true, TreeUnitRtl::Variant::TieFlip, chip_heap(), chip_ram());
  const auto stream = make_stream(2026, 12000);
  std::string diff;
  uint64_t ties = 0;
  run_in_thread([&] { diff = coverify(tlm, broken, stream, &ties); });
  ASSERT_NE(diff, "");
  std::cout << "[ tree unit heap RTL, tie flipped ] " << diff << "\n";
  EXPECT_NE(diff.find("tree_unit_heap: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" starting at cycle "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" in RTL, "), std::string::npos) << diff;
}

// The TLM model's timing is its compare stage (compare_cycles, paid by a pop or top when both
// levels hold entries) and its memories' latencies (one access per heap read or write, per
// tie id read): on a stream without conflicts (one initiator, single-row accesses), each
// operation's RTL cycles must be exactly those parameters applied to the TLM model's own
// access counts, at the chip's latencies and at others.
void calibrate(unsigned rl, unsigned wl) {
  MultiBankSram::Config heap = sram_config(2048, 2, 8, rl), ram = sram_config(kRamBytes, 2, 8, rl);
  heap.write_latency_cycles = ram.write_latency_cycles = wl;
  Bench tlm("tlm", false, TreeUnitRtl::Variant::Chip, heap, ram);
  Bench rtl("rtl", true, TreeUnitRtl::Variant::Chip, heap, ram);
  auto stream = make_stream(99, 4000);
  std::vector<Txn> s;
  for (Txn x : stream) {
    if (x.kind == Kind::Scan) continue;                   // multi-row accesses
    if (x.kind == Kind::Begin) x.kind = Kind::BeginHeap;  // the state table's burst writes
    if (x.kind == Kind::BeginHeap) {
      x.spill_bytes = 8 * 300;
      x.spill_base = kSpillBase;
    }
    x.issue_ns = 0;
    s.push_back(x);
  }
  const TreeUnit::Config cfg;
  const unsigned state_rl = state_table_config(kSlots).read_latency_cycles;
  uint64_t checked = 0, compared = 0, spill = 0;  // spill: the TLM model's spill level's entries
  run_in_thread([&] {
    const auto get = [](const Bench& b) {
      CounterList l;
      b.tu->add_counters(l, "t");
      return l;
    };
    for (const Txn& x : s) {
      const CounterList before = get(tlm);
      const auto c = [](const CounterList& l, const char* n) { return l.find(n).value_or(0); };
      if (x.kind == Kind::BeginHeap) spill = 0;
      const bool both = spill > 0 && tlm.tu->size() > spill;
      const Result a = apply(*tlm.tu, x);
      apply(*rtl.tu, x);
      const CounterList after = get(tlm);
      const auto d = [&](const char* n) { return c(after, n) - c(before, n); };
      spill += d("t.spill_pushes");
      spill -= d("t.spill_pops");
      uint64_t expect = (d("t.heap_reads") + d("t.spill_reads")) * rl +
                        (d("t.heap_writes") + d("t.spill_writes")) * wl + d("t.tie_id_reads") * state_rl;
      if (both && (x.kind == Kind::Pop || x.kind == Kind::Top || x.kind == Kind::TopEntry)) {
        expect += cfg.compare_cycles;
        ++compared;
      }
      ASSERT_EQ(rtl.rtl->last_cycles(), expect) << show(x) << " at latencies " << rl << "/" << wl;
      ++checked;
      sc_core::wait(a.done);
    }
  });
  EXPECT_GT(checked, 3000u);
  EXPECT_GT(compared, 100u);
}

TEST(TreeUnitHeapRtl, CyclesAreTheTlmModelsTimingParametersAtTheChipsLatencies) { calibrate(1, 1); }
TEST(TreeUnitHeapRtl, CyclesAreTheTlmModelsTimingParametersAtOtherLatencies) { calibrate(2, 3); }

TEST(TreeUnitHeapRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  TreeUnit::Config c;
  EXPECT_EQ(TreeUnitRtl::config_error(c, "accel.tree"), "");
  c.heap_bytes = 4096;
  EXPECT_NE(TreeUnitRtl::config_error(c, "accel.tree").find("accel.heap_mem.size=4096"), std::string::npos);
  EXPECT_THROW(TreeUnitRtl("bad", c), std::invalid_argument);
  c.heap_bytes = 2048;
  c.compare_cycles = TreeUnitRtl::compare_cycles() + 1;
  EXPECT_NE(TreeUnitRtl::config_error(c, "accel.tree").find("accel.tree.compare_cycles="), std::string::npos);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
