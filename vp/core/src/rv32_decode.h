// The decoder: one RV32IMC instruction (32-bit word, or a 16-bit RVC halfword) into an opcode
// and its operands. Compressed instructions decode into the base instruction they expand to
// (same opcode, len 2), so the executor and the cycle table see one opcode set.
#pragma once

#include <cstdint>

namespace arborist::vp::detail {

enum class Op : uint8_t {
  Illegal,
  Lui, Auipc, Jal, Jalr,
  Beq, Bne, Blt, Bge, Bltu, Bgeu,
  Lb, Lh, Lw, Lbu, Lhu,
  Sb, Sh, Sw,
  Addi, Slti, Sltiu, Xori, Ori, Andi, Slli, Srli, Srai,
  Add, Sub, Sll, Slt, Sltu, Xor, Srl, Sra, Or, And,
  Mul, Mulh, Mulhsu, Mulhu, Div, Divu, Rem, Remu,
  Fence, FenceI,
  Ecall, Ebreak, Mret, Wfi,
  Csrrw, Csrrs, Csrrc, Csrrwi, Csrrsi, Csrrci,
  Count
};

struct Decoded {
  Op op = Op::Illegal;
  uint8_t rd = 0, rs1 = 0, rs2 = 0;  // csrr*i: rs1 holds the 5-bit immediate
  uint8_t len = 4;                   // 2 for a compressed instruction
  int32_t imm = 0;                   // csr*: the CSR number
};

// One slot of the decoded-instruction cache, indexed by pc. Decoding depends only on the
// instruction bits, so the slot is valid while the fetched bits equal key, whatever pc put it
// there (and any change to memory, by whatever path, is seen on the next fetch).
struct DecodeEntry {
  static constexpr uint32_t kInvalid = 0xFFFF0000u;  // never a key: keys of 16-bit instructions are < 0x10000
  uint32_t key = kInvalid;
  Op op = Op::Illegal;
  uint8_t rd = 0, rs1 = 0, rs2 = 0;
  int32_t imm = 0;
  uint8_t len = 4;
};
static_assert(sizeof(DecodeEntry) == 16, "one decode-cache slot is 16 bytes");

// insn: the 32-bit word, or (when insn & 3 != 3) the 16-bit halfword in the low bits with the
// upper bits 0.
Decoded decode(uint32_t insn);

enum class CycleClass : uint8_t { None, Alu, Branch, Jump, Load, Store, Mul, Div, Csr, System, Fence, Wfi };
CycleClass cycle_class(Op op);
const char* op_name(Op op);

}  // namespace arborist::vp::detail
