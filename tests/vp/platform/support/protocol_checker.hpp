#pragma once
// A small base-protocol checker for loosely-timed traffic, placed between an initiator and a
// target: it forwards everything unchanged and records rule violations (not asserting):
//  - b_transport: the initiator sets TLM_INCOMPLETE_RESPONSE, a data pointer, a non-zero data
//    length and streaming width, byte enables with a non-zero length; the target sets a
//    response status, returns a delay no smaller than the one it got, and leaves command,
//    data pointer, data length, streaming width and byte enables untouched;
//  - transport_dbg returns at most the data length;
//  - get_direct_mem_ptr: the answered range contains the requested address, a grant has a
//    pointer and the access asked for;
//  - invalidate_direct_mem_ptr: start <= end.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

namespace arborist::vp::test {

class ProtocolChecker : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<ProtocolChecker> target_socket;        // from the initiator
  tlm_utils::simple_initiator_socket<ProtocolChecker> initiator_socket;  // to the target

  explicit ProtocolChecker(sc_core::sc_module_name name);

  const std::vector<std::string>& violations() const { return violations_; }
  std::string report() const;
  uint64_t checked() const { return checked_; }  // calls seen, all interfaces

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& trans);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
  void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);
  void violation(const tlm::tlm_generic_payload& trans, const std::string& what);

  std::vector<std::string> violations_;
  uint64_t checked_ = 0;
};

}  // namespace arborist::vp::test
