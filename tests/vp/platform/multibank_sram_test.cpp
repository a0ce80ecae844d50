// The multi-bank SRAM model: bank-conflict timing from the request stream, ports, per-bank
// counters, interleaving, error responses, byte enables, streaming, debug transport and DMI.
// Each TEST runs in its own process (gtest_discover_tests), so each builds its own bench.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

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

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
