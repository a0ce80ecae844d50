// RV32C: every compressed instruction of RV32C, the HINTs (legal, no effect) and the reserved
// and non-RV32IMC encodings (illegal, mtval = the 16 instruction bits).
#include "rv32_test_support.h"

namespace rv32test {
namespace {

using namespace enc;

class Rv32cTest : public Rv32CoreTest {
 protected:
  // Executes one compressed instruction at `at`; registers set by the caller beforehand.
  void exec(uint16_t h, uint32_t at = kBase) {
    core.set_pc(at);
    bus.put16(at, h);
    bus.put16(at + 2, 0xFFFF);  // the next halfword must not matter
    step();
  }
};

TEST_F(Rv32cTest, AddiSpn) {
  core.set_reg(2, 0x1000);
  exec(c_addi4spn(8, 4));
  EXPECT_EQ(core.reg(8), 0x1004u);
  EXPECT_EQ(core.pc(), kBase + 2);
  exec(c_addi4spn(15, 1020));
  EXPECT_EQ(core.reg(15), 0x1000u + 1020);
  exec(c_addi4spn(9, 520));
  EXPECT_EQ(core.reg(9), 0x1000u + 520);
}

TEST_F(Rv32cTest, LwAndSw) {
  const uint32_t data = kBase + 0x800;
  bus.put32(data + 124, 0x80000001u);
  bus.put32(data + 64, 0x12345678u);
  core.set_reg(9, data);
  exec(c_lw(8, 9, 124));
  EXPECT_EQ(core.reg(8), 0x80000001u);
  exec(c_lw(15, 9, 64));
  EXPECT_EQ(core.reg(15), 0x12345678u);
  core.set_reg(10, 0xCAFEF00Du);
  exec(c_sw(10, 9, 4));
  EXPECT_EQ(bus.word(data + 4), 0xCAFEF00Du);
  exec(c_sw(10, 9, 68));
  EXPECT_EQ(bus.word(data + 68), 0xCAFEF00Du);
}

TEST_F(Rv32cTest, NopAddiLi) {
  exec(c_nop());
  EXPECT_EQ(core.pc(), kBase + 2);
  core.set_reg(5, 10);
  exec(c_addi(5, -32));
  EXPECT_EQ(core.reg(5), static_cast<uint32_t>(-22));
  exec(c_addi(5, 31));
  EXPECT_EQ(core.reg(5), 9u);
  exec(c_li(7, -1));
  EXPECT_EQ(core.reg(7), 0xFFFFFFFFu);
  exec(c_li(7, 21));
  EXPECT_EQ(core.reg(7), 21u);
  exec(c_li(31, -32));
  EXPECT_EQ(core.reg(31), static_cast<uint32_t>(-32));
}

TEST_F(Rv32cTest, JalLinksPcPlus2) {
  exec(c_jal(-0x100), kBase + 0x100);
  EXPECT_EQ(core.pc(), kBase);
  EXPECT_EQ(core.reg(1), kBase + 0x102);
  exec(c_jal(2046), kBase + 0x100);
  EXPECT_EQ(core.pc(), kBase + 0x100 + 2046);
  exec(c_jal(-2048), kBase + 0x1000);
  EXPECT_EQ(core.pc(), kBase + 0x800);
  exec(c_jal(0x2AA), kBase);
  EXPECT_EQ(core.pc(), kBase + 0x2AA);
}

TEST_F(Rv32cTest, JDoesNotLink) {
  core.set_reg(1, 0x55);
  exec(c_j(0x554), kBase);
  EXPECT_EQ(core.pc(), kBase + 0x554);
  exec(c_j(-2), kBase + 0x10);
  EXPECT_EQ(core.pc(), kBase + 0x0E);
  EXPECT_EQ(core.reg(1), 0x55u);
}

TEST_F(Rv32cTest, Addi16sp) {
  core.set_reg(2, 0x2000);
  exec(c_addi16sp(-512));
  EXPECT_EQ(core.reg(2), 0x1E00u);
  exec(c_addi16sp(496));
  EXPECT_EQ(core.reg(2), 0x1E00u + 496);
  exec(c_addi16sp(16));
  EXPECT_EQ(core.reg(2), 0x1E00u + 512);
  exec(c_addi16sp(0x150));
  EXPECT_EQ(core.reg(2), 0x2000u + 0x150);
}

TEST_F(Rv32cTest, LuiSignExtendsFromBit17) {
  exec(c_lui(3, -32));
  EXPECT_EQ(core.reg(3), 0xFFFE0000u);
  exec(c_lui(3, -1));
  EXPECT_EQ(core.reg(3), 0xFFFFF000u);
  exec(c_lui(3, 31));
  EXPECT_EQ(core.reg(3), 0x1F000u);
  exec(c_lui(31, 1));
  EXPECT_EQ(core.reg(31), 0x1000u);
}

TEST_F(Rv32cTest, ShiftsAndAndi) {
  core.set_reg(8, 0x80000000u);
  exec(c_srli(8, 31));
  EXPECT_EQ(core.reg(8), 1u);
  core.set_reg(15, 0x80000000u);
  exec(c_srai(15, 1));
  EXPECT_EQ(core.reg(15), 0xC0000000u);
  exec(c_srai(15, 31));
  EXPECT_EQ(core.reg(15), 0xFFFFFFFFu);
  core.set_reg(9, 0xFFFFFFFFu);
  exec(c_andi(9, -32));
  EXPECT_EQ(core.reg(9), 0xFFFFFFE0u);
  exec(c_andi(9, 0x15));
  EXPECT_EQ(core.reg(9), 0u);
  core.set_reg(9, 0xFF);
  exec(c_andi(9, 0x15));
  EXPECT_EQ(core.reg(9), 0x15u);
  core.set_reg(1, 1);
  exec(c_slli(1, 31));
  EXPECT_EQ(core.reg(1), 0x80000000u);
  core.set_reg(20, 3);
  exec(c_slli(20, 4));
  EXPECT_EQ(core.reg(20), 48u);
}

TEST_F(Rv32cTest, RegisterArithmetic) {
  core.set_reg(8, 10);
  core.set_reg(9, 3);
  exec(c_sub(8, 9));
  EXPECT_EQ(core.reg(8), 7u);
  core.set_reg(10, 0xF0F0);
  core.set_reg(11, 0xFF00);
  exec(c_xor(10, 11));
  EXPECT_EQ(core.reg(10), 0x0FF0u);
  core.set_reg(12, 0xF0F0);
  core.set_reg(13, 0xFF00);
  exec(c_or(12, 13));
  EXPECT_EQ(core.reg(12), 0xFFF0u);
  core.set_reg(14, 0xF0F0);
  core.set_reg(15, 0xFF00);
  exec(c_and(14, 15));
  EXPECT_EQ(core.reg(14), 0xF000u);
  core.set_reg(6, 0xFFFFFFFFu);
  core.set_reg(7, 2);
  exec(c_add(6, 7));
  EXPECT_EQ(core.reg(6), 1u);
  core.set_reg(2, 0x1234);
  exec(c_mv(1, 2));
  EXPECT_EQ(core.reg(1), 0x1234u);
  exec(c_mv(31, 0 + 2));
  EXPECT_EQ(core.reg(31), 0x1234u);
}

TEST_F(Rv32cTest, BeqzBnez) {
  core.set_reg(8, 0);
  exec(c_beqz(8, 254), kBase + 0x100);
  EXPECT_EQ(core.pc(), kBase + 0x100 + 254);
  exec(c_beqz(8, -256), kBase + 0x200);
  EXPECT_EQ(core.pc(), kBase + 0x100);
  exec(c_bnez(8, 0xAA), kBase + 0x100);
  EXPECT_EQ(core.pc(), kBase + 0x102);  // not taken
  core.set_reg(15, 1);
  exec(c_bnez(15, -0x56), kBase + 0x100);
  EXPECT_EQ(core.pc(), kBase + 0x100 - 0x56);
  exec(c_beqz(15, 0x20), kBase + 0x100);
  EXPECT_EQ(core.pc(), kBase + 0x102);  // not taken
}

TEST_F(Rv32cTest, LwspSwsp) {
  const uint32_t sp = kBase + 0x800;
  core.set_reg(2, sp);
  bus.put32(sp + 252, 0xA5A5A5A5u);
  exec(c_lwsp(1, 252));
  EXPECT_EQ(core.reg(1), 0xA5A5A5A5u);
  bus.put32(sp + 0xA4, 0x01020304u);
  exec(c_lwsp(31, 0xA4));
  EXPECT_EQ(core.reg(31), 0x01020304u);
  core.set_reg(5, 0x5A5A5A5Au);
  exec(c_swsp(5, 0));
  EXPECT_EQ(bus.word(sp), 0x5A5A5A5Au);
  exec(c_swsp(5, 0xA8));
  EXPECT_EQ(bus.word(sp + 0xA8), 0x5A5A5A5Au);
  exec(c_swsp(0, 252));
  EXPECT_EQ(bus.word(sp + 252), 0u);
}

TEST_F(Rv32cTest, JrAndJalr) {
  core.set_reg(1, kBase + 0x301);  // bit 0 is cleared as by jalr
  exec(c_jr(1));
  EXPECT_EQ(core.pc(), kBase + 0x300);
  core.set_reg(5, kBase + 0x400);
  exec(c_jalr(5), kBase + 0x10);
  EXPECT_EQ(core.pc(), kBase + 0x400);
  EXPECT_EQ(core.reg(1), kBase + 0x12);
  // c.jalr ra: the target is the old ra.
  core.set_reg(1, kBase + 0x500);
  exec(c_jalr(1), kBase + 0x20);
  EXPECT_EQ(core.pc(), kBase + 0x500);
  EXPECT_EQ(core.reg(1), kBase + 0x22);
}

TEST_F(Rv32cTest, EbreakTrapsAsABreakpoint) {
  install_handler();
  exec(c_ebreak(), kBase + 0x40);
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::breakpoint);
  EXPECT_EQ(csr(csr::mepc), kBase + 0x40);
  EXPECT_EQ(csr(csr::mtval), kBase + 0x40);
  EXPECT_EQ(core.instret(), 0u);
}

TEST_F(Rv32cTest, HintsExecuteWithoutEffect) {
  for (unsigned r = 1; r < 32; ++r) core.set_reg(r, 100 + r);
  const uint16_t hints[] = {
      c_addi(0, 5), c_addi(5, 0),          c_li(0, 7),    c_lui(0, 3),   c_mv(0, 5),
      c_add(0, 5),  c_slli(0, 3),          c_slli(5, 0),  c_srli(8, 0),  c_srai(9, 0),
      c_nop(),
  };
  uint32_t at = kBase;
  for (uint16_t h : hints) {
    exec(h, at);
    EXPECT_EQ(core.pc(), at + 2) << std::hex << h;
    at += 2;
  }
  for (unsigned r = 1; r < 32; ++r) EXPECT_EQ(core.reg(r), 100u + r) << "x" << r;
  EXPECT_EQ(core.instret(), sizeof hints / sizeof hints[0]);
}

TEST_F(Rv32cTest, ReservedAndUnsupportedEncodingsAreIllegal) {
  install_handler();
  const uint16_t bad[] = {
      0x0000,                       // all zeros (c.addi4spn with nzuimm 0, rd' = x8)
      c_addi4spn(9, 0),             // nzuimm 0
      c_addi16sp(0),                // nzimm 0
      c_lui(3, 0),                  // nzimm 0
      c_lui(0, 0),
      c_lwsp(0, 4),                 // rd = 0
      c_jr(0),                      // rs1 = 0
      c_srli(8, 32),                // RV32: shamt[5] = 1
      c_srai(8, 32),
      c_slli(1, 32),
      0x9C01,                       // c.subw (RV64)
      0x9C21,                       // c.addw (RV64)
      0x9C41, 0x9C61,               // reserved
      0x2000, 0x2084,               // c.fld
      0x6000, 0x6084,               // c.flw
      0x8000, 0x8084,               // Q0 funct3 100: reserved
      0xA000,                       // c.fsd
      0xE000,                       // c.fsw
      0x2002, 0x2082,               // c.fldsp
      0x6002, 0x6082,               // c.flwsp
      0xA002,                       // c.fsdsp
      0xE002,                       // c.fswsp
  };
  for (uint16_t h : bad) {
    core.set_pc(kBase);
    bus.put16(kBase, h);
    step();
    EXPECT_EQ(core.pc(), handler()) << std::hex << h;
    EXPECT_EQ(csr(csr::mcause), cause::illegal_instruction) << std::hex << h;
    EXPECT_EQ(csr(csr::mtval), h) << std::hex << h;  // the 16 bits only
    EXPECT_EQ(csr(csr::mepc), kBase);
  }
}

TEST_F(Rv32cTest, CompressedIllegalFaultNamesTheHalfword) {
  bus.put16(kBase, 0x0000);
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_EQ(r.message, "illegal instruction 0x0000 at pc 0x80000000 (no trap handler: mtvec = 0)");
  EXPECT_EQ(core.pc(), kBase);
}

TEST_F(Rv32cTest, MixedStreamOfCompressedAndFullInstructions) {
  // x10 = sum of 5..1 with a compressed loop around a 32-bit add at a halfword address.
  Asm a = code();
  a.c(c_li(8, 5));                        // +0
  a.c(c_li(10, 0));                       // +2
  const uint32_t loop = a.here();
  a(add(10, 10, 8));                      // +4, 32-bit at a word address
  a.c(c_addi(8, -1));                     // +8
  a.c(c_bnez(8, static_cast<int32_t>(loop - a.here())));  // +10
  a.c(c_nop());                           // +12
  a(addi(11, 10, 1));                     // +14, 32-bit at a halfword address
  for (int i = 0; i < 2 + 5 * 3 + 2; ++i) step();
  EXPECT_EQ(core.reg(10), 15u);
  EXPECT_EQ(core.reg(11), 16u);
  EXPECT_EQ(core.pc(), kBase + 18);
}

TEST_F(Rv32cTest, SixteenBitInstructionInTheLastHalfwordOfMemory) {
  install_handler();
  const uint32_t last = kBase + static_cast<uint32_t>(bus.mem.size()) - 2;
  bus.put16(last, c_li(9, 13));
  core.set_pc(last);
  step();  // the 4-byte fetch fails; the halfword read succeeds
  EXPECT_EQ(core.reg(9), 13u);
  EXPECT_EQ(core.pc(), last + 2);
  step();  // nothing mapped there
  EXPECT_EQ(csr(csr::mcause), cause::instruction_access_fault);
  EXPECT_EQ(csr(csr::mtval), last + 2);
  EXPECT_EQ(csr(csr::mepc), last + 2);
}

TEST_F(Rv32cTest, ThirtyTwoBitInstructionCutByTheEndOfMemoryIsAnAccessFault) {
  install_handler();
  const uint32_t last = kBase + static_cast<uint32_t>(bus.mem.size()) - 2;
  bus.put16(last, static_cast<uint16_t>(addi(1, 0, 1) & 0xFFFF));
  core.set_pc(last);
  step();
  EXPECT_EQ(csr(csr::mcause), cause::instruction_access_fault);
  EXPECT_EQ(csr(csr::mtval), last);
  EXPECT_EQ(core.reg(1), 0u);
}

// A BusPort whose fetches always fail: the core falls back to halfword reads.
struct HalfwordOnlyBus : TestBus {
  bool fetch(uint32_t, uint32_t&, uint32_t&) override {
    ++fetches;
    return false;
  }
};

TEST(Rv32cFetch, HalfwordFallbackExecutesCompressedAndFullInstructions) {
  HalfwordOnlyBus bus;
  bus.read_wait = 3;
  Rv32Core core(bus);
  core.reset(kBase + 2);
  bus.put16(kBase + 2, c_li(9, 13));
  bus.put32(kBase + 4, lui(4, 0x12345));  // at a word address
  bus.put32(kBase + 8, 0);                // then lui at a halfword address, across words:
  bus.put16(kBase + 10, static_cast<uint16_t>(lui(5, 0xABCDE) & 0xFFFF));
  bus.put16(kBase + 12, static_cast<uint16_t>(lui(5, 0xABCDE) >> 16));
  StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Ok) << r.message;
  EXPECT_EQ(core.reg(9), 13u);
  EXPECT_EQ(r.cycles, CycleTable::defaults().alu + 3);  // one halfword read
  r = core.step();
  EXPECT_EQ(core.reg(4), 0x12345000u);
  EXPECT_EQ(r.cycles, CycleTable::defaults().alu + 6);  // two halfword reads
  core.set_pc(kBase + 10);
  r = core.step();
  EXPECT_EQ(r.status, StepStatus::Ok) << r.message;
  EXPECT_EQ(core.reg(5), 0xABCDE000u);
  EXPECT_EQ(core.pc(), kBase + 14);
}

}  // namespace
}  // namespace rv32test
