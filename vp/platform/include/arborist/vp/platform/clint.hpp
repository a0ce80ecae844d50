#pragma once
// A SiFive-CLINT-compatible core-local interruptor for one hart: msip at 0x0, mtimecmp at
// 0x4000 and mtime at 0xBFF8 (both 64-bit, little-endian), in a 64 KiB window.
//
// mtime is not a ticking process: it is computed from simulated time, at the initiator's
// local time (sc_time_stamp() + delay) of each access, so a read gives the same value
// whatever the quantum. mtime(t) = floor(t / timebase_period) + offset, where a write to
// mtime sets the offset. The core runner asks mtip_at() / next_mtip_time() / msip() directly
// instead of watching a signal.
//
// Accesses: 32-bit to any of the five 32-bit words, 64-bit to mtimecmp or mtime. Other sizes
// and a streaming width below the data length answer TLM_BURST_ERROR_RESPONSE; other or
// misaligned offsets TLM_ADDRESS_ERROR_RESPONSE; disabled byte enables
// TLM_BYTE_ENABLE_ERROR_RESPONSE. No DMI. The block adds no delay of its own.
//
// mtimecmp resets to all ones (no timer interrupt until the firmware programs it); msip to 0.
#include <cstdint>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

namespace arborist::vp {

class Clint : public sc_core::sc_module {
 public:
  static constexpr uint64_t kMsip = 0x0;
  static constexpr uint64_t kMtimecmp = 0x4000;
  static constexpr uint64_t kMtime = 0xBFF8;
  static constexpr uint64_t kSize = 0x10000;  // bytes of address space to map
  static constexpr const char* kMsgType = "arborist/vp/platform/clint";

  tlm_utils::simple_target_socket<Clint> socket;

  // The timebase period is 1 / timebase_hz rounded to the SystemC time resolution (10 MHz:
  // 100 ns). Throws std::invalid_argument if timebase_hz is not positive or the period
  // rounds to zero.
  explicit Clint(sc_core::sc_module_name name, double timebase_hz = 10e6);

  const sc_core::sc_time& timebase_period() const { return period_; }
  uint64_t mtime(const sc_core::sc_time& t) const;  // the value a read at time t would give
  uint64_t mtimecmp() const { return mtimecmp_; }
  bool msip() const { return msip_; }
  // mtime(t) >= mtimecmp.
  bool mtip_at(const sc_core::sc_time& t) const;
  // The earliest time at which mtip becomes true with the present registers: SC_ZERO_TIME if
  // it is true at sc_time_stamp() already, sc_max_time() if it never becomes true (or only
  // beyond the largest representable time).
  sc_core::sc_time next_mtip_time() const;
  // Notified (at the writer's local time) on every write to msip, mtimecmp or mtime, so that
  // a sleeping core can recompute next_mtip_time().
  const sc_core::sc_event& changed_event() const { return changed_; }

 private:
  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay);
  unsigned transport_dbg(tlm::tlm_generic_payload& trans);
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi);
  // Decodes and performs one access at time t; sets the response status. True if it wrote.
  bool access(tlm::tlm_generic_payload& trans, const sc_core::sc_time& t);
  uint64_t read_register(uint64_t word_offset, const sc_core::sc_time& t) const;  // 32-bit word
  void write_register(uint64_t word_offset, uint32_t value, const sc_core::sc_time& t);

  sc_core::sc_time period_;
  uint64_t mtime_offset_ = 0;  // mtime = ticks since time 0 + offset (mod 2^64)
  uint64_t mtimecmp_ = ~uint64_t(0);
  bool msip_ = false;
  sc_core::sc_event changed_;
  bool warned_ = false;
};

}  // namespace arborist::vp
