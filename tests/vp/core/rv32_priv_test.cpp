// Privilege and traps: CSR access rules, M/U mode, ecall/mret, misaligned and faulting
// accesses, the unhandled-trap Fault.
#include "rv32_test_support.h"

namespace rv32test {
namespace {

using namespace enc;

class Rv32PrivTest : public Rv32CoreTest {
 protected:
  // Runs one instruction at kBase (in the current mode); true if it trapped to the handler.
  bool traps(uint32_t insn) {
    core.set_pc(kBase);
    bus.put32(kBase, insn);
    step();
    return core.pc() == handler();
  }
  // Drops to U-mode at `at` through mret.
  void enter_user(uint32_t at) {
    ASSERT_TRUE(core.write_csr(csr::mepc, at));
    uint32_t s = 0;
    ASSERT_TRUE(core.read_csr(csr::mstatus, s));
    ASSERT_TRUE(core.write_csr(csr::mstatus, s & ~mstatus_bits::mpp));  // MPP = U
    bus.put32(kBase + 0x2000, mret());
    core.set_pc(kBase + 0x2000);
    step();
    ASSERT_EQ(core.priv(), Rv32Core::Priv::User);
    ASSERT_EQ(core.pc(), at);
  }
};

TEST_F(Rv32PrivTest, MachineInformationRegisters) {
  code()(csrr(1, csr::misa))(csrr(2, csr::mhartid))(csrr(3, csr::mvendorid))(csrr(4, csr::marchid))(
      csrr(5, csr::mimpid))(csrr(6, csr::mconfigptr));
  for (unsigned r = 2; r <= 6; ++r) core.set_reg(r, 0xFFFFFFFF);
  step(6);
  EXPECT_EQ(core.reg(1), 0x40101104u);
  for (unsigned r = 2; r <= 6; ++r) EXPECT_EQ(core.reg(r), 0u) << "x" << r;
  EXPECT_EQ(core.priv(), Rv32Core::Priv::Machine);
}

TEST_F(Rv32PrivTest, CsrInstructionsReadModifyWrite) {
  core.set_reg(1, 0xF0F0F0F0u);
  core.set_reg(2, 0x0000FFFFu);
  code()(csrrw(3, csr::mscratch, 1))   // mscratch = F0F0F0F0, x3 = 0
      (csrrs(4, csr::mscratch, 2))     // |= FFFF
      (csrrc(5, csr::mscratch, 1))     // &= ~F0F0F0F0
      (csrrwi(6, csr::mscratch, 31))   // = 31
      (csrrsi(7, csr::mscratch, 0x40 >> 2))  // |= 16 (no-op: already set)
      (csrrci(8, csr::mscratch, 3))    // &= ~3
      (csrr(9, csr::mscratch));
  step(7);
  EXPECT_EQ(core.reg(3), 0u);
  EXPECT_EQ(core.reg(4), 0xF0F0F0F0u);
  EXPECT_EQ(core.reg(5), 0xF0F0FFFFu);
  EXPECT_EQ(core.reg(6), 0x00000F0Fu);
  EXPECT_EQ(core.reg(7), 31u);
  EXPECT_EQ(core.reg(8), 31u);
  EXPECT_EQ(core.reg(9), 28u);
}

TEST_F(Rv32PrivTest, CsrrwWithRdX0StillWrites) {
  core.set_reg(1, 0x1234);
  code()(csrw(csr::mscratch, 1))(csrrw(2, csr::mscratch, 0));
  step(2);
  EXPECT_EQ(core.reg(2), 0x1234u);
  EXPECT_EQ(csr(csr::mscratch), 0u);
}

TEST_F(Rv32PrivTest, UnknownCsrsAreIllegal) {
  install_handler();
  const uint16_t unknown[] = {0x100 /* sstatus */, 0x180 /* satp */, 0x302 /* medeleg */, 0x303 /* mideleg */,
                              0x7A0 /* tselect */, 0x7B0 /* dcsr */, 0x7C0, 0x5C0, 0x001 /* fflags */,
                              0x003 /* fcsr */, 0x000, csr::time, csr::timeh, 0xFFF, 0xF16, 0x30B};
  for (uint16_t n : unknown) {
    const uint32_t insn = csrr(1, n);
    EXPECT_TRUE(traps(insn)) << std::hex << n;
    EXPECT_EQ(csr(csr::mcause), cause::illegal_instruction);
    EXPECT_EQ(csr(csr::mtval), insn);
    uint32_t v;
    EXPECT_FALSE(core.read_csr(n, v)) << std::hex << n;
  }
}

TEST_F(Rv32PrivTest, WritesToReadOnlyCsrsAreIllegalReadsAreNot) {
  install_handler();
  core.set_reg(1, 5);
  const uint16_t ro[] = {csr::mhartid, csr::mvendorid, csr::marchid, csr::mimpid, csr::cycle, csr::instret,
                         csr::cycleh, csr::instreth, csr::hpmcounter3};
  for (uint16_t n : ro) {
    EXPECT_TRUE(traps(csrrw(0, n, 1))) << std::hex << n;
    EXPECT_EQ(csr(csr::mtval), csrrw(0, n, 1));
    EXPECT_TRUE(traps(csrrs(2, n, 1))) << std::hex << n;
    EXPECT_TRUE(traps(csrrci(2, n, 1))) << std::hex << n;
    EXPECT_TRUE(traps(csrrwi(0, n, 0))) << std::hex << n;  // csrrwi always writes
    // rs1 = x0 / uimm = 0: no write, so no trap.
    EXPECT_FALSE(traps(csrrs(2, n, 0))) << std::hex << n;
    EXPECT_FALSE(traps(csrrc(2, n, 0))) << std::hex << n;
    EXPECT_FALSE(traps(csrrsi(2, n, 0))) << std::hex << n;
    EXPECT_FALSE(traps(csrrci(2, n, 0))) << std::hex << n;
  }
  EXPECT_FALSE(core.write_csr(csr::mhartid, 1));
}

TEST_F(Rv32PrivTest, MstatusFieldsAndMppWarl) {
  core.set_reg(1, 0xFFFFFFFFu);
  code()(csrw(csr::mstatus, 1))(csrr(2, csr::mstatus));
  step(2);
  EXPECT_EQ(core.reg(2), mstatus_bits::mie | mstatus_bits::mpie | mstatus_bits::mpp | mstatus_bits::mprv |
                             mstatus_bits::tw);
  const uint32_t writes[][2] = {{3u << 11, 3u << 11}, {1u << 11, 0}, {2u << 11, 0}, {0, 0}, {1u << 1, 0} /* SIE */,
                                {1u << 5, 0} /* SPIE */, {1u << 8, 0} /* SPP */, {3u << 13, 0} /* FS */};
  for (const auto& w : writes) {
    ASSERT_TRUE(core.write_csr(csr::mstatus, w[0]));
    EXPECT_EQ(csr(csr::mstatus), w[1]) << std::hex << w[0];
  }
  EXPECT_EQ(csr(csr::mstatush), 0u);
  EXPECT_TRUE(core.write_csr(csr::mstatush, 0xFFFFFFFF));  // WARL zero
  EXPECT_EQ(csr(csr::mstatush), 0u);
}

TEST_F(Rv32PrivTest, WarlRegisters) {
  core.write_csr(csr::mtvec, kBase + 0x103);  // mode 3 is reserved: legalized to direct
  EXPECT_EQ(csr(csr::mtvec), kBase + 0x100);
  core.write_csr(csr::mtvec, kBase + 0x101);
  EXPECT_EQ(csr(csr::mtvec), kBase + 0x101);
  core.write_csr(csr::mepc, kBase + 0x33);
  EXPECT_EQ(csr(csr::mepc), kBase + 0x32);  // IALIGN 16: bit 0 only
  core.write_csr(csr::mie, 0xFFFFFFFF);
  EXPECT_EQ(csr(csr::mie), 0x888u);
  core.write_csr(csr::misa, 0);
  EXPECT_EQ(csr(csr::misa), 0x40101104u);
  core.write_csr(csr::mcounteren, 0xFFFFFFFF);
  EXPECT_EQ(csr(csr::mcounteren), 0xFFFFFFFDu);
  core.write_csr(csr::mcause, 0x8000000B);
  EXPECT_EQ(csr(csr::mcause), 0x8000000Bu);
  core.write_csr(csr::mtval, 0x1234);
  EXPECT_EQ(csr(csr::mtval), 0x1234u);
  // No PMP entries, no event counters: read-only zero, writes ignored.
  for (uint16_t n : {csr::pmpcfg0, uint16_t(0x3AF), csr::pmpaddr0, uint16_t(0x3EF), csr::mhpmevent3,
                     uint16_t(0x33F), csr::mhpmcounter3, uint16_t(0xB9F), csr::mcountinhibit, csr::menvcfg}) {
    EXPECT_TRUE(core.write_csr(n, 0xFFFFFFFF)) << std::hex << n;
    EXPECT_EQ(csr(n), 0u) << std::hex << n;
  }
}

TEST_F(Rv32PrivTest, MipReflectsTheInputsAndIgnoresWrites) {
  core.set_irq(irq::mtip, true);
  core.set_irq(irq::meip, true);
  core.set_irq(5, true);  // not an input of this core
  EXPECT_EQ(csr(csr::mip), 0x880u);
  core.set_reg(1, 0xFFFFFFFF);
  code()(csrw(csr::mip, 1))(csrrc(2, csr::mip, 1))(csrr(3, csr::mip));
  step(3);
  EXPECT_EQ(core.reg(3), 0x880u);
  core.set_irq(irq::mtip, false);
  EXPECT_EQ(csr(csr::mip), 0x800u);
}

TEST_F(Rv32PrivTest, EcallFromMachineMode) {
  install_handler();
  code(kBase + 0x20)(ecall());
  core.set_pc(kBase + 0x20);
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::ecall_from_m);
  EXPECT_EQ(csr(csr::mepc), kBase + 0x20);
  EXPECT_EQ(csr(csr::mtval), 0u);
  EXPECT_EQ(core.instret(), 0u);  // ecall does not retire
  EXPECT_EQ((csr(csr::mstatus) & mstatus_bits::mpp) >> 11, 3u);
}

TEST_F(Rv32PrivTest, MretToUserThenEcallFromUser) {
  install_handler();
  bus.put32(kBase + 0x300, ecall());
  enter_user(kBase + 0x300);
  step();
  EXPECT_EQ(core.priv(), Rv32Core::Priv::Machine);
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::ecall_from_u);
  EXPECT_EQ(csr(csr::mepc), kBase + 0x300);
  EXPECT_EQ(csr(csr::mstatus) & mstatus_bits::mpp, 0u);  // came from U
}

TEST_F(Rv32PrivTest, MretRestoresInterruptEnableAndClearsMpp) {
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mpie | mstatus_bits::mpp));
  ASSERT_TRUE(core.write_csr(csr::mepc, kBase + 0x80));
  code()(mret());
  step();
  EXPECT_EQ(core.pc(), kBase + 0x80);
  EXPECT_EQ(core.priv(), Rv32Core::Priv::Machine);
  EXPECT_EQ(csr(csr::mstatus), mstatus_bits::mie | mstatus_bits::mpie);  // MIE = 1, MPIE = 1, MPP = U
  EXPECT_EQ(csr(csr::mstatus) & mstatus_bits::mpp, 0u);
  // MPIE = 0: MIE ends up 0; MPP = U: to user mode.
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mie));
  core.set_pc(kBase);
  step();
  EXPECT_EQ(csr(csr::mstatus), mstatus_bits::mpie);
  EXPECT_EQ(core.priv(), Rv32Core::Priv::User);
}

TEST_F(Rv32PrivTest, MretToUserClearsMprv) {
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mprv));  // MPP = U
  ASSERT_TRUE(core.write_csr(csr::mepc, kBase + 0x80));
  code()(mret());
  step();
  EXPECT_EQ(core.priv(), Rv32Core::Priv::User);
  EXPECT_EQ(csr(csr::mstatus) & mstatus_bits::mprv, 0u);
}

TEST_F(Rv32PrivTest, TrapEntryStacksTheInterruptEnable) {
  install_handler();
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mie));
  EXPECT_TRUE(traps(0xFFFFFFFF));
  EXPECT_EQ(csr(csr::mstatus), mstatus_bits::mpie | mstatus_bits::mpp);  // MIE -> MPIE, MPP = M
}

TEST_F(Rv32PrivTest, UserModeCannotTouchMachineCsrsOrMret) {
  install_handler();
  const uint32_t insns[] = {csrr(1, csr::mstatus), csrw(csr::mscratch, 1), csrr(1, csr::mhartid),
                            csrr(1, csr::misa),    mret(),                 csrr(1, csr::mcycle)};
  for (uint32_t insn : insns) {
    bus.put32(kBase + 0x300, insn);
    enter_user(kBase + 0x300);
    step();
    EXPECT_EQ(core.priv(), Rv32Core::Priv::Machine) << std::hex << insn;
    EXPECT_EQ(core.pc(), handler());
    EXPECT_EQ(csr(csr::mcause), cause::illegal_instruction);
    EXPECT_EQ(csr(csr::mtval), insn);
    EXPECT_EQ(csr(csr::mepc), kBase + 0x300);
  }
}

TEST_F(Rv32PrivTest, UserCounterAccessFollowsMcounteren) {
  install_handler();
  bus.put32(kBase + 0x300, csrr(1, csr::cycle));
  bus.put32(kBase + 0x304, csrr(2, csr::instret));
  bus.put32(kBase + 0x308, csrr(3, csr::cycleh));
  enter_user(kBase + 0x300);
  step();
  EXPECT_EQ(core.pc(), handler());  // mcounteren = 0 after reset
  ASSERT_TRUE(core.write_csr(csr::mcounteren, 1));  // CY only
  enter_user(kBase + 0x300);
  step();
  EXPECT_EQ(core.pc(), kBase + 0x304);
  EXPECT_NE(core.reg(1), 0u);
  step();
  EXPECT_EQ(core.pc(), handler());  // IR not enabled
  ASSERT_TRUE(core.write_csr(csr::mcounteren, 5));
  enter_user(kBase + 0x304);
  step(2);
  EXPECT_EQ(core.pc(), kBase + 0x30C);
  EXPECT_EQ(core.priv(), Rv32Core::Priv::User);
}

TEST_F(Rv32PrivTest, UserWfiTrapsOnlyWithTimeoutWait) {
  install_handler();
  bus.put32(kBase + 0x300, wfi());
  enter_user(kBase + 0x300);
  StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Wfi);  // TW = 0: allowed, sleeps
  EXPECT_EQ(core.pc(), kBase + 0x304);
  EXPECT_TRUE(core.in_wfi());
  ASSERT_TRUE(core.write_csr(csr::mie, 1u << irq::mtip));
  core.set_irq(irq::mtip, true);
  core.step();  // wakes and takes the interrupt (from U-mode it is enabled whatever mstatus.MIE)
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::interrupt_bit | cause::machine_timer_interrupt);
  core.set_irq(irq::mtip, false);
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::tw));
  enter_user(kBase + 0x300);
  step();
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::illegal_instruction);
  EXPECT_EQ(csr(csr::mtval), wfi());
  EXPECT_FALSE(core.in_wfi());
}

TEST_F(Rv32PrivTest, MisalignedLoadsAndStoresTrapWithTheAddress) {
  install_handler();
  const uint32_t data = kBase + 0x800;
  core.set_reg(1, data);
  struct Case {
    uint32_t insn;
    uint32_t cause;
    uint32_t addr;
  } cases[] = {
      {lw(2, 1, 1), cause::load_misaligned, data + 1},   {lw(2, 1, 2), cause::load_misaligned, data + 2},
      {lw(2, 1, 3), cause::load_misaligned, data + 3},   {lh(2, 1, 1), cause::load_misaligned, data + 1},
      {lhu(2, 1, -1), cause::load_misaligned, data - 1}, {sw(2, 1, 2), cause::store_misaligned, data + 2},
      {sh(2, 1, 3), cause::store_misaligned, data + 3},  {sw(2, 1, -1), cause::store_misaligned, data - 1},
  };
  bus.put32(data, 0x11111111);
  for (const Case& c : cases) {
    core.set_reg(2, 0xABCD);
    EXPECT_TRUE(traps(c.insn)) << std::hex << c.insn;
    EXPECT_EQ(csr(csr::mcause), c.cause) << std::hex << c.insn;
    EXPECT_EQ(csr(csr::mtval), c.addr) << std::hex << c.insn;
    EXPECT_EQ(csr(csr::mepc), kBase);
    EXPECT_EQ(core.reg(2), 0xABCDu);  // no write-back
  }
  EXPECT_EQ(bus.word(data), 0x11111111u);  // no partial store
  EXPECT_FALSE(traps(lb(2, 1, 3)));
  EXPECT_FALSE(traps(sb(2, 1, 1)));
  EXPECT_FALSE(traps(lh(2, 1, 2)));
  EXPECT_EQ(core.instret(), 3u);
}

TEST_F(Rv32PrivTest, UnmappedLoadsAndStoresAreAccessFaults) {
  install_handler();
  core.set_reg(1, kUnmapped);
  struct Case {
    uint32_t insn;
    uint32_t cause;
    uint32_t addr;
  } cases[] = {
      {lw(2, 1, 4), cause::load_access_fault, kUnmapped + 4}, {lb(2, 1, 1), cause::load_access_fault, kUnmapped + 1},
      {lhu(2, 1, 2), cause::load_access_fault, kUnmapped + 2}, {sw(2, 1, 8), cause::store_access_fault, kUnmapped + 8},
      {sb(2, 1, 3), cause::store_access_fault, kUnmapped + 3}, {sh(2, 1, 0), cause::store_access_fault, kUnmapped},
  };
  for (const Case& c : cases) {
    core.set_reg(2, 0x77);
    EXPECT_TRUE(traps(c.insn)) << std::hex << c.insn;
    EXPECT_EQ(csr(csr::mcause), c.cause);
    EXPECT_EQ(csr(csr::mtval), c.addr);
    EXPECT_EQ(core.reg(2), 0x77u);
  }
  EXPECT_EQ(core.instret(), 0u);
}

TEST_F(Rv32PrivTest, FetchFromUnmappedMemoryIsAnInstructionAccessFault) {
  install_handler();
  core.set_reg(1, kUnmapped + 0x10);
  code()(jalr(0, 1, 0));
  step();
  EXPECT_EQ(core.pc(), kUnmapped + 0x10);
  step();
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::instruction_access_fault);
  EXPECT_EQ(csr(csr::mtval), kUnmapped + 0x10);
  EXPECT_EQ(csr(csr::mepc), kUnmapped + 0x10);
}

TEST_F(Rv32PrivTest, EbreakTrapsWithThePcInMtval) {
  install_handler();
  code(kBase + 0x10)(ebreak());
  core.set_pc(kBase + 0x10);
  step();
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::breakpoint);
  EXPECT_EQ(csr(csr::mtval), kBase + 0x10);
  EXPECT_EQ(csr(csr::mepc), kBase + 0x10);
  EXPECT_EQ(core.instret(), 0u);
}

TEST_F(Rv32PrivTest, UnhandledIllegalInstructionIsAFaultNamingPcAndWord) {
  code()(addi(1, 0, 1))(addi(1, 1, 1))(addi(1, 1, 1))(addi(1, 1, 1))(0x0000FFFF);
  step(4);
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_EQ(r.message, "illegal instruction 0x0000ffff at pc 0x80000010 (no trap handler: mtvec = 0)");
  // The state stays at the faulting instruction.
  EXPECT_EQ(core.pc(), kBase + 0x10);
  EXPECT_EQ(csr(csr::mepc), 0u);
  EXPECT_EQ(csr(csr::mcause), 0u);
  EXPECT_EQ(core.reg(1), 4u);
}

TEST_F(Rv32PrivTest, UnhandledAccessFaultsAndEcallMessages) {
  core.set_reg(1, kUnmapped);
  bus.put32(kBase, lw(2, 1, 8));
  StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_EQ(r.message,
            "load access fault at address 0x90000008 by instruction 0x0080a103 at pc 0x80000000 (no trap handler: "
            "mtvec = 0)");
  bus.put32(kBase, sw(2, 1, 2));
  r = core.step();
  EXPECT_EQ(r.message,
            "store address misaligned at address 0x90000002 by instruction 0x0020a123 at pc 0x80000000 (no trap "
            "handler: mtvec = 0)");
  bus.put32(kBase, ecall());
  r = core.step();
  EXPECT_EQ(r.message, "ecall from M-mode: instruction 0x00000073 at pc 0x80000000 (no trap handler: mtvec = 0)");
  core.set_pc(kUnmapped);
  r = core.step();
  EXPECT_EQ(r.message, "instruction access fault at pc 0x90000000 (no trap handler: mtvec = 0)");
}

TEST_F(Rv32PrivTest, UnfetchableTrapVectorIsAFaultNotALoop) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, kUnmapped));
  bus.put32(kBase, 0xFFFFFFFF);
  step();  // the illegal instruction traps to the vector
  EXPECT_EQ(core.pc(), kUnmapped);
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_EQ(r.message,
            "instruction access fault at pc 0x90000000, the trap vector (mtvec = 0x90000000): the trap handler "
            "cannot be fetched");
}

TEST_F(Rv32PrivTest, WithoutFaultOnUnhandledTrapsGoToAddressZero) {
  core.set_fault_on_unhandled_trap(false);
  bus.put32(kBase + 8, 0xFFFFFFFF);
  core.set_pc(kBase + 8);
  step();
  EXPECT_EQ(core.pc(), 0u);
  EXPECT_EQ(csr(csr::mcause), cause::illegal_instruction);
  EXPECT_EQ(csr(csr::mepc), kBase + 8);
  step();  // a fetch fault at 0 traps to 0 again: the spec's behaviour
  EXPECT_EQ(csr(csr::mcause), cause::instruction_access_fault);
  EXPECT_EQ(core.pc(), 0u);
}

TEST_F(Rv32PrivTest, TrapHandlerRoundTripSkipsTheFaultingInstruction) {
  // Handler: mepc += 4; mret. Main: an illegal instruction, then addi.
  Asm h = code(handler());
  h(csrr(5, csr::mepc))(addi(5, 5, 4))(csrw(csr::mepc, 5))(csrr(6, csr::mcause))(mret());
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  code()(0xFFFFFFFF)(addi(1, 0, 9));
  step(1 + 5 + 1);
  EXPECT_EQ(core.reg(1), 9u);
  EXPECT_EQ(core.reg(6), cause::illegal_instruction);
  EXPECT_EQ(core.pc(), kBase + 8);
  EXPECT_EQ(core.instret(), 6u);  // the illegal instruction did not retire
}

TEST_F(Rv32PrivTest, CounterWritesAreSeenByTheNextInstruction) {
  core.set_reg(1, 100);
  core.set_reg(2, 5000);
  core.set_reg(3, 7);
  code()(csrw(csr::minstret, 1))(csrr(4, csr::minstret))(csrw(csr::mcycle, 2))(csrr(5, csr::mcycle))(
      csrw(csr::minstreth, 3))(csrr(6, csr::minstreth))(csrr(7, csr::minstret))(csrw(csr::mcycleh, 3))(
      csrr(8, csr::mcycleh))(csrr(9, csr::cycleh));
  step(10);
  EXPECT_EQ(core.reg(4), 100u);
  EXPECT_EQ(core.reg(5), 5000u);
  EXPECT_EQ(core.reg(6), 7u);
  EXPECT_EQ(core.reg(7), 104u);
  EXPECT_EQ(core.reg(8), 7u);
  EXPECT_EQ(core.reg(9), 7u);
  EXPECT_EQ(core.instret(), (uint64_t{7} << 32) + 108);
  // The csrw of mcycle and of mcycleh add no cycles of their own to the value they wrote.
  EXPECT_EQ(core.cycle(), (uint64_t{7} << 32) + 5000 + 6 * CycleTable::defaults().csr);
}

TEST_F(Rv32PrivTest, MinstretWrapsIn64BitsAndTheRetiredCountIgnoresWrites) {
  core.set_reg(1, 0xFFFFFFFFu);
  // All ones into both halves, one more retired instruction, then both halves read back.
  code()(csrw(csr::minstreth, 1))(csrw(csr::minstret, 1))(addi(0, 0, 0))(csrr(4, csr::minstret))(
      csrr(5, csr::minstreth));
  core.set_reg(4, 7);
  core.set_reg(5, 7);
  step(5);
  EXPECT_EQ(core.reg(4), 0u);
  EXPECT_EQ(core.reg(5), 0u);
  EXPECT_EQ(core.instret(), 2u);
  // The count the runner's limits and reports use moves by one per retired instruction only.
  EXPECT_EQ(core.retired(), 5u);
  core.reset(kBase);
  EXPECT_EQ(core.retired(), 0u);
}

}  // namespace
}  // namespace rv32test
