#pragma once
// A many-initiator front of one single-initiator path: the accelerator's masters towards the
// system bus (DMA, point spill, heap spill) each bind their own initiator socket to `socket`;
// every transaction is passed to `target` unchanged, so what is behind it (the router, then
// system RAM) sees the one merged request stream. (A MultiBankSram needs no front: any number
// of initiators bind to its socket.)
#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>

namespace arborist::vp {

class MemoryFront : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<MemoryFront> socket;  // the blocks
  tlm_utils::simple_initiator_socket<MemoryFront> target;          // the memory (a MultiBankSram)

  explicit MemoryFront(sc_core::sc_module_name name);

 private:
  void b_transport(int id, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(int id, tlm::tlm_generic_payload& trans);
};

}  // namespace arborist::vp
