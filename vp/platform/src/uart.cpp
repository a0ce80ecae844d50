#include "arborist/vp/platform/device_access.hpp"
#include "arborist/vp/platform/uart.hpp"

#include <cstdio>
#include <stdexcept>

namespace arborist::vp {

namespace {

uint32_t register_value(uint64_t word) {
  switch (word) {
    case Uart::kStatus: return 1;            // always ready to transmit
    case Uart::kRxData: return 0xFFFFFFFFu;  // bit 31 set: the receive FIFO is empty
    default: return 0;                       // TXDATA: never full
  }
}

}  // namespace

Uart::Uart(sc_core::sc_module_name name, std::ostream& out) : sc_module(name), socket("socket"), out_(&out) {
  register_callbacks();
}

Uart::Uart(sc_core::sc_module_name name, const std::string& path)
    : sc_module(name), socket("socket"), file_(std::make_unique<std::ofstream>(path, std::ios::binary)) {
  if (!*file_) throw std::invalid_argument(std::string(this->name()) + ": cannot open the output file '" + path + "'");
  out_ = file_.get();
  register_callbacks();
}

Uart::~Uart() { flush(); }

void Uart::register_callbacks() {
  socket.register_b_transport(this, &Uart::b_transport);
  socket.register_transport_dbg(this, &Uart::transport_dbg);
  socket.register_get_direct_mem_ptr(this, &Uart::get_direct_mem_ptr);
}

void Uart::flush() { out_->flush(); }

void Uart::end_of_simulation() { flush(); }

void Uart::access(tlm::tlm_generic_payload& trans, bool send) {
  const tlm::tlm_command cmd = trans.get_command();
  const uint64_t addr = trans.get_address();
  const unsigned len = trans.get_data_length();
  unsigned char* const ptr = trans.get_data_ptr();

  tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  if (cmd != tlm::TLM_READ_COMMAND && cmd != tlm::TLM_WRITE_COMMAND && cmd != tlm::TLM_IGNORE_COMMAND) {
    status = tlm::TLM_COMMAND_ERROR_RESPONSE;
  } else if ((len != 1 && len != 2 && len != 4) || trans.get_streaming_width() < len) {
    status = tlm::TLM_BURST_ERROR_RESPONSE;
  } else if (addr >= kSize || addr % len != 0) {
    status = tlm::TLM_ADDRESS_ERROR_RESPONSE;
  }
  status = check_device_access(trans, len, status);
  trans.set_response_status(status);
  if (status != tlm::TLM_OK_RESPONSE) {
    warn_bad_access_once(warned_, kMsgType, name(), trans);
    return;
  }
  const uint64_t word = addr & ~uint64_t(3), byte = addr & 3;
  if (cmd == tlm::TLM_READ_COMMAND) {
    const uint32_t v = register_value(word);
    for (unsigned i = 0; i < len; ++i) ptr[i] = uint8_t(v >> (8 * (byte + i)));
  } else if (cmd == tlm::TLM_WRITE_COMMAND && word == kTxData && byte == 0 && send) {
    const char c = char(ptr[0]);
    transmitted_.push_back(c);
    out_->put(c);
    out_->flush();  // a console byte is rare and precious: never leave one in a buffer
  }
}

void Uart::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time&) { access(trans, true); }

unsigned Uart::transport_dbg(tlm::tlm_generic_payload& trans) {
  // A debugger reads the registers; its writes send nothing (debug accesses have no effect).
  access(trans, false);
  return trans.is_response_ok() && trans.get_command() != tlm::TLM_IGNORE_COMMAND ? trans.get_data_length() : 0;
}

bool Uart::get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  dmi.set_start_address(0);
  dmi.set_end_address(kSize - 1);
  dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
  return false;
}

}  // namespace arborist::vp
