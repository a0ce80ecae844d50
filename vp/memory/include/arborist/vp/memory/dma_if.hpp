#pragma once
// The DMA engine's interface: system RAM to an on-chip memory and back. Times are the
// caller's local time. The TLM model is Dma.
#include <cstdint>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"

namespace arborist::vp {

class DmaIf {
 public:
  virtual ~DmaIf() = default;
  // System RAM [src, src + bytes) -> dst at dst_addr. False on an error response (either side).
  virtual bool copy_in(uint64_t src, accel::MemPort& dst, uint64_t dst_addr, uint64_t bytes, sc_core::sc_time& t) = 0;
  // data -> system RAM at dst. False on an error response.
  virtual bool write_out(uint64_t dst, const void* data, uint64_t bytes, sc_core::sc_time& t) = 0;
};

}  // namespace arborist::vp
