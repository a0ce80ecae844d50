// The multi-bank SRAM model: bank-conflict timing from the request stream, ports, per-bank
// counters, interleaving, error responses, byte enables, streaming, debug transport and DMI.
// Each TEST runs in its own process (gtest_discover_tests), so each builds its own bench.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <tlm_utils/simple_initiator_socket.h>

#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/platform/router.hpp"
#include "support/bench.hpp"

namespace {

using arborist::vp::MultiBankSram;
using arborist::vp::Router;
using namespace arborist::vp::test;
using sc_core::SC_NS;
using sc_core::sc_time;

sc_time ns(double v) { return sc_time(v, SC_NS); }

// 4 banks of 4-byte rows, word-interleaved: bank = (address / 4) % 4. Reads take 2 cycles,
// writes 3, at 10 ns a cycle.
MultiBankSram::Config four_banks(unsigned ports = 1) {
  MultiBankSram::Config c;
  c.size_bytes = 1024;
  c.banks = 4;
  c.bank_width_bytes = 4;
  c.interleave = MultiBankSram::Config::Word;
  c.read_latency_cycles = 2;
  c.write_latency_cycles = 3;
  c.ports_per_bank = ports;
  c.clock_period = ns(10);
  return c;
}

TEST(MultiBankSram, SameBankSameCycleSerializes) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x00, 4).expect_delay(ns(20)).named("bank 0, first"),
      Transfer::read(0x10, 4).expect_delay(ns(40)).named("bank 0 again, same cycle: one latency later"),
      Transfer::read(0x20, 4).expect_delay(ns(60)).named("and a third"),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.conflicts(0), 2u);
  EXPECT_EQ(sram.conflict_stall_cycles(0), 2u + 4u);
  EXPECT_EQ(sram.reads(0), 3u);
}

TEST(MultiBankSram, DifferentBanksOverlap) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x00, 4).expect_delay(ns(20)),
      Transfer::read(0x04, 4).expect_delay(ns(20)),
      Transfer::read(0x08, 4).expect_delay(ns(20)),
      Transfer::write_u(0x0C, 4, 7).expect_delay(ns(30)),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.total().conflicts, 0u);
}

TEST(MultiBankSram, LocalTimeIsRoundedUpToTheClockAndBusyPortsDelay) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      // Issued at 5 ns: captured at the 10 ns edge, done at 30 ns.
      Transfer::read(0x00, 4).issue_at(ns(5)).expect_delay(ns(25)),
      // At 20 ns the bank is still busy until 30 ns: one cycle of stall.
      Transfer::read(0x10, 4).issue_at(ns(20)).expect_delay(ns(30)),
      // At 50 ns it is free again.
      Transfer::read(0x00, 4).issue_at(ns(50)).expect_delay(ns(20)),
      // The same, with the generator synchronised to 100 ns (zero delay).
      Transfer::read(0x00, 4).issue_at(ns(100)).synced().expect_delay(ns(20)),
      Transfer::read(0x00, 4).issue_at(ns(100)).expect_delay(ns(40)),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.conflicts(0), 2u);
  EXPECT_EQ(sram.conflict_stall_cycles(0), 1u + 2u);
  EXPECT_EQ(cpu[1].issued_delay, ns(20));
  EXPECT_EQ(cpu[1].returned_delay, ns(50));
}

TEST(MultiBankSram, TwoPortsLetTwoThrough) {
  MultiBankSram sram("sram", four_banks(2));
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x00, 4).expect_delay(ns(20)),
      Transfer::read(0x10, 4).expect_delay(ns(20)).named("second port"),
      Transfer::read(0x20, 4).expect_delay(ns(40)).named("third access: waits for a port"),
      Transfer::write_u(0x30, 4, 1).expect_delay(ns(50)).named("fourth: the other port, free at cycle 2"),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.conflicts(0), 2u);
  EXPECT_EQ(sram.conflict_stall_cycles(0), 4u);
}

TEST(MultiBankSram, PerBankCountersAreExactForAScriptedStream) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::write_u(0x00, 4, 0x11).expect_delay(ns(30)),                    // bank 0
      Transfer::write_u(0x04, 4, 0x22).expect_delay(ns(30)),                    // bank 1
      Transfer::read(0x10, 4).expect_delay(ns(50)),                             // bank 0: waits 3 cycles
      Transfer::read(0x08, 8).expect_delay(ns(20)),                             // banks 2 and 3 at once
      Transfer::read(0x21, 2).issue_at(ns(100)).expect_delay(ns(20)),           // bank 0, part of a row
      Transfer::write(0x30, std::vector<uint8_t>(16, 0xAB)).issue_at(ns(200)).expect_delay(ns(30)),  // one row each
      Transfer::read(0x40, 32).issue_at(ns(300)).expect_delay(ns(40)),          // two rows each: 4 cycles
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);

  const auto& c = sram.counters();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].writes, 2u);
  EXPECT_EQ(c[0].bytes_written, 8u);
  EXPECT_EQ(c[0].reads, 4u);
  EXPECT_EQ(c[0].bytes_read, 14u);
  EXPECT_EQ(c[0].conflicts, 1u);
  EXPECT_EQ(c[0].conflict_stall_cycles, 3u);
  EXPECT_EQ(c[0].busy_cycles, 3u + 2u + 2u + 3u + 4u);
  for (unsigned b = 1; b < 4; ++b) {
    SCOPED_TRACE("bank " + std::to_string(b));
    EXPECT_EQ(c[b].writes, b == 1 ? 2u : 1u);
    EXPECT_EQ(c[b].bytes_written, b == 1 ? 8u : 4u);
    EXPECT_EQ(c[b].reads, b == 1 ? 2u : 3u);
    EXPECT_EQ(c[b].bytes_read, b == 1 ? 8u : 12u);
    EXPECT_EQ(c[b].conflicts, 0u);
    EXPECT_EQ(c[b].conflict_stall_cycles, 0u);
  }
  const MultiBankSram::BankCounters t = sram.total();
  EXPECT_EQ(t.reads, 12u);
  EXPECT_EQ(t.writes, 6u);
  EXPECT_EQ(t.bytes_read, 4u + 8u + 2u + 32u);
  EXPECT_EQ(t.bytes_written, 4u + 4u + 16u);
  EXPECT_EQ(sram.data()[0x30], 0xAB);

  sram.reset_counters();
  EXPECT_EQ(sram.total().reads, 0u);
  EXPECT_EQ(sram.total().busy_cycles, 0u);
}

TEST(MultiBankSram, WordAndBlockInterleaveMapBanksDifferently) {
  MultiBankSram::Config block = four_banks();
  block.interleave = MultiBankSram::Config::Block;  // 256 bytes a bank
  MultiBankSram word_sram("word", four_banks());
  MultiBankSram block_sram("block", block);

  for (uint64_t a : {0u, 4u, 8u, 12u, 16u, 255u, 256u, 1023u}) {
    SCOPED_TRACE(a);
    EXPECT_EQ(word_sram.bank_of(a), (a / 4) % 4);
    EXPECT_EQ(block_sram.bank_of(a), a / 256);
  }

  // Consecutive words: different banks in Word (overlap), one bank in Block (serialize).
  const std::vector<Transfer> word_script = {
      Transfer::read(0x00, 4).expect_delay(ns(20)),
      Transfer::read(0x04, 4).expect_delay(ns(20)),
      Transfer::read(0x108, 4).expect_delay(ns(20)),  // bank 2
  };
  const std::vector<Transfer> block_script = {
      Transfer::read(0x00, 4).expect_delay(ns(20)),
      Transfer::read(0x04, 4).expect_delay(ns(40)),
      Transfer::read(0x108, 4).expect_delay(ns(20)),  // bank 1
  };
  CheckedInitiator on_word("on_word", word_script, word_sram.socket);
  CheckedInitiator on_block("on_block", block_script, block_sram.socket);
  sc_core::sc_start();
  expect_clean(on_word);
  expect_clean(on_block);
  EXPECT_EQ(word_sram.reads(0), 1u);
  EXPECT_EQ(word_sram.reads(1), 1u);
  EXPECT_EQ(word_sram.reads(2), 1u);
  EXPECT_EQ(block_sram.reads(0), 2u);
  EXPECT_EQ(block_sram.reads(1), 1u);
  EXPECT_EQ(block_sram.conflicts(0), 1u);

  // A Block access across a bank boundary touches both banks.
  EXPECT_EQ(block_sram.bank_of(0xFC), 0u);
  EXPECT_EQ(block_sram.bank_of(0x100), 1u);
}

TEST(MultiBankSram, GeometriesThatAreNotPowersOfTwo) {
  MultiBankSram::Config c = four_banks();
  c.banks = 3;
  c.bank_width_bytes = 3;
  c.size_bytes = 90;  // 10 stripes of 9 bytes
  MultiBankSram word("word", c);
  c.interleave = MultiBankSram::Config::Block;  // 30 bytes a bank
  MultiBankSram block("block", c);
  for (uint64_t a = 0; a < 90; ++a) {
    SCOPED_TRACE(a);
    EXPECT_EQ(word.bank_of(a), (a / 3) % 3);
    EXPECT_EQ(block.bank_of(a), a / 30);
  }
  CheckedInitiator on_word("on_word", {
      Transfer::read(0, 18).expect_delay(ns(40)).named("rows 0-5: two rows in each bank"),
  }, word.socket);
  CheckedInitiator on_block("on_block", {
      Transfer::read(27, 6).expect_delay(ns(20)).named("rows 9 and 10: banks 0 and 1"),
      Transfer::read(87, 3).expect_delay(ns(20)).named("the last row"),
  }, block.socket);
  sc_core::sc_start();
  expect_clean(on_word);
  expect_clean(on_block);
  for (unsigned b = 0; b < 3; ++b) EXPECT_EQ(word.reads(b), 2u);
  EXPECT_EQ(block.reads(0), 1u);
  EXPECT_EQ(block.reads(1), 1u);
  EXPECT_EQ(block.reads(2), 1u);
  EXPECT_EQ(block.bytes_read(0), 3u);
  EXPECT_EQ(block.bytes_read(1), 3u);
}

TEST(MultiBankSram, WideAccessOccupiesEveryBankItTouches) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x02, 8).expect_delay(ns(20)).named("misaligned: rows 0, 1, 2 -> banks 0, 1, 2"),
      Transfer::read(0x14, 4).expect_delay(ns(40)).named("bank 1 is busy"),
      Transfer::read(0x1C, 4).expect_delay(ns(20)).named("bank 3 is not"),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.bytes_read(0), 2u);
  EXPECT_EQ(sram.bytes_read(1), 4u + 4u);
  EXPECT_EQ(sram.bytes_read(2), 2u);
  EXPECT_EQ(sram.conflicts(1), 1u);
}

TEST(MultiBankSram, OutOfRangeAccessesAnswerAddressError) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::read(1024, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("just past the end"),
      Transfer::read(1022, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("runs past the end"),
      Transfer::write_u(1022, 4, 0xFFFFFFFF).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE),
      Transfer::read(~uint64_t(0) - 1, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("wraps around"),
      Transfer::read(1020, 4).expect_delay(ns(20)).named("the last word is fine"),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.data()[1022], 0);
  EXPECT_EQ(sram.total().reads, 1u);
  EXPECT_EQ(sram.total().writes, 0u);
}

TEST(MultiBankSram, MalformedTransactionsAnswerErrorResponses) {
  MultiBankSram sram("sram", four_banks());
  TrafficGenerator* tgp = nullptr;
  std::vector<tlm::tlm_response_status> raw;
  // Sends a payload the generator would not build: streaming width 0, or byte enables of length 0.
  auto send_raw = [&](unsigned streaming_width, bool empty_enables) {
    return Transfer::invoke([&, streaming_width, empty_enables] {
      tlm::tlm_generic_payload p;
      uint8_t buf[4] = {}, be[1] = {0xFF};
      p.set_read();
      p.set_address(0);
      p.set_data_ptr(buf);
      p.set_data_length(4);
      p.set_streaming_width(streaming_width);
      p.set_byte_enable_ptr(empty_enables ? be : nullptr);
      p.set_byte_enable_length(0);
      p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
      sc_time d = sc_core::SC_ZERO_TIME;
      tgp->socket->b_transport(p, d);
      raw.push_back(p.get_response_status());
    });
  };
  Transfer bad_command = Transfer::read(0, 4);
  bad_command.command = tlm::tlm_command(3);  // no such command (and still a valid enum value)
  Transfer ignore = Transfer::read(0, 4);
  ignore.command = tlm::TLM_IGNORE_COMMAND;
  // No protocol checker here: these break the base protocol on purpose.
  TrafficGenerator tg("tg", {
      Transfer::read(0, 0).expect(tlm::TLM_BURST_ERROR_RESPONSE).named("data length 0"),
      bad_command.expect(tlm::TLM_COMMAND_ERROR_RESPONSE),
      ignore.expect_delay(ns(0)).named("IGNORE: OK, no time"),
      Transfer::read(2000, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE),
      send_raw(0, false),
      send_raw(4, true),
  });
  tgp = &tg;
  tg.socket.bind(sram.socket);
  sc_core::sc_start();
  expect_clean(tg);
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[0], tlm::TLM_BURST_ERROR_RESPONSE);
  EXPECT_EQ(raw[1], tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
  EXPECT_EQ(sram.total().reads, 0u);
}

TEST(MultiBankSram, ByteEnablesSelectBytes) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::write(0x20, {0x11, 0x22, 0x33, 0x44}).with_byte_enable({0xFF, 0x00}),  // repeats: bytes 0 and 2
      Transfer::read(0x20, 4).with_initial({0xAA, 0xAA, 0xAA, 0xAA}).with_byte_enable({0x00, 0xFF, 0x00, 0xFF})
          .expect_bytes({0xAA, 0x00, 0xAA, 0x00}),
      Transfer::read(0x20, 4).expect_bytes({0x11, 0x00, 0x33, 0x00}),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
}

TEST(MultiBankSram, StreamingWidthRepeatsTheSameBytes) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      // 8 bytes through a 4-byte window at 0x20 (bank 0): two row writes back to back.
      Transfer::write(0x20, {1, 2, 3, 4, 5, 6, 7, 8}).with_streaming_width(4).expect_delay(ns(60)),
      Transfer::read(0x20, 8).with_streaming_width(4).issue_at(ns(100)).expect_bytes({5, 6, 7, 8, 5, 6, 7, 8}),
      Transfer::read(0x24, 4).expect_bytes({0, 0, 0, 0}).named("the window's neighbour is untouched"),
      Transfer::read(1020, 8).with_streaming_width(4).named("a window at the end fits"),
      Transfer::read(1020, 8).with_streaming_width(8).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.writes(0), 2u);
  EXPECT_EQ(sram.bytes_written(0), 8u);
  EXPECT_EQ(sram.reads(0), 2u);
}

TEST(MultiBankSram, DebugTransportTakesNoTimeAndLeavesCountersUntouched) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::debug_write(0x10, {1, 2, 3, 4}).expect_debug(4),
      Transfer::debug_read(0x10, 4).expect_debug(4).expect_bytes({1, 2, 3, 4}),
      Transfer::debug_read(1022, 4).expect_debug(2).named("clipped at the end"),
      Transfer::debug_read(4096, 4).expect_debug(0).named("outside"),
      Transfer::read(0x10, 4).expect_delay(ns(20)).expect_bytes({1, 2, 3, 4}).named("the bank was never busy"),
  }, sram.socket);
  bool untouched_after_debug = false;
  sc_core::sc_start();
  untouched_after_debug = sram.total().reads == 1 && sram.total().writes == 0 && sram.total().conflicts == 0;
  expect_clean(cpu);
  EXPECT_TRUE(untouched_after_debug);
  EXPECT_EQ(sram.total().bytes_read, 4u);
  EXPECT_EQ(sram.total().bytes_written, 0u);
  EXPECT_EQ(cpu[2].status, tlm::TLM_OK_RESPONSE);
  EXPECT_EQ(cpu[3].status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

TEST(MultiBankSram, DmiGrantsTheWholeArrayWithItsLatencies) {
  MultiBankSram sram("sram", four_banks());
  std::vector<uint8_t> via_dmi;
  CheckedInitiator* self = nullptr;
  CheckedInitiator cpu("cpu", {
      Transfer::dmi(0x40).expect_dmi(true),
      Transfer::invoke([&] {
        // Write through the pointer, read back through b_transport.
        const tlm::tlm_dmi& d = (*self)[0].dmi;
        const uint32_t v = 0xCAFEF00D;
        std::memcpy(d.get_dmi_ptr() + 0x40, &v, 4);
      }),
      Transfer::read_u(0x40, 4, 0xCAFEF00D),
      Transfer::dmi(4096).expect_dmi(false).named("past the end"),
      Transfer::invoke([&] { sram.set_dmi_enabled(false); }),
      Transfer::dmi(0x40).expect_dmi(false).named("disabled"),
      Transfer::read(0x40, 4),
  }, sram.socket);
  self = &cpu;
  sc_core::sc_start();
  expect_clean(cpu);

  const tlm::tlm_dmi& d = cpu[0].dmi;
  EXPECT_EQ(d.get_dmi_ptr(), sram.data());
  EXPECT_EQ(d.get_start_address(), 0u);
  EXPECT_EQ(d.get_end_address(), 1023u);
  EXPECT_TRUE(d.is_read_write_allowed());
  EXPECT_EQ(d.get_read_latency(), ns(20));
  EXPECT_EQ(d.get_write_latency(), ns(30));
  EXPECT_FALSE(cpu[3].dmi_granted);
  // Turning DMI off revoked the pointer on the whole array.
  ASSERT_EQ(cpu.tg.invalidations().size(), 1u);
  EXPECT_EQ(cpu.tg.invalidations()[0], std::make_pair(uint64_t(0), uint64_t(1023)));
  EXPECT_FALSE(sram.dmi_enabled());
}

TEST(MultiBankSram, DmiHintFollowsTheSetting) {
  MultiBankSram sram("sram", four_banks());
  bool hint_on = false, hint_off = true;
  TrafficGenerator* tgp = nullptr;
  auto probe = [&](bool& out) {
    return Transfer::invoke([&] {
      tlm::tlm_generic_payload p;
      uint8_t buf[4];
      p.set_read();
      p.set_address(0);
      p.set_data_ptr(buf);
      p.set_data_length(4);
      p.set_streaming_width(4);
      sc_time d = sc_core::SC_ZERO_TIME;
      tgp->socket->b_transport(p, d);
      out = p.is_dmi_allowed();
    });
  };
  TrafficGenerator tg("tg", {probe(hint_on), Transfer::invoke([&] { sram.set_dmi_enabled(false); }), probe(hint_off)});
  tgp = &tg;
  tg.socket.bind(sram.socket);
  sc_core::sc_start();
  expect_clean(tg);
  EXPECT_TRUE(hint_on);
  EXPECT_FALSE(hint_off);
}

TEST(MultiBankSram, BadConfigurationsThrowWithAClearMessage) {
  auto error_of = [](const char* name, MultiBankSram::Config c) -> std::string {
    try {
      MultiBankSram sram(name, c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  MultiBankSram::Config c = four_banks();
  c.banks = 0;
  EXPECT_NE(error_of("no_banks", c).find("no_banks: banks is 0"), std::string::npos) << error_of("no_banks2", c);
  c = four_banks();
  c.size_bytes = 1000;  // not a multiple of 4 banks * 4 bytes
  EXPECT_NE(error_of("odd_size", c).find("not a multiple of banks * bank_width_bytes"), std::string::npos);
  c = four_banks();
  c.read_latency_cycles = 0;
  EXPECT_NE(error_of("zero_latency", c).find("read_latency_cycles"), std::string::npos);
  c = four_banks();
  c.ports_per_bank = 0;
  EXPECT_NE(error_of("no_ports", c).find("ports_per_bank"), std::string::npos);
  c = four_banks();
  c.clock_period = sc_core::SC_ZERO_TIME;
  EXPECT_NE(error_of("no_clock", c).find("clock_period"), std::string::npos);
  c = four_banks();
  c.size_bytes = 0;
  EXPECT_NE(error_of("empty", c).find("size_bytes is 0"), std::string::npos);
  EXPECT_EQ(MultiBankSram::config_error(four_banks()), "");

  // Sizes that are not powers of two are fine when the rows tile them.
  c = four_banks();
  c.size_bytes = 48;  // 3 stripes of 16 bytes
  c.interleave = MultiBankSram::Config::Block;
  MultiBankSram odd("odd", c);
  EXPECT_EQ(odd.bank_of(47), 3u);

  // The kernel is still usable after the failed constructions.
  CheckedInitiator cpu("cpu", {Transfer::read(44, 4).expect_delay(ns(20))}, odd.socket);
  sc_core::sc_start();
  expect_clean(cpu);
}

// Two initiators through the router: one ran ahead in its quantum and reserved bank 0 in its
// future; a request from the other, earlier in simulated time, still gets the bank at once.
// Where the two really meet, they serialize.
TEST(MultiBankSram, AnInitiatorAheadInTimeDoesNotDelayEarlierRequests) {
  MultiBankSram sram("sram", four_banks());
  Router bus("bus");
  bus.initiator_socket.bind(sram.socket);
  bus.map(0, 0x0, 1024);
  CheckedInitiator ahead("ahead", {
      Transfer::read(0x00, 4).issue_at(ns(1000)).expect_delay(ns(20)),
  }, bus.target_socket);
  CheckedInitiator behind("behind", {
      // A zero wait: runs after `ahead` has played its first transfer.
      Transfer::read(0x10, 4).synced().expect_delay(ns(20)).named("fits before the reservation at 1000 ns"),
      Transfer::read(0x10, 4).issue_at(ns(1000)).expect_delay(ns(40)).named("1000-1020 is taken: waits"),
      Transfer::read(0x20, 4).issue_at(ns(1050)).expect_delay(ns(20)),
  }, bus.target_socket);
  sc_core::sc_start();
  expect_clean(ahead);
  expect_clean(behind);
  EXPECT_EQ(sram.conflicts(0), 1u);
  EXPECT_EQ(sram.conflict_stall_cycles(0), 2u);
}

// An access whose rows wrap round the banks (bank 3, then 0 and 1) counts each bank once, with
// the partial first and last rows' bytes; one busy bank in the middle of a wide access delays
// that bank alone, and the access completes with it.
TEST(MultiBankSram, AccessesThatWrapRoundTheBanksAndMeetOneBusyBank) {
  MultiBankSram sram("sram", four_banks());
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x0E, 8).expect_delay(ns(20)).named("banks 3, 0, 1: 2 + 4 + 2 bytes"),
      Transfer::read(0x14, 4).issue_at(ns(100)).synced().expect_delay(ns(20)).named("bank 1 busy until 120 ns"),
      Transfer::read(0x10, 16).issue_at(ns(100)).expect_delay(ns(40)).named("banks 0-3, bank 1 two cycles late"),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  const auto& c = sram.counters();
  EXPECT_EQ(c[3].reads, 2u);
  EXPECT_EQ(c[3].bytes_read, 2u + 4u);
  EXPECT_EQ(c[0].reads, 2u);
  EXPECT_EQ(c[0].bytes_read, 4u + 4u);
  EXPECT_EQ(c[1].reads, 3u);
  EXPECT_EQ(c[1].bytes_read, 2u + 4u + 4u);
  EXPECT_EQ(c[2].reads, 1u);
  EXPECT_EQ(c[1].conflicts, 1u);
  EXPECT_EQ(c[1].conflict_stall_cycles, 2u);
  EXPECT_EQ(sram.total().conflicts, 1u);
  EXPECT_EQ(c[1].busy_cycles, 6u);
}

// The port calendars span whatever lead the initiators take: a reservation far in the future
// (the window grows to it) still meets a later request at the same cycle, and dropping the past
// as simulated time moves on keeps both. A request beyond the documented lead limit is a broken
// initiator: a generic error response, and neither data nor counters change.
TEST(MultiBankSram, FarAheadReservationsAreKeptAndTheLeadLimitAnswersAnError) {
  MultiBankSram sram("sram", four_banks());
  const sc_time far = ns(10) * 200000.0;  // 200000 cycles ahead: far past the initial window
  const sc_time limit = ns(10) * static_cast<double>(MultiBankSram::kMaxLeadCycles + 10);
  CheckedInitiator cpu("cpu", {
      Transfer::read(0x00, 4).issue_at(far).expect_delay(ns(20)),
      Transfer::read(0x10, 4).issue_at(ns(30)).synced().expect_delay(ns(20)).named("simulated time moves to 30 ns"),
      Transfer::read(0x20, 4).issue_at(far).expect_delay(ns(40)).named("meets the far reservation"),
      Transfer::read(0x30, 4).issue_at(far + ns(20)).expect_delay(ns(40)).named("and the one after it"),
      Transfer::write_u(0x04, 4, 0x5A).issue_at(limit).expect(tlm::TLM_GENERIC_ERROR_RESPONSE),
  }, sram.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(sram.conflicts(0), 2u);
  EXPECT_EQ(sram.conflict_stall_cycles(0), 2u + 2u);
  EXPECT_EQ(sram.total().writes, 0u);
  EXPECT_EQ(sram.data()[0x04], 0u);
}


// The port calendars against a reference of their rule, on random streams: a request captured
// at cycle c needs, on each bank it touches, rows * latency consecutive cycles of one port; it
// takes the first start >= c where some port of the bank has them free (the lowest such port),
// a start after c being a conflict of start - c stall cycles; it completes when its last bank
// does. The reference books cycles in plain arrays. The geometries cover one word holding 64,
// 32, ..., 1 cycles (64, 33, 17, 9, 5, 3, 2, 1 ports) and several words per cycle (over 64
// ports); the streams cover wide accesses that wrap round the banks, bursts and streaming
// widths, latencies that cross calendar words, queues of hundreds of cycles on one bank,
// requests far ahead (the window grows) and simulated time moving on (the past is dropped).
struct ReferenceCalendar {
  unsigned ports;
  std::vector<std::vector<uint8_t>> busy;  // [bank * ports + port][cycle]
  ReferenceCalendar(unsigned banks, unsigned p) : ports(p), busy(size_t(banks) * p) {}
  bool is_busy(size_t col, uint64_t c) const { return c < busy[col].size() && busy[col][c]; }
  uint64_t reserve(unsigned bank, uint64_t cycle, uint64_t length) {
    uint64_t best = UINT64_MAX;
    size_t best_col = 0;
    for (unsigned p = 0; p < ports; ++p) {
      const size_t col = size_t(bank) * ports + p;
      uint64_t s = cycle;
      for (uint64_t e = s; e < s + length; ++e)
        if (is_busy(col, e)) s = e + 1;  // restart after the busy cycle
      if (s < best) {
        best = s;
        best_col = col;
      }
    }
    if (busy[best_col].size() < best + length) busy[best_col].resize(best + length + 4096, 0);
    for (uint64_t e = best; e < best + length; ++e) busy[best_col][e] = 1;
    return best;
  }
};

struct CalendarCase {
  MultiBankSram::Config cfg;
  unsigned seed;
};

struct RandomStream : sc_core::sc_module {
  SC_HAS_PROCESS(RandomStream);
  MultiBankSram sram;
  CalendarCase cs;
  ReferenceCalendar ref;
  std::vector<uint64_t> conflicts, stalls;
  std::vector<std::string> mismatches;
  uint64_t accesses = 0, conflicted = 0, max_stall = 0, max_lead = 0, waits = 0;
  tlm::tlm_generic_payload payload;
  tlm_utils::simple_initiator_socket<RandomStream> initiator;

  RandomStream(sc_core::sc_module_name n, const CalendarCase& c)
      : sc_module(n), sram("sram", c.cfg), cs(c), ref(c.cfg.banks, c.cfg.ports_per_bank),
        conflicts(c.cfg.banks, 0), stalls(c.cfg.banks, 0), initiator("initiator") {
    initiator.bind(sram.socket);
    SC_THREAD(run);
  }

  unsigned bank_of_row(uint64_t row) const {
    const MultiBankSram::Config& c = cs.cfg;
    if (c.interleave == MultiBankSram::Config::Word) return unsigned(row % c.banks);
    return unsigned(std::min<uint64_t>(row * c.bank_width_bytes / (c.size_bytes / c.banks), c.banks - 1));
  }

  // The reference timing of an access of `len` bytes at addr, streaming width `sw`, issued at
  // local time `delay`: the delay it returns, and the conflicts it adds.
  sc_time expect(bool is_read, uint64_t addr, uint64_t len, uint64_t sw, const sc_time& delay) {
    const MultiBankSram::Config& c = cs.cfg;
    const uint64_t period = c.clock_period.value(), now = sc_core::sc_time_stamp().value();
    const uint64_t x = now + delay.value(), cycle = (x + period - 1) / period;
    max_lead = std::max(max_lead, cycle - now / period);
    const uint64_t latency = is_read ? c.read_latency_cycles : c.write_latency_cycles;
    const uint64_t extent = std::min(len, sw), w = c.bank_width_bytes;
    std::vector<uint64_t> rows(c.banks, 0);
    const auto tally = [&](uint64_t n, uint64_t times) {
      if (n == 0) return;
      for (uint64_t r = addr / w; r <= (addr + n - 1) / w; ++r) rows[bank_of_row(r)] += times;
    };
    tally(extent, len / extent);
    tally(len % extent, 1);
    uint64_t done = cycle;
    for (unsigned b = 0; b < c.banks; ++b) {
      if (rows[b] == 0) continue;
      const uint64_t start = ref.reserve(b, cycle, rows[b] * latency);
      done = std::max(done, start + rows[b] * latency);
      if (start > cycle) {
        ++conflicts[b];
        stalls[b] += start - cycle;
        ++conflicted;
        max_stall = std::max(max_stall, start - cycle);
      }
    }
    return sc_time::from_value(done * period - now);
  }

  void one(std::mt19937_64& rng, const sc_time& delay0) {
    const MultiBankSram::Config& c = cs.cfg;
    const uint64_t stripe = uint64_t(c.banks) * c.bank_width_bytes;
    const bool is_read = rng() % 3 != 0;
    uint64_t len = 1 + rng() % stripe, sw = len;
    switch (rng() % 8) {
      case 0: len = 1 + rng() % (3 * stripe); sw = len; break;       // a burst: rows repeat on banks
      case 1: sw = 1 + rng() % len; len += rng() % (2 * stripe); break;  // a streaming width
      default: break;
    }
    const uint64_t extent = std::min(len, sw);
    const uint64_t addr = rng() % (c.size_bytes - extent + 1);
    const sc_time want = expect(is_read, addr, len, sw, delay0);
    std::vector<uint8_t> data(len, 0x5A);
    sc_time delay = delay0;
    tlm::tlm_response_status st;
    if (sw == len && rng() % 2) {
      st = sram.access(is_read, addr, data.data(), len, delay);
    } else {
      payload.set_command(is_read ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND);
      payload.set_address(addr);
      payload.set_data_ptr(data.data());
      payload.set_data_length(uint32_t(len));
      payload.set_streaming_width(uint32_t(sw));
      payload.set_byte_enable_ptr(nullptr);
      payload.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
      initiator->b_transport(payload, delay);
      st = payload.get_response_status();
    }
    ++accesses;
    if ((st != tlm::TLM_OK_RESPONSE || delay != want) && mismatches.size() < 5)
      mismatches.push_back("access " + std::to_string(accesses) + " at " + std::to_string(addr) + " len " +
                           std::to_string(len) + " sw " + std::to_string(sw) + " issued at " +
                           (sc_core::sc_time_stamp() + delay0).to_string() + ": delay " + delay.to_string() +
                           ", reference " + want.to_string());
  }

  void run() {
    std::mt19937_64 rng(cs.seed);
    const sc_time period = cs.cfg.clock_period;
    for (int step = 0; step < 1500; ++step) {
      const unsigned kind = unsigned(rng() % 100);
      sc_time delay = period * double(rng() % 40) + sc_time::from_value(rng() % period.value());
      if (kind < 3) delay = period * double(4000 + rng() % 70000);  // far ahead: the window grows
      if (kind >= 90) {
        // A queue: the same address many times at one local time (hundreds of cycles deep).
        const uint64_t addr = rng() % (cs.cfg.size_bytes - 4);
        const int n = 20 + int(rng() % 120);
        for (int k = 0; k < n; ++k) {
          const sc_time want = expect(true, addr, 4, 4, delay);
          uint32_t v = 0;
          sc_time d = delay;
          sram.access(true, addr, reinterpret_cast<uint8_t*>(&v), 4, d);
          ++accesses;
          if (d != want && mismatches.size() < 5)
            mismatches.push_back("queued access " + std::to_string(k) + " at " + std::to_string(addr) + ": delay " +
                                 d.to_string() + ", reference " + want.to_string());
        }
      } else {
        one(rng, delay);
      }
      if (rng() % 5 == 0) {  // simulated time moves on: the calendar drops its past
        wait(period * double(rng() % 300) + sc_time::from_value(rng() % period.value()));
        ++waits;
      }
    }
  }
};

TEST(MultiBankSram, CalendarsMatchAReferenceOnRandomStreams) {
  std::vector<CalendarCase> cases;
  const unsigned geometries[][3] = {
      // banks, ports, bank width
      {64, 1, 4}, {33, 1, 4}, {17, 1, 8}, {9, 1, 16}, {5, 1, 4}, {3, 1, 3}, {2, 1, 8}, {1, 1, 4},
      {32, 1, 4}, {8, 1, 16}, {4, 2, 4}, {3, 3, 4}, {1, 2, 4}, {70, 1, 4}, {40, 2, 4}, {130, 1, 2},
  };
  unsigned seed = 1;
  for (const auto& g : geometries) {
    for (int variant = 0; variant < 2; ++variant) {
      MultiBankSram::Config c;
      c.banks = g[0];
      c.ports_per_bank = g[1];
      c.bank_width_bytes = g[2];
      c.size_bytes = uint64_t(c.banks) * c.bank_width_bytes * 64;
      c.interleave = variant == 1 && seed % 3 == 0 ? MultiBankSram::Config::Block : MultiBankSram::Config::Word;
      c.read_latency_cycles = variant == 0 ? 1 : 1 + seed % 4;
      c.write_latency_cycles = variant == 0 ? 1 + seed % 2 : (seed % 5 == 0 ? 70 : 2 + seed % 3);
      c.clock_period = ns(10);
      cases.push_back({c, seed++});
    }
  }
  std::vector<std::unique_ptr<RandomStream>> streams;
  for (size_t i = 0; i < cases.size(); ++i)
    streams.push_back(std::make_unique<RandomStream>(("stream" + std::to_string(i)).c_str(), cases[i]));
  sc_core::sc_start();
  uint64_t conflicted = 0, max_stall = 0, max_lead = 0, waits = 0;
  for (size_t i = 0; i < streams.size(); ++i) {
    const RandomStream& s = *streams[i];
    const MultiBankSram::Config& c = s.cs.cfg;
    SCOPED_TRACE("banks " + std::to_string(c.banks) + ", ports " + std::to_string(c.ports_per_bank) + ", width " +
                 std::to_string(c.bank_width_bytes) + ", latencies " + std::to_string(c.read_latency_cycles) + "/" +
                 std::to_string(c.write_latency_cycles) +
                 (c.interleave == MultiBankSram::Config::Block ? ", block" : ", word") + " interleave");
    EXPECT_GT(s.accesses, 1500u);
    for (const std::string& m : s.mismatches) ADD_FAILURE() << m;
    for (unsigned b = 0; b < c.banks; ++b) {
      EXPECT_EQ(s.sram.conflicts(b), s.conflicts[b]) << "bank " << b;
      EXPECT_EQ(s.sram.conflict_stall_cycles(b), s.stalls[b]) << "bank " << b;
    }
    conflicted += s.conflicted;
    max_stall = std::max(max_stall, s.max_stall);
    max_lead = std::max(max_lead, s.max_lead);
    waits += s.waits;
  }
  // The streams reach what they are meant to: conflicts, deep queues, far leads, time moving.
  EXPECT_GT(conflicted, 10000u);
  EXPECT_GT(max_stall, 200u);
  EXPECT_GT(max_lead, 60000u);
  EXPECT_GT(waits, 1000u);
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
