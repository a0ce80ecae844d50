#include "rv32_decode.h"

namespace arborist::vp::detail {
namespace {

int32_t sext(uint32_t v, unsigned bits) {
  const uint32_t m = 1u << (bits - 1);
  return static_cast<int32_t>((v ^ m) - m);
}

Decoded make(Op op, unsigned rd, unsigned rs1, unsigned rs2, int32_t imm, unsigned len = 4) {
  Decoded d;
  d.op = op;
  d.rd = static_cast<uint8_t>(rd);
  d.rs1 = static_cast<uint8_t>(rs1);
  d.rs2 = static_cast<uint8_t>(rs2);
  d.imm = imm;
  d.len = static_cast<uint8_t>(len);
  return d;
}

Decoded illegal(unsigned len) {
  Decoded d;
  d.len = static_cast<uint8_t>(len);
  return d;
}

Decoded decode32(uint32_t i) {
  const unsigned rd = (i >> 7) & 31, rs1 = (i >> 15) & 31, rs2 = (i >> 20) & 31;
  const unsigned f3 = (i >> 12) & 7, f7 = i >> 25;
  const int32_t imm_i = static_cast<int32_t>(i) >> 20;
  const int32_t imm_s = ((static_cast<int32_t>(i) >> 25) * 32) | static_cast<int32_t>((i >> 7) & 0x1F);
  const int32_t imm_b = (static_cast<int32_t>(i & 0x80000000u) >> 19) | static_cast<int32_t>(((i & 0x80) << 4) |
                                                                                            ((i >> 20) & 0x7E0) |
                                                                                            ((i >> 7) & 0x1E));
  const int32_t imm_u = static_cast<int32_t>(i & 0xFFFFF000u);
  const int32_t imm_j = (static_cast<int32_t>(i & 0x80000000u) >> 11) |
                        static_cast<int32_t>((i & 0xFF000) | ((i >> 9) & 0x800) | ((i >> 20) & 0x7FE));
  switch (i & 0x7F) {
    case 0x37: return make(Op::Lui, rd, 0, 0, imm_u);
    case 0x17: return make(Op::Auipc, rd, 0, 0, imm_u);
    case 0x6F: return make(Op::Jal, rd, 0, 0, imm_j);
    case 0x67:
      if (f3 != 0) break;
      return make(Op::Jalr, rd, rs1, 0, imm_i);
    case 0x63: {
      static constexpr Op ops[8] = {Op::Beq, Op::Bne, Op::Illegal, Op::Illegal, Op::Blt, Op::Bge, Op::Bltu, Op::Bgeu};
      if (ops[f3] == Op::Illegal) break;
      return make(ops[f3], 0, rs1, rs2, imm_b);
    }
    case 0x03: {
      static constexpr Op ops[8] = {Op::Lb, Op::Lh, Op::Lw, Op::Illegal, Op::Lbu, Op::Lhu, Op::Illegal, Op::Illegal};
      if (ops[f3] == Op::Illegal) break;
      return make(ops[f3], rd, rs1, 0, imm_i);
    }
    case 0x23: {
      static constexpr Op ops[8] = {Op::Sb, Op::Sh, Op::Sw, Op::Illegal, Op::Illegal, Op::Illegal, Op::Illegal, Op::Illegal};
      if (ops[f3] == Op::Illegal) break;
      return make(ops[f3], 0, rs1, rs2, imm_s);
    }
    case 0x13:
      switch (f3) {
        case 0: return make(Op::Addi, rd, rs1, 0, imm_i);
        case 2: return make(Op::Slti, rd, rs1, 0, imm_i);
        case 3: return make(Op::Sltiu, rd, rs1, 0, imm_i);
        case 4: return make(Op::Xori, rd, rs1, 0, imm_i);
        case 6: return make(Op::Ori, rd, rs1, 0, imm_i);
        case 7: return make(Op::Andi, rd, rs1, 0, imm_i);
        case 1:  // RV32: shamt[5] (bit 25) must be 0
          if (f7 != 0) break;
          return make(Op::Slli, rd, rs1, 0, static_cast<int32_t>(rs2));
        case 5:
          if (f7 == 0) return make(Op::Srli, rd, rs1, 0, static_cast<int32_t>(rs2));
          if (f7 == 0x20) return make(Op::Srai, rd, rs1, 0, static_cast<int32_t>(rs2));
          break;
      }
      break;
    case 0x33:
      if (f7 == 0) {
        static constexpr Op ops[8] = {Op::Add, Op::Sll, Op::Slt, Op::Sltu, Op::Xor, Op::Srl, Op::Or, Op::And};
        return make(ops[f3], rd, rs1, rs2, 0);
      }
      if (f7 == 1) {
        static constexpr Op ops[8] = {Op::Mul, Op::Mulh, Op::Mulhsu, Op::Mulhu, Op::Div, Op::Divu, Op::Rem, Op::Remu};
        return make(ops[f3], rd, rs1, rs2, 0);
      }
      if (f7 == 0x20 && f3 == 0) return make(Op::Sub, rd, rs1, rs2, 0);
      if (f7 == 0x20 && f3 == 5) return make(Op::Sra, rd, rs1, rs2, 0);
      break;
    case 0x0F:
      // fence: the unused fields (fm, rs1, rd) are ignored as the spec asks for forward
      // compatibility. fence.i: likewise for imm, rs1 and rd.
      if (f3 == 0) return make(Op::Fence, 0, 0, 0, 0);
      if (f3 == 1) return make(Op::FenceI, 0, 0, 0, 0);
      break;
    case 0x73:
      if (f3 == 0) {
        switch (i) {
          case 0x00000073: return make(Op::Ecall, 0, 0, 0, 0);
          case 0x00100073: return make(Op::Ebreak, 0, 0, 0, 0);
          case 0x30200073: return make(Op::Mret, 0, 0, 0, 0);
          case 0x10500073: return make(Op::Wfi, 0, 0, 0, 0);
          default: break;
        }
        break;
      }
      {
        static constexpr Op ops[8] = {Op::Illegal, Op::Csrrw, Op::Csrrs, Op::Csrrc,
                                      Op::Illegal, Op::Csrrwi, Op::Csrrsi, Op::Csrrci};
        if (ops[f3] == Op::Illegal) break;
        return make(ops[f3], rd, rs1, 0, static_cast<int32_t>(i >> 20));
      }
    default:
      break;
  }
  return illegal(4);
}

Decoded decode16(uint32_t h) {
  const unsigned q = h & 3, f3 = (h >> 13) & 7;
  const unsigned rd = (h >> 7) & 31, rs2 = (h >> 2) & 31;  // full register fields
  const unsigned rdp = 8 + ((h >> 2) & 7), rs1p = 8 + ((h >> 7) & 7);  // rd' / rs2' and rs1' / rd'
  const int32_t imm6 = sext(((h >> 7) & 0x20) | ((h >> 2) & 0x1F), 6);
  const uint32_t shamt = ((h >> 7) & 0x20) | ((h >> 2) & 0x1F);
  if (q == 0) {
    switch (f3) {
      case 0: {  // c.addi4spn (nzuimm == 0, including the all-zero halfword, is reserved)
        const uint32_t imm = ((h >> 7) & 0x30) | ((h >> 1) & 0x3C0) | ((h >> 4) & 0x4) | ((h >> 2) & 0x8);
        if (imm == 0) break;
        return make(Op::Addi, rdp, 2, 0, static_cast<int32_t>(imm), 2);
      }
      case 2: {  // c.lw
        const uint32_t imm = ((h >> 7) & 0x38) | ((h >> 4) & 0x4) | ((h << 1) & 0x40);
        return make(Op::Lw, rdp, rs1p, 0, static_cast<int32_t>(imm), 2);
      }
      case 6: {  // c.sw
        const uint32_t imm = ((h >> 7) & 0x38) | ((h >> 4) & 0x4) | ((h << 1) & 0x40);
        return make(Op::Sw, 0, rs1p, rdp, static_cast<int32_t>(imm), 2);
      }
      default:  // c.fld, c.flw, reserved, c.fsd, c.fsw: no F/D
        break;
    }
    return illegal(2);
  }
  if (q == 1) {
    switch (f3) {
      case 0:  // c.addi (rd = 0: c.nop and HINTs; imm = 0: HINT) — all execute as addi
        return make(Op::Addi, rd, rd, 0, imm6, 2);
      case 1:    // c.jal (RV32)
      case 5: {  // c.j
        const uint32_t imm = ((h >> 1) & 0x800) | ((h >> 7) & 0x10) | ((h >> 1) & 0x300) | ((h << 2) & 0x400) |
                             ((h >> 1) & 0x40) | ((h << 1) & 0x80) | ((h >> 2) & 0xE) | ((h << 3) & 0x20);
        return make(Op::Jal, f3 == 1 ? 1 : 0, 0, 0, sext(imm, 12), 2);
      }
      case 2:  // c.li (rd = 0: HINT)
        return make(Op::Addi, rd, 0, 0, imm6, 2);
      case 3:
        if (rd == 2) {  // c.addi16sp (nzimm == 0 reserved)
          const uint32_t imm = ((h >> 3) & 0x200) | ((h >> 2) & 0x10) | ((h << 1) & 0x40) | ((h << 4) & 0x180) |
                               ((h << 3) & 0x20);
          if (imm == 0) break;
          return make(Op::Addi, 2, 2, 0, sext(imm, 10), 2);
        } else {  // c.lui (nzimm == 0 reserved; rd = 0: HINT)
          const uint32_t imm = ((h << 5) & 0x20000) | ((h << 10) & 0x1F000);
          if (imm == 0) break;
          return make(Op::Lui, rd, 0, 0, sext(imm, 18), 2);
        }
      case 4:
        switch ((h >> 10) & 3) {
          case 0:  // c.srli (RV32: shamt[5] = 1 is reserved for custom use; shamt 0 is a HINT)
            if (shamt & 0x20) break;
            return make(Op::Srli, rs1p, rs1p, 0, static_cast<int32_t>(shamt), 2);
          case 1:  // c.srai
            if (shamt & 0x20) break;
            return make(Op::Srai, rs1p, rs1p, 0, static_cast<int32_t>(shamt), 2);
          case 2:  // c.andi
            return make(Op::Andi, rs1p, rs1p, 0, imm6, 2);
          case 3: {
            if (h & 0x1000) break;  // c.subw / c.addw (RV64) and reserved
            static constexpr Op ops[4] = {Op::Sub, Op::Xor, Op::Or, Op::And};
            return make(ops[(h >> 5) & 3], rs1p, rs1p, rdp, 0, 2);
          }
        }
        break;
      case 6:    // c.beqz
      case 7: {  // c.bnez
        const uint32_t imm = ((h >> 4) & 0x100) | ((h >> 7) & 0x18) | ((h << 1) & 0xC0) | ((h >> 2) & 0x6) |
                             ((h << 3) & 0x20);
        return make(f3 == 6 ? Op::Beq : Op::Bne, 0, rs1p, 0, sext(imm, 9), 2);
      }
    }
    return illegal(2);
  }
  // q == 2
  switch (f3) {
    case 0:  // c.slli (RV32: shamt[5] = 1 reserved; rd = 0 or shamt = 0: HINT)
      if (shamt & 0x20) break;
      return make(Op::Slli, rd, rd, 0, static_cast<int32_t>(shamt), 2);
    case 2: {  // c.lwsp (rd = 0 reserved)
      if (rd == 0) break;
      const uint32_t imm = ((h >> 7) & 0x20) | ((h >> 2) & 0x1C) | ((h << 4) & 0xC0);
      return make(Op::Lw, rd, 2, 0, static_cast<int32_t>(imm), 2);
    }
    case 4:
      if ((h & 0x1000) == 0) {
        if (rs2 == 0) {  // c.jr (rs1 = 0 reserved)
          if (rd == 0) break;
          return make(Op::Jalr, 0, rd, 0, 0, 2);
        }
        return make(Op::Add, rd, 0, rs2, 0, 2);  // c.mv (rd = 0: HINT)
      }
      if (rs2 == 0) {
        if (rd == 0) return make(Op::Ebreak, 0, 0, 0, 0, 2);  // c.ebreak
        return make(Op::Jalr, 1, rd, 0, 0, 2);                 // c.jalr
      }
      return make(Op::Add, rd, rd, rs2, 0, 2);  // c.add (rd = 0: HINT)
    case 6: {  // c.swsp
      const uint32_t imm = ((h >> 7) & 0x3C) | ((h >> 1) & 0xC0);
      return make(Op::Sw, 0, 2, rs2, static_cast<int32_t>(imm), 2);
    }
    default:  // c.fldsp, c.flwsp, c.fsdsp, c.fswsp: no F/D
      break;
  }
  return illegal(2);
}

}  // namespace

Decoded decode(uint32_t insn) {
  if ((insn & 3) != 3) return decode16(insn & 0xFFFF);
  // Longer encodings (bits 4:2 = 111: 48-bit and up) are not supported; their opcodes fall
  // into decode32's default case.
  return decode32(insn);
}

CycleClass cycle_class(Op op) {
  switch (op) {
    case Op::Illegal:
    case Op::Count:
      return CycleClass::None;
    case Op::Jal:
    case Op::Jalr:
      return CycleClass::Jump;
    case Op::Beq:
    case Op::Bne:
    case Op::Blt:
    case Op::Bge:
    case Op::Bltu:
    case Op::Bgeu:
      return CycleClass::Branch;
    case Op::Lb:
    case Op::Lh:
    case Op::Lw:
    case Op::Lbu:
    case Op::Lhu:
      return CycleClass::Load;
    case Op::Sb:
    case Op::Sh:
    case Op::Sw:
      return CycleClass::Store;
    case Op::Mul:
    case Op::Mulh:
    case Op::Mulhsu:
    case Op::Mulhu:
      return CycleClass::Mul;
    case Op::Div:
    case Op::Divu:
    case Op::Rem:
    case Op::Remu:
      return CycleClass::Div;
    case Op::Fence:
      return CycleClass::Fence;
    case Op::FenceI:
    case Op::Ecall:
    case Op::Ebreak:
    case Op::Mret:
      return CycleClass::System;
    case Op::Wfi:
      return CycleClass::Wfi;
    case Op::Csrrw:
    case Op::Csrrs:
    case Op::Csrrc:
    case Op::Csrrwi:
    case Op::Csrrsi:
    case Op::Csrrci:
      return CycleClass::Csr;
    default:
      return CycleClass::Alu;
  }
}

const char* op_name(Op op) {
  static const char* const names[] = {
      "illegal", "lui",  "auipc", "jal",    "jalr",  "beq",   "bne",    "blt",    "bge",    "bltu",
      "bgeu",    "lb",   "lh",    "lw",     "lbu",   "lhu",   "sb",     "sh",     "sw",     "addi",
      "slti",    "sltiu", "xori", "ori",    "andi",  "slli",  "srli",   "srai",   "add",    "sub",
      "sll",     "slt",  "sltu",  "xor",    "srl",   "sra",   "or",     "and",    "mul",    "mulh",
      "mulhsu",  "mulhu", "div",  "divu",   "rem",   "remu",  "fence",  "fence.i", "ecall", "ebreak",
      "mret",    "wfi",  "csrrw", "csrrs",  "csrrc", "csrrwi", "csrrsi", "csrrci"};
  static_assert(sizeof(names) / sizeof(names[0]) == static_cast<unsigned>(Op::Count), "one name per opcode");
  const auto i = static_cast<unsigned>(op);
  return i < static_cast<unsigned>(Op::Count) ? names[i] : "?";
}

}  // namespace arborist::vp::detail
