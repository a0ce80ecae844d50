#include "support/recording_target.hpp"

#include <algorithm>
#include <cstring>

namespace arborist::vp::test {

RecordingTarget::RecordingTarget(sc_core::sc_module_name name, uint64_t size, uint64_t dmi_start, uint64_t dmi_end,
                                 sc_core::sc_time latency)
    : sc_module(name), socket("socket"), mem_(size, 0), dmi_start_(dmi_start), dmi_end_(dmi_end), latency_(latency) {
  socket.register_b_transport(this, &RecordingTarget::b_transport);
  socket.register_transport_dbg(this, &RecordingTarget::transport_dbg);
  socket.register_get_direct_mem_ptr(this, &RecordingTarget::get_direct_mem_ptr);
}

unsigned RecordingTarget::copy(tlm::tlm_generic_payload& trans) {
  const uint64_t addr = trans.get_address();
  if (addr >= mem_.size()) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  const unsigned n = unsigned(std::min<uint64_t>(trans.get_data_length(), mem_.size() - addr));
  if (trans.is_read()) std::memcpy(trans.get_data_ptr(), mem_.data() + addr, n);
  else if (trans.is_write()) std::memcpy(mem_.data() + addr, trans.get_data_ptr(), n);
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
  return n;
}

void RecordingTarget::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  addresses_.push_back(trans.get_address());
  if (trans.get_address() + trans.get_data_length() > mem_.size()) {
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  copy(trans);
  delay += latency_;
}

unsigned RecordingTarget::transport_dbg(tlm::tlm_generic_payload& trans) {
  debug_addresses_.push_back(trans.get_address());
  return copy(trans);
}

bool RecordingTarget::get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi) {
  const uint64_t addr = trans.get_address();
  dmi_addresses_.push_back(addr);
  if (dmi_start_ <= dmi_end_ && addr >= dmi_start_ && addr <= dmi_end_) {
    dmi.set_dmi_ptr(mem_.data() + dmi_start_);
    dmi.set_start_address(dmi_start_);
    dmi.set_end_address(dmi_end_);
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_READ_WRITE);
    dmi.set_read_latency(latency_);
    dmi.set_write_latency(latency_);
    return true;
  }
  dmi.set_start_address(addr);
  dmi.set_end_address(addr);
  dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
  return false;
}

}  // namespace arborist::vp::test
