#include "support/protocol_checker.hpp"

#include <cstdio>

namespace arborist::vp::test {

ProtocolChecker::ProtocolChecker(sc_core::sc_module_name name)
    : sc_module(name), target_socket("target_socket"), initiator_socket("initiator_socket") {
  target_socket.register_b_transport(this, &ProtocolChecker::b_transport);
  target_socket.register_transport_dbg(this, &ProtocolChecker::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &ProtocolChecker::get_direct_mem_ptr);
  initiator_socket.register_invalidate_direct_mem_ptr(this, &ProtocolChecker::invalidate_direct_mem_ptr);
}

std::string ProtocolChecker::report() const {
  std::string out;
  for (const std::string& v : violations_) out += v + "\n";
  return out;
}

void ProtocolChecker::violation(const tlm::tlm_generic_payload& trans, const std::string& what) {
  char where[64];
  std::snprintf(where, sizeof where, " (address 0x%llx, %u bytes)", static_cast<unsigned long long>(trans.get_address()),
                trans.get_data_length());
  violations_.push_back(std::string(name()) + ": " + what + where);
}

void ProtocolChecker::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  ++checked_;
  const tlm::tlm_command cmd = trans.get_command();
  unsigned char* const ptr = trans.get_data_ptr();
  const unsigned len = trans.get_data_length(), sw = trans.get_streaming_width();
  unsigned char* const be = trans.get_byte_enable_ptr();
  const unsigned be_len = trans.get_byte_enable_length();
  const sc_core::sc_time before = delay;

  if (trans.get_response_status() != tlm::TLM_INCOMPLETE_RESPONSE) violation(trans, "initiator did not set INCOMPLETE");
  if (cmd != tlm::TLM_IGNORE_COMMAND && !ptr) violation(trans, "no data pointer");
  if (len == 0) violation(trans, "data length 0");
  if (sw == 0) violation(trans, "streaming width 0");
  if (be && be_len == 0) violation(trans, "byte enable pointer with length 0");

  initiator_socket->b_transport(trans, delay);

  if (trans.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) violation(trans, "target left the response INCOMPLETE");
  if (delay < before) violation(trans, "target returned a delay below the one it got: " + delay.to_string());
  if (trans.get_command() != cmd || trans.get_data_ptr() != ptr || trans.get_data_length() != len ||
      trans.get_streaming_width() != sw || trans.get_byte_enable_ptr() != be || trans.get_byte_enable_length() != be_len) {
    violation(trans, "an attribute the target must not modify changed");
  }
}

unsigned ProtocolChecker::transport_dbg(tlm::tlm_generic_payload& trans) {
  ++checked_;
  const unsigned len = trans.get_data_length();
  const unsigned n = initiator_socket->transport_dbg(trans);
  if (n > len) violation(trans, "debug transport returned " + std::to_string(n) + " bytes for a request of " + std::to_string(len));
  return n;
}

bool ProtocolChecker::get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi) {
  ++checked_;
  const uint64_t addr = trans.get_address();
  const bool granted = initiator_socket->get_direct_mem_ptr(trans, dmi);
  if (dmi.get_start_address() > addr || dmi.get_end_address() < addr) {
    violation(trans, "DMI range does not contain the requested address");
  }
  if (granted) {
    if (!dmi.get_dmi_ptr()) violation(trans, "DMI granted without a pointer");
    const bool want_write = trans.get_command() == tlm::TLM_WRITE_COMMAND;
    if (want_write ? !dmi.is_write_allowed() : !dmi.is_read_allowed()) {
      violation(trans, "DMI granted without the access asked for");
    }
  }
  return granted;
}

void ProtocolChecker::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) {
  ++checked_;
  if (start > end) violations_.push_back(std::string(name()) + ": invalidate_direct_mem_ptr with start > end");
  target_socket->invalidate_direct_mem_ptr(start, end);
}

}  // namespace arborist::vp::test
