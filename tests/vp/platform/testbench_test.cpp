// The test bench itself: the traffic generator reports every unmet expectation and the
// protocol checker every rule a target breaks, so the platform tests cannot pass vacuously.
#include <gtest/gtest.h>

#include "support/bench.hpp"
#include "support/recording_target.hpp"

namespace {

using namespace arborist::vp::test;
using sc_core::SC_NS;
using sc_core::sc_time;

sc_time ns(double v) { return sc_time(v, SC_NS); }

// Breaks the base protocol in every way the checker knows.
SC_MODULE(BrokenTarget) {
  tlm_utils::simple_target_socket<BrokenTarget> socket;
  void b_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
    if (trans.get_address() == 0) return;  // leaves the response INCOMPLETE
    delay = sc_core::SC_ZERO_TIME;         // goes back in time
    trans.set_data_length(trans.get_data_length() - 1);
    trans.set_response_status(tlm::TLM_OK_RESPONSE);
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& trans) { return trans.get_data_length() + 1; }
  bool get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
    dmi.set_start_address(0x100);  // does not contain the address asked for
    dmi.set_end_address(0x1FF);
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_READ);  // no pointer, no write
    return true;
  }
  SC_CTOR(BrokenTarget) : socket("socket") {
    socket.register_b_transport(this, &BrokenTarget::b_transport);
    socket.register_transport_dbg(this, &BrokenTarget::transport_dbg);
    socket.register_get_direct_mem_ptr(this, &BrokenTarget::get_direct_mem_ptr);
  }
};

TEST(TrafficGenerator, ReportsEveryUnmetExpectation) {
  RecordingTarget target("target", 0x100, 0x0, 0xFF, ns(5));
  target.memory()[0] = 0x42;
  TrafficGenerator tg("tg", {
      Transfer::read_u(0x0, 1, 0x42).expect_delay(ns(5)).named("met"),
      Transfer::read_u(0x0, 1, 0x43).named("wrong data"),
      Transfer::read(0x0, 1).expect_delay(ns(6)).named("wrong delay"),
      Transfer::read(0x200, 1).named("wrong status"),
      Transfer::dmi(0x0).expect_dmi(false).named("wrong grant"),
      Transfer::debug_read(0x0, 4).expect_debug(3).named("wrong debug count"),
      Transfer::read(0x0, 1).issue_at(ns(10)).synced(),
      Transfer::read(0x0, 1).issue_at(ns(5)).named("back in time"),
  });
  tg.socket.bind(target.socket);
  sc_core::sc_start();
  EXPECT_TRUE(tg.done());
  ASSERT_EQ(tg.errors().size(), 6u) << tg.report();
  EXPECT_NE(tg.errors()[0].find("(wrong data)"), std::string::npos) << tg.errors()[0];
  EXPECT_NE(tg.errors()[1].find("added delay 5 ns, expected 6 ns"), std::string::npos) << tg.errors()[1];
  EXPECT_NE(tg.errors()[2].find("response TLM_ADDRESS_ERROR_RESPONSE, expected TLM_OK_RESPONSE"), std::string::npos)
      << tg.errors()[2];
  EXPECT_NE(tg.errors()[5].find("back in time"), std::string::npos) << tg.errors()[5];
}

TEST(ProtocolChecker, ReportsATargetThatBreaksTheRules) {
  BrokenTarget target("target");
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x0, 4).expect(tlm::TLM_INCOMPLETE_RESPONSE),
      Transfer::read(0x4, 4).issue_at(ns(10)),
      Transfer::debug_read(0x0, 4),
      Transfer::dmi(0x0, tlm::TLM_WRITE_COMMAND),
  }, target.socket);
  sc_core::sc_start();
  const std::vector<std::string>& v = cpu.checker.violations();
  const std::string all = cpu.checker.report();
  EXPECT_EQ(cpu.checker.checked(), 4u);
  EXPECT_NE(all.find("left the response INCOMPLETE"), std::string::npos) << all;
  EXPECT_NE(all.find("returned a delay below the one it got"), std::string::npos) << all;
  EXPECT_NE(all.find("attribute the target must not modify changed"), std::string::npos) << all;
  EXPECT_NE(all.find("debug transport returned 5 bytes for a request of 4"), std::string::npos) << all;
  EXPECT_NE(all.find("DMI range does not contain the requested address"), std::string::npos) << all;
  EXPECT_NE(all.find("DMI granted without a pointer"), std::string::npos) << all;
  EXPECT_NE(all.find("DMI granted without the access asked for"), std::string::npos) << all;
  EXPECT_EQ(v.size(), 7u) << all;
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
