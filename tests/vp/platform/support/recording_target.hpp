#pragma once
// A plain memory target for bus tests that records what reaches it: the (local) address of
// every b_transport and debug access, and DMI requests. It grants DMI on a configurable
// window of its array and can invalidate a range on request.
#include <cstdint>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

namespace arborist::vp::test {

class RecordingTarget : public sc_core::sc_module {
 public:
  tlm_utils::simple_target_socket<RecordingTarget> socket;

  // An array of `size` bytes; DMI granted on [dmi_start, dmi_end] (local offsets) if
  // dmi_start <= dmi_end, else never. Accesses add `latency`.
  RecordingTarget(sc_core::sc_module_name name, uint64_t size, uint64_t dmi_start = 1, uint64_t dmi_end = 0,
                  sc_core::sc_time latency = sc_core::SC_ZERO_TIME);

  std::vector<uint8_t>& memory() { return mem_; }
  const std::vector<uint64_t>& addresses() const { return addresses_; }  // b_transport, in order
  const std::vector<uint64_t>& debug_addresses() const { return debug_addresses_; }
  const std::vector<uint64_t>& dmi_addresses() const { return dmi_addresses_; }
  // Calls invalidate_direct_mem_ptr(start, end) backwards (during simulation only).
  void invalidate(uint64_t start, uint64_t end) { socket->invalidate_direct_mem_ptr(start, end); }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& trans);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
  unsigned copy(tlm::tlm_generic_payload& trans);

  std::vector<uint8_t> mem_;
  uint64_t dmi_start_, dmi_end_;
  sc_core::sc_time latency_;
  std::vector<uint64_t> addresses_, debug_addresses_, dmi_addresses_;
};

}  // namespace arborist::vp::test
