// The transmit UART: bytes written to TXDATA reach the output stream (or file) at once and
// are kept for transmitted(); STATUS and RXDATA read as documented; bad accesses answer
// error responses.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include "arborist/vp/platform/uart.hpp"
#include "support/bench.hpp"

namespace {

using arborist::vp::Uart;
using namespace arborist::vp::test;

std::vector<Transfer> send(const std::string& text) {
  std::vector<Transfer> out;
  for (const char c : text) out.push_back(Transfer::write_u(Uart::kTxData, 4, uint8_t(c)));
  return out;
}

std::string file_contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(Uart, WritesToTxdataReachTheOutput) {
  std::ostringstream out;
  Uart uart("uart", out);
  std::vector<Transfer> script = send("Hi!\n");
  script.push_back(Transfer::write(Uart::kTxData, {'x'}).named("a byte store"));
  script.push_back(Transfer::write_u(Uart::kTxData, 4, 0x4241'0079).named("only bits 7:0 are sent"));
  script.push_back(Transfer::write(Uart::kTxData + 1, {'z'}).named("a byte store above bit 7 sends nothing"));
  script.push_back(Transfer::write_u(Uart::kTxData, 2, 0x00'0A).named("a halfword store"));
  CheckedInitiator cpu("cpu", script, uart.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(out.str(), "Hi!\nxy\n");
  EXPECT_EQ(uart.transmitted(), "Hi!\nxy\n");
}

TEST(Uart, StatusAndReceiveRegisters) {
  std::ostringstream out;
  Uart uart("uart", out);
  CheckedInitiator cpu("cpu", {
      Transfer::read_u(Uart::kStatus, 4, 1).named("transmitter ready"),
      Transfer::read_u(Uart::kStatus, 1, 1),
      Transfer::read_u(Uart::kRxData, 4, 0xFFFFFFFF).named("no input"),
      Transfer::read_u(Uart::kRxData + 3, 1, 0xFF),
      Transfer::read_u(Uart::kRxData + 2, 2, 0xFFFF),
      Transfer::read_u(Uart::kTxData, 4, 0).named("never full"),
      Transfer::write_u(Uart::kStatus, 4, 0).named("read-only: ignored"),
      Transfer::write_u(Uart::kRxData, 4, 'r').named("read-only: ignored"),
      Transfer::read_u(Uart::kStatus, 4, 1),
      Transfer::debug_read(Uart::kStatus, 4).expect_debug(4).expect_bytes(le_bytes(1, 4)),
      Transfer::debug_write(Uart::kTxData, {'d'}).expect_debug(1).named("debug writes send nothing"),
  }, uart.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(uart.transmitted(), "");
}

TEST(Uart, BadAccessesAnswerErrorResponses) {
  std::ostringstream out;
  Uart uart("uart", out);
  CheckedInitiator cpu("cpu", {
      Transfer::read(Uart::kSize, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("past the registers"),
      Transfer::read(Uart::kStatus + 2, 4).expect(tlm::TLM_ADDRESS_ERROR_RESPONSE).named("misaligned"),
      Transfer::read(Uart::kStatus, 8).expect(tlm::TLM_BURST_ERROR_RESPONSE),
      Transfer::read(Uart::kStatus, 3).expect(tlm::TLM_BURST_ERROR_RESPONSE),
      Transfer::write(Uart::kTxData, {'a', 'b', 'c', 'd'}).with_streaming_width(1).expect(tlm::TLM_BURST_ERROR_RESPONSE),
      Transfer::write(Uart::kTxData, {'e', 0, 0, 0}).with_byte_enable({0x00, 0xFF, 0xFF, 0xFF})
          .expect(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE),
      Transfer::dmi(Uart::kTxData).expect_dmi(false),
  }, uart.socket);
  sc_core::sc_start();
  expect_clean(cpu);
  EXPECT_EQ(uart.transmitted(), "");
  EXPECT_EQ(cpu[6].dmi.get_end_address(), Uart::kSize - 1);
}

TEST(Uart, FileOutputIsOnDiskAsSoonAsItIsSent) {
  const std::string path = ::testing::TempDir() + "uart_test_" + std::to_string(::getpid()) + ".txt";
  std::string mid_run, at_end;
  {
    Uart uart("uart", path);
    std::vector<Transfer> script = send("boot");
    script.push_back(Transfer::invoke([&] { mid_run = file_contents(path); }));
    for (Transfer& t : send(" ok")) script.push_back(t);
    CheckedInitiator cpu("cpu", script, uart.socket);
    sc_core::sc_start();
    expect_clean(cpu);
    at_end = file_contents(path);  // the UART still exists: nothing waits for its destructor
    sc_core::sc_stop();
  }
  EXPECT_EQ(mid_run, "boot");
  EXPECT_EQ(at_end, "boot ok");
  EXPECT_EQ(file_contents(path), "boot ok");
  std::remove(path.c_str());
}

TEST(Uart, UnwritableFileIsRefused) {
  try {
    Uart uart("uart", std::string("/nonexistent-dir/console.txt"));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("uart: cannot open the output file '/nonexistent-dir/console.txt'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace

int sc_main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
