#pragma once
// A many-initiator front of one target (a MultiBankSram takes a single initiator): the blocks
// that share a memory (the KD tree and index memories, the state table, map memory) or the
// accelerator's path to the system bus each bind their own initiator socket to `socket`;
// every transaction is passed to `target` unchanged, so the memory behind it sees the one
// merged request stream and charges its bank conflicts.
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
