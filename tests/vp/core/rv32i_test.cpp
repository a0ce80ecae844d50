// RV32I: every base instruction with its edge cases.
#include "rv32_test_support.h"

namespace rv32test {
namespace {

using namespace enc;

class Rv32iTest : public Rv32CoreTest {
 protected:
  // Executes one instruction at kBase with x1 = a, x2 = b; returns x3.
  uint32_t exec(uint32_t insn, uint32_t a, uint32_t b = 0) {
    core.reset(kBase);
    core.set_reg(1, a);
    core.set_reg(2, b);
    bus.put32(kBase, insn);
    step();
    EXPECT_EQ(core.pc(), kBase + 4);
    return core.reg(3);
  }
  // Executes a branch at kBase + 0x100 with x1 = a, x2 = b; true if it was taken (+0x40).
  bool taken(uint32_t insn, uint32_t a, uint32_t b) {
    core.reset(kBase + 0x100);
    core.set_reg(1, a);
    core.set_reg(2, b);
    bus.put32(kBase + 0x100, insn);
    step();
    EXPECT_TRUE(core.pc() == kBase + 0x140 || core.pc() == kBase + 0x104) << std::hex << core.pc();
    return core.pc() == kBase + 0x140;
  }
};

TEST_F(Rv32iTest, LuiLoadsTheUpperImmediate) {
  EXPECT_EQ(exec(lui(3, 0x12345), 0), 0x12345000u);
  EXPECT_EQ(exec(lui(3, 0xFFFFF), 0), 0xFFFFF000u);
  EXPECT_EQ(exec(lui(3, 0x80000), 0), 0x80000000u);
  EXPECT_EQ(exec(lui(3, 0), 7), 0u);
}

TEST_F(Rv32iTest, AuipcAddsTheUpperImmediateToPc) {
  EXPECT_EQ(exec(auipc(3, 0x1), 0), kBase + 0x1000);
  EXPECT_EQ(exec(auipc(3, 0), 0), kBase);
  EXPECT_EQ(exec(auipc(3, 0xFFFFF), 0), kBase - 0x1000);
  EXPECT_EQ(exec(auipc(3, 0x80000), 0), 0u);  // wraps
}

TEST_F(Rv32iTest, AddiSignExtendsItsImmediate) {
  EXPECT_EQ(exec(addi(3, 1, -1), 0), 0xFFFFFFFFu);
  EXPECT_EQ(exec(addi(3, 1, 2047), 1), 2048u);
  EXPECT_EQ(exec(addi(3, 1, -2048), 0), 0xFFFFF800u);
  EXPECT_EQ(exec(addi(3, 1, 1), 0xFFFFFFFFu), 0u);  // wraps
}

TEST_F(Rv32iTest, SltiAndSltiuCompareSignedAndUnsigned) {
  EXPECT_EQ(exec(slti(3, 1, 0), 0xFFFFFFFFu), 1u);  // -1 < 0
  EXPECT_EQ(exec(slti(3, 1, -1), 0), 0u);
  EXPECT_EQ(exec(slti(3, 1, -2048), 0x80000000u), 1u);
  EXPECT_EQ(exec(slti(3, 1, 5), 5), 0u);
  EXPECT_EQ(exec(sltiu(3, 1, -1), 0xFFFFFFFEu), 1u);  // imm sign-extends to 0xFFFFFFFF, compared unsigned
  EXPECT_EQ(exec(sltiu(3, 1, -1), 0xFFFFFFFFu), 0u);
  EXPECT_EQ(exec(sltiu(3, 1, 1), 0), 1u);  // seqz
  EXPECT_EQ(exec(sltiu(3, 1, 1), 9), 0u);
}

TEST_F(Rv32iTest, LogicalImmediates) {
  EXPECT_EQ(exec(xori(3, 1, -1), 0x12345678u), 0xEDCBA987u);  // not
  EXPECT_EQ(exec(xori(3, 1, 0x0F0), 0xFF), 0x0Fu);
  EXPECT_EQ(exec(ori(3, 1, -2048), 0x1), 0xFFFFF801u);
  EXPECT_EQ(exec(ori(3, 1, 0x7FF), 0x800), 0xFFFu);
  EXPECT_EQ(exec(andi(3, 1, -16), 0xFFFFFFFFu), 0xFFFFFFF0u);
  EXPECT_EQ(exec(andi(3, 1, 0x7FF), 0xFFFFFFFFu), 0x7FFu);
}

TEST_F(Rv32iTest, ShiftImmediatesIncludingBy31AndBy0) {
  EXPECT_EQ(exec(slli(3, 1, 31), 1), 0x80000000u);
  EXPECT_EQ(exec(slli(3, 1, 31), 2), 0u);
  EXPECT_EQ(exec(slli(3, 1, 0), 0xABCDu), 0xABCDu);
  EXPECT_EQ(exec(srli(3, 1, 31), 0x80000000u), 1u);
  EXPECT_EQ(exec(srli(3, 1, 4), 0xF0000000u), 0x0F000000u);
  EXPECT_EQ(exec(srai(3, 1, 31), 0x80000000u), 0xFFFFFFFFu);
  EXPECT_EQ(exec(srai(3, 1, 31), 0x7FFFFFFFu), 0u);
  EXPECT_EQ(exec(srai(3, 1, 4), 0xF0000000u), 0xFF000000u);
  EXPECT_EQ(exec(srai(3, 1, 0), 0x80000001u), 0x80000001u);
}

TEST_F(Rv32iTest, RegisterRegisterArithmetic) {
  EXPECT_EQ(exec(add(3, 1, 2), 0xFFFFFFFFu, 2), 1u);
  EXPECT_EQ(exec(add(3, 1, 2), 0x7FFFFFFFu, 1), 0x80000000u);
  EXPECT_EQ(exec(sub(3, 1, 2), 0, 1), 0xFFFFFFFFu);
  EXPECT_EQ(exec(sub(3, 1, 2), 0x80000000u, 1), 0x7FFFFFFFu);
  EXPECT_EQ(exec(slt(3, 1, 2), 0x80000000u, 0x7FFFFFFFu), 1u);
  EXPECT_EQ(exec(slt(3, 1, 2), 1, 0xFFFFFFFFu), 0u);
  EXPECT_EQ(exec(slt(3, 1, 2), 3, 3), 0u);
  EXPECT_EQ(exec(sltu(3, 1, 2), 1, 0xFFFFFFFFu), 1u);
  EXPECT_EQ(exec(sltu(3, 1, 2), 0xFFFFFFFFu, 1), 0u);
  EXPECT_EQ(exec(sltu(3, 0, 2), 0, 5), 1u);  // snez
  EXPECT_EQ(exec(xor_(3, 1, 2), 0xFF00FF00u, 0x0FF00FF0u), 0xF0F0F0F0u);
  EXPECT_EQ(exec(or_(3, 1, 2), 0xFF00FF00u, 0x0FF00FF0u), 0xFFF0FFF0u);
  EXPECT_EQ(exec(and_(3, 1, 2), 0xFF00FF00u, 0x0FF00FF0u), 0x0F000F00u);
}

TEST_F(Rv32iTest, RegisterShiftsUseTheLowFiveBits) {
  EXPECT_EQ(exec(sll(3, 1, 2), 1, 31), 0x80000000u);
  EXPECT_EQ(exec(sll(3, 1, 2), 1, 33), 2u);  // 33 & 31 = 1
  EXPECT_EQ(exec(sll(3, 1, 2), 1, 32), 1u);
  EXPECT_EQ(exec(srl(3, 1, 2), 0x80000000u, 31), 1u);
  EXPECT_EQ(exec(srl(3, 1, 2), 0x80000000u, 0xFFFFFFE1u), 0x40000000u);
  EXPECT_EQ(exec(sra(3, 1, 2), 0x80000000u, 31), 0xFFFFFFFFu);
  EXPECT_EQ(exec(sra(3, 1, 2), 0x80000000u, 63), 0xFFFFFFFFu);
  EXPECT_EQ(exec(sra(3, 1, 2), 0x40000000u, 30), 1u);
}

TEST_F(Rv32iTest, X0IsHardwiredToZero) {
  code()(addi(0, 0, 5))(lui(0, 0x12345))(add(3, 0, 0))(jal(0, 4))(csrr(0, csr::misa));
  step(5);
  EXPECT_EQ(core.reg(0), 0u);
  EXPECT_EQ(core.reg(3), 0u);
  core.set_reg(0, 7);
  EXPECT_EQ(core.reg(0), 0u);
}

TEST_F(Rv32iTest, LoadsSignAndZeroExtend) {
  const uint32_t data = kBase + 0x800;
  bus.put32(data, 0x8001FF80u);  // bytes 80 ff 01 80
  bus.put32(data + 4, 0x7FFF017Fu);
  struct Case {
    uint32_t insn;
    uint32_t expect;
  } cases[] = {
      {lb(3, 1, 0), 0xFFFFFF80u},  {lbu(3, 1, 0), 0x80u},       {lb(3, 1, 1), 0xFFFFFFFFu},
      {lbu(3, 1, 1), 0xFFu},       {lb(3, 1, 2), 0x01u},        {lh(3, 1, 0), 0xFFFFFF80u},
      {lhu(3, 1, 0), 0xFF80u},     {lh(3, 1, 2), 0xFFFF8001u},  {lhu(3, 1, 2), 0x8001u},
      {lw(3, 1, 0), 0x8001FF80u},  {lb(3, 1, 4), 0x7Fu},        {lh(3, 1, 6), 0x7FFFu},
      {lhu(3, 1, 6), 0x7FFFu},     {lw(3, 1, 4), 0x7FFF017Fu},
  };
  for (const Case& c : cases) EXPECT_EQ(exec(c.insn, data), c.expect) << std::hex << c.insn;
  // Negative and positive offsets.
  EXPECT_EQ(exec(lw(3, 1, -4), data + 8), 0x7FFF017Fu);
  EXPECT_EQ(exec(lbu(3, 1, 2047), data - 2047), 0x80u);
  EXPECT_EQ(exec(lbu(3, 1, -2048), data + 2048 + 1), 0xFFu);
}

TEST_F(Rv32iTest, LoadIntoX0IsDiscardedButStillAccessesMemory) {
  bus.put32(kBase + 0x800, 0xDEADBEEF);
  EXPECT_EQ(exec(lw(0, 1, 0), kBase + 0x800), 0u);
  EXPECT_EQ(core.reg(0), 0u);
  EXPECT_EQ(core.instret(), 1u);
}

TEST_F(Rv32iTest, StoresWriteOnlyTheirBytes) {
  const uint32_t data = kBase + 0x800;
  bus.put32(data, 0x11223344u);
  bus.put32(data + 4, 0x55667788u);
  exec(sb(2, 1, 1), data, 0xAABBCCDDu);
  EXPECT_EQ(bus.word(data), 0x1122DD44u);
  exec(sh(2, 1, 2), data, 0xAABBCCDDu);
  EXPECT_EQ(bus.word(data), 0xCCDDDD44u);
  exec(sw(2, 1, 4), data, 0xAABBCCDDu);
  EXPECT_EQ(bus.word(data + 4), 0xAABBCCDDu);
  exec(sb(2, 1, -1), data + 4, 0x99u);
  EXPECT_EQ(bus.byte(data + 3), 0x99u);
  exec(sw(0, 1, 0), data, 0);
  EXPECT_EQ(bus.word(data), 0u);
}

TEST_F(Rv32iTest, ConditionalBranchesSignedAndUnsigned) {
  EXPECT_TRUE(taken(beq(1, 2, 0x40), 5, 5));
  EXPECT_FALSE(taken(beq(1, 2, 0x40), 5, 6));
  EXPECT_TRUE(taken(bne(1, 2, 0x40), 5, 6));
  EXPECT_FALSE(taken(bne(1, 2, 0x40), 6, 6));
  EXPECT_TRUE(taken(blt(1, 2, 0x40), 0xFFFFFFFFu, 1));  // -1 < 1
  EXPECT_FALSE(taken(blt(1, 2, 0x40), 1, 0xFFFFFFFFu));
  EXPECT_FALSE(taken(blt(1, 2, 0x40), 3, 3));
  EXPECT_TRUE(taken(bge(1, 2, 0x40), 3, 3));
  EXPECT_TRUE(taken(bge(1, 2, 0x40), 1, 0x80000000u));
  EXPECT_FALSE(taken(bge(1, 2, 0x40), 0x80000000u, 1));
  EXPECT_TRUE(taken(bltu(1, 2, 0x40), 1, 0xFFFFFFFFu));
  EXPECT_FALSE(taken(bltu(1, 2, 0x40), 0xFFFFFFFFu, 1));
  EXPECT_FALSE(taken(bltu(1, 2, 0x40), 7, 7));
  EXPECT_TRUE(taken(bgeu(1, 2, 0x40), 0xFFFFFFFFu, 1));
  EXPECT_TRUE(taken(bgeu(1, 2, 0x40), 7, 7));
  EXPECT_FALSE(taken(bgeu(1, 2, 0x40), 0, 1));
}

TEST_F(Rv32iTest, BranchOffsetsBackwardAndFarAndHalfwordAligned) {
  core.reset(kBase + 0x1000);
  bus.put32(kBase + 0x1000, beq(0, 0, -4096));
  step();
  EXPECT_EQ(core.pc(), kBase);
  core.reset(kBase);
  bus.put32(kBase, bne(1, 0, 4094));
  core.set_reg(1, 1);
  step();
  EXPECT_EQ(core.pc(), kBase + 4094);
  core.reset(kBase + 0x10);
  bus.put32(kBase + 0x10, beq(0, 0, -2));  // IALIGN = 16: a 2-aligned target is fine
  step();
  EXPECT_EQ(core.pc(), kBase + 0x0E);
}

TEST_F(Rv32iTest, JalLinksAndJumps) {
  code()(jal(1, 0x100));
  step();
  EXPECT_EQ(core.pc(), kBase + 0x100);
  EXPECT_EQ(core.reg(1), kBase + 4);
  bus.put32(kBase + 0x100, jal(5, -0x100));
  step();
  EXPECT_EQ(core.pc(), kBase);
  EXPECT_EQ(core.reg(5), kBase + 0x104);
  bus.put32(kBase, jal(0, 2));  // to a halfword: legal with C
  step();
  EXPECT_EQ(core.pc(), kBase + 2);
  EXPECT_EQ(core.reg(0), 0u);
}

TEST_F(Rv32iTest, JalrClearsBitZeroAndReadsRs1BeforeLinking) {
  code()(jalr(3, 1, 3));
  core.set_reg(1, kBase + 0x200);
  step();
  EXPECT_EQ(core.pc(), kBase + 0x202);  // 0x203 with bit 0 cleared
  EXPECT_EQ(core.reg(3), kBase + 4);
  // rd == rs1: the target uses the old value.
  core.reset(kBase);
  bus.put32(kBase, jalr(1, 1, -4));
  core.set_reg(1, kBase + 0x104);
  step();
  EXPECT_EQ(core.pc(), kBase + 0x100);
  EXPECT_EQ(core.reg(1), kBase + 4);
  // jalr x0, 0(x1): ret
  core.reset(kBase);
  bus.put32(kBase, jalr(0, 1, 0));
  core.set_reg(1, kBase + 0x40);
  step();
  EXPECT_EQ(core.pc(), kBase + 0x40);
}

TEST_F(Rv32iTest, FenceAndFenceIAreNops) {
  code()(fence())(fence_i())(0x0000000F /* fence with no sets */)(0x8330000F /* fence.tso */);
  step(4);
  EXPECT_EQ(core.pc(), kBase + 16);
  EXPECT_EQ(core.instret(), 4u);
}

TEST_F(Rv32iTest, InvalidEncodingsAreIllegal) {
  install_handler();
  const uint32_t bad[] = {
      0xFFFFFFFFu,              // opcode 1111111
      0x0000007Fu,              // 80-bit+ encoding space
      0x0000001Fu,              // 48-bit encoding space
      0x0000003Fu,              // 64-bit encoding space
      0x0000000Bu,              // custom-0
      0x00000053u,              // OP-FP (no F)
      0x00000007u,              // LOAD-FP
      0x0000002Fu,              // AMO (no A)
      0x0000001Bu,              // OP-IMM-32 (RV64)
      b_type(8, 2, 1, 2, 0x63),  // branch funct3 010
      b_type(8, 2, 1, 3, 0x63),  // branch funct3 011
      i_type(0, 1, 3, 3, 0x03),  // ld (RV64)
      i_type(0, 1, 6, 3, 0x03),  // lwu (RV64)
      i_type(0, 1, 7, 3, 0x03),
      s_type(0, 2, 1, 3, 0x23),  // sd (RV64)
      s_type(0, 2, 1, 4, 0x23),
      i_type(0, 1, 1, 3, 0x67),  // jalr funct3 001
      r_type(0x01, 1, 1, 1, 3, 0x13),  // slli with shamt[5] = 1
      r_type(0x01, 1, 1, 5, 3, 0x13),  // srli with shamt[5] = 1
      r_type(0x21, 1, 1, 5, 3, 0x13),  // srai with shamt[5] = 1
      r_type(0x20, 1, 1, 1, 3, 0x13),  // slli with funct7 0100000
      r_type(0x20, 2, 1, 1, 3, 0x33),  // "sub" funct3 001
      r_type(0x20, 2, 1, 7, 3, 0x33),
      r_type(0x02, 2, 1, 0, 3, 0x33),
      r_type(0x40, 2, 1, 0, 3, 0x33),
      0x0000200Fu,              // MISC-MEM funct3 010
      0x00004073u,              // SYSTEM funct3 100
      0x000000F3u,              // ecall with rd = 1
      0x00008073u,              // ecall with rs1 = 1
      0x00200073u,              // uret
      0x10200073u,              // sret
      0x7B200073u,              // dret
      0x12000073u,              // sfence.vma
      0x30200173u,              // mret with rd = 2
  };
  for (uint32_t insn : bad) {
    core.set_pc(kBase);
    bus.put32(kBase, insn);
    const uint64_t before = core.instret();
    step();
    EXPECT_EQ(core.pc(), handler()) << std::hex << insn;
    EXPECT_EQ(csr(csr::mcause), cause::illegal_instruction) << std::hex << insn;
    EXPECT_EQ(csr(csr::mtval), insn);
    EXPECT_EQ(csr(csr::mepc), kBase);
    EXPECT_EQ(core.instret(), before);
  }
}

TEST_F(Rv32iTest, ThirtyTwoBitInstructionAtAHalfwordAddress) {
  code().c(c_nop())(addi(1, 0, 77))(lui(2, 0xABCDE)).c(c_nop());
  step(4);
  EXPECT_EQ(core.reg(1), 77u);
  EXPECT_EQ(core.reg(2), 0xABCDE000u);
  EXPECT_EQ(core.pc(), kBase + 12);
}

TEST_F(Rv32iTest, SmallProgramSumsAnArray) {
  // sum of 1..10 stored in memory, with a loop.
  const uint32_t data = kBase + 0x800;
  for (uint32_t i = 0; i < 10; ++i) bus.put32(data + 4 * i, i + 1);
  Asm a = code();
  li(a, 1, data);                 // x1 = pointer
  a(addi(2, 0, 10));              // x2 = count
  a(addi(3, 0, 0));               // x3 = sum
  const uint32_t loop = a.here();
  a(lw(4, 1, 0));
  a(add(3, 3, 4));
  a(addi(1, 1, 4));
  a(addi(2, 2, -1));
  a(bne(2, 0, static_cast<int32_t>(loop - a.here())));
  a(sw(3, 0, 0));  // to address 0: unmapped; stop before it
  for (int i = 0; i < 4 + 50; ++i) step();
  EXPECT_EQ(core.reg(3), 55u);
  EXPECT_EQ(core.pc(), a.here() - 4);
}

}  // namespace
}  // namespace rv32test
