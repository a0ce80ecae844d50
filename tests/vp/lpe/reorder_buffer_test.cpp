// The reorder buffer: sequence numbers modulo its capacity, the issue window of L entries
// beyond the head, wrap-around, flushes that rewind the tail, its parameters.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/lpe/reorder_buffer.hpp"

namespace {

using arborist::vp::CounterList;
using arborist::vp::ParamSet;
using arborist::vp::lpe::ReorderBuffer;
using sc_core::sc_time;
using sc_core::SC_NS;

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

TEST(ReorderBuffer, IssueWindowIsTheHeadAndLBeyondIt) {
  ReorderBuffer rob(cfg());
  rob.begin(3);
  EXPECT_TRUE(rob.empty());
  EXPECT_TRUE(rob.can_issue());
  for (uint32_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(rob.can_issue()) << k;
    rob.allocate(100 + k, float(k), sc_time(k, SC_NS));
  }
  EXPECT_FALSE(rob.can_issue());  // t_seq - h_seq = 3 = L beyond the head
  EXPECT_EQ(rob.in_flight(), 4u);
  rob.retire();
  EXPECT_TRUE(rob.can_issue());
  EXPECT_EQ(rob.head().z, 101u);
  EXPECT_EQ(rob.counters().peak_in_flight, 4u);
}

TEST(ReorderBuffer, LookaheadZeroIsTheSequentialDatapath) {
  ReorderBuffer rob(cfg());
  rob.begin(0);
  rob.allocate(7, 1.0f, sc_time(0, SC_NS));
  EXPECT_FALSE(rob.can_issue());
  rob.retire();
  EXPECT_TRUE(rob.can_issue());
}

TEST(ReorderBuffer, SequenceNumbersWrapAroundTheRing) {
  ReorderBuffer rob(cfg(32));  // 4 entries
  rob.begin(3);
  for (uint32_t k = 0; k < 11; ++k) {
    const uint64_t seq = rob.tail_seq();
    EXPECT_EQ(seq, k);
    ReorderBuffer::Entry& e = rob.allocate(k, float(k), sc_time(k, SC_NS));
    EXPECT_EQ(&e, &rob.at(seq));
    EXPECT_EQ(&rob.at(seq), &rob.at(seq + rob.capacity()));  // modulo the capacity
    rob.mark_ready(seq, sc_time(k + 1, SC_NS));
    if (rob.in_flight() == 4) {
      EXPECT_EQ(rob.head().z, uint32_t(k - 3));
      rob.retire();
    }
  }
  // Allocations 4 and 8 wrapped the index past the ring's end.
  EXPECT_EQ(rob.counters().wraps, 2u);
  EXPECT_EQ(rob.head_seq(), 8u);
  EXPECT_EQ(rob.at(10).z, 10u);
  EXPECT_EQ(rob.at(10).state, ReorderBuffer::State::Ready);
}

TEST(ReorderBuffer, FlushDropsTheYoungerEntriesAndRewindsTheTail) {
  ReorderBuffer rob(cfg());
  rob.begin(5);
  for (uint32_t k = 0; k < 5; ++k) rob.allocate(k, float(k), sc_time(0, SC_NS));
  rob.retire();                        // head is seq 1
  EXPECT_EQ(rob.flush_from(3), 2u);    // seqs 3 and 4
  EXPECT_EQ(rob.tail_seq(), 3u);
  EXPECT_EQ(rob.in_flight(), 2u);
  EXPECT_EQ(rob.at(3).state, ReorderBuffer::State::Free);
  EXPECT_EQ(rob.flush_from(rob.tail_seq()), 0u);  // nothing beyond the tail
  // The next allocation reuses the flushed sequence number.
  EXPECT_EQ(rob.allocate(42, 1.5f, sc_time(0, SC_NS)).seq, 3u);
  EXPECT_EQ(rob.counters().flushed, 2u);
  EXPECT_EQ(rob.counters().issued, 6u);
  EXPECT_EQ(rob.counters().committed, 1u);
}

TEST(ReorderBuffer, CountersAreListedAndReset) {
  ReorderBuffer rob(cfg());
  rob.begin(1);
  rob.allocate(1, 0.0f, sc_time(0, SC_NS));
  rob.counters().choice_mismatches = 3;
  CounterList list;
  rob.add_counters(list, "accel.lpe.rob");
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
