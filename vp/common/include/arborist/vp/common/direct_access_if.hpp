#pragma once
// A memory that a block's MemPort may call without a payload: the timed path of b_transport
// for a plain read or write (no byte enables, streaming width = length). It gives the data,
// time, counters and response that b_transport gives the same access, so the choice of path
// never shows. MemPort finds it behind its socket; a target without it (a router, the system
// bus) gets the payload.
#include <cstdint>

#include <systemc>
#include <tlm>

namespace arborist::vp {

class DirectAccessIf {
 public:
  // `len` bytes at `addr` into (read) or from (write) `data`, issued at local time `delay`;
  // on return `delay` is when the access completed.
  virtual tlm::tlm_response_status access(bool is_read, uint64_t addr, uint8_t* data, uint64_t len,
                                          sc_core::sc_time& delay) = 0;

 protected:
  ~DirectAccessIf() = default;
};

}  // namespace arborist::vp
