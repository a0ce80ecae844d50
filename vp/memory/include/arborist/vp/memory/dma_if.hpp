#pragma once
// The DMA engine's interface: system RAM to an on-chip memory and back. Times are the
// caller's local time. The TLM model is Dma.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"

namespace arborist::vp {

// One transfer descriptor: copy_in (system RAM [src, src + bytes) -> dst at dst_addr) or
// write_out (data -> system RAM at dst_addr).
struct DmaRequest {
  enum class Kind { CopyIn, WriteOut };
  Kind kind = Kind::CopyIn;
  uint64_t src = 0;               // CopyIn: the system RAM address
  accel::MemPort* dst = nullptr;  // CopyIn: the on-chip memory's port
  uint64_t dst_addr = 0;          // CopyIn: the on-chip address; WriteOut: the system RAM address
  const void* data = nullptr;     // WriteOut: the bytes
  uint64_t bytes = 0;
  sc_core::sc_time issue;
};
struct DmaResponse {
  bool ok = true;  // false: an error response (either side)
  sc_core::sc_time done;
};

class DmaIf {
 public:
  virtual ~DmaIf() = default;
  // System RAM [src, src + bytes) -> dst at dst_addr. False on an error response (either side).
  virtual bool copy_in(uint64_t src, accel::MemPort& dst, uint64_t dst_addr, uint64_t bytes, sc_core::sc_time& t) = 0;
  // data -> system RAM at dst. False on an error response.
  virtual bool write_out(uint64_t dst, const void* data, uint64_t bytes, sc_core::sc_time& t) = 0;
  // Independent transfers with their issue times, out[i] answering in[i], in index order: the
  // same as copy_in or write_out per request in that order (a failed one does not stop the rest).
  virtual void transfer_batch(const std::vector<DmaRequest>& in, std::vector<DmaResponse>& out) = 0;
  // One descriptor by copy_in or write_out, from its issue time.
  DmaResponse transfer(const DmaRequest& q) {
    DmaResponse r{true, q.issue};
    r.ok = q.kind == DmaRequest::Kind::CopyIn ? copy_in(q.src, *q.dst, q.dst_addr, q.bytes, r.done)
                                              : write_out(q.dst_addr, q.data, q.bytes, r.done);
    return r;
  }
};

}  // namespace arborist::vp
