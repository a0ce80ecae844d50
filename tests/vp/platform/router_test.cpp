// The platform router: address translation, decode misses (an error response, never an
// abort), overlap refusal, debug forwarding, DMI range translation, invalidation broadcast,
// counters; and the counter listing.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/platform/clint.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/platform/router.hpp"
#include "support/bench.hpp"
#include "support/recording_target.hpp"

namespace {

using arborist::vp::Clint;
using arborist::vp::CounterList;
using arborist::vp::MultiBankSram;
using arborist::vp::Router;
using namespace arborist::vp::test;
using sc_core::SC_NS;
using sc_core::sc_time;

sc_time ns(double v) { return sc_time(v, SC_NS); }

constexpr uint64_t kClintBase = 0x0200'0000, kRecBase = 0x1000'0000, kRamBase = 0x8000'0000, kBigBase = 0x9000'0000;

MultiBankSram::Config ram_config(uint64_t size) {
  MultiBankSram::Config c;
  c.size_bytes = size;
  c.banks = 1;
  c.bank_width_bytes = 4;
  c.read_latency_cycles = 1;
  c.write_latency_cycles = 1;
  c.clock_period = ns(10);
  return c;
}

// Targets: 0 RAM (4 KiB), 1 a recording target (256 bytes, DMI on offsets 0x40..0x7f),
// 2 the CLINT, 3 an 8 KiB RAM seen through a 4 KiB window.
struct Platform {
  MultiBankSram ram{"ram", ram_config(0x1000)};
  RecordingTarget rec{"rec", 0x100, 0x40, 0x7F, ns(5)};
  Clint clint{"clint"};
  MultiBankSram big{"big", ram_config(0x2000)};
  Router bus{"bus"};

  Platform() {
    bus.initiator_socket.bind(ram.socket);
    bus.initiator_socket.bind(rec.socket);
    bus.initiator_socket.bind(clint.socket);
    bus.initiator_socket.bind(big.socket);
    bus.map(0, kRamBase, 0x1000);
    bus.map(1, kRecBase, 0x100);
    bus.map(2, kClintBase, Clint::kSize);
    bus.map(3, kBigBase, 0x1000);
  }
};

TEST(Router, TranslatesAddressesToTargetOffsets) {
  Platform p;
  for (int i = 0; i < 16; ++i) p.rec.memory()[0x20 + i] = uint8_t(i);
  CheckedInitiator cpu("cpu", {
      Transfer::write_u(kRamBase + 0x10, 4, 0xDEADBEEF).expect_delay(ns(10)),
      Transfer::read_u(kRamBase + 0x10, 4, 0xDEADBEEF),
      Transfer::read(kRecBase + 0x20, 4).expect_bytes({0, 1, 2, 3}).expect_delay(ns(5)),
      Transfer::read(kRecBase + 0xFC, 4).named("the last word of the region"),
      Transfer::read_u(kClintBase + Clint::kMtimecmp + 4, 4, 0xFFFFFFFF),
      Transfer::write_u(kBigBase + 0xFFC, 4, 0x01020304),
  }, p.bus.target_socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(p.ram.data()[0x10], 0xEF);
  EXPECT_EQ(p.ram.data()[0x13], 0xDE);
  EXPECT_EQ(p.big.data()[0xFFC], 0x04);
  EXPECT_EQ(p.rec.addresses(), (std::vector<uint64_t>{0x20, 0xFC}));
  EXPECT_EQ(p.bus.transactions(0), 2u);
  EXPECT_EQ(p.bus.transactions(1), 2u);
  EXPECT_EQ(p.bus.transactions(2), 1u);
  EXPECT_EQ(p.bus.transactions(3), 1u);
  EXPECT_EQ(p.bus.decode_misses(), 0u);
}

TEST(Router, DecodeMissAnswersAddressErrorAndTheSimulationGoesOn) {
  Platform p;
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x0, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("below every region"),
      Transfer::write_u(kRamBase - 4, 4, 1).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("just below the RAM"),
      Transfer::read(kRamBase + 0x1000, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("just past the RAM"),
      Transfer::read(~uint64_t(0) - 3, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("the top"),
      Transfer::read(kRamBase + 0xFFC, 8).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("runs past its region"),
      Transfer::read(kBigBase + 0xFFC, 8).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE)
          .named("past the window, though the target is larger"),
      Transfer::read(kRamBase + 0xFFC, 4).named("and the bus still works"),
  }, p.bus.target_socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(p.bus.decode_misses(), 6u);
  EXPECT_EQ(p.bus.transactions(0), 1u);
  EXPECT_EQ(p.bus.transactions(3), 0u);
  EXPECT_EQ(p.big.total().reads, 0u);
  EXPECT_FALSE(p.bus.decode(kRamBase + 0x1000).has_value());
  ASSERT_TRUE(p.bus.decode(kRamBase + 0xFFF).has_value());
  EXPECT_EQ(p.bus.decode(kRamBase + 0xFFF)->target, 0u);
}

TEST(Router, RefusesOverlappingAndMalformedRegions) {
  Router bus("bus");
  bus.map(0, 0x1000, 0x1000);
  auto error_of = [&](unsigned t, uint64_t base, uint64_t size) -> std::string {
    try {
      bus.map(t, base, size);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(1, 0x1800, 0x100).find("overlaps [0x1000, 0x1fff] of target 0"), std::string::npos);
  EXPECT_NE(error_of(1, 0x0F00, 0x200).find("overlaps"), std::string::npos) << "overlap from below";
  EXPECT_NE(error_of(1, 0x1FFF, 0x10).find("overlaps"), std::string::npos) << "last byte";
  EXPECT_NE(error_of(1, 0x0, 0x10000).find("overlaps"), std::string::npos) << "covering";
  EXPECT_NE(error_of(1, 0x3000, 0).find("empty"), std::string::npos);
  EXPECT_NE(error_of(1, ~uint64_t(0) - 0xFF, 0x200).find("wraps"), std::string::npos);
  EXPECT_EQ(error_of(1, 0x0F00, 0x100), "") << "adjacent below";
  EXPECT_EQ(error_of(2, 0x2000, 0x100), "") << "adjacent above";
  EXPECT_EQ(error_of(3, ~uint64_t(0) - 0xFF, 0x100), "") << "up to the top";
  EXPECT_EQ(error_of(0, 0x4000, 0x100), "") << "an alias of target 0";
  const std::vector<Router::Region> regions = bus.regions();
  ASSERT_EQ(regions.size(), 5u);
  EXPECT_EQ(regions[0].base, 0x0F00u);
  EXPECT_EQ(regions[4].last(), ~uint64_t(0));
}

TEST(Router, ForwardsDebugTransportTranslated) {
  Platform p;
  CheckedInitiator cpu("cpu", {
      Transfer::debug_write(kRamBase + 0x100, {9, 8, 7, 6}).expect_debug(4),
      Transfer::debug_read(kRamBase + 0x100, 4).expect_debug(4).expect_bytes({9, 8, 7, 6}),
      Transfer::debug_read(kRecBase + 0xFE, 4).expect_debug(2).named("clipped at the region's end"),
      Transfer::debug_read(kBigBase + 0xFFE, 4).expect_debug(2).named("clipped at the window"),
      Transfer::debug_read(0x0, 4).expect_debug(0).named("a miss"),
      Transfer::debug_read(kClintBase + Clint::kMtime, 8).expect_debug(8),
  }, p.bus.target_socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(p.ram.data()[0x100], 9);
  EXPECT_EQ(p.rec.debug_addresses(), (std::vector<uint64_t>{0xFE}));
  EXPECT_EQ(cpu[4].status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
  EXPECT_EQ(p.bus.transactions(0), 0u);
  EXPECT_EQ(p.bus.decode_misses(), 0u);
  EXPECT_EQ(p.ram.total().reads + p.ram.total().writes, 0u);
}

TEST(Router, TranslatesDmiRangesBackToGlobalAddresses) {
  Platform p;
  CheckedInitiator cpu("cpu", {
      Transfer::dmi(kRamBase + 0x40).expect_dmi(true),
      Transfer::dmi(kRecBase + 0x50, tlm::TLM_WRITE_COMMAND).expect_dmi(true),
      Transfer::dmi(kRecBase + 0x10).expect_dmi(false).named("outside the target's DMI window"),
      Transfer::dmi(0x5000'0000).expect_dmi(false).named("unmapped"),
      Transfer::dmi(kClintBase + 0x4000).expect_dmi(false).named("a peripheral"),
      Transfer::dmi(kBigBase + 0x10).expect_dmi(true).named("clamped to the window"),
      Transfer::dmi(0x100).expect_dmi(false).named("below everything"),
  }, p.bus.target_socket);
  sc_core::sc_start();
  expect_clean(cpu);

  const tlm::tlm_dmi& ram = cpu[0].dmi;
  EXPECT_EQ(ram.get_dmi_ptr(), p.ram.data());
  EXPECT_EQ(ram.get_start_address(), kRamBase);
  EXPECT_EQ(ram.get_end_address(), kRamBase + 0xFFF);
  EXPECT_EQ(ram.get_read_latency(), ns(10));

  const tlm::tlm_dmi& rec = cpu[1].dmi;
  EXPECT_EQ(rec.get_dmi_ptr(), p.rec.memory().data() + 0x40);
  EXPECT_EQ(rec.get_start_address(), kRecBase + 0x40);
  EXPECT_EQ(rec.get_end_address(), kRecBase + 0x7F);
  EXPECT_EQ(p.rec.dmi_addresses(), (std::vector<uint64_t>{0x50, 0x10}));

  EXPECT_EQ(cpu[2].dmi.get_start_address(), kRecBase + 0x10);
  // The hole between the recording target and the RAM.
  EXPECT_EQ(cpu[3].dmi.get_start_address(), kRecBase + 0x100);
  EXPECT_EQ(cpu[3].dmi.get_end_address(), kRamBase - 1);
  EXPECT_EQ(cpu[4].dmi.get_start_address(), kClintBase);
  EXPECT_EQ(cpu[4].dmi.get_end_address(), kClintBase + Clint::kSize - 1);
  EXPECT_EQ(cpu[5].dmi.get_start_address(), kBigBase);
  EXPECT_EQ(cpu[5].dmi.get_end_address(), kBigBase + 0xFFF);
  EXPECT_EQ(cpu[6].dmi.get_start_address(), 0u);
  EXPECT_EQ(cpu[6].dmi.get_end_address(), kClintBase - 1);
}

TEST(Router, TranslatesInvalidationsAndSendsThemToEveryInitiator) {
  Platform p;
  CheckedInitiator cpu("cpu", {
      Transfer::invoke([&] { p.rec.invalidate(0x40, 0x7F); }),
      Transfer::invoke([&] { p.ram.set_dmi_enabled(false); }),
      Transfer::invoke([&] { p.rec.invalidate(0x0, ~uint64_t(0)); }),
      Transfer::invoke([&] { p.big.set_dmi_enabled(false); }),
  }, p.bus.target_socket);
  CheckedInitiator dma("dma", {}, p.bus.target_socket);
  sc_core::sc_start();
  expect_clean(cpu);
  expect_clean(dma);
  const std::vector<std::pair<uint64_t, uint64_t>> expected = {
      {kRecBase + 0x40, kRecBase + 0x7F},
      {kRamBase, kRamBase + 0xFFF},
      {kRecBase, kRecBase + 0xFF},  // "everything" clamped to the region
      {kBigBase, kBigBase + 0xFFF},  // the target's 8 KiB clamped to its 4 KiB window
  };
  EXPECT_EQ(cpu.tg.invalidations(), expected);
  EXPECT_EQ(dma.tg.invalidations(), expected);
}

TEST(Router, CountsPerTargetFromSeveralInitiators) {
  Platform p;
  CheckedInitiator cpu("cpu", {
      Transfer::write_u(kRamBase, 4, 1),
      Transfer::write_u(kRamBase + 4, 4, 2),
      Transfer::read(kRecBase, 4),
      Transfer::read(0x0, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE),
  }, p.bus.target_socket);
  CheckedInitiator dma("dma", {
      Transfer::read_u(kRamBase, 4, 1).issue_at(ns(100)).synced(),
      Transfer::read_u(kRamBase + 4, 4, 2).issue_at(ns(100)),
      Transfer::read_u(kRamBase + 8, 4, 0).issue_at(ns(110)),
  }, p.bus.target_socket);
  sc_core::sc_start();
  expect_clean(cpu);
  expect_clean(dma);
  const Router::Counters c = p.bus.counters();
  ASSERT_EQ(c.transactions.size(), 4u);
  EXPECT_EQ(c.transactions[0], 5u);
  EXPECT_EQ(c.transactions[1], 1u);
  EXPECT_EQ(c.transactions[2], 0u);
  EXPECT_EQ(c.decode_misses, 1u);
  EXPECT_EQ(p.ram.total().writes, 2u);
  EXPECT_EQ(p.ram.total().reads, 3u);

  CounterList list;
  add_counters(list, "platform.bus", p.bus);
  add_counters(list, "platform.ram", p.ram);
  EXPECT_EQ(list.find("platform.bus.target0.transactions"), 5u);
  EXPECT_EQ(list.find("platform.bus.decode_misses"), 1u);
  EXPECT_EQ(list.find("platform.ram.reads"), 3u);
  EXPECT_EQ(list.find("platform.ram.bank0.bytes_written"), 8u);
  EXPECT_FALSE(list.find("platform.ram.bank1.reads").has_value());
  std::ostringstream text;
  list.print(text);
  EXPECT_NE(text.str().find("platform.bus.decode_misses"), std::string::npos);
  EXPECT_EQ(list.entries().at(0), (CounterList::Entry{"platform.bus.decode_misses", 1}));
  EXPECT_EQ(list.entries().at(1), (CounterList::Entry{"platform.bus.target0.transactions", 5}));

  p.bus.reset_counters();
  EXPECT_EQ(p.bus.transactions(0), 0u);
  EXPECT_EQ(p.bus.decode_misses(), 0u);
}

TEST(Router, ReportsARegionWhoseTargetIsNotBound) {
  MultiBankSram ram("ram", ram_config(0x100));
  Router bus("bus");
  bus.initiator_socket.bind(ram.socket);
  bus.map(0, 0x0, 0x100);
  bus.map(1, 0x1000, 0x100);  // nothing bound as target 1
  TrafficGenerator tg("tg", {});
  tg.socket.bind(bus.target_socket);
  try {
    sc_core::sc_start();
    FAIL() << "expected an error report";
  } catch (const sc_core::sc_report& r) {
    EXPECT_STREQ(r.get_msg_type(), Router::kMsgType);
    EXPECT_NE(std::string(r.get_msg()).find("names a target that is not bound (1 bound)"), std::string::npos)
        << r.get_msg();
  }
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
