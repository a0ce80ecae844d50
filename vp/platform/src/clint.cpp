#include "arborist/vp/platform/device_access.hpp"
#include "arborist/vp/platform/clint.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace arborist::vp {

using sc_core::sc_time;

namespace {

sc_time timebase(double hz, const char* name) {
  if (!(hz > 0) || !std::isfinite(hz)) {
    throw std::invalid_argument(std::string(name) + ": timebase_hz (" + std::to_string(hz) + ") is not a positive frequency");
  }
  const sc_time period(1.0 / hz, sc_core::SC_SEC);
  if (period == sc_core::SC_ZERO_TIME) {
    throw std::invalid_argument(std::string(name) + ": timebase_hz (" + std::to_string(hz) +
                                ") gives a period below the time resolution " +
                                sc_core::sc_get_time_resolution().to_string());
  }
  return period;
}

bool is_word(uint64_t offset) {
  return offset == Clint::kMsip || offset == Clint::kMtimecmp || offset == Clint::kMtimecmp + 4 ||
         offset == Clint::kMtime || offset == Clint::kMtime + 4;
}

}  // namespace

Clint::Clint(sc_core::sc_module_name name, double timebase_hz)
    : sc_module(name), socket("socket"), period_(timebase(timebase_hz, this->name())) {
  socket.register_b_transport(this, &Clint::b_transport);
  socket.register_transport_dbg(this, &Clint::transport_dbg);
  socket.register_get_direct_mem_ptr(this, &Clint::get_direct_mem_ptr);
}

uint64_t Clint::mtime(const sc_time& t) const { return t.value() / period_.value() + mtime_offset_; }

bool Clint::mtip_at(const sc_time& t) const { return mtime(t) >= mtimecmp_; }

sc_time Clint::next_mtip_time() const {
  const sc_time now = sc_core::sc_time_stamp();
  const uint64_t value = mtime(now);
  if (value >= mtimecmp_) return sc_core::SC_ZERO_TIME;
  // mtime counts up from `value` and reaches mtimecmp before it could wrap.
  const uint64_t ticks_now = now.value() / period_.value();
  uint64_t ticks = 0, at = 0;
  if (__builtin_add_overflow(ticks_now, mtimecmp_ - value, &ticks) ||
      __builtin_mul_overflow(ticks, period_.value(), &at)) {
    return sc_core::sc_max_time();
  }
  return sc_time::from_value(at);
}

uint64_t Clint::read_register(uint64_t word, const sc_time& t) const {
  switch (word) {
    case kMsip: return msip_ ? 1 : 0;
    case kMtimecmp: return uint32_t(mtimecmp_);
    case kMtimecmp + 4: return uint32_t(mtimecmp_ >> 32);
    case kMtime: return uint32_t(mtime(t));
    case kMtime + 4: return uint32_t(mtime(t) >> 32);
    default: return 0;
  }
}

void Clint::write_register(uint64_t word, uint32_t value, const sc_time& t) {
  const uint64_t lo_mask = 0xFFFFFFFFull, hi_mask = ~lo_mask;
  switch (word) {
    case kMsip: msip_ = value & 1; break;  // the other bits are hardwired to 0
    case kMtimecmp: mtimecmp_ = (mtimecmp_ & hi_mask) | value; break;
    case kMtimecmp + 4: mtimecmp_ = (mtimecmp_ & lo_mask) | (uint64_t(value) << 32); break;
    case kMtime:
    case kMtime + 4: {
      const uint64_t now = mtime(t);
      const uint64_t next = word == kMtime ? (now & hi_mask) | value : (now & lo_mask) | (uint64_t(value) << 32);
      mtime_offset_ += next - now;  // mod 2^64
      break;
    }
    default: break;
  }
}

bool Clint::access(tlm::tlm_generic_payload& trans, const sc_time& t) {
  const tlm::tlm_command cmd = trans.get_command();
  const uint64_t addr = trans.get_address();
  const unsigned len = trans.get_data_length();
  unsigned char* const ptr = trans.get_data_ptr();

  tlm::tlm_response_status status = tlm::TLM_OK_RESPONSE;
  if (cmd != tlm::TLM_READ_COMMAND && cmd != tlm::TLM_WRITE_COMMAND && cmd != tlm::TLM_IGNORE_COMMAND) {
    status = tlm::TLM_COMMAND_ERROR_RESPONSE;
  } else if ((len != 4 && len != 8) || trans.get_streaming_width() < len) {
    status = tlm::TLM_BURST_ERROR_RESPONSE;
  } else if (!is_word(addr) || (len == 8 && addr != kMtimecmp && addr != kMtime)) {
    status = tlm::TLM_ADDRESS_ERROR_RESPONSE;
  }
  status = check_device_access(trans, len, status);
  trans.set_response_status(status);
  if (status != tlm::TLM_OK_RESPONSE) {
    warn_bad_access_once(warned_, kMsgType, name(), trans);
    return false;
  }
  if (cmd == tlm::TLM_IGNORE_COMMAND) return false;
  // Little-endian words, as the RISC-V hart sees them.
  for (unsigned w = 0; w < len / 4; ++w) {
    unsigned char* bytes = ptr + 4 * w;
    if (cmd == tlm::TLM_READ_COMMAND) {
      const uint32_t v = uint32_t(read_register(addr + 4 * w, t));
      for (unsigned i = 0; i < 4; ++i) bytes[i] = uint8_t(v >> (8 * i));
    } else {
      uint32_t v = 0;
      for (unsigned i = 0; i < 4; ++i) v |= uint32_t(bytes[i]) << (8 * i);
      write_register(addr + 4 * w, v, t);
    }
  }
  return cmd == tlm::TLM_WRITE_COMMAND;
}

void Clint::b_transport(tlm::tlm_generic_payload& trans, sc_time& delay) {
  if (access(trans, sc_core::sc_time_stamp() + delay)) changed_.notify(delay);
}

unsigned Clint::transport_dbg(tlm::tlm_generic_payload& trans) {
  // A debugger sees (and may set) the registers as at the current simulated time.
  if (access(trans, sc_core::sc_time_stamp())) changed_.notify(sc_core::SC_ZERO_TIME);
  const bool moved = trans.is_response_ok() && trans.get_command() != tlm::TLM_IGNORE_COMMAND;
  return moved ? trans.get_data_length() : 0;
}

bool Clint::get_direct_mem_ptr(tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
  // Registers with side effects: never DMI, anywhere in the block.
  dmi.set_start_address(0);
  dmi.set_end_address(kSize - 1);
  dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
  return false;
}

}  // namespace arborist::vp
