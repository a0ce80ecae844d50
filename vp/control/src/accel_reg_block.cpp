#include "arborist/vp/control/accel_reg_block.hpp"

#include <cstring>
#include <sstream>

namespace arborist::vp {

namespace {
constexpr const char* kMsg = "arborist/vp/control/regs";
using regmap::Access;
using regmap::kRegisters;
}  // namespace

AccelRegBlock::AccelRegBlock(sc_core::sc_module_name name, sc_core::sc_time access_latency)
    : sc_module(name), socket("socket"), irq("irq"), latency_(access_latency) {
  socket.register_b_transport(this, &AccelRegBlock::b_transport);
  socket.register_transport_dbg(this, &AccelRegBlock::transport_dbg);
  socket.register_get_direct_mem_ptr(this, &AccelRegBlock::get_direct_mem_ptr);
  by_word_.assign(regmap::ARBORIST_ACCEL_SIZE / 4, -1);
  for (size_t i = 0; i < regmap::kNumRegisters; ++i) {
    values_.push_back(kRegisters[i].reset);
    by_word_[kRegisters[i].offset / 4] = static_cast<int>(i);
  }
}

int AccelRegBlock::index_of(uint64_t offset) const {
  if (offset % 4 != 0 || offset / 4 >= by_word_.size()) return -1;
  return by_word_[offset / 4];
}

uint32_t AccelRegBlock::value(regmap::Reg r) const { return values_[index_of(regmap::offset_of(r))]; }

void AccelRegBlock::set_hw(regmap::Reg r, uint32_t v) {
  values_[index_of(regmap::offset_of(r))] = v;
  update_irq();
}

bool AccelRegBlock::irq_level() const {
  return (value(regmap::Reg::IRQ_STATUS) & value(regmap::Reg::IRQ_ENABLE)) != 0;
}

void AccelRegBlock::update_irq() {
  const bool level = irq_level();
  if (irq.get_interface() && irq.read() != level) irq.write(level);
}

// 32-bit, aligned accesses to listed registers only; anything else is an error response that
// names the offset (never an assert), so a firmware bug shows as a bus fault.
void AccelRegBlock::b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) {
  ++accesses_;
  if (sync_when_ && sync_when_()) {
    const sc_core::sc_process_handle self = sc_core::sc_get_current_process_handle();
    if (self.valid() && self.proc_kind() == sc_core::SC_THREAD_PROC_) {
      ++syncs_;
      sc_core::wait(delay);
      sc_core::wait(sc_core::SC_ZERO_TIME);  // what the accelerator did at this very time, first
      delay = sc_core::SC_ZERO_TIME;
    }
  }
  delay += latency_;
  const uint64_t off = trans.get_address();
  const int idx = index_of(off);
  if (trans.get_data_length() != 4 || trans.get_streaming_width() != 4 || trans.get_byte_enable_ptr()) {
    ++errors_;
    trans.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    SC_REPORT_WARNING(kMsg, ("only single 32-bit accesses are supported, offset 0x" +
                             [&] { std::ostringstream s; s << std::hex << off; return s.str(); }())
                                .c_str());
    return;
  }
  if (idx < 0) {
    ++errors_;
    trans.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    std::ostringstream s;
    s << "no register at offset 0x" << std::hex << off;
    SC_REPORT_WARNING(kMsg, s.str().c_str());
    return;
  }
  const Access access = kRegisters[idx].access;
  uint32_t data = 0;
  if (trans.is_read()) {
    data = regmap::readable(access) ? values_[idx] : 0u;
    std::memcpy(trans.get_data_ptr(), &data, 4);
  } else if (trans.is_write()) {
    std::memcpy(&data, trans.get_data_ptr(), 4);
    switch (access) {
      case Access::RW:
        if (accept_ && !accept_(static_cast<regmap::Reg>(kRegisters[idx].offset))) break;
        values_[idx] = data;
        if (write_) write_(static_cast<regmap::Reg>(kRegisters[idx].offset), data);
        break;
      case Access::W1C: values_[idx] &= ~data; break;
      case Access::W1S:
      case Access::WO:
        if (command_ && data) command_(static_cast<regmap::Reg>(kRegisters[idx].offset), data, delay);
        break;
      case Access::RO: break;  // read-only: the write is ignored, as the map documents
    }
    update_irq();
  } else {
    trans.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
    return;
  }
  trans.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned AccelRegBlock::transport_dbg(tlm::tlm_generic_payload& trans) {
  const uint64_t off = trans.get_address();
  const unsigned n = trans.get_data_length();
  for (unsigned k = 0; k < n; ++k) {
    const int idx = index_of((off + k) & ~3ULL);
    if (idx < 0) return k;
    uint8_t* word = reinterpret_cast<uint8_t*>(&values_[idx]);
    if (trans.is_read()) trans.get_data_ptr()[k] = word[(off + k) & 3];
    else word[(off + k) & 3] = trans.get_data_ptr()[k];
  }
  return n;
}

}  // namespace arborist::vp
