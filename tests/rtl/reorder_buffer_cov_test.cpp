// Co-verification of the LPE's reorder buffer: the same seeded transaction stream (begin with an L,
// allocate, complete, the commit stage's head read, commit, flush with hand-backs that take time and
// sometimes fail, reads, the occupancy) through the TLM model and the Verilated RTL behind the same
// interface. Every answer (ok, sequence numbers, entries with their g's bits and times, the
// occupancy, each hand-back and its time, the local time after a head read or a flush) must be
// equal exactly, and the counters. The stream reaches the corners: empty and full, the ring's
// index wrapping, flushes of all, none and the middle, L = 0, L = capacity - 1 and above it,
// commits of the wrong entry or of one not READY, issue refused when the window is full. The
// test-only OffByOne build must be caught, with the block, the transaction and the cycle named.
// The TLM model's validate_cycles and flush_cycles are what the RTL does on a stream.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/reorder_buffer_rtl.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/lpe/reorder_buffer.hpp"

namespace {

using arborist::rtl::ReorderBufferRtl;
using arborist::vp::CounterList;
using arborist::vp::lpe::ReorderBuffer;
using arborist::vp::lpe::ReorderBufferIf;
using sc_core::SC_NS;
using sc_core::sc_time;
using Entry = ReorderBufferIf::Entry;
using Variant = ReorderBufferRtl::Variant;

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}

ReorderBuffer::Config config_of(Variant v) {
  ReorderBuffer::Config c;
  c.enabled = true;
  c.entry_bytes = 8;
  c.rob_bytes = ReorderBufferRtl::depth(v) * 8;
  c.validate_cycles = ReorderBufferRtl::validate_cycles(v);
  c.flush_cycles = ReorderBufferRtl::flush_cycles(v);
  return c;
}

std::string show(const Entry& e) {
  std::ostringstream s;
  s << "{seq " << e.seq << ", z " << e.z << ", g 0x" << std::hex << bits(e.g) << std::dec << ", "
    << (e.state == ReorderBufferIf::State::Ready ? "READY" : "ISSUED") << ", issued " << e.issued << ", ready "
    << e.ready << "}";
  return s.str();
}

enum class Op { Begin, Allocate, MarkReady, Validate, Commit, Flush, Read };
const char* op_name(Op o) {
  static const char* n[] = {"begin", "allocate", "mark_ready", "validate", "commit", "flush", "read"};
  return n[int(o)];
}
struct Tx {
  Op op;
  uint32_t lookahead = 0;  // Begin
  uint32_t z = 0;          // Allocate
  float g = 0.0f;
  uint64_t at_ps = 0;      // Allocate, MarkReady: absolute; Validate, Flush: the local start
  int64_t seq_off = 0;     // MarkReady, Commit, Flush, Read: relative to the head
  uint32_t fail_at = ~0u;  // Flush: the hand-back that fails (none: ~0)
  uint32_t push_seed = 0;  // Flush: each hand-back's duration
};

// What the stream reached (the corners the test requires).
struct Coverage {
  uint64_t full_refusals = 0, empty_validates = 0, wraps = 0, flush_all = 0, flush_none = 0, flush_middle = 0;
  uint64_t flush_aborts = 0, bad_commits = 0, unready_commits = 0, l0 = 0, lmax = 0, lclamped = 0, bad_reads = 0;
  uint64_t flush_refused = 0, hand_backs = 0;
};

// The g values: ties, both zeros, extremes, a subnormal, infinity.
const float kG[] = {0.0f, -0.0f, 1.0f, 1.0f, 2.5f, 1e-45f, 3.4e38f, std::numeric_limits<float>::infinity(), 7.75f};

// A stream of n transactions for a ring of `cap` entries, sequence numbers relative to the head at
// the time: mostly legal (as the scheduler issues them) with the illegal ones mixed in.
std::vector<Tx> make_stream(uint32_t seed, size_t n, uint32_t cap) {
  std::mt19937 rng(seed);
  std::vector<Tx> txs;
  const auto pick = [&](uint32_t k) { return uint32_t(rng() % k); };
  uint64_t now = 0;
  const uint32_t ls[] = {0, 1, 2, cap / 2, cap - 2, cap - 1, cap - 1, cap, 255, 3};
  while (txs.size() < n) {
    Tx b{Op::Begin};
    b.lookahead = ls[pick(sizeof ls / sizeof ls[0])];
    txs.push_back(b);
    const size_t len = 20 + pick(400);
    for (size_t i = 0; i < len && txs.size() < n; ++i) {
      now += 1000 * pick(7) + pick(3) * 500;  // ps: whole and half cycles
      Tx t{};
      const uint32_t r = pick(100);
      if (r < 34) {
        t.op = Op::Allocate;
        t.z = pick(4) == 0 ? pick(8) : rng();
        t.g = pick(3) == 0 ? kG[pick(sizeof kG / sizeof kG[0])] : float(pick(100000)) / 64.0f;
      } else if (r < 54) {
        t.op = Op::MarkReady;
        t.seq_off = int64_t(pick(cap + 2)) - (pick(10) == 0 ? 2 : 0);
      } else if (r < 64) {
        t.op = Op::Validate;
      } else if (r < 82) {
        t.op = Op::Commit;
        t.seq_off = pick(8) == 0 ? int64_t(pick(4)) - 1 : 0;
      } else if (r < 90) {
        t.op = Op::Flush;
        const uint32_t k = pick(6);
        t.seq_off = k == 0 ? 0 : k == 1 ? 1000 : k == 2 ? -1 : int64_t(pick(cap + 1));  // 1000: from the tail
        t.fail_at = pick(7) == 0 ? pick(4) : ~0u;
        t.push_seed = rng();
      } else {
        t.op = Op::Read;
        t.seq_off = int64_t(pick(cap + 3)) - 1;
      }
      t.at_ps = now;
      txs.push_back(t);
    }
  }
  return txs;
}

// One transaction on one model: everything it answered, as text, and the hand-backs' times.
struct Answer {
  std::string text;
  std::vector<sc_time> backs;  // each hand-back's start
  sc_time t0, t1;              // Validate, Flush: local time before and after
  uint64_t flushed = 0;
  bool ok = false;
};

Answer apply(ReorderBufferIf& rob, const Tx& tx, Coverage* cov) {
  Answer a;
  std::ostringstream s;
  const ReorderBufferIf::Occupancy o = rob.occupancy();
  const uint64_t seq = tx.seq_off == 1000 ? o.tail : o.head + uint64_t(tx.seq_off);  // a negative offset wraps
  const sc_time at = sc_time::from_value(tx.at_ps);
  switch (tx.op) {
    case Op::Begin:
      rob.begin(tx.lookahead);
      if (cov) {
        cov->l0 += tx.lookahead == 0;
        cov->lmax += tx.lookahead == rob.capacity() - 1;
        cov->lclamped += tx.lookahead >= rob.capacity();
      }
      break;
    case Op::Allocate: {
      uint64_t q = 0;
      a.ok = rob.allocate(tx.z, tx.g, at, q);
      s << "ok " << a.ok;
      if (a.ok) s << " seq " << q;
      if (cov && !a.ok && o.in_flight() == rob.capacity()) ++cov->full_refusals;
      if (cov && a.ok && q > 0 && q % rob.capacity() == 0) ++cov->wraps;
      break;
    }
    case Op::MarkReady:
      a.ok = rob.mark_ready(seq, at);
      s << "ok " << a.ok;
      break;
    case Op::Validate: {
      Entry h;
      sc_time t = at;
      a.t0 = t;
      a.ok = rob.validate(h, t);
      a.t1 = t;
      s << "ok " << a.ok << " t " << t;
      if (a.ok) s << " head " << show(h);
      if (cov && !a.ok) ++cov->empty_validates;
      break;
    }
    case Op::Commit: {
      Entry h;
      const bool ready = rob.read(o.head, h) && h.state == ReorderBufferIf::State::Ready;
      a.ok = rob.commit(seq);
      s << "ok " << a.ok;
      if (cov && seq != o.head) ++cov->bad_commits;
      if (cov && seq == o.head && !ready) ++cov->unready_commits;
      break;
    }
    case Op::Flush: {
      sc_time t = at;
      a.t0 = t;
      uint32_t k = 0;
      std::mt19937 push(tx.push_seed);
      const ReorderBufferIf::HandBack back = [&](const Entry& e, sc_time& te) {
        a.backs.push_back(te);
        s << " back " << show(e) << " at " << te;
        if (k++ == tx.fail_at) return false;
        te += sc_time::from_value(500 * uint64_t(push() % 9));  // the push: 0 to 4 cycles, on half cycles
        return true;
      };
      const ReorderBufferIf::FlushResult f = rob.flush(seq, back, t);
      a.ok = f.ok;
      a.flushed = f.flushed;
      a.t1 = t;
      s << " ok " << f.ok << " flushed " << f.flushed << " t " << t;
      if (cov) {
        const bool legal = seq >= o.head && seq <= o.tail;
        cov->flush_refused += !legal;
        cov->flush_aborts += legal && !f.ok;
        cov->hand_backs += a.backs.size();
        if (f.ok && f.flushed == 0) ++cov->flush_none;
        if (f.ok && f.flushed > 0 && seq == o.head) ++cov->flush_all;
        if (f.ok && f.flushed > 0 && seq > o.head) ++cov->flush_middle;
      }
      break;
    }
    case Op::Read: {
      Entry e;
      a.ok = rob.read(seq, e);
      s << "ok " << a.ok;
      if (a.ok) s << " " << show(e);
      if (cov && !a.ok) ++cov->bad_reads;
      break;
    }
  }
  const ReorderBufferIf::Occupancy p = rob.occupancy();
  s << " | head " << p.head << " tail " << p.tail << " can_issue " << p.can_issue;
  a.text = s.str();
  return a;
}

std::string counters_text(const ReorderBufferIf& r) {
  const auto& c = r.counters();
  std::ostringstream s;
  s << "issued " << c.issued << " committed " << c.committed << " flushed " << c.flushed << " peak "
    << c.peak_in_flight << " wraps " << c.wraps;
  return s.str();
}

// Runs the stream through both; "" when every answer is equal, else the first difference, naming
// the block, the transaction and the RTL's cycle.
std::string coverify(ReorderBuffer& tlm, ReorderBufferRtl& rtl, const std::vector<Tx>& txs, Coverage* cov) {
  for (size_t i = 0; i < txs.size(); ++i) {
    const uint64_t cycle = rtl.cycles();
    const Answer a = apply(tlm, txs[i], cov);
    const Answer b = apply(rtl, txs[i], nullptr);
    if (a.text != b.text)
      return "reorder_buffer: transaction " + std::to_string(i) + " (" + op_name(txs[i].op) + ") at RTL cycle " +
             std::to_string(cycle) + ": TLM " + a.text + " / RTL " + b.text;
    if (counters_text(tlm) != counters_text(rtl))
      return "reorder_buffer: transaction " + std::to_string(i) + " (" + op_name(txs[i].op) + ") at RTL cycle " +
             std::to_string(cycle) + ": counters TLM " + counters_text(tlm) + " / RTL " + counters_text(rtl);
  }
  return "";
}

struct Pair {
  ReorderBuffer tlm;
  ReorderBufferRtl rtl;
  Pair(Variant model, Variant broken = Variant::Chip)
      : tlm("tlm", config_of(model)), rtl("rtl", config_of(model), broken == Variant::Chip ? model : broken) {}
};

void expect_corners(const Coverage& c) {
  EXPECT_GT(c.full_refusals, 20u);
  EXPECT_GT(c.empty_validates, 20u);
  EXPECT_GT(c.wraps, 40u);
  EXPECT_GT(c.flush_all, 20u);
  EXPECT_GT(c.flush_none, 20u);
  EXPECT_GT(c.flush_middle, 20u);
  EXPECT_GT(c.flush_aborts, 5u);
  EXPECT_GT(c.flush_refused, 20u);
  EXPECT_GT(c.bad_commits, 20u);
  EXPECT_GT(c.unready_commits, 20u);
  EXPECT_GT(c.l0, 3u);
  EXPECT_GT(c.lmax, 3u);
  EXPECT_GT(c.lclamped, 3u);
  EXPECT_GT(c.bad_reads, 20u);
}

void report(const char* what, const Coverage& c, size_t n) {
  std::cout << "[ reorder buffer RTL, " << what << " ] " << n << " transactions: full refusals " << c.full_refusals
            << ", empty head reads " << c.empty_validates << ", wraps " << c.wraps << ", flushes all/none/middle "
            << c.flush_all << "/" << c.flush_none << "/" << c.flush_middle << " (" << c.hand_backs << " hand-backs, "
            << c.flush_aborts << " aborted, " << c.flush_refused << " refused), bad commits " << c.bad_commits
            << ", commits not READY " << c.unready_commits << ", L = 0 / cap - 1 / above: " << c.l0 << " / " << c.lmax
            << " / " << c.lclamped << "\n";
}

TEST(ReorderBufferRtl, EqualsTheTlmModelOnASeededStream) {
  Pair p(Variant::Chip);
  const auto txs = make_stream(2026, 12000, p.tlm.capacity());
  Coverage cov;
  EXPECT_EQ(coverify(p.tlm, p.rtl, txs, &cov), "");
  report("16 entries", cov, txs.size());
  expect_corners(cov);
}

TEST(ReorderBufferRtl, ARingOfFiveWithSlowerStagesEqualsTheTlmModel) {
  Pair p(Variant::Small);
  const auto txs = make_stream(7, 12000, p.tlm.capacity());
  Coverage cov;
  EXPECT_EQ(coverify(p.tlm, p.rtl, txs, &cov), "");
  report("5 entries", cov, txs.size());
  expect_corners(cov);
}

// validate_cycles and flush_cycles as the RTL does them: the local time a head read takes, and
// each hand-back's start after the request or the previous hand-back's end.
void calibrate(Variant v) {
  Pair p(v);
  const ReorderBuffer::Config c = config_of(v);
  const sc_time cycle = c.clock.cycles(1);
  const auto txs = make_stream(99, 4000, p.tlm.capacity());
  std::vector<uint64_t> validate, flush;
  for (const Tx& tx : txs) {
    const Answer a = apply(p.rtl, tx, nullptr);
    if (tx.op == Op::Validate) validate.push_back((a.t1 - a.t0) / cycle);
    if (tx.op != Op::Flush || a.backs.empty()) continue;
    flush.push_back((a.backs[0] - a.t0) / cycle);
    // The pushes end where the next hand-back's wait starts: the stream's own durations.
    std::mt19937 push(tx.push_seed);
    for (size_t k = 1; k < a.backs.size(); ++k) {
      const sc_time end = a.backs[k - 1] + sc_time::from_value(500 * uint64_t(push() % 9));
      flush.push_back((a.backs[k] - end) / cycle);
    }
  }
  ASSERT_GT(validate.size(), 100u);
  ASSERT_GT(flush.size(), 100u);
  for (uint64_t x : validate) ASSERT_EQ(x, c.validate_cycles);
  for (uint64_t x : flush) ASSERT_EQ(x, c.flush_cycles);
  std::cout << "[ reorder buffer RTL timing ] " << validate.size() << " head reads of " << c.validate_cycles
            << " cycle(s), " << flush.size() << " hand-backs " << c.flush_cycles << " cycle(s) apart\n";
}

TEST(ReorderBufferRtl, ValidateAndFlushCyclesAreWhatTheRtlDoes) {
  calibrate(Variant::Chip);
  calibrate(Variant::Small);
}

TEST(ReorderBufferRtl, TheOffByOneBuildIsCaughtWithBlockTransactionAndCycle) {
  Pair p(Variant::Chip, Variant::OffByOne);
  const auto txs = make_stream(2026, 12000, p.tlm.capacity());
  const std::string diff = coverify(p.tlm, p.rtl, txs, nullptr);
  ASSERT_NE(diff, "");
  std::cout << "[ reorder buffer RTL, issue check off by one ] " << diff.substr(0, 300) << "\n";
  EXPECT_NE(diff.find("reorder_buffer: transaction "), std::string::npos) << diff;
  EXPECT_NE(diff.find(" (allocate) at RTL cycle "), std::string::npos) << diff;
}

TEST(ReorderBufferRtl, TraceWritesTheSignals) {
  Pair p(Variant::Chip);
  const std::string path = testing::TempDir() + "rob_rtl_trace.fst";
  p.rtl.trace(path);
  for (const Tx& tx : make_stream(5, 200, p.rtl.capacity())) apply(p.rtl, tx, nullptr);
  p.rtl.trace("");
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
}

TEST(ReorderBufferRtl, ConfigurationsTheRtlDoesNotImplementAreNamed) {
  const std::string pre = "accel.lpe";
  const ReorderBuffer::Config c = config_of(Variant::Chip);
  EXPECT_EQ(ReorderBufferRtl::config_error(c, pre), "");
  const auto named = [&](const ReorderBuffer::Config& bad, const std::string& what) {
    const std::string e = ReorderBufferRtl::config_error(bad, pre);
    EXPECT_NE(e.find(what), std::string::npos) << e;
    EXPECT_THROW(ReorderBufferRtl("bad", bad), std::invalid_argument);
  };
  ReorderBuffer::Config t = c;
  t.rob_bytes = 256;
  named(t, "accel.lpe.rob_bytes=256");
  t = c;
  t.entry_bytes = 16;
  named(t, "accel.lpe.entry_bytes=16");
  t = c;
  t.validate_cycles = 2;
  named(t, "accel.lpe.validate_cycles=2");
  t = c;
  t.flush_cycles = 0;
  named(t, "accel.lpe.flush_cycles=0");
  // Another entry size that gives the same entries is the same ring.
  t = c;
  t.rob_bytes = 16 * 6;
  t.entry_bytes = 6;
  EXPECT_EQ(ReorderBufferRtl::config_error(t, pre), "");
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
