#pragma once
// A block's initiator socket to one memory, with a reused payload: the one way the
// accelerator's blocks read and write their memories (loosely-timed b_transport with the
// block's local time as the annotated delay). An error response is returned, never thrown:
// the block turns it into its error code. A plain read or write to a target that offers a
// DirectAccessIf (the project's memories) skips the payload; the target answers it as it
// answers the payload.
#include <cstdint>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "arborist/vp/common/direct_access_if.hpp"

namespace arborist::vp::accel {

class MemPort {
 public:
  explicit MemPort(const char* name) : socket(name) {}

  // Issues a read or write of `bytes` at `address`, at local time `t` (offset from
  // sc_time_stamp()); on return `t` is when the access completed. A byte-enable mask (TLM's
  // convention, repeated every `enable_bytes`) writes only the enabled bytes in one access.
  tlm::tlm_response_status access(tlm::tlm_command cmd, uint64_t address, void* data, uint32_t bytes, sc_core::sc_time& t,
                                  const unsigned char* enables = nullptr, uint32_t enable_bytes = 0) {
    ++transactions_;
    if (!enables && (cmd == tlm::TLM_READ_COMMAND || cmd == tlm::TLM_WRITE_COMMAND) && direct_target())
      return direct_->access(cmd == tlm::TLM_READ_COMMAND, address, static_cast<uint8_t*>(data), bytes, t);
    pl_.set_command(cmd);
    pl_.set_address(address);
    pl_.set_data_ptr(static_cast<unsigned char*>(data));
    pl_.set_data_length(bytes);
    pl_.set_streaming_width(bytes);
    pl_.set_byte_enable_ptr(const_cast<unsigned char*>(enables));
    pl_.set_byte_enable_length(enables ? enable_bytes : 0);
    pl_.set_dmi_allowed(false);
    pl_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    socket->b_transport(pl_, t);
    return pl_.get_response_status();
  }
  tlm::tlm_response_status read(uint64_t address, void* data, uint32_t bytes, sc_core::sc_time& t) {
    return access(tlm::TLM_READ_COMMAND, address, data, bytes, t);
  }
  tlm::tlm_response_status write(uint64_t address, const void* data, uint32_t bytes, sc_core::sc_time& t) {
    return access(tlm::TLM_WRITE_COMMAND, address, const_cast<void*>(data), bytes, t);
  }
  tlm::tlm_response_status write_enabled(uint64_t address, const void* data, uint32_t bytes, const unsigned char* enables,
                                         uint32_t enable_bytes, sc_core::sc_time& t) {
    return access(tlm::TLM_WRITE_COMMAND, address, const_cast<void*>(data), bytes, t, enables, enable_bytes);
  }
  // Debug access (no time, no counters): test benches and result readers.
  unsigned debug(tlm::tlm_command cmd, uint64_t address, void* data, uint32_t bytes) {
    tlm::tlm_generic_payload p;
    p.set_command(cmd);
    p.set_address(address);
    p.set_data_ptr(static_cast<unsigned char*>(data));
    p.set_data_length(bytes);
    p.set_streaming_width(bytes);
    return socket->transport_dbg(p);
  }
  uint64_t transactions() const { return transactions_; }

  tlm_utils::simple_initiator_socket<MemPort> socket;

 private:
  // The bound target's DirectAccessIf, looked up at the first access (after elaboration, when
  // the binding is final).
  bool direct_target() {
    if (!resolved_) {
      resolved_ = true;
      direct_ = dynamic_cast<DirectAccessIf*>(socket.get_interface());
    }
    return direct_ != nullptr;
  }

  tlm::tlm_generic_payload pl_;
  uint64_t transactions_ = 0;
  DirectAccessIf* direct_ = nullptr;
  bool resolved_ = false;
};

}  // namespace arborist::vp::accel
