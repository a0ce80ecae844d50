#pragma once
// Checks and reports shared by the small memory-mapped devices (CLINT, UART): the parts of a
// register access that do not depend on the device's register layout.
#include <cstdio>

#include <systemc>
#include <tlm>

namespace arborist::vp {

// The generic checks after the device's own command/length/address checks: every byte
// enabled, and a data pointer for a real command. Returns `status` when it is already an error.
inline tlm::tlm_response_status check_device_access(const tlm::tlm_generic_payload& trans, unsigned len,
                                                    tlm::tlm_response_status status) {
  const unsigned char* be = trans.get_byte_enable_ptr();
  const unsigned be_len = trans.get_byte_enable_length();
  if (status == tlm::TLM_OK_RESPONSE && be)
    for (unsigned i = 0; i < len; ++i)
      if (be_len == 0 || be[i % be_len] != TLM_BYTE_ENABLED) status = tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  if (status == tlm::TLM_OK_RESPONSE && trans.get_command() != tlm::TLM_IGNORE_COMMAND && !trans.get_data_ptr())
    status = tlm::TLM_GENERIC_ERROR_RESPONSE;
  return status;
}

// The initiator sees the error response; one warning per device tells the user.
inline void warn_bad_access_once(bool& warned, const char* msg_type, const char* device,
                                 const tlm::tlm_generic_payload& trans) {
  if (warned) return;
  warned = true;
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s: bad access of %u bytes at offset 0x%llx: %s (further ones not reported)", device,
                trans.get_data_length(), static_cast<unsigned long long>(trans.get_address()),
                trans.get_response_string().c_str());
  SC_REPORT_WARNING(msg_type, buf);
}

}  // namespace arborist::vp
