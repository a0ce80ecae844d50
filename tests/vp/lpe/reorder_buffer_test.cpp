// The reorder buffer: sequence numbers modulo its capacity, the issue window of L entries
// beyond the head, wrap-around, flushes that rewind the tail, its parameters.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/lpe/reorder_buffer.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::ParamSet;
using arborist::vp::lpe::ReorderBuffer;
using sc_core::SC_NS;
using sc_core::sc_time;

ReorderBuffer::Config cfg(uint32_t bytes = 128) {
  ReorderBuffer::Config c;
  c.enabled = true;
  c.rob_bytes = bytes;
  return c;
}

TEST(ReorderBuffer, CapacityAndLookaheadFollowThePapersBytes) {
  EXPECT_EQ(ReorderBuffer::capacity_of(cfg()), 16u);  // 128 B of 8 B entries
  EXPECT_EQ(ReorderBuffer::max_lookahead(cfg()), 15u);
  ReorderBuffer::Config off = cfg();
  off.enabled = false;
  EXPECT_EQ(ReorderBuffer::max_lookahead(off), 0u);
  EXPECT_EQ(ReorderBuffer::max_lookahead(cfg(16)), 1u);
}

// Allocates z (k) with g = k; the allocation must be accepted.
uint64_t issue(ReorderBuffer& rob, uint32_t k) {
  uint64_t seq = ~0ull;
  EXPECT_TRUE(rob.allocate(k, float(k), sc_time(k, SC_NS), seq)) << k;
  return seq;
}
const ReorderBuffer::HandBack kDrop = [](const ReorderBuffer::Entry&, sc_time&) { return true; };
const ReorderBuffer::HandBack kFail = [](const ReorderBuffer::Entry&, sc_time&) { return false; };

TEST(ReorderBuffer, IssueWindowIsTheHeadAndLBeyondIt) {
  ReorderBuffer rob("rob", cfg());
  rob.begin(3);
  EXPECT_TRUE(rob.occupancy().empty());
  EXPECT_TRUE(rob.occupancy().can_issue);
  for (uint32_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(rob.occupancy().can_issue) << k;
    issue(rob, 100 + k);
  }
  EXPECT_FALSE(rob.occupancy().can_issue);  // t_seq - h_seq = 3 = L beyond the head
  uint64_t seq = 0;
  EXPECT_FALSE(rob.allocate(7, 0.0f, sc_time(0, SC_NS), seq));  // refused: nothing changes
  EXPECT_EQ(rob.occupancy().in_flight(), 4u);
  EXPECT_FALSE(rob.commit(0));  // not READY
  ASSERT_TRUE(rob.mark_ready(0, sc_time(9, SC_NS)));
  EXPECT_FALSE(rob.commit(1));  // not the head
  ASSERT_TRUE(rob.commit(0));
  EXPECT_TRUE(rob.occupancy().can_issue);
  ReorderBuffer::Entry h;
  sc_time t(0, SC_NS);
  ASSERT_TRUE(rob.validate(h, t));
  EXPECT_EQ(h.z, 101u);
  EXPECT_EQ(t, cfg().clock.cycles(cfg().validate_cycles));
  EXPECT_EQ(rob.counters().peak_in_flight, 4u);
}

TEST(ReorderBuffer, LookaheadZeroIsTheSequentialDatapath) {
  ReorderBuffer rob("rob", cfg());
  rob.begin(0);
  const uint64_t s = issue(rob, 7);
  EXPECT_FALSE(rob.occupancy().can_issue);
  rob.mark_ready(s, sc_time(1, SC_NS));
  ASSERT_TRUE(rob.commit(s));
  EXPECT_TRUE(rob.occupancy().can_issue);
}

TEST(ReorderBuffer, SequenceNumbersWrapAroundTheRing) {
  ReorderBuffer rob("rob", cfg(32));  // 4 entries
  rob.begin(3);
  for (uint32_t k = 0; k < 11; ++k) {
    const uint64_t seq = issue(rob, k);
    EXPECT_EQ(seq, k);
    rob.mark_ready(seq, sc_time(k + 1, SC_NS));
    if (rob.occupancy().in_flight() == 4) {
      ReorderBuffer::Entry h;
      ASSERT_TRUE(rob.read(rob.occupancy().head, h));
      EXPECT_EQ(h.z, uint32_t(k - 3));
      ASSERT_TRUE(rob.commit(h.seq));
    }
  }
  // Allocations 4 and 8 wrapped the index past the ring's end.
  EXPECT_EQ(rob.counters().wraps, 2u);
  EXPECT_EQ(rob.occupancy().head, 8u);
  ReorderBuffer::Entry e;
  ASSERT_TRUE(rob.read(10, e));
  EXPECT_EQ(e.z, 10u);
  EXPECT_EQ(e.state, ReorderBuffer::State::Ready);
  EXPECT_FALSE(rob.read(7, e));   // committed
  EXPECT_FALSE(rob.read(11, e));  // beyond the tail
}

TEST(ReorderBuffer, FlushHandsBackTheYoungerEntriesAndRewindsTheTail) {
  ReorderBuffer rob("rob", cfg());
  rob.begin(5);
  for (uint32_t k = 0; k < 5; ++k) issue(rob, k);
  rob.mark_ready(0, sc_time(0, SC_NS));
  ASSERT_TRUE(rob.commit(0));  // head is seq 1
  std::vector<uint32_t> back;
  sc_time t(0, SC_NS);
  const sc_time cycle = cfg().clock.cycles(1);
  const ReorderBuffer::FlushResult f = rob.flush(
      3,
      [&](const ReorderBuffer::Entry& e, sc_time& te) {
        EXPECT_EQ(te, cycle * double(1 + 4 * back.size()));  // flush_cycles after the last hand-back
        back.push_back(e.z);
        te += cycle * 3.0;  // the heap push
        return true;
      },
      t);
  EXPECT_TRUE(f.ok);
  EXPECT_EQ(f.flushed, 2u);  // seqs 3 and 4
  EXPECT_EQ(back, (std::vector<uint32_t>{3, 4}));
  EXPECT_EQ(t, cycle * 8.0);
  EXPECT_EQ(rob.occupancy().tail, 3u);
  EXPECT_EQ(rob.occupancy().in_flight(), 2u);
  EXPECT_EQ(rob.flush(rob.occupancy().tail, kDrop, t).flushed, 0u);  // nothing beyond the tail
  EXPECT_FALSE(rob.flush(0, kDrop, t).ok);                           // below the head: refused
  // A hand-back that fails stops the flush with the buffer as it was.
  EXPECT_FALSE(rob.flush(1, kFail, t).ok);
  EXPECT_EQ(rob.occupancy().tail, 3u);
  // The next allocation reuses the flushed sequence number.
  EXPECT_EQ(issue(rob, 42), 3u);
  EXPECT_EQ(rob.counters().flushed, 2u);
  EXPECT_EQ(rob.counters().issued, 6u);
  EXPECT_EQ(rob.counters().committed, 1u);
}

TEST(ReorderBuffer, CountersAreListedAndReset) {
  ReorderBuffer rob("rob", cfg());
  rob.begin(1);
  issue(rob, 1);
  arborist::vp::lpe::ScheduleCounters use;
  use.choice_mismatches = 3;
  CounterList list;
  ReorderBuffer::add_counters(rob.counters(), use, list, "accel.lpe.rob");
  EXPECT_EQ(list.find("accel.lpe.rob.choice_mismatches"), std::optional<uint64_t>(3));
  EXPECT_EQ(list.find("accel.lpe.rob.issued"), std::optional<uint64_t>(1));
  rob.reset_counters();
  EXPECT_EQ(rob.counters().issued, 0u);
}

TEST(ReorderBuffer, ParametersRejectBuffersThatCannotLookAhead) {
  ParamSet p;
  ReorderBuffer::declare_params(p, "accel.lpe");
  EXPECT_EQ(ReorderBuffer::read_params(p, "accel.lpe").rob_bytes, 128u);
  p.set("accel.lpe.rob_bytes", "8", "test");
  try {
    ReorderBuffer::read_params(p, "accel.lpe");
    FAIL() << "a one-entry buffer was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("accel.lpe.rob_bytes=8"), std::string::npos) << e.what();
  }
  p.set("accel.lpe.rob_bytes", "4096", "test");
  EXPECT_THROW(ReorderBuffer::read_params(p, "accel.lpe"), std::exception);  // 512 entries > CAPS field
}

}  // namespace
