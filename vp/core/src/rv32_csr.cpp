// The control and status registers of the core (privileged spec 1.12, M and U modes, no PMP
// entries, no hardware performance counters beyond mcycle / minstret).
#include "arborist/vp/core/rv32_core.h"

namespace arborist::vp {
namespace {

constexpr uint32_t kMieMask = (1u << irq::msip) | (1u << irq::mtip) | (1u << irq::meip);
constexpr uint32_t kMstatusMask =
    mstatus_bits::mie | mstatus_bits::mpie | mstatus_bits::mpp | mstatus_bits::mprv | mstatus_bits::tw;
constexpr uint32_t kMcounterenMask = ~2u;  // CY, IR, HPM3..31; TM stays 0 (no time CSR)

bool in(uint16_t a, uint16_t lo, uint16_t hi) { return a >= lo && a <= hi; }

// CSRs that exist but are read-only zero with writes ignored (WARL with no legal value but 0).
bool warl_zero(uint16_t a) {
  return a == csr::mstatush || a == csr::menvcfg || a == csr::menvcfgh || a == csr::mcountinhibit ||
         in(a, csr::mhpmevent3, 0x33F) || in(a, csr::pmpcfg0, 0x3EF) || in(a, csr::mhpmcounter3, 0xB1F) ||
         in(a, csr::mhpmcounter3h, 0xB9F);
}

}  // namespace

bool Rv32Core::csr_accessible(uint16_t a, bool write) const {
  const unsigned lowest_priv = (a >> 8) & 3;
  if (lowest_priv > static_cast<unsigned>(priv_)) return false;
  if (write && ((a >> 10) & 3) == 3) return false;  // read-only by its number
  if (priv_ == Priv::User && (in(a, csr::cycle, 0xC1F) || in(a, csr::cycleh, 0xC9F)))
    return (mcounteren_ >> (a & 31)) & 1;
  return true;
}

bool Rv32Core::csr_read(uint16_t a, uint32_t& v) const {
  switch (a) {
    case csr::mstatus: v = mstatus_; return true;
    case csr::misa: v = rv32_misa; return true;
    case csr::mie: v = mie_; return true;
    case csr::mtvec: v = mtvec_; return true;
    case csr::mcounteren: v = mcounteren_; return true;
    case csr::mscratch: v = mscratch_; return true;
    case csr::mepc: v = mepc_; return true;
    case csr::mcause: v = mcause_; return true;
    case csr::mtval: v = mtval_; return true;
    case csr::mip: v = mip_; return true;
    case csr::mcycle:
    case csr::cycle: v = static_cast<uint32_t>(mcycle_); return true;
    case csr::mcycleh:
    case csr::cycleh: v = static_cast<uint32_t>(mcycle_ >> 32); return true;
    case csr::minstret:
    case csr::instret: v = static_cast<uint32_t>(minstret_); return true;
    case csr::minstreth:
    case csr::instreth: v = static_cast<uint32_t>(minstret_ >> 32); return true;
    case csr::mvendorid:
    case csr::marchid:
    case csr::mimpid:
    case csr::mhartid:
    case csr::mconfigptr: v = 0; return true;
    default: break;
  }
  if (warl_zero(a) || in(a, csr::hpmcounter3, 0xC1F) || in(a, csr::hpmcounter3h, 0xC9F)) {
    v = 0;
    return true;
  }
  return false;  // unknown, including time / timeh (the CLINT provides mtime in memory)
}

bool Rv32Core::csr_write(uint16_t a, uint32_t v, bool by_insn, uint32_t step_cycles) {
  // A write by an instruction to a counter is what the next instruction reads: that
  // instruction's own increment (1 retired, step_cycles) is taken off in advance.
  const uint64_t instret_bias = by_insn ? 1 : 0;
  const uint64_t cycle_bias = by_insn ? step_cycles : 0;
  switch (a) {
    case csr::mstatus: {
      uint32_t s = v & kMstatusMask;
      if ((s & mstatus_bits::mpp) != mstatus_bits::mpp) s &= ~mstatus_bits::mpp;  // MPP WARL {U, M}
      mstatus_ = s;
      return true;
    }
    case csr::misa: return true;  // WARL, fixed
    case csr::mie:
      mie_ = v & kMieMask;
      pending_ = mip_ & mie_;
      return true;
    case csr::mtvec: mtvec_ = (v & ~3u) | ((v & 3) == 1 ? 1 : 0); return true;  // modes 2, 3 reserved
    case csr::mcounteren: mcounteren_ = v & kMcounterenMask; return true;
    case csr::mscratch: mscratch_ = v; return true;
    case csr::mepc: mepc_ = v & ~1u; return true;
    case csr::mcause: mcause_ = v; return true;
    case csr::mtval: mtval_ = v; return true;
    case csr::mip: return true;  // MSIP / MTIP / MEIP follow the inputs
    case csr::mcycle: mcycle_ = ((mcycle_ & 0xFFFFFFFF00000000ull) | v) - cycle_bias; return true;
    case csr::mcycleh: mcycle_ = ((uint64_t{v} << 32) | (mcycle_ & 0xFFFFFFFFull)) - cycle_bias; return true;
    case csr::minstret:
    case csr::minstreth: {
      const uint64_t before = minstret_;
      minstret_ = a == csr::minstret ? (minstret_ & 0xFFFFFFFF00000000ull) | v
                                     : (uint64_t{v} << 32) | (minstret_ & 0xFFFFFFFFull);
      minstret_ -= instret_bias;
      instret_written_ += minstret_ - before;  // retired() = minstret - what writes added
      return true;
    }
    default: break;
  }
  return warl_zero(a);
}

bool Rv32Core::read_csr(uint16_t a, uint32_t& v) const { return csr_read(a, v); }

bool Rv32Core::write_csr(uint16_t a, uint32_t v) {
  if (((a >> 10) & 3) == 3) return false;
  uint32_t old;
  if (!csr_read(a, old)) return false;
  return csr_write(a, v, false, 0);
}

}  // namespace arborist::vp
