// The CLINT: mtime from simulated time at the initiator's local time (so a read with a delay
// equals a read after time has advanced), mtimecmp and the core-runner queries, msip,
// writable mtime, error responses, and the change event.
#include <gtest/gtest.h>

#include <stdexcept>

#include "arborist/vp/platform/clint.hpp"
#include "support/bench.hpp"

namespace {

using arborist::vp::Clint;
using namespace arborist::vp::test;
using sc_core::SC_NS;
using sc_core::sc_time;

sc_time ns(double v) { return sc_time(v, SC_NS); }

TEST(Clint, MtimeFollowsTheInitiatorsLocalTime) {
  Clint clint("clint");  // 10 MHz: one tick per 100 ns
  EXPECT_EQ(clint.timebase_period(), ns(100));
  CheckedInitiator cpu("cpu", {
      Transfer::read_u(Clint::kMtime, 8, 12).issue_at(ns(1234)).named("1234 ns ahead in the quantum"),
      Transfer::read_u(Clint::kMtime, 8, 12).issue_at(ns(1234)).synced().named("after time has advanced to 1234 ns"),
      Transfer::read_u(Clint::kMtime, 4, 12).issue_at(ns(1299)).named("low word, still tick 12"),
      Transfer::read_u(Clint::kMtime, 4, 13).issue_at(ns(1300)),
      Transfer::read_u(Clint::kMtime + 4, 4, 0),
      Transfer::read_u(Clint::kMtime, 8, 10'000'000).issue_at(sc_time(1, sc_core::SC_SEC)).named("a second"),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(cpu[0].value(), cpu[1].value());
  EXPECT_EQ(cpu[0].issued_delay, ns(1234));
  EXPECT_EQ(cpu[1].issued_delay, sc_core::SC_ZERO_TIME);
  EXPECT_EQ(cpu[0].latency(), sc_core::SC_ZERO_TIME);
  EXPECT_EQ(clint.mtime(ns(5050)), 50u);
}

TEST(Clint, OtherTimebaseFrequencies) {
  Clint fast("fast", 1e9);  // 1 ns
  Clint slow("slow", 32768);
  EXPECT_EQ(fast.mtime(ns(1234)), 1234u);
  EXPECT_EQ(slow.timebase_period(), sc_time(1.0 / 32768, sc_core::SC_SEC));
  EXPECT_EQ(slow.mtime(sc_time(1, sc_core::SC_SEC)), 32768u);
  EXPECT_THROW(Clint("zero", 0.0), std::invalid_argument);
  EXPECT_THROW(Clint("negative", -5.0), std::invalid_argument);
  EXPECT_THROW(Clint("too_fast", 1e15), std::invalid_argument);  // below the 1 ps resolution
}

TEST(Clint, MtimecmpDrivesMtip) {
  Clint clint("clint");
  bool at_reset_never = false, zero_when_pending = false;
  sc_time next_at_0, next_after_change, next_at_500;
  CheckedInitiator cpu("cpu", {
      Transfer::invoke([&] {
        at_reset_never = clint.mtimecmp() == ~uint64_t(0) && clint.next_mtip_time() == sc_core::sc_max_time() &&
                         !clint.mtip_at(sc_time(1, sc_core::SC_SEC));
      }),
      Transfer::write_u(Clint::kMtimecmp, 8, 50),
      Transfer::read_u(Clint::kMtimecmp, 8, 50),
      Transfer::invoke([&] { next_at_0 = clint.next_mtip_time(); }),
      Transfer::write_u(Clint::kMtimecmp + 4, 4, 1).named("high word"),
      Transfer::read_u(Clint::kMtimecmp, 8, 0x1'0000'0032),
      Transfer::invoke([&] { next_after_change = clint.next_mtip_time(); }),
      Transfer::write_u(Clint::kMtimecmp, 4, 80).issue_at(ns(500)).synced().named("low word; high word still 1"),
      Transfer::write_u(Clint::kMtimecmp + 4, 4, 0).issue_at(ns(500)),
      Transfer::invoke([&] { next_at_500 = clint.next_mtip_time(); }),
      Transfer::invoke([&] { zero_when_pending = false; }).issue_at(ns(8000)).synced(),
      Transfer::invoke([&] { zero_when_pending = clint.next_mtip_time() == sc_core::SC_ZERO_TIME; }).issue_at(ns(8000)),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_TRUE(at_reset_never);
  EXPECT_EQ(next_at_0, ns(5000));
  EXPECT_EQ(next_after_change, ns(100) * double(0x1'0000'0032ull));
  EXPECT_EQ(next_at_500, ns(8000));
  EXPECT_TRUE(zero_when_pending);
  EXPECT_EQ(clint.mtimecmp(), 80u);
  EXPECT_FALSE(clint.mtip_at(ns(7999)));
  EXPECT_TRUE(clint.mtip_at(ns(8000)));
  EXPECT_TRUE(clint.mtip_at(ns(1e6)));
}

TEST(Clint, NextMtipTimeIsMaxTimeWhenItWouldOverflow) {
  Clint clint("clint");
  CheckedInitiator cpu("cpu", {
      Transfer::write_u(Clint::kMtimecmp, 8, 0xFFFF'FFFF'FFFF'FFF0ull),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(clint.next_mtip_time(), sc_core::sc_max_time());
  EXPECT_FALSE(clint.mtip_at(sc_core::sc_max_time()));
}

TEST(Clint, MtimeIsWritable) {
  Clint clint("clint");
  sc_time next;
  CheckedInitiator cpu("cpu", {
      Transfer::write_u(Clint::kMtime, 8, 1000).issue_at(ns(1000)).named("at tick 10"),
      Transfer::read_u(Clint::kMtime, 8, 1005).issue_at(ns(1500)),
      Transfer::write_u(Clint::kMtime, 4, 0).issue_at(ns(2000)).named("low word only"),
      Transfer::read_u(Clint::kMtime, 8, 3).issue_at(ns(2300)),
      Transfer::write_u(Clint::kMtime + 4, 4, 2).issue_at(ns(2300)).named("high word only"),
      Transfer::read_u(Clint::kMtime, 8, 0x2'0000'0003ull).issue_at(ns(2300)),
      Transfer::write_u(Clint::kMtime, 8, 0).issue_at(ns(3000)).synced(),
      Transfer::write_u(Clint::kMtimecmp, 8, 15).issue_at(ns(3000)),
      Transfer::invoke([&] { next = clint.next_mtip_time(); }).issue_at(ns(3000)),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(next, ns(4500));
  EXPECT_EQ(clint.mtime(ns(4500)), 15u);
  EXPECT_TRUE(clint.mtip_at(ns(4500)));
  EXPECT_FALSE(clint.mtip_at(ns(4499)));
}

TEST(Clint, MsipHoldsBitZero) {
  Clint clint("clint");
  bool after_set = false;
  CheckedInitiator cpu("cpu", {
      Transfer::read_u(Clint::kMsip, 4, 0),
      Transfer::write_u(Clint::kMsip, 4, 0xFFFFFFFF),
      Transfer::read_u(Clint::kMsip, 4, 1).named("only bit 0 is implemented"),
      Transfer::invoke([&] { after_set = clint.msip(); }),
      Transfer::write_u(Clint::kMsip, 4, 2),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_TRUE(after_set);
  EXPECT_FALSE(clint.msip());
}

TEST(Clint, BadAccessesAnswerErrorResponses) {
  Clint clint("clint");
  CheckedInitiator cpu("cpu", {
      Transfer::read(Clint::kMsip, 2).expect(tlm::TLM_BURST_ERROR_RESPONSE).named("16-bit"),
      Transfer::read(Clint::kMtime, 1).expect(tlm::TLM_BURST_ERROR_RESPONSE).named("8-bit"),
      Transfer::read(Clint::kMtime, 16).expect(tlm::TLM_BURST_ERROR_RESPONSE).named("128-bit"),
      Transfer::read(Clint::kMtimecmp, 8).with_streaming_width(4).expect(tlm::TLM_BURST_ERROR_RESPONSE),
      Transfer::read(Clint::kMtimecmp + 4, 8).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("64-bit, misaligned"),
      Transfer::read(Clint::kMsip, 8).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("64-bit msip"),
      Transfer::read(Clint::kMtimecmp + 2, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE),
      Transfer::read(0x8, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("reserved"),
      Transfer::read(Clint::kSize, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("outside"),
      Transfer::write_u(Clint::kMtimecmp, 4, 5).with_byte_enable({0xFF, 0x00}).expect(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE),
      Transfer::read_u(Clint::kMtimecmp, 8, ~uint64_t(0)).named("nothing was written"),
      Transfer::read(Clint::kMtimecmp, 4).with_byte_enable({0xFF}).named("all bytes enabled is fine"),
      Transfer::debug_read(Clint::kMtime, 8).issue_at(ns(700)).synced().expect_debug(8).expect_bytes(le_bytes(7, 8)),
      Transfer::debug_read(0x8, 4).expect_debug(0),
      Transfer::dmi(Clint::kMtime).expect_dmi(false),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(cpu[14].dmi.get_start_address(), 0u);
  EXPECT_EQ(cpu[14].dmi.get_end_address(), Clint::kSize - 1);
}

// A stand-in for a core sleeping in WFI: it waits for the CLINT's change event.
SC_MODULE(Sleeper) {
  const Clint* clint = nullptr;
  std::vector<sc_time> woken;
  void run() {
    for (;;) {
      wait(clint->changed_event());
      woken.push_back(sc_core::sc_time_stamp());
    }
  }
  SC_CTOR(Sleeper) { SC_THREAD(run); }
};

TEST(Clint, WritesNotifyTheChangeEventAtTheWritersLocalTime) {
  Clint clint("clint");
  Sleeper sleeper("sleeper");
  sleeper.clint = &clint;
  CheckedInitiator cpu("cpu", {
      Transfer::write_u(Clint::kMtimecmp, 8, 100).issue_at(ns(700)),
      Transfer::read(Clint::kMtime, 8).issue_at(ns(2000)).synced().named("reads do not notify"),
      Transfer::write_u(Clint::kMsip, 4, 1).issue_at(ns(3000)),
  }, clint.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sleeper.woken, (std::vector<sc_time>{ns(700), ns(3000)}));
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
