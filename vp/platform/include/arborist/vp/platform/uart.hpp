#pragma once
// A transmit-only UART for the firmware's console.
//   0x0 TXDATA  write: bits 7:0 are sent; read: 0 (never full)
//   0x4 STATUS  read: bit 0 = transmitter ready, always 1
//   0x8 RXDATA  read: 0xFFFFFFFF (no input)
// Writes to STATUS and RXDATA are ignored. 8-, 16- and 32-bit naturally aligned accesses
// inside one register; a byte is sent when a write covers bit 0 of TXDATA.
// Other offsets answer TLM_ADDRESS_ERROR_RESPONSE, other sizes or a streaming width below the
// data length TLM_BURST_ERROR_RESPONSE, disabled byte enables TLM_BYTE_ENABLE_ERROR_RESPONSE.
// No DMI, no added delay.
//
// Every byte is flushed to the output as it is sent, so nothing is lost however the
// simulation ends (sc_stop, an error report that aborts, an exception); end_of_simulation
// and the destructor flush as well.
#include <cstdint>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

namespace arborist::vp {

class Uart : public sc_core::sc_module {
 public:
  static constexpr uint64_t kTxData = 0x0;
  static constexpr uint64_t kStatus = 0x4;
  static constexpr uint64_t kRxData = 0x8;
  static constexpr uint64_t kSize = 0xC;  // bytes of registers; map at least this much
  static constexpr const char* kMsgType = "arborist/vp/platform/uart";

  tlm_utils::simple_target_socket<Uart> socket;

  // Sends to `out`, which must outlive the UART.
  explicit Uart(sc_core::sc_module_name name, std::ostream& out = std::cout);
  // Sends to the file at `path` (created or truncated); throws std::invalid_argument if it
  // cannot be opened.
  Uart(sc_core::sc_module_name name, const std::string& path);
  ~Uart() override;

  const std::string& transmitted() const { return transmitted_; }  // every byte sent so far
  void flush();

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& trans);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
  void end_of_simulation() override;
  // Decodes and performs one access; sets the response status. `send`: a TXDATA write outputs.
  void access(tlm::tlm_generic_payload& trans, bool send);
  void register_callbacks();

  std::unique_ptr<std::ofstream> file_;
  std::ostream* out_;
  std::string transmitted_;
  bool warned_ = false;
};

}  // namespace arborist::vp
