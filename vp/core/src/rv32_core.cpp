// The executor: fetch (DMI window or BusPort), decode (through the decoded-instruction cache),
// execute, trap. CSRs are in rv32_csr.cpp, semihosting in rv32_semihost.cpp.
#include "arborist/vp/core/rv32_core.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "rv32_decode.h"

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "the DMI path of the RV32 core assumes a little-endian host"
#endif

namespace arborist::vp {

using detail::Op;

namespace {

constexpr unsigned kDecodeCacheBits = 13;  // 8192 entries: 16 KiB of code without conflicts
constexpr uint32_t kDecodeMask = (1u << kDecodeCacheBits) - 1;
static_assert(static_cast<unsigned>(Op::Count) <= 64, "op_cycles_ is sized for 64 opcodes");

inline uint32_t ld32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline uint32_t ld16(const uint8_t* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

std::string hex(uint32_t v, int digits = 8) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%0*" PRIx32, digits, v);
  return buf;
}

const char* cause_name(uint32_t mcause) {
  switch (mcause) {
    case cause::instruction_misaligned: return "instruction address misaligned";
    case cause::instruction_access_fault: return "instruction access fault";
    case cause::illegal_instruction: return "illegal instruction";
    case cause::breakpoint: return "breakpoint";
    case cause::load_misaligned: return "load address misaligned";
    case cause::load_access_fault: return "load access fault";
    case cause::store_misaligned: return "store address misaligned";
    case cause::store_access_fault: return "store access fault";
    case cause::ecall_from_u: return "ecall from U-mode";
    case cause::ecall_from_m: return "ecall from M-mode";
    default: return "exception";
  }
}

}  // namespace

Rv32Core::Rv32Core(BusPort& bus, CycleTable table)
    : bus_(bus), table_(table), decode_cache_(new detail::DecodeEntry[size_t{1} << kDecodeCacheBits]) {
  rebuild_op_cycles();
  reset(0);
}

Rv32Core::~Rv32Core() = default;

void Rv32Core::reset(uint32_t pc) {
  std::memset(regs_, 0, sizeof regs_);
  pc_ = pc & ~1u;
  priv_ = Priv::Machine;
  wfi_ = false;
  mstatus_ = mie_ = mip_ = mtvec_ = mepc_ = mcause_ = mtval_ = mscratch_ = mcounteren_ = pending_ = 0;
  mcycle_ = minstret_ = instret_written_ = 0;
  semihost_features_pos_ = 0;
}

void Rv32Core::set_cycle_table(const CycleTable& table) {
  table_ = table;
  rebuild_op_cycles();
}

void Rv32Core::rebuild_op_cycles() {
  using detail::CycleClass;
  for (unsigned i = 0; i < kMaxOps; ++i) {
    uint32_t c = 0;
    if (i < static_cast<unsigned>(Op::Count)) {
      switch (detail::cycle_class(static_cast<Op>(i))) {
        case CycleClass::None: c = 0; break;
        case CycleClass::Alu: c = table_.alu; break;
        case CycleClass::Branch: c = table_.branch_not_taken; break;  // taken: see the branch cases
        case CycleClass::Jump: c = table_.jump; break;
        case CycleClass::Load: c = table_.load; break;
        case CycleClass::Store: c = table_.store; break;
        case CycleClass::Mul: c = table_.mul; break;
        case CycleClass::Div: c = table_.div; break;
        case CycleClass::Csr: c = table_.csr; break;
        case CycleClass::System: c = table_.system; break;
        case CycleClass::Fence: c = table_.fence; break;
        case CycleClass::Wfi: c = table_.wfi; break;
      }
    }
    op_cycles_[i] = c;
  }
  taken_extra_ = table_.branch_taken - table_.branch_not_taken;
}

void Rv32Core::set_irq(unsigned mip_bit, bool level) {
  if (mip_bit != irq::msip && mip_bit != irq::mtip && mip_bit != irq::meip) return;
  const uint32_t m = 1u << mip_bit;
  mip_ = level ? (mip_ | m) : (mip_ & ~m);
  pending_ = mip_ & mie_;
}

bool Rv32Core::interrupt_pending() const { return pending_ != 0; }

void Rv32Core::set_tohost(uint32_t addr) { tohost_ = addr; }
void Rv32Core::clear_tohost() { tohost_ = uint64_t{1} << 32; }
void Rv32Core::set_semihosting(SemihostIo* io) { semihost_ = io; }
void Rv32Core::set_debug_break(bool on) { debug_break_ = on; }
void Rv32Core::set_fault_on_unhandled_trap(bool on) { fault_on_unhandled_ = on; }

void Rv32Core::set_dmi(uint8_t* base, uint32_t start, uint32_t size, uint32_t read_wait, uint32_t write_wait,
                       bool writable, uint32_t row_bytes) {
  if (!base || size == 0) {
    clear_dmi();
    return;
  }
  // Keep the window inside the 32-bit address space.
  const uint64_t end = uint64_t{start} + size;
  if (end > (uint64_t{1} << 32)) size = static_cast<uint32_t>((uint64_t{1} << 32) - start);
  dmi_base_ = base;
  dmi_start_ = start;
  dmi_size_ = size;
  dmi_write_size_ = writable ? size : 0;
  dmi_fetch_span_ = size >= 4 ? size - 3 : 0;  // offsets where a 4-byte fetch fits
  dmi_read_wait_ = read_wait;
  dmi_write_wait_ = write_wait;
  const bool rows = row_bytes >= 4 && (row_bytes & (row_bytes - 1)) == 0;
  dmi_row_mask_ = rows ? row_bytes - 1 : 0;
  dmi_straddle_from_ = rows ? row_bytes - 3 : ~0u;
}

void Rv32Core::clear_dmi() {
  dmi_base_ = nullptr;
  dmi_start_ = dmi_size_ = dmi_write_size_ = dmi_fetch_span_ = dmi_read_wait_ = dmi_write_wait_ = 0;
  dmi_row_mask_ = 0;
  dmi_straddle_from_ = ~0u;
}

// ---- memory ------------------------------------------------------------------------------

// After a failed 4-byte fetch: only a halfword may be mapped here (the last one of a memory),
// or the instruction may straddle two targets. Reads it as halfwords.
__attribute__((noinline)) bool Rv32Core::fetch_halfwords(uint32_t pc, uint32_t& raw, uint32_t& wait) {
  uint32_t lo = 0, w = 0;
  const bool lo_ok = bus_.read(pc, 2, lo, w);
  wait += w;
  if (!lo_ok) return false;
  lo &= 0xFFFF;
  if ((lo & 3) != 3) {
    raw = lo;
    return true;
  }
  uint32_t hi = 0;
  w = 0;
  const bool hi_ok = bus_.read(pc + 2, 2, hi, w);
  wait += w;
  if (!hi_ok) return false;
  raw = lo | (hi << 16);
  return true;
}

inline bool Rv32Core::load(uint32_t addr, unsigned size, uint32_t& v, uint32_t& cycles) {
  const uint32_t off = addr - dmi_start_;
  if (off < dmi_size_ && dmi_size_ - off >= size) {
    const uint8_t* p = dmi_base_ + off;
    v = size == 4 ? ld32(p) : size == 2 ? ld16(p) : p[0];
    cycles += dmi_read_wait_;
    return true;
  }
  uint32_t w = 0, value = 0;
  const bool ok = bus_.read(addr, size, value, w);
  cycles += w;
  v = value;
  return ok;
}

inline bool Rv32Core::store(uint32_t addr, unsigned size, uint32_t v, uint32_t& cycles) {
  const uint32_t off = addr - dmi_start_;
  if (off < dmi_write_size_ && dmi_write_size_ - off >= size) {
    std::memcpy(dmi_base_ + off, &v, size);
    cycles += dmi_write_wait_;
    return true;
  }
  uint32_t w = 0;
  const bool ok = bus_.write(addr, size, v, w);
  cycles += w;
  return ok;
}

// Semihosting's addresses (pc - 4 at a 2-aligned ebreak, a parameter block in a1) need not be
// aligned: such an access goes byte by byte, so the BusPort still sees only aligned accesses.
bool Rv32Core::peek(uint32_t addr, unsigned size, uint32_t& v) {
  uint32_t ignored = 0;
  if (addr % size == 0) return load(addr, size, v, ignored);
  v = 0;
  for (unsigned i = 0; i < size; ++i) {
    uint32_t b = 0;
    if (!load(addr + i, 1, b, ignored)) return false;
    v |= b << (8 * i);
  }
  return true;
}

bool Rv32Core::poke(uint32_t addr, unsigned size, uint32_t v) {
  uint32_t ignored = 0;
  if (addr % size == 0) return store(addr, size, v, ignored);
  for (unsigned i = 0; i < size; ++i)
    if (!store(addr + i, 1, (v >> (8 * i)) & 0xffu, ignored)) return false;
  return true;
}

bool Rv32Core::next_data_access(uint32_t insn, DataAccess& a) const {
  // As execute(): asleep, or a pending enabled interrupt is taken instead of the instruction.
  if (wfi_ && pending_ == 0) return false;
  if (pending_ != 0 && (priv_ != Priv::Machine || (mstatus_ & mstatus_bits::mie))) return false;
  const detail::Decoded d = detail::decode((insn & 3) == 3 ? insn : (insn & 0xFFFF));
  switch (d.op) {
    case Op::Lb: case Op::Lbu: a = {false, 0, 1}; break;
    case Op::Lh: case Op::Lhu: a = {false, 0, 2}; break;
    case Op::Lw: a = {false, 0, 4}; break;
    case Op::Sb: a = {true, 0, 1}; break;
    case Op::Sh: a = {true, 0, 2}; break;
    case Op::Sw: a = {true, 0, 4}; break;
    default: return false;
  }
  a.addr = regs_[d.rs1] + static_cast<uint32_t>(d.imm);
  return (a.addr & (a.size - 1)) == 0;  // a misaligned access traps before it is made
}

// ---- traps -------------------------------------------------------------------------------

void Rv32Core::trap_enter(uint32_t mcause, uint32_t mtval) {
  using namespace mstatus_bits;
  mepc_ = pc_ & ~1u;
  mcause_ = mcause;
  mtval_ = mtval;
  uint32_t s = mstatus_ & ~(mie | mpie | mpp);
  if (mstatus_ & mie) s |= mpie;
  s |= static_cast<uint32_t>(priv_) << mpp_shift;
  mstatus_ = s;
  priv_ = Priv::Machine;
  wfi_ = false;
  const uint32_t base = mtvec_ & ~3u;
  if ((mtvec_ & 1) && (mcause & cause::interrupt_bit))
    pc_ = base + 4 * (mcause & ~cause::interrupt_bit);
  else
    pc_ = base;
}

uint32_t Rv32Core::take_interrupt() {
  const uint32_t pending = pending_;
  // Priority MEI > MSI > MTI.
  const uint32_t code = (pending & (1u << irq::meip))   ? cause::machine_external_interrupt
                        : (pending & (1u << irq::msip)) ? cause::machine_software_interrupt
                                                        : cause::machine_timer_interrupt;
  trap_enter(cause::interrupt_bit | code, 0);
  mcycle_ += table_.trap_entry;
  elapsed_ += table_.trap_entry;
  return table_.trap_entry;
}

__attribute__((noinline, cold)) uint32_t Rv32Core::exception(StepResult& r, uint32_t mcause, uint32_t mtval,
                                                             uint32_t insn, unsigned insn_len, uint32_t cycles) {
  if (fault_on_unhandled_) {
    const uint32_t base = mtvec_ & ~3u;
    const bool no_handler = base == 0;
    const bool vector_unfetchable = mcause == cause::instruction_access_fault && pc_ == base;
    if (no_handler || vector_unfetchable) {
      const std::string insn_text = hex(insn, insn_len == 2 ? 4 : 8);
      const std::string tvec = mtvec_ == 0 ? std::string("mtvec = 0") : "mtvec = " + hex(mtvec_);
      std::string m;
      if (vector_unfetchable && !no_handler) {
        m = "instruction access fault at pc " + hex(pc_) + ", the trap vector (" + tvec +
            "): the trap handler cannot be fetched";
      } else {
        switch (mcause) {
          case cause::illegal_instruction:
            m = "illegal instruction " + insn_text + " at pc " + hex(pc_);
            break;
          case cause::instruction_access_fault:
          case cause::instruction_misaligned:
            m = std::string(cause_name(mcause)) + " at pc " + hex(pc_);
            break;
          case cause::load_misaligned:
          case cause::load_access_fault:
          case cause::store_misaligned:
          case cause::store_access_fault:
            m = std::string(cause_name(mcause)) + " at address " + hex(mtval) + " by instruction " + insn_text +
                " at pc " + hex(pc_);
            break;
          default:
            m = std::string(cause_name(mcause)) + ": instruction " + insn_text + " at pc " + hex(pc_);
            break;
        }
        m += " (no trap handler: " + tvec + ")";
      }
      r.status = StepStatus::Fault;
      r.message = std::move(m);
      mcycle_ += cycles;
      elapsed_ += cycles;
      return cycles;
    }
  }
  trap_enter(mcause, mtval);
  cycles += table_.trap_entry;
  mcycle_ += cycles;
  elapsed_ += cycles;
  return cycles;
}

inline uint32_t Rv32Core::retire(uint32_t next_pc, uint32_t cycles) {
  regs_[0] = 0;
  pc_ = next_pc;
  ++minstret_;
  mcycle_ += cycles;
  elapsed_ += cycles;
  return cycles;
}

__attribute__((noinline, cold)) uint32_t Rv32Core::tohost_exit(StepResult& r, uint32_t value, uint32_t next_pc,
                                                               uint32_t cycles) {
  retire(next_pc, cycles);
  if (value & 1) {
    r.status = StepStatus::Exit;
    r.exit_code = static_cast<int>(value >> 1);
  } else {
    r.status = StepStatus::Fault;
    r.message = "tohost write " + hex(value) + " at pc " + hex(next_pc) +
                ": an HTIF syscall request, which this core does not serve";
  }
  return cycles;
}

// ---- the step ----------------------------------------------------------------------------

__attribute__((always_inline)) inline uint32_t Rv32Core::execute_one(StepResult& r) {
  const uint32_t pc = pc_;
  uint32_t raw;
  uint32_t cycles = 0;
  const uint32_t off = pc - dmi_start_;
  if (off < dmi_fetch_span_) {
    raw = ld32(dmi_base_ + off);
    cycles = (pc & dmi_row_mask_) >= dmi_straddle_from_ ? 2 * dmi_read_wait_ : dmi_read_wait_;
    dmi_fetch_wait_ = cycles;
  } else {
    dmi_fetch_wait_ = 0;
    // Temporaries whose addresses go to the bus, so that raw and cycles stay in registers.
    uint32_t word = 0, wait = 0;
    const bool ok = bus_.fetch(pc, word, wait) || fetch_halfwords(pc, word, wait);
    cycles = wait;
    if (!ok) return exception(r, cause::instruction_access_fault, pc, 0, 4, cycles);
    raw = word;
  }
  const uint32_t key = (raw & 3) == 3 ? raw : (raw & 0xFFFF);
  detail::DecodeEntry& d = decode_cache_[(pc >> 1) & kDecodeMask];
  if (__builtin_expect(d.key != key, 0)) {
    const detail::Decoded n = detail::decode(key);
    d.key = key;
    d.op = n.op;
    d.rd = n.rd;
    d.rs1 = n.rs1;
    d.rs2 = n.rs2;
    d.imm = n.imm;
    d.len = n.len;
  }
  const unsigned len = d.len;
  uint32_t* const x = regs_;
  const uint32_t a = x[d.rs1];
  const uint32_t b = x[d.rs2];
  const uint32_t imm = static_cast<uint32_t>(d.imm);
  uint32_t next = pc + len;
  cycles += op_cycles_[static_cast<unsigned>(d.op)];

  switch (d.op) {
    case Op::Lui: x[d.rd] = imm; break;
    case Op::Auipc: x[d.rd] = pc + imm; break;
    case Op::Jal:
      x[d.rd] = next;
      next = pc + imm;
      break;
    case Op::Jalr:
      x[d.rd] = next;
      next = (a + imm) & ~1u;
      break;

#define ARBORIST_BRANCH(OP, COND) \
  case Op::OP:                    \
    if (COND) {                   \
      next = pc + imm;            \
      cycles += taken_extra_;     \
    }                             \
    break;
      ARBORIST_BRANCH(Beq, a == b)
      ARBORIST_BRANCH(Bne, a != b)
      ARBORIST_BRANCH(Blt, static_cast<int32_t>(a) < static_cast<int32_t>(b))
      ARBORIST_BRANCH(Bge, static_cast<int32_t>(a) >= static_cast<int32_t>(b))
      ARBORIST_BRANCH(Bltu, a < b)
      ARBORIST_BRANCH(Bgeu, a >= b)
#undef ARBORIST_BRANCH

#define ARBORIST_LOAD(OP, SIZE, EXTEND)                                                   \
  case Op::OP: {                                                                          \
    const uint32_t addr = a + imm;                                                        \
    if (addr & ((SIZE)-1)) return exception(r, cause::load_misaligned, addr, key, len, cycles); \
    uint32_t v;                                                                           \
    if (!load(addr, SIZE, v, cycles)) return exception(r, cause::load_access_fault, addr, key, len, cycles); \
    x[d.rd] = EXTEND;                                                                     \
    break;                                                                                \
  }
      ARBORIST_LOAD(Lb, 1, static_cast<uint32_t>(static_cast<int32_t>(static_cast<int8_t>(v & 0xFF))))
      ARBORIST_LOAD(Lh, 2, static_cast<uint32_t>(static_cast<int32_t>(static_cast<int16_t>(v & 0xFFFF))))
      ARBORIST_LOAD(Lw, 4, v)
      ARBORIST_LOAD(Lbu, 1, v & 0xFF)
      ARBORIST_LOAD(Lhu, 2, v & 0xFFFF)
#undef ARBORIST_LOAD

// A store to tohost ends the run even when tohost is not mapped.
#define ARBORIST_STORE(OP, SIZE, VALUE)                                                   \
  case Op::OP: {                                                                          \
    const uint32_t addr = a + imm;                                                        \
    if (addr & ((SIZE)-1)) return exception(r, cause::store_misaligned, addr, key, len, cycles); \
    const uint32_t v = VALUE;                                                             \
    const bool ok = store(addr, SIZE, v, cycles);                                         \
    if (__builtin_expect(addr == tohost_, 0) && v != 0) return tohost_exit(r, v, next, cycles); \
    if (!ok) return exception(r, cause::store_access_fault, addr, key, len, cycles);    \
    break;                                                                                \
  }
      ARBORIST_STORE(Sb, 1, b & 0xFF)
      ARBORIST_STORE(Sh, 2, b & 0xFFFF)
      ARBORIST_STORE(Sw, 4, b)
#undef ARBORIST_STORE

    case Op::Addi: x[d.rd] = a + imm; break;
    case Op::Slti: x[d.rd] = static_cast<int32_t>(a) < d.imm; break;
    case Op::Sltiu: x[d.rd] = a < imm; break;
    case Op::Xori: x[d.rd] = a ^ imm; break;
    case Op::Ori: x[d.rd] = a | imm; break;
    case Op::Andi: x[d.rd] = a & imm; break;
    case Op::Slli: x[d.rd] = a << imm; break;
    case Op::Srli: x[d.rd] = a >> imm; break;
    case Op::Srai: x[d.rd] = static_cast<uint32_t>(static_cast<int32_t>(a) >> imm); break;
    case Op::Add: x[d.rd] = a + b; break;
    case Op::Sub: x[d.rd] = a - b; break;
    case Op::Sll: x[d.rd] = a << (b & 31); break;
    case Op::Slt: x[d.rd] = static_cast<int32_t>(a) < static_cast<int32_t>(b); break;
    case Op::Sltu: x[d.rd] = a < b; break;
    case Op::Xor: x[d.rd] = a ^ b; break;
    case Op::Srl: x[d.rd] = a >> (b & 31); break;
    case Op::Sra: x[d.rd] = static_cast<uint32_t>(static_cast<int32_t>(a) >> (b & 31)); break;
    case Op::Or: x[d.rd] = a | b; break;
    case Op::And: x[d.rd] = a & b; break;

    case Op::Mul: x[d.rd] = a * b; break;
    case Op::Mulh:
      x[d.rd] = static_cast<uint32_t>(static_cast<uint64_t>(int64_t{static_cast<int32_t>(a)} *
                                                            int64_t{static_cast<int32_t>(b)}) >> 32);
      break;
    case Op::Mulhsu:
      x[d.rd] = static_cast<uint32_t>(static_cast<uint64_t>(int64_t{static_cast<int32_t>(a)} * int64_t{b}) >> 32);
      break;
    case Op::Mulhu: x[d.rd] = static_cast<uint32_t>((uint64_t{a} * b) >> 32); break;
    case Op::Div:
      if (b == 0)
        x[d.rd] = UINT32_MAX;
      else if (a == 0x80000000u && b == UINT32_MAX)
        x[d.rd] = a;
      else
        x[d.rd] = static_cast<uint32_t>(static_cast<int32_t>(a) / static_cast<int32_t>(b));
      break;
    case Op::Divu: x[d.rd] = b == 0 ? UINT32_MAX : a / b; break;
    case Op::Rem:
      if (b == 0)
        x[d.rd] = a;
      else if (a == 0x80000000u && b == UINT32_MAX)
        x[d.rd] = 0;
      else
        x[d.rd] = static_cast<uint32_t>(static_cast<int32_t>(a) % static_cast<int32_t>(b));
      break;
    case Op::Remu: x[d.rd] = b == 0 ? a : a % b; break;

    case Op::Fence:   // one hart, no caches: ordering is implicit
    case Op::FenceI:  // the decode cache is checked against the fetched bits on every fetch
      break;

    case Op::Ecall:
      return exception(r, priv_ == Priv::User ? cause::ecall_from_u : cause::ecall_from_m, 0, key, len, cycles);
    case Op::Ebreak:
      if (len == 4 && semihost_ && semihosting_call(r)) break;  // r.status may now be Exit
      if (debug_break_) {
        r.status = StepStatus::DebugBreak;
        return 0;
      }
      return exception(r, cause::breakpoint, pc, key, len, cycles);
    case Op::Mret: {
      using namespace mstatus_bits;
      if (priv_ != Priv::Machine) {
        return exception(r, cause::illegal_instruction, key, key, len, cycles);
      }
      const uint32_t s = mstatus_;
      priv_ = ((s & mpp) >> mpp_shift) == 3 ? Priv::Machine : Priv::User;
      uint32_t ns = (s & ~(mie | mpp)) | mpie;  // MIE = MPIE, MPIE = 1, MPP = U
      if (s & mpie) ns |= mie;
      if (priv_ != Priv::Machine) ns &= ~mprv;
      mstatus_ = ns;
      next = mepc_;
      break;
    }
    case Op::Wfi:
      if (priv_ == Priv::User && (mstatus_ & mstatus_bits::tw)) {
        return exception(r, cause::illegal_instruction, key, key, len, cycles);
      }
      if (pending_ == 0) {
        wfi_ = true;
        r.status = StepStatus::Wfi;
      }
      break;

    case Op::Csrrw:
    case Op::Csrrs:
    case Op::Csrrc:
    case Op::Csrrwi:
    case Op::Csrrsi:
    case Op::Csrrci: {
      const uint16_t csr = static_cast<uint16_t>(imm & 0xFFF);
      const bool imm_form = d.op == Op::Csrrwi || d.op == Op::Csrrsi || d.op == Op::Csrrci;
      const bool is_rw = d.op == Op::Csrrw || d.op == Op::Csrrwi;
      const uint32_t src = imm_form ? d.rs1 : a;
      const bool write = is_rw || d.rs1 != 0;  // csrrs/csrrc with rs1 = x0 (uimm = 0) do not write
      uint32_t old = 0;
      if (!csr_accessible(csr, write) || !csr_read(csr, old)) {
        return exception(r, cause::illegal_instruction, key, key, len, cycles);
      }
      if (write) {
        const bool set = d.op == Op::Csrrs || d.op == Op::Csrrsi;
        csr_write(csr, is_rw ? src : set ? (old | src) : (old & ~src), true, cycles);
      }
      x[d.rd] = old;
      break;
    }

    case Op::Illegal:
    case Op::Count:
      return exception(r, cause::illegal_instruction, key, key, len, cycles);
    default:
      __builtin_unreachable();  // the decoder produces nothing else
  }
  return retire(next, cycles);
}

// step() and run() each get their own copy of the interpreter (execute_one is always
// inlined): step() is called once per instruction by some runners and must stay lean.
template <bool kOneStep>
__attribute__((always_inline)) inline void Rv32Core::execute(StepResult& r, uint64_t budget) {
  if (__builtin_expect(wfi_, 0)) {
    if (pending_ == 0) {  // asleep
      r.status = StepStatus::Wfi;
      r.cycles = 0;
      return;
    }
    wfi_ = false;  // woken: take the interrupt if enabled, else continue after the wfi
  }
  // A WFI that goes to sleep stops the loop (status Wfi), so wfi_ stays false inside it.
  stop_requested_ = false;
  uint64_t spent = 0;
  for (;;) {
    if (__builtin_expect(pending_ != 0, 0) && (priv_ != Priv::Machine || (mstatus_ & mstatus_bits::mie)))
      spent += take_interrupt();
    else
      spent += execute_one(r);
    if (kOneStep || r.status != StepStatus::Ok || spent >= budget || stop_requested_) break;
  }
  r.cycles = spent > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(spent);
}

StepResult Rv32Core::step() {
  StepResult r;
  execute<true>(r, 0);
  return r;
}

StepResult Rv32Core::run(uint64_t cycle_budget) {
  StepResult r;
  execute<false>(r, cycle_budget);
  return r;
}

}  // namespace arborist::vp
