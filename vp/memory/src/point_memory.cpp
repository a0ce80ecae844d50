#include "arborist/vp/memory/point_memory.hpp"

#include <algorithm>
#include <string>

namespace arborist::vp {

PointMemory::PointMemory(sc_core::sc_module_name name, uint64_t capacity_bytes, unsigned record_row_bytes)
    : sc_module(name), socket("socket"), sram("sram"), spill("spill"), capacity_(capacity_bytes), row_(record_row_bytes) {
  socket.bind(*this);
}

void PointMemory::end_of_elaboration() { sram_direct_ = MultiBankSram::behind(sram.get_interface()); }

void PointMemory::set_dims(unsigned dims) {
  const uint64_t bytes = uint64_t(dims) * 4;
  if (dims == 0 || (row_ != 0 && bytes > row_)) {
    SC_REPORT_ERROR("arborist/vp/memory/point_mem", (std::string(name()) + ": a record of " + std::to_string(dims) +
                                                 " floats does not fit a " + std::to_string(row_) + "-byte row")
                                                    .c_str());
    return;
  }
  record_ = unsigned(bytes);
}

tlm::tlm_response_status PointMemory::on_chip(tlm::tlm_command cmd, uint64_t addr, unsigned char* ptr, uint32_t len,
                                              sc_core::sc_time& delay, bool debug, unsigned* dbg_bytes) {
  if (row_ == 0) return part(true, cmd, addr, ptr, len, delay, debug, dbg_bytes);
  // One SRAM access per record the range covers, all issued at the caller's time.
  const sc_core::sc_time issue = delay;
  sc_core::sc_time done = delay;
  uint64_t a = addr;
  const uint64_t end = addr + len;
  while (a < end) {
    const uint64_t r = a / record_, off = a % record_;
    const uint32_t n = uint32_t(std::min<uint64_t>(record_ - off, end - a));
    sc_core::sc_time t = issue;
    const tlm::tlm_response_status st = part(true, cmd, r * row_ + off, ptr + (a - addr), n, t, debug, dbg_bytes);
    if (st != tlm::TLM_OK_RESPONSE) return st;
    done = std::max(done, t);
    a += n;
  }
  delay = done;
  return tlm::TLM_OK_RESPONSE;
}

tlm::tlm_response_status PointMemory::part(bool on_chip, tlm::tlm_command cmd, uint64_t addr, unsigned char* ptr,
                                           uint32_t len, sc_core::sc_time& delay, bool debug, unsigned* dbg_bytes) {
  if (on_chip && !debug && sram_direct_ && (cmd == tlm::TLM_READ_COMMAND || cmd == tlm::TLM_WRITE_COMMAND))
    return sram_direct_->access(cmd == tlm::TLM_READ_COMMAND, addr, ptr, len, delay);  // without the payload
  // One reused payload per side: a payload's construction allocates its extension array.
  tlm::tlm_generic_payload& p = on_chip ? sram_pl_ : spill_pl_;
  p.set_command(cmd);
  p.set_byte_enable_ptr(nullptr);
  p.set_dmi_allowed(false);
  p.set_data_ptr(ptr);
  p.set_data_length(len);
  p.set_streaming_width(len);
  p.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  if (on_chip) {
    p.set_address(addr);
  } else {
    const uint64_t off = addr - capacity_;
    if (off >= spill_bytes_ || len > spill_bytes_ - off) return tlm::TLM_ADDRESS_ERROR_RESPONSE;
    p.set_address(spill_base_ + off);
    if (!debug) ++spilled_;
  }
  auto& s = on_chip ? sram : spill;
  if (debug) {
    *dbg_bytes += s->transport_dbg(p);
    return tlm::TLM_OK_RESPONSE;
  }
  s->b_transport(p, delay);
  return p.get_response_status();
}

tlm::tlm_response_status PointMemory::transfer(tlm::tlm_command cmd, uint64_t addr, unsigned char* ptr, uint32_t len,
                                               sc_core::sc_time& delay, bool debug, unsigned* dbg_bytes) {
  const uint64_t split = addr >= capacity_ ? 0 : std::min<uint64_t>(len, capacity_ - addr);
  tlm::tlm_response_status st = tlm::TLM_OK_RESPONSE;
  sc_core::sc_time t0 = delay, t1 = delay;
  if (split > 0) st = on_chip(cmd, addr, ptr, uint32_t(split), t0, debug, dbg_bytes);
  if ((st == tlm::TLM_OK_RESPONSE || debug) && split < len)
    st = part(false, cmd, addr + split, ptr + split, uint32_t(len - split), t1, debug, dbg_bytes);
  delay = std::max(t0, t1);
  return st;
}

tlm::tlm_response_status PointMemory::access(bool is_read, uint64_t addr, uint8_t* data, uint64_t len,
                                             sc_core::sc_time& delay) {
  if (len == 0 || len > UINT32_MAX) return tlm::TLM_BURST_ERROR_RESPONSE;
  return transfer(is_read ? tlm::TLM_READ_COMMAND : tlm::TLM_WRITE_COMMAND, addr, data, uint32_t(len), delay, false,
                  nullptr);
}

void PointMemory::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  const uint32_t len = trans.get_data_length();
  if (trans.get_byte_enable_ptr() || trans.get_streaming_width() != len || len == 0) {
    trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  trans.set_response_status(
      transfer(trans.get_command(), trans.get_address(), trans.get_data_ptr(), len, delay, false, nullptr));
}

tlm::tlm_sync_enum PointMemory::nb_transport_fw(tlm::tlm_generic_payload& trans, tlm::tlm_phase& phase,
                                                sc_core::sc_time& delay) {
  // Loosely timed only: a BEGIN_REQ completes at once, timed as b_transport times it.
  if (phase != tlm::BEGIN_REQ) {
    trans.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    return tlm::TLM_COMPLETED;
  }
  b_transport(trans, delay);
  phase = tlm::BEGIN_RESP;
  return tlm::TLM_COMPLETED;
}

unsigned PointMemory::transport_dbg(tlm::tlm_generic_payload& trans) {
  unsigned n = 0;
  sc_core::sc_time t;
  transfer(trans.get_command(), trans.get_address(), trans.get_data_ptr(), trans.get_data_length(), t, true, &n);
  return n;
}

}  // namespace arborist::vp
