// A small encoder for the test programs of the RV32 core: the base formats (R/I/S/B/U/J), the
// RV32IM and Zicsr instructions and every RV32C form, written bit by bit from the spec's
// tables (independently of the core's decoder). No dependencies: the benchmark uses it too.
#pragma once

#include <cstdint>

namespace rv32test {

namespace enc {

// Bit b of v, placed at position p.
constexpr uint32_t bit(uint32_t v, unsigned b, unsigned p) { return ((v >> b) & 1u) << p; }
// Bits hi..lo of v, placed with lo at position p.
constexpr uint32_t field(uint32_t v, unsigned hi, unsigned lo, unsigned p) {
  return ((v >> lo) & ((1u << (hi - lo + 1)) - 1)) << p;
}

constexpr uint32_t r_type(uint32_t f7, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return (f7 << 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr uint32_t i_type(int32_t imm, uint32_t rs1, uint32_t f3, uint32_t rd, uint32_t op) {
  return field(static_cast<uint32_t>(imm), 11, 0, 20) | (rs1 << 15) | (f3 << 12) | (rd << 7) | op;
}
constexpr uint32_t s_type(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t op) {
  const auto u = static_cast<uint32_t>(imm);
  return field(u, 11, 5, 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | field(u, 4, 0, 7) | op;
}
constexpr uint32_t b_type(int32_t imm, uint32_t rs2, uint32_t rs1, uint32_t f3, uint32_t op) {
  const auto u = static_cast<uint32_t>(imm);
  return bit(u, 12, 31) | field(u, 10, 5, 25) | (rs2 << 20) | (rs1 << 15) | (f3 << 12) | field(u, 4, 1, 8) |
         bit(u, 11, 7) | op;
}
constexpr uint32_t u_type(uint32_t imm20, uint32_t rd, uint32_t op) { return (imm20 << 12) | (rd << 7) | op; }
constexpr uint32_t j_type(int32_t imm, uint32_t rd, uint32_t op) {
  const auto u = static_cast<uint32_t>(imm);
  return bit(u, 20, 31) | field(u, 10, 1, 21) | bit(u, 11, 20) | field(u, 19, 12, 12) | (rd << 7) | op;
}

// RV32I
constexpr uint32_t lui(uint32_t rd, uint32_t imm20) { return u_type(imm20, rd, 0x37); }
constexpr uint32_t auipc(uint32_t rd, uint32_t imm20) { return u_type(imm20, rd, 0x17); }
constexpr uint32_t jal(uint32_t rd, int32_t off) { return j_type(off, rd, 0x6F); }
constexpr uint32_t jalr(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 0, rd, 0x67); }
constexpr uint32_t beq(uint32_t rs1, uint32_t rs2, int32_t off) { return b_type(off, rs2, rs1, 0, 0x63); }
constexpr uint32_t bne(uint32_t rs1, uint32_t rs2, int32_t off) { return b_type(off, rs2, rs1, 1, 0x63); }
constexpr uint32_t blt(uint32_t rs1, uint32_t rs2, int32_t off) { return b_type(off, rs2, rs1, 4, 0x63); }
constexpr uint32_t bge(uint32_t rs1, uint32_t rs2, int32_t off) { return b_type(off, rs2, rs1, 5, 0x63); }
constexpr uint32_t bltu(uint32_t rs1, uint32_t rs2, int32_t off) { return b_type(off, rs2, rs1, 6, 0x63); }
constexpr uint32_t bgeu(uint32_t rs1, uint32_t rs2, int32_t off) { return b_type(off, rs2, rs1, 7, 0x63); }
constexpr uint32_t lb(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 0, rd, 0x03); }
constexpr uint32_t lh(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 1, rd, 0x03); }
constexpr uint32_t lw(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 2, rd, 0x03); }
constexpr uint32_t lbu(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 4, rd, 0x03); }
constexpr uint32_t lhu(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 5, rd, 0x03); }
constexpr uint32_t sb(uint32_t rs2, uint32_t rs1, int32_t imm) { return s_type(imm, rs2, rs1, 0, 0x23); }
constexpr uint32_t sh(uint32_t rs2, uint32_t rs1, int32_t imm) { return s_type(imm, rs2, rs1, 1, 0x23); }
constexpr uint32_t sw(uint32_t rs2, uint32_t rs1, int32_t imm) { return s_type(imm, rs2, rs1, 2, 0x23); }
constexpr uint32_t addi(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 0, rd, 0x13); }
constexpr uint32_t slti(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 2, rd, 0x13); }
constexpr uint32_t sltiu(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 3, rd, 0x13); }
constexpr uint32_t xori(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 4, rd, 0x13); }
constexpr uint32_t ori(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 6, rd, 0x13); }
constexpr uint32_t andi(uint32_t rd, uint32_t rs1, int32_t imm) { return i_type(imm, rs1, 7, rd, 0x13); }
constexpr uint32_t slli(uint32_t rd, uint32_t rs1, uint32_t sh) { return r_type(0, sh, rs1, 1, rd, 0x13); }
constexpr uint32_t srli(uint32_t rd, uint32_t rs1, uint32_t sh) { return r_type(0, sh, rs1, 5, rd, 0x13); }
constexpr uint32_t srai(uint32_t rd, uint32_t rs1, uint32_t sh) { return r_type(0x20, sh, rs1, 5, rd, 0x13); }
constexpr uint32_t add(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 0, rd, 0x33); }
constexpr uint32_t sub(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0x20, rs2, rs1, 0, rd, 0x33); }
constexpr uint32_t sll(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 1, rd, 0x33); }
constexpr uint32_t slt(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 2, rd, 0x33); }
constexpr uint32_t sltu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 3, rd, 0x33); }
constexpr uint32_t xor_(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 4, rd, 0x33); }
constexpr uint32_t srl(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 5, rd, 0x33); }
constexpr uint32_t sra(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0x20, rs2, rs1, 5, rd, 0x33); }
constexpr uint32_t or_(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 6, rd, 0x33); }
constexpr uint32_t and_(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(0, rs2, rs1, 7, rd, 0x33); }
constexpr uint32_t fence() { return 0x0FF0000F; }  // fence iorw, iorw
constexpr uint32_t fence_i() { return 0x0000100F; }
constexpr uint32_t ecall() { return 0x00000073; }
constexpr uint32_t ebreak() { return 0x00100073; }
constexpr uint32_t mret() { return 0x30200073; }
constexpr uint32_t wfi() { return 0x10500073; }
// RV32M
constexpr uint32_t mul(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 0, rd, 0x33); }
constexpr uint32_t mulh(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 1, rd, 0x33); }
constexpr uint32_t mulhsu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 2, rd, 0x33); }
constexpr uint32_t mulhu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 3, rd, 0x33); }
constexpr uint32_t div(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 4, rd, 0x33); }
constexpr uint32_t divu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 5, rd, 0x33); }
constexpr uint32_t rem(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 6, rd, 0x33); }
constexpr uint32_t remu(uint32_t rd, uint32_t rs1, uint32_t rs2) { return r_type(1, rs2, rs1, 7, rd, 0x33); }
// Zicsr
constexpr uint32_t csrrw(uint32_t rd, uint32_t csr, uint32_t rs1) { return (csr << 20) | (rs1 << 15) | (1 << 12) | (rd << 7) | 0x73; }
constexpr uint32_t csrrs(uint32_t rd, uint32_t csr, uint32_t rs1) { return (csr << 20) | (rs1 << 15) | (2 << 12) | (rd << 7) | 0x73; }
constexpr uint32_t csrrc(uint32_t rd, uint32_t csr, uint32_t rs1) { return (csr << 20) | (rs1 << 15) | (3 << 12) | (rd << 7) | 0x73; }
constexpr uint32_t csrrwi(uint32_t rd, uint32_t csr, uint32_t u) { return (csr << 20) | (u << 15) | (5 << 12) | (rd << 7) | 0x73; }
constexpr uint32_t csrrsi(uint32_t rd, uint32_t csr, uint32_t u) { return (csr << 20) | (u << 15) | (6 << 12) | (rd << 7) | 0x73; }
constexpr uint32_t csrrci(uint32_t rd, uint32_t csr, uint32_t u) { return (csr << 20) | (u << 15) | (7 << 12) | (rd << 7) | 0x73; }
constexpr uint32_t csrr(uint32_t rd, uint32_t csr) { return csrrs(rd, csr, 0); }
constexpr uint32_t csrw(uint32_t csr, uint32_t rs1) { return csrrw(0, csr, rs1); }

// RVC. Registers written x8..x15 as their full numbers (rd' = r - 8).
constexpr uint32_t p(uint32_t r) { return r - 8; }
constexpr uint16_t c16(uint32_t v) { return static_cast<uint16_t>(v); }
constexpr uint16_t c_addi4spn(uint32_t rd, uint32_t u) {
  return c16((0u << 13) | field(u, 5, 4, 11) | field(u, 9, 6, 7) | bit(u, 2, 6) | bit(u, 3, 5) | (p(rd) << 2) | 0);
}
constexpr uint16_t c_lw(uint32_t rd, uint32_t rs1, uint32_t u) {
  return c16((2u << 13) | field(u, 5, 3, 10) | (p(rs1) << 7) | bit(u, 2, 6) | bit(u, 6, 5) | (p(rd) << 2) | 0);
}
constexpr uint16_t c_sw(uint32_t rs2, uint32_t rs1, uint32_t u) {
  return c16((6u << 13) | field(u, 5, 3, 10) | (p(rs1) << 7) | bit(u, 2, 6) | bit(u, 6, 5) | (p(rs2) << 2) | 0);
}
constexpr uint16_t c_nop() { return 0x0001; }
constexpr uint16_t ci(uint32_t f3, uint32_t rd, int32_t imm, uint32_t q) {
  const auto u = static_cast<uint32_t>(imm);
  return c16((f3 << 13) | bit(u, 5, 12) | (rd << 7) | field(u, 4, 0, 2) | q);
}
constexpr uint16_t c_addi(uint32_t rd, int32_t imm) { return ci(0, rd, imm, 1); }
constexpr uint16_t c_li(uint32_t rd, int32_t imm) { return ci(2, rd, imm, 1); }
constexpr uint16_t cj(uint32_t f3, int32_t off) {
  const auto u = static_cast<uint32_t>(off);
  return c16((f3 << 13) | bit(u, 11, 12) | bit(u, 4, 11) | field(u, 9, 8, 9) | bit(u, 10, 8) | bit(u, 6, 7) |
             bit(u, 7, 6) | field(u, 3, 1, 3) | bit(u, 5, 2) | 1);
}
constexpr uint16_t c_jal(int32_t off) { return cj(1, off); }
constexpr uint16_t c_j(int32_t off) { return cj(5, off); }
constexpr uint16_t c_addi16sp(int32_t imm) {
  const auto u = static_cast<uint32_t>(imm);
  return c16((3u << 13) | bit(u, 9, 12) | (2u << 7) | bit(u, 4, 6) | bit(u, 6, 5) | field(u, 8, 7, 3) | bit(u, 5, 2) |
             1);
}
constexpr uint16_t c_lui(uint32_t rd, int32_t imm18) {  // imm18: the value's bits 17..12 (nzimm[17:12])
  const auto u = static_cast<uint32_t>(imm18);
  return c16((3u << 13) | bit(u, 5, 12) | (rd << 7) | field(u, 4, 0, 2) | 1);
}
constexpr uint16_t c_sr(uint32_t f2, uint32_t rd, uint32_t sh) {
  return c16((4u << 13) | bit(sh, 5, 12) | (f2 << 10) | (p(rd) << 7) | field(sh, 4, 0, 2) | 1);
}
constexpr uint16_t c_srli(uint32_t rd, uint32_t sh) { return c_sr(0, rd, sh); }
constexpr uint16_t c_srai(uint32_t rd, uint32_t sh) { return c_sr(1, rd, sh); }
constexpr uint16_t c_andi(uint32_t rd, int32_t imm) { return c_sr(2, rd, static_cast<uint32_t>(imm) & 0x3F); }
constexpr uint16_t ca(uint32_t f2, uint32_t rd, uint32_t rs2) {
  return c16((4u << 13) | (0u << 12) | (3u << 10) | (p(rd) << 7) | (f2 << 5) | (p(rs2) << 2) | 1);
}
constexpr uint16_t c_sub(uint32_t rd, uint32_t rs2) { return ca(0, rd, rs2); }
constexpr uint16_t c_xor(uint32_t rd, uint32_t rs2) { return ca(1, rd, rs2); }
constexpr uint16_t c_or(uint32_t rd, uint32_t rs2) { return ca(2, rd, rs2); }
constexpr uint16_t c_and(uint32_t rd, uint32_t rs2) { return ca(3, rd, rs2); }
constexpr uint16_t cb(uint32_t f3, uint32_t rs1, int32_t off) {
  const auto u = static_cast<uint32_t>(off);
  return c16((f3 << 13) | bit(u, 8, 12) | field(u, 4, 3, 10) | (p(rs1) << 7) | field(u, 7, 6, 5) | field(u, 2, 1, 3) |
             bit(u, 5, 2) | 1);
}
constexpr uint16_t c_beqz(uint32_t rs1, int32_t off) { return cb(6, rs1, off); }
constexpr uint16_t c_bnez(uint32_t rs1, int32_t off) { return cb(7, rs1, off); }
constexpr uint16_t c_slli(uint32_t rd, uint32_t sh) {
  return c16((0u << 13) | bit(sh, 5, 12) | (rd << 7) | field(sh, 4, 0, 2) | 2);
}
constexpr uint16_t c_lwsp(uint32_t rd, uint32_t u) {
  return c16((2u << 13) | bit(u, 5, 12) | (rd << 7) | field(u, 4, 2, 4) | field(u, 7, 6, 2) | 2);
}
constexpr uint16_t c_swsp(uint32_t rs2, uint32_t u) {
  return c16((6u << 13) | field(u, 5, 2, 9) | field(u, 7, 6, 7) | (rs2 << 2) | 2);
}
constexpr uint16_t cr(uint32_t f4, uint32_t rd, uint32_t rs2) { return c16((f4 << 12) | (rd << 7) | (rs2 << 2) | 2); }
constexpr uint16_t c_jr(uint32_t rs1) { return cr(8, rs1, 0); }
constexpr uint16_t c_mv(uint32_t rd, uint32_t rs2) { return cr(8, rd, rs2); }
constexpr uint16_t c_ebreak() { return cr(9, 0, 0); }
constexpr uint16_t c_jalr(uint32_t rs1) { return cr(9, rs1, 0); }
constexpr uint16_t c_add(uint32_t rd, uint32_t rs2) { return cr(9, rd, rs2); }

}  // namespace enc

}  // namespace rv32test
