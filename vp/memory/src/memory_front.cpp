#include "arborist/vp/memory/memory_front.hpp"

namespace arborist::vp {

MemoryFront::MemoryFront(sc_core::sc_module_name name) : sc_module(name), socket("socket"), target("target") {
  socket.register_b_transport(this, &MemoryFront::b_transport);
  socket.register_transport_dbg(this, &MemoryFront::transport_dbg);
}

void MemoryFront::b_transport(int, tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  target->b_transport(trans, delay);
}

unsigned MemoryFront::transport_dbg(int, tlm::tlm_generic_payload& trans) { return target->transport_dbg(trans); }

}  // namespace arborist::vp
