// The core as the platform uses it: tohost and semihosting exits, the debug break,
// interrupts and WFI, the cycle table, DMI against the BusPort, run() and reset().
#include "rv32_test_support.h"

namespace rv32test {
namespace {

using namespace enc;

// ---- tohost ------------------------------------------------------------------------------

class Rv32TohostTest : public Rv32CoreTest {
 protected:
  // sw/sb of `value` to tohost (held in x1) at kBase.
  StepResult store_to_tohost(uint32_t tohost, uint32_t value, uint32_t insn = sw(2, 1, 0)) {
    core.reset(kBase);
    core.set_tohost(tohost);
    core.set_reg(1, tohost);
    core.set_reg(2, value);
    bus.put32(kBase, insn);
    bus.put32(kBase + 4, jal(0, 0));
    return core.step();
  }
};

TEST_F(Rv32TohostTest, OneMeansExitZero) {
  const StepResult r = store_to_tohost(kBase + 0x900, 1);
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(bus.word(kBase + 0x900), 1u);  // the store still reaches memory
  EXPECT_EQ(core.instret(), 1u);
  EXPECT_EQ(r.cycles, CycleTable::defaults().store);
}

TEST_F(Rv32TohostTest, OddValuesCarryTheExitCode) {
  StepResult r = store_to_tohost(kBase + 0x900, (5u << 1) | 1);
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 5);
  r = store_to_tohost(kBase + 0x900, (1000u << 1) | 1);
  EXPECT_EQ(r.exit_code, 1000);
  r = store_to_tohost(kBase + 0x900, 3, sb(2, 1, 0));
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 1);
}

TEST_F(Rv32TohostTest, ZeroAndOtherAddressesDoNotExit) {
  EXPECT_EQ(store_to_tohost(kBase + 0x900, 0).status, StepStatus::Ok);
  // A store next to tohost.
  EXPECT_EQ(store_to_tohost(kBase + 0x900, 1, sw(2, 1, 4)).status, StepStatus::Ok);
  // clear_tohost switches it off.
  core.reset(kBase);
  core.set_tohost(kBase + 0x900);
  core.clear_tohost();
  bus.put32(kBase, sw(2, 1, 0));
  core.set_reg(1, kBase + 0x900);
  core.set_reg(2, 1);
  EXPECT_EQ(core.step().status, StepStatus::Ok);
  EXPECT_EQ(bus.word(kBase + 0x900), 1u);
}

TEST_F(Rv32TohostTest, UnmappedTohostStillExits) {
  const StepResult r = store_to_tohost(kUnmapped, 7);
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 3);
}

TEST_F(Rv32TohostTest, EvenValueIsAnUnservedSyscall) {
  const StepResult r = store_to_tohost(kBase + 0x900, 0x80001000u);
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_NE(r.message.find("tohost write 0x80001000"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("HTIF syscall"), std::string::npos) << r.message;
}

TEST_F(Rv32TohostTest, ThroughDmi) {
  core.set_dmi(bus.mem.data(), kBase, static_cast<uint32_t>(bus.mem.size()), 0, 0);
  const StepResult r = store_to_tohost(kBase + 0x900, 9);
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 4);
  EXPECT_EQ(bus.word(kBase + 0x900), 9u);
  EXPECT_EQ(bus.writes, 0u);
}

// ---- semihosting -------------------------------------------------------------------------

class Rv32SemihostTest : public Rv32CoreTest {
 protected:
  Rv32SemihostTest() {
    core.set_semihosting(&io);
    Asm a = code(kSeq);
    a(slli(0, 0, 0x1f))(ebreak())(srai(0, 0, 7));
  }
  // Runs the semihosting sequence with a0 = op, a1 = arg; returns the ebreak's step.
  StepResult call(uint32_t op, uint32_t arg) {
    core.set_pc(kSeq);
    core.set_reg(10, op);
    core.set_reg(11, arg);
    step();  // slli x0
    const StepResult r = core.step();
    if (r.status == StepStatus::Ok) {
      EXPECT_EQ(core.pc(), kSeq + 8);
      step();  // srai x0
    }
    return r;
  }
  uint32_t put_string(uint32_t at, const std::string& s) {
    for (size_t i = 0; i < s.size(); ++i) bus.put8(at + static_cast<uint32_t>(i), static_cast<uint8_t>(s[i]));
    bus.put8(at + static_cast<uint32_t>(s.size()), 0);
    return at;
  }
  uint32_t block(std::initializer_list<uint32_t> words) {
    uint32_t at = kBlock;
    for (uint32_t w : words) {
      bus.put32(at, w);
      at += 4;
    }
    return kBlock;
  }
  static constexpr uint32_t kSeq = kBase + 0x100;
  static constexpr uint32_t kBlock = kBase + 0x800;
  static constexpr uint32_t kText = kBase + 0x900;
  RecordingIo io;
};

TEST_F(Rv32SemihostTest, Write0WritecWrite) {
  StepResult r = call(semihost::sys_write0, put_string(kText, "hello, "));
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_EQ(r.cycles, CycleTable::defaults().system);
  put_string(kText + 0x40, "W");
  call(semihost::sys_writec, kText + 0x40);
  EXPECT_EQ(core.reg(10), semihost::sys_writec);  // a0 untouched by SYS_WRITEC
  put_string(kText + 0x80, "orld!\nIGNORED");
  call(semihost::sys_write, block({1, kText + 0x80, 6}));
  EXPECT_EQ(core.reg(10), 0u);  // bytes not written
  call(semihost::sys_write, block({2, kText + 0x80, 1}));
  EXPECT_EQ(io.out, "hello, World!\no");
  call(semihost::sys_write, block({7, kText + 0x80, 3}));  // not a console handle
  EXPECT_EQ(core.reg(10), 3u);
  EXPECT_EQ(io.out, "hello, World!\no");
  EXPECT_EQ(core.instret(), 5u * 3);
}

// A semihosting ebreak at a 2-aligned pc (compressed code) and a parameter block at an odd
// address: the core still asks the bus only for aligned accesses (found by tests/fuzz/fuzz_iss).
TEST_F(Rv32SemihostTest, UnalignedSequenceAndBlockUseAlignedBusAccesses) {
  constexpr uint32_t seq = kBase + 0x202;
  Asm a = code(seq);
  a(slli(0, 0, 0x1f))(ebreak())(srai(0, 0, 7));
  put_string(kText, "odd");
  const uint32_t blk = kBlock + 0x41;
  const uint32_t words[3] = {1, kText, 3};
  for (unsigned i = 0; i < 12; ++i) bus.put8(blk + i, static_cast<uint8_t>(words[i / 4] >> (8 * (i % 4))));
  core.set_pc(seq);
  core.set_reg(10, semihost::sys_write);
  core.set_reg(11, blk);
  step(2);
  EXPECT_EQ(core.pc(), seq + 8);
  EXPECT_EQ(io.out, "odd");
  EXPECT_EQ(core.reg(10), 0u);  // every byte written
  EXPECT_EQ(bus.misaligned, 0u);
}

TEST_F(Rv32SemihostTest, ExitAndExitExtended) {
  StepResult r = call(semihost::sys_exit, semihost::adp_stopped_application_exit);
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 0);
  r = call(semihost::sys_exit, 0x20023);  // ADP_Stopped_RunTimeErrorUnknown
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 1);
  r = call(semihost::sys_exit_extended, block({semihost::adp_stopped_application_exit, 42}));
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 42);
  r = call(semihost::sys_exit_extended, block({0x20023, 42}));
  EXPECT_EQ(r.exit_code, 1);
  // The 64-bit style block passed to SYS_EXIT by some RV32 programs.
  r = call(semihost::sys_exit, block({semihost::adp_stopped_application_exit, 3}));
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 3);
}

TEST_F(Rv32SemihostTest, UnknownOperationsReturnMinusOne) {
  for (uint32_t op : {0x00u, 0x10u, 0x11u, 0x12u, 0x16u, 0x17u, 0x30u, 0x31u, 0x99u, 0x100u}) {
    const StepResult r = call(op, 0);
    EXPECT_EQ(r.status, StepStatus::Ok);
    EXPECT_EQ(core.reg(10), 0xFFFFFFFFu) << std::hex << op;
  }
}

TEST_F(Rv32SemihostTest, FeaturesFileAnnouncesExitExtended) {
  // picolibc's sys_semihost_feature: open, flen, read the magic, read the feature byte, close.
  put_string(kText, ":semihosting-features");
  call(semihost::sys_open, block({kText, 0, 21}));
  const uint32_t h = core.reg(10);
  EXPECT_NE(h, 0xFFFFFFFFu);
  call(semihost::sys_flen, block({h}));
  EXPECT_EQ(core.reg(10), 5u);
  call(semihost::sys_read, block({h, kText + 0x40, 4}));
  EXPECT_EQ(core.reg(10), 0u);
  EXPECT_EQ(bus.word(kText + 0x40), 0x42464853u);  // "SHFB"
  call(semihost::sys_read, block({h, kText + 0x44, 1}));
  EXPECT_EQ(core.reg(10), 0u);
  EXPECT_EQ(bus.byte(kText + 0x44), 0x03u);  // EXIT_EXTENDED | STDOUT_STDERR
  call(semihost::sys_read, block({h, kText + 0x45, 4}));
  EXPECT_EQ(core.reg(10), 4u);  // end of file
  call(semihost::sys_seek, block({h, 4}));
  EXPECT_EQ(core.reg(10), 0u);
  call(semihost::sys_read, block({h, kText + 0x46, 1}));
  EXPECT_EQ(bus.byte(kText + 0x46), 0x03u);
  call(semihost::sys_close, block({h}));
  EXPECT_EQ(core.reg(10), 0u);
}

TEST_F(Rv32SemihostTest, ConsoleHandlesAndOtherCalls) {
  put_string(kText, ":tt");
  call(semihost::sys_open, block({kText, 0, 3}));
  EXPECT_EQ(core.reg(10), 0u);
  call(semihost::sys_open, block({kText, 4, 3}));
  EXPECT_EQ(core.reg(10), 1u);
  call(semihost::sys_open, block({kText, 8, 3}));
  EXPECT_EQ(core.reg(10), 2u);
  put_string(kText, "file.txt");
  call(semihost::sys_open, block({kText, 0, 8}));
  EXPECT_EQ(core.reg(10), 0xFFFFFFFFu);
  call(semihost::sys_istty, block({1}));
  EXPECT_EQ(core.reg(10), 1u);
  call(semihost::sys_istty, block({9}));
  EXPECT_EQ(core.reg(10), 0u);
  call(semihost::sys_read, block({0, kText, 10}));
  EXPECT_EQ(core.reg(10), 10u);  // stdin: end of file
  call(semihost::sys_readc, 0);
  EXPECT_EQ(core.reg(10), 0xFFFFFFFFu);
  call(semihost::sys_errno, 0);
  EXPECT_EQ(core.reg(10), 0u);
  call(semihost::sys_iserror, block({0xFFFFFFFFu}));
  EXPECT_EQ(core.reg(10), 1u);
  bus.put8(kText + 0x40, 'x');
  call(semihost::sys_get_cmdline, block({kText + 0x40, 80}));
  EXPECT_EQ(core.reg(10), 0u);
  EXPECT_EQ(bus.byte(kText + 0x40), 0u);
  EXPECT_EQ(bus.word(kBlock + 4), 0u);
  EXPECT_EQ(io.out, "");
}

TEST_F(Rv32SemihostTest, EbreakOutsideTheSequenceIsABreakpoint) {
  install_handler();
  bus.put32(kBase + 0x200, ebreak());
  core.set_pc(kBase + 0x200);
  step();
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), cause::breakpoint);
  // Sequence with a compressed ebreak: not semihosting either.
  Asm a = code(kBase + 0x300);
  a(slli(0, 0, 0x1f)).c(c_ebreak())(srai(0, 0, 7));
  core.set_pc(kBase + 0x304);
  step();
  EXPECT_EQ(core.pc(), handler());
}

TEST_F(Rv32SemihostTest, OffMeansAnOrdinaryEbreak) {
  install_handler();
  core.set_semihosting(nullptr);
  core.set_pc(kSeq + 4);
  step();
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mepc), kSeq + 4);
}

TEST_F(Rv32SemihostTest, ServedEvenWithTheDebugBreakOnAndThroughDmi) {
  core.set_debug_break(true);
  core.set_dmi(bus.mem.data(), kBase, static_cast<uint32_t>(bus.mem.size()), 1, 1);
  call(semihost::sys_write0, put_string(kText, "via dmi"));
  EXPECT_EQ(io.out, "via dmi");
  EXPECT_EQ(bus.reads + bus.fetches, 0u);
}

// ---- debug break -------------------------------------------------------------------------

TEST_F(Rv32CoreTest, DebugBreakStopsAtTheEbreak) {
  core.set_debug_break(true);
  code()(addi(1, 0, 1))(ebreak()).c(c_ebreak());
  step();
  const uint64_t cycles = core.cycle();
  StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::DebugBreak);
  EXPECT_EQ(r.cycles, 0u);
  EXPECT_EQ(core.pc(), kBase + 4);
  EXPECT_EQ(core.instret(), 1u);
  EXPECT_EQ(core.cycle(), cycles);
  EXPECT_EQ(csr(csr::mcause), 0u);
  r = core.step();  // stays there
  EXPECT_EQ(r.status, StepStatus::DebugBreak);
  EXPECT_EQ(core.pc(), kBase + 4);
  core.set_pc(kBase + 8);
  r = core.step();
  EXPECT_EQ(r.status, StepStatus::DebugBreak);  // c.ebreak too
  EXPECT_EQ(core.pc(), kBase + 8);
  core.set_debug_break(false);
  r = core.step();
  EXPECT_EQ(r.status, StepStatus::Fault);  // breakpoint, no handler
  EXPECT_EQ(r.message, "breakpoint: instruction 0x9002 at pc 0x80000008 (no trap handler: mtvec = 0)");
}

// ---- interrupts --------------------------------------------------------------------------

class Rv32IrqTest : public Rv32CoreTest {
 protected:
  Rv32IrqTest() {
    Asm a = code();
    for (int i = 0; i < 16; ++i) a(addi(1, 1, 1));
    bus.put32(handler(), jal(0, 0));
    bus.put32(kVectors, jal(0, 0));
  }
  void enable(uint32_t mie, bool global) {
    ASSERT_TRUE(core.write_csr(csr::mie, mie));
    ASSERT_TRUE(core.write_csr(csr::mstatus, global ? mstatus_bits::mie : 0));
  }
  static constexpr uint32_t kVectors = kBase + 0x2000;
};

TEST_F(Rv32IrqTest, TimerInterruptIsTakenWithTheRightCauseAndEpc) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  enable(1u << irq::mtip, true);
  step(2);
  core.set_irq(irq::mtip, true);
  EXPECT_TRUE(core.interrupt_pending());
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_EQ(r.cycles, CycleTable::defaults().trap_entry);
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mcause), 0x80000007u);
  EXPECT_EQ(csr(csr::mepc), kBase + 8);
  EXPECT_EQ(csr(csr::mtval), 0u);
  EXPECT_EQ(csr(csr::mstatus), mstatus_bits::mpie | mstatus_bits::mpp);
  EXPECT_EQ(core.instret(), 2u);
  EXPECT_EQ(core.reg(1), 2u);
  // MIE is now 0: the still-pending interrupt is not taken again.
  step();
  EXPECT_EQ(core.pc(), handler());
}

TEST_F(Rv32IrqTest, VectoredMtvecSendsInterruptsToBasePlusFourTimesCause) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, kVectors | 1));
  enable(0x888, true);
  core.set_irq(irq::mtip, true);
  step();
  EXPECT_EQ(core.pc(), kVectors + 4 * 7);
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mie));
  core.set_irq(irq::mtip, false);
  core.set_irq(irq::msip, true);
  step();
  EXPECT_EQ(core.pc(), kVectors + 4 * 3);
  EXPECT_EQ(csr(csr::mcause), 0x80000003u);
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mie));
  core.set_irq(irq::msip, false);
  core.set_irq(irq::meip, true);
  step();
  EXPECT_EQ(core.pc(), kVectors + 4 * 11);
  EXPECT_EQ(csr(csr::mcause), 0x8000000Bu);
  // Exceptions go to the base.
  core.set_irq(irq::meip, false);
  bus.put32(kBase + 0x40, ecall());
  core.set_pc(kBase + 0x40);
  step();
  EXPECT_EQ(core.pc(), kVectors);
}

TEST_F(Rv32IrqTest, PriorityIsExternalThenSoftwareThenTimer) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  core.set_irq(irq::mtip, true);
  core.set_irq(irq::msip, true);
  core.set_irq(irq::meip, true);
  const std::pair<uint32_t, uint32_t> order[] = {{0x888, 11}, {0x088, 3}, {0x080, 7}};
  for (const auto& [mie, code] : order) {
    core.set_pc(kBase);
    enable(mie, true);
    step();
    EXPECT_EQ(csr(csr::mcause), cause::interrupt_bit | code);
  }
}

TEST_F(Rv32IrqTest, NotTakenInMachineModeWithMieClearNorWhenMaskedOrLowered) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  enable(1u << irq::mtip, false);
  core.set_irq(irq::mtip, true);
  EXPECT_TRUE(core.interrupt_pending());
  step(2);
  EXPECT_EQ(core.pc(), kBase + 8);
  enable(1u << irq::msip, true);  // pending, but not enabled in mie
  EXPECT_FALSE(core.interrupt_pending());
  step();
  EXPECT_EQ(core.pc(), kBase + 12);
  enable(1u << irq::mtip, true);
  core.set_irq(irq::mtip, false);  // level-sensitive: lowered before the step
  step();
  EXPECT_EQ(core.pc(), kBase + 16);
}

TEST_F(Rv32IrqTest, TakenInUserModeWhateverMstatusMie) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  ASSERT_TRUE(core.write_csr(csr::mepc, kBase));
  bus.put32(kBase + 0x3000, mret());
  core.set_pc(kBase + 0x3000);
  enable(1u << irq::meip, false);  // MPP = U
  step();
  ASSERT_EQ(core.priv(), Rv32Core::Priv::User);
  core.set_irq(irq::meip, true);
  step();
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(core.priv(), Rv32Core::Priv::Machine);
  EXPECT_EQ(csr(csr::mcause), 0x8000000Bu);
  EXPECT_EQ(csr(csr::mepc), kBase);
  EXPECT_EQ(csr(csr::mstatus) & mstatus_bits::mpp, 0u);
}

TEST_F(Rv32IrqTest, HandlerReturnsWithMret) {
  Asm h = code(handler());
  h(addi(9, 9, 1))(csrw(csr::mie, 0))(mret());
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  enable(1u << irq::mtip, true);
  step();
  core.set_irq(irq::mtip, true);
  step(4);  // take, addi, csrw mie, mret
  EXPECT_EQ(core.pc(), kBase + 4);
  EXPECT_EQ(core.reg(9), 1u);
  EXPECT_EQ(csr(csr::mstatus) & mstatus_bits::mie, mstatus_bits::mie);
  step();
  EXPECT_EQ(core.reg(1), 2u);
}

// ---- WFI -----------------------------------------------------------------------------------

TEST_F(Rv32IrqTest, WfiSleepsUntilAnInterruptIsPendingThenContinuesWhenMieIsClear) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  enable(1u << irq::mtip, false);
  bus.put32(kBase + 4, wfi());
  step();
  StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Wfi);
  EXPECT_EQ(r.cycles, CycleTable::defaults().wfi);
  EXPECT_TRUE(core.in_wfi());
  EXPECT_EQ(core.pc(), kBase + 8);  // wfi completed
  EXPECT_EQ(core.instret(), 2u);
  for (int i = 0; i < 3; ++i) {
    r = core.step();
    EXPECT_EQ(r.status, StepStatus::Wfi);
    EXPECT_EQ(r.cycles, 0u);
  }
  EXPECT_EQ(core.pc(), kBase + 8);
  EXPECT_EQ(core.instret(), 2u);
  const uint64_t before = core.cycle();
  core.add_idle_cycles(1000);
  EXPECT_EQ(core.cycle(), before + 1000);
  core.set_irq(irq::msip, true);  // not enabled in mie: still asleep
  EXPECT_EQ(core.step().status, StepStatus::Wfi);
  core.set_irq(irq::mtip, true);
  r = core.step();  // wakes; MIE = 0, so the next instruction runs instead of the handler
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_FALSE(core.in_wfi());
  EXPECT_EQ(core.pc(), kBase + 12);
  EXPECT_EQ(core.reg(1), 2u);
  EXPECT_EQ(csr(csr::mcause), 0u);
}

TEST_F(Rv32IrqTest, WfiWakesIntoTheHandlerWhenEnabled) {
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  enable(1u << irq::mtip, true);
  bus.put32(kBase, wfi());
  EXPECT_EQ(core.step().status, StepStatus::Wfi);
  EXPECT_EQ(core.step().status, StepStatus::Wfi);
  core.set_irq(irq::mtip, true);
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_EQ(r.cycles, CycleTable::defaults().trap_entry);
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(csr(csr::mepc), kBase + 4);  // after the wfi
  EXPECT_EQ(csr(csr::mcause), 0x80000007u);
  EXPECT_FALSE(core.in_wfi());
}

TEST_F(Rv32IrqTest, WfiWithAnInterruptAlreadyPendingDoesNotSleep) {
  enable(1u << irq::meip, false);
  core.set_irq(irq::meip, true);
  bus.put32(kBase, wfi());
  const StepResult r = core.step();
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_FALSE(core.in_wfi());
  EXPECT_EQ(core.pc(), kBase + 4);
}

// ---- cycles ------------------------------------------------------------------------------

CycleTable distinct_table() {
  CycleTable t;
  t.alu = 2;
  t.branch_taken = 7;
  t.branch_not_taken = 3;
  t.jump = 11;
  t.load = 13;
  t.store = 17;
  t.mul = 19;
  t.div = 23;
  t.csr = 29;
  t.system = 31;
  t.fence = 37;
  t.wfi = 41;
  t.trap_entry = 43;
  return t;
}

class Rv32CycleTest : public Rv32CoreTest {
 protected:
  Rv32CycleTest() : Rv32CoreTest(distinct_table()) {}
  // One instruction at kBase from reset, with a trap handler installed and x1 = kBase + 0x800.
  uint32_t cost(uint32_t insn) {
    core.reset(kBase);
    install_handler();
    core.set_reg(1, kBase + 0x800);
    bus.put32(kBase, insn);
    const StepResult r = core.step();
    EXPECT_NE(r.status, StepStatus::Fault) << r.message;
    return r.cycles;
  }
  uint32_t cost16(uint16_t insn) {
    core.reset(kBase);
    core.set_reg(8, kBase + 0x800);
    bus.put16(kBase, insn);
    return core.step().cycles;
  }
};

TEST_F(Rv32CycleTest, EveryClassCostsItsTableEntry) {
  EXPECT_EQ(cost(addi(2, 0, 1)), 2u);
  EXPECT_EQ(cost(lui(2, 1)), 2u);
  EXPECT_EQ(cost(auipc(2, 1)), 2u);
  EXPECT_EQ(cost(sra(2, 1, 1)), 2u);
  EXPECT_EQ(cost(beq(0, 0, 8)), 7u);
  EXPECT_EQ(cost(bne(0, 0, 8)), 3u);
  EXPECT_EQ(cost(bltu(0, 1, 8)), 7u);
  EXPECT_EQ(cost(jal(0, 8)), 11u);
  EXPECT_EQ(cost(jalr(0, 1, 0)), 11u);
  EXPECT_EQ(cost(lw(2, 1, 0)), 13u);
  EXPECT_EQ(cost(lbu(2, 1, 1)), 13u);
  EXPECT_EQ(cost(sw(2, 1, 0)), 17u);
  EXPECT_EQ(cost(sb(2, 1, 0)), 17u);
  EXPECT_EQ(cost(mulhu(2, 1, 1)), 19u);
  EXPECT_EQ(cost(remu(2, 1, 0)), 23u);
  EXPECT_EQ(cost(csrr(2, csr::mscratch)), 29u);
  EXPECT_EQ(cost(csrrwi(2, csr::mscratch, 1)), 29u);
  EXPECT_EQ(cost(fence_i()), 31u);
  EXPECT_EQ(cost(fence()), 37u);
  EXPECT_EQ(cost(wfi()), 41u);
  // mret (M-mode, mepc = 0 after reset)
  EXPECT_EQ(cost(mret()), 31u);
}

TEST_F(Rv32CycleTest, CompressedInstructionsUseTheSameClasses) {
  EXPECT_EQ(cost16(c_li(9, 1)), 2u);
  EXPECT_EQ(cost16(c_lw(9, 8, 0)), 13u);
  EXPECT_EQ(cost16(c_sw(9, 8, 0)), 17u);
  EXPECT_EQ(cost16(c_j(8)), 11u);
  EXPECT_EQ(cost16(c_beqz(9, 8)), 7u);  // x9 = 0
  EXPECT_EQ(cost16(c_bnez(9, 8)), 3u);
  EXPECT_EQ(cost16(c_jr(8)), 11u);
}

TEST_F(Rv32CycleTest, TrapsCostTheirInstructionPlusTrapEntry) {
  EXPECT_EQ(cost(ecall()), 31u + 43u);
  EXPECT_EQ(core.pc(), handler());
  EXPECT_EQ(cost(ebreak()), 31u + 43u);
  EXPECT_EQ(cost(0xFFFFFFFF), 43u);  // illegal: no class
  EXPECT_EQ(cost(lw(2, 1, 2)), 13u + 43u);  // misaligned
  EXPECT_EQ(cost(csrr(2, 0x7C0)), 29u + 43u);  // illegal CSR
  EXPECT_EQ(core.pc(), handler());
  core.reset(kBase);
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  core.set_reg(1, kUnmapped);
  bus.put32(kBase, sw(2, 1, 0));
  EXPECT_EQ(core.step().cycles, 17u + 43u);
  // An interrupt costs trap_entry.
  ASSERT_TRUE(core.write_csr(csr::mie, 0x80));
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mie));
  core.set_irq(irq::mtip, true);
  EXPECT_EQ(core.step().cycles, 43u);
}

TEST_F(Rv32CycleTest, BusWaitCyclesAreAddedPerAccess) {
  bus.read_wait = 5;
  bus.write_wait = 6;
  EXPECT_EQ(cost(addi(2, 0, 1)), 2u + 5);        // fetch
  EXPECT_EQ(cost(lw(2, 1, 0)), 13u + 5 + 5);     // fetch + read
  EXPECT_EQ(cost(sh(2, 1, 0)), 17u + 5 + 6);     // fetch + write
  EXPECT_EQ(cost(beq(0, 0, 8)), 7u + 5);
}

TEST_F(Rv32CycleTest, McycleIsTheSumOfStepsAndIdleCycles) {
  bus.read_wait = 1;
  Asm a = code();
  a(addi(1, 0, 3));                                 // 2 + 1
  a(addi(1, 1, -1));                                // loop: 2 + 1
  a(bne(1, 0, -4));                                 // 7 + 1 taken x2, 3 + 1 once
  a(csrr(5, csr::mcycle));                          // reads the cycles before it: 29 + 1
  uint64_t sum = 0;
  for (int i = 0; i < 8; ++i) sum += core.step().cycles;
  EXPECT_EQ(sum, 3u + 3 * 3 + 8 * 2 + 4 + 30);
  EXPECT_EQ(core.cycle(), sum);
  EXPECT_EQ(core.reg(5), sum - 30);
  core.add_idle_cycles(77);
  EXPECT_EQ(core.cycle(), sum + 77);
  EXPECT_EQ(core.instret(), 8u);
}

TEST_F(Rv32CycleTest, TableCanBeReplacedAtRunTime) {
  CycleTable t = distinct_table();
  t.alu = 100;
  core.set_cycle_table(t);
  EXPECT_EQ(cost(addi(2, 0, 1)), 100u);
  EXPECT_EQ(core.cycle_table().alu, 100u);
}

TEST(Rv32CycleTableTest, NamedAccess) {
  const std::vector<std::string> names = CycleTable::names();
  const std::vector<std::string> expect = {"alu",   "branch_taken", "branch_not_taken", "jump",  "load",
                                           "store", "mul",          "div",              "csr",   "system",
                                           "fence", "wfi",          "trap_entry"};
  EXPECT_EQ(names, expect);
  CycleTable t;
  for (const std::string& n : names) {
    uint32_t v = 0;
    EXPECT_TRUE(t.get(n, v)) << n;
    EXPECT_TRUE(t.set(n, v + 1000)) << n;
    uint32_t w = 0;
    EXPECT_TRUE(t.get(n, w));
    EXPECT_EQ(w, v + 1000) << n;
    EXPECT_FALSE(CycleTable::description(n).empty()) << n;
  }
  EXPECT_EQ(t.div, 34u + 1000);
  EXPECT_FALSE(t.set("bogus", 1));
  EXPECT_FALSE(t.set("", 1));
  uint32_t v;
  EXPECT_FALSE(t.get("ALU", v));
  const CycleTable& d = CycleTable::defaults();
  EXPECT_EQ(d.alu, 1u);
  EXPECT_EQ(d.branch_taken, 3u);
  EXPECT_EQ(d.branch_not_taken, 1u);
  EXPECT_EQ(d.jump, 3u);
  EXPECT_EQ(d.load, 2u);
  EXPECT_EQ(d.store, 1u);
  EXPECT_EQ(d.mul, 3u);
  EXPECT_EQ(d.div, 34u);
  EXPECT_EQ(d.csr, 2u);
  EXPECT_EQ(d.system, 4u);
  EXPECT_EQ(d.fence, 1u);
  EXPECT_EQ(d.wfi, 2u);
  EXPECT_EQ(d.trap_entry, 4u);
}

// ---- DMI -----------------------------------------------------------------------------------

// A loop with loads, stores, a multiply, a division, compressed and full instructions, ending
// with a store to tohost.
void put_loop_program(TestBus& bus) {
  Asm a(bus, kBase);
  li(a, 1, kBase + 0x8000);   // x1 = array
  a(addi(2, 0, 200));         // x2 = count
  a(addi(3, 0, 0));           // x3 = checksum
  li(a, 10, kBase + 0xFF00);  // x10 = tohost
  const uint32_t loop = a.here();
  a(lw(4, 1, 0));
  a(add(4, 4, 2));
  a(mul(5, 4, 2));
  a(sw(5, 1, 0));
  a.c(c_addi(1, 4));
  a(divu(6, 5, 2));
  a(xor_(3, 3, 6));
  a(sb(3, 1, 1));
  a.c(c_addi(2, -1));
  a(bne(2, 0, static_cast<int32_t>(loop - a.here())));
  a(addi(11, 0, 1));
  a(sw(11, 10, 0));
  for (uint32_t i = 0; i < 256; ++i) bus.put32(kBase + 0x8000 + 4 * i, i * 7919u);
}

struct RunTrace {
  std::vector<uint32_t> cycles;
  uint64_t total = 0, instret = 0;
  uint32_t regs[32] = {};
  std::vector<uint8_t> mem;
  StepResult last;
};

RunTrace run_loop(bool dmi, uint32_t dmi_size, uint32_t read_wait, uint32_t write_wait) {
  TestBus bus;
  bus.read_wait = read_wait;
  bus.write_wait = write_wait;
  put_loop_program(bus);
  Rv32Core core(bus);
  core.reset(kBase);
  core.set_tohost(kBase + 0xFF00);
  if (dmi) core.set_dmi(bus.mem.data(), kBase, dmi_size, read_wait, write_wait);
  RunTrace t;
  for (int i = 0; i < 100000; ++i) {
    t.last = core.step();
    t.cycles.push_back(t.last.cycles);
    if (t.last.status != StepStatus::Ok) break;
  }
  t.total = core.cycle();
  t.instret = core.instret();
  for (unsigned r = 0; r < 32; ++r) t.regs[r] = core.reg(r);
  t.mem = bus.mem;
  if (dmi && dmi_size == bus.mem.size()) {
    EXPECT_EQ(bus.reads + bus.writes + bus.fetches, 0u) << "everything inside the window";
  }
  return t;
}

void expect_same(const RunTrace& a, const RunTrace& b) {
  EXPECT_EQ(a.last.status, StepStatus::Exit);
  EXPECT_EQ(b.last.status, StepStatus::Exit);
  EXPECT_EQ(a.cycles, b.cycles);
  EXPECT_EQ(a.total, b.total);
  EXPECT_EQ(a.instret, b.instret);
  for (unsigned r = 0; r < 32; ++r) EXPECT_EQ(a.regs[r], b.regs[r]) << "x" << r;
  EXPECT_TRUE(a.mem == b.mem);
}

TEST(Rv32DmiTest, SameCyclesAndResultsAsTheBusPort) {
  const RunTrace bus = run_loop(false, 0, 2, 3);
  const RunTrace dmi = run_loop(true, 0x10000, 2, 3);
  expect_same(bus, dmi);
  EXPECT_GT(bus.instret, 2000u);
  EXPECT_GT(bus.total, bus.instret * 3);
}

TEST(Rv32DmiTest, PartialWindowFallsBackToTheBusPortWithTheSameTiming) {
  // The window covers the code but not the data at +0x8000, nor tohost.
  const RunTrace bus = run_loop(false, 0, 1, 4);
  const RunTrace dmi = run_loop(true, 0x8000, 1, 4);
  expect_same(bus, dmi);
  // A window ending in the middle of the loop's code: fetches straddle its end.
  const RunTrace odd = run_loop(true, 0x2A, 1, 4);
  expect_same(bus, odd);
}

TEST(Rv32DmiTest, WithoutWaitCycles) { expect_same(run_loop(false, 0, 0, 0), run_loop(true, 0x10000, 0, 0)); }

TEST_F(Rv32CoreTest, DmiAccessesHitMemoryAndClearDmiRestoresTheBus) {
  core.set_dmi(bus.mem.data(), kBase, static_cast<uint32_t>(bus.mem.size()), 0, 0);
  EXPECT_TRUE(core.has_dmi());
  bus.put32(kBase + 0x800, 0x8081FF7Fu);
  core.set_reg(1, kBase + 0x800);
  core.set_reg(2, 0xDEADBEEF);
  code()(lb(3, 1, 0))(lh(4, 1, 2))(lbu(5, 1, 3))(sh(2, 1, 4))(sb(2, 1, 7))(lw(6, 1, 4));
  step(6);
  EXPECT_EQ(core.reg(3), 0x7Fu);
  EXPECT_EQ(core.reg(4), 0xFFFF8081u);
  EXPECT_EQ(core.reg(5), 0x80u);
  EXPECT_EQ(core.reg(6), 0xEF00BEEFu);
  EXPECT_EQ(bus.reads + bus.writes + bus.fetches, 0u);
  core.clear_dmi();
  EXPECT_FALSE(core.has_dmi());
  core.set_pc(kBase);
  step();
  EXPECT_EQ(bus.fetches, 1u);
  EXPECT_EQ(bus.reads, 2u);  // the fetch (through read) and the load
}

TEST_F(Rv32CoreTest, ReadOnlyDmiWindowSendsStoresToTheBusPort) {
  bus.read_wait = 2;
  bus.write_wait = 3;
  core.set_dmi(bus.mem.data(), kBase, static_cast<uint32_t>(bus.mem.size()), 2, 3, false);
  core.set_reg(1, kBase + 0x800);
  core.set_reg(2, 0x55);
  code()(sw(2, 1, 0))(lw(3, 1, 0));
  const uint32_t store_cycles = step();
  EXPECT_EQ(store_cycles, CycleTable::defaults().store + 2 + 3);
  EXPECT_EQ(bus.writes, 1u);
  EXPECT_EQ(bus.fetches + bus.reads, 0u);
  step();
  EXPECT_EQ(core.reg(3), 0x55u);
  EXPECT_EQ(bus.reads, 0u);
  // A store the BusPort refuses (a ROM behind it) is a store access fault.
  struct RomBus : TestBus {
    bool write(uint32_t, unsigned, uint32_t, uint32_t&) override { return false; }
  } rom;
  Rv32Core c2(rom);
  c2.reset(kBase);
  c2.set_dmi(rom.mem.data(), kBase, static_cast<uint32_t>(rom.mem.size()), 0, 0, false);
  c2.set_fault_on_unhandled_trap(true);
  rom.put32(kBase, sw(0, 1, 0));
  c2.set_reg(1, kBase + 0x800);
  const StepResult r = c2.step();
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_NE(r.message.find("store access fault at address 0x80000800"), std::string::npos) << r.message;
}

TEST_F(Rv32CoreTest, SelfModifyingCodeIsSeenThroughBothPaths) {
  for (int path = 0; path < 2; ++path) {
    core.reset(kBase);
    if (path == 1) core.set_dmi(bus.mem.data(), kBase, static_cast<uint32_t>(bus.mem.size()), 0, 0);
    // x5 = a new instruction, stored over the one at +12 before it first runs.
    Asm a = code();
    li(a, 5, addi(7, 7, 100));   // +0, +4
    a(sw(5, 6, 12));             // +8
    a(addi(7, 7, 1));            // +12
    a(jal(0, -4));               // +16: back to +12
    core.set_reg(6, kBase);
    step(2 + 1);                 // li, store: patches +12 before it runs
    step(1);                     // +12: the new instruction
    EXPECT_EQ(core.reg(7), 100u) << "path " << path;
    step(2);                     // jal, +12 again (the decode cache must not hold the old one)
    EXPECT_EQ(core.reg(7), 200u) << "path " << path;
    core.set_reg(7, 0);
    bus.put32(kBase + 12, addi(7, 7, 1));  // patched from outside (a DMA, a debugger)
    step(2);
    EXPECT_EQ(core.reg(7), 1u) << "path " << path;
  }
}

// ---- run(), reset() ----------------------------------------------------------------------

TEST_F(Rv32CoreTest, RunStepsUntilTheBudgetOrAStop) {
  Asm a = code();
  for (int i = 0; i < 100; ++i) a(addi(1, 1, 1));
  a(wfi());
  StepResult r = core.run(10);
  EXPECT_EQ(r.status, StepStatus::Ok);
  EXPECT_EQ(r.cycles, 10u);
  EXPECT_EQ(core.reg(1), 10u);
  r = core.run(1000000);
  EXPECT_EQ(r.status, StepStatus::Wfi);
  EXPECT_EQ(r.cycles, 90u + CycleTable::defaults().wfi);
  EXPECT_EQ(core.reg(1), 100u);
  r = core.run(1000);
  EXPECT_EQ(r.status, StepStatus::Wfi);
  EXPECT_EQ(r.cycles, 0u);
  EXPECT_EQ(core.cycle(), 100u + CycleTable::defaults().wfi);
}

TEST_F(Rv32CoreTest, RunReportsFaultsAndExits) {
  code()(addi(1, 0, 1))(0xFFFFFFFF);
  StepResult r = core.run(1000);
  EXPECT_EQ(r.status, StepStatus::Fault);
  EXPECT_EQ(r.message, "illegal instruction 0xffffffff at pc 0x80000004 (no trap handler: mtvec = 0)");
  core.reset(kBase);
  core.set_tohost(kBase + 0x800);
  Asm a = code();
  li(a, 1, kBase + 0x800);
  a(addi(2, 0, 5))(sw(2, 1, 0));
  r = core.run(1000);
  EXPECT_EQ(r.status, StepStatus::Exit);
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(Rv32CoreTest, ResetClearsTheArchitecturalState) {
  install_handler();
  core.set_irq(irq::mtip, true);
  ASSERT_TRUE(core.write_csr(csr::mie, 0x80));
  ASSERT_TRUE(core.write_csr(csr::mscratch, 5));
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mpie));
  code()(addi(1, 0, 1))(ecall());
  step(2);
  core.set_priv(Rv32Core::Priv::User);
  core.reset(kBase + 0x40);
  EXPECT_EQ(core.pc(), kBase + 0x40);
  EXPECT_EQ(core.priv(), Rv32Core::Priv::Machine);
  EXPECT_FALSE(core.in_wfi());
  EXPECT_FALSE(core.interrupt_pending());
  for (unsigned r = 0; r < 32; ++r) EXPECT_EQ(core.reg(r), 0u);
  for (uint16_t n : {csr::mstatus, csr::mie, csr::mip, csr::mtvec, csr::mepc, csr::mcause, csr::mtval,
                     csr::mscratch, csr::mcounteren, csr::mcycle, csr::minstret, csr::mcycleh, csr::minstreth})
    EXPECT_EQ(csr(n), 0u) << std::hex << n;
  EXPECT_EQ(core.instret(), 0u);
  EXPECT_EQ(core.cycle(), 0u);
}

TEST_F(Rv32CoreTest, RegisterAccessorsForTheDebugger) {
  core.set_reg(0, 5);
  core.set_reg(31, 6);
  core.set_reg(32, 7);  // ignored
  EXPECT_EQ(core.reg(0), 0u);
  EXPECT_EQ(core.reg(31), 6u);
  EXPECT_EQ(core.reg(40), 0u);
  core.set_pc(kBase + 0x11);
  EXPECT_EQ(core.pc(), kBase + 0x10);
}

}  // namespace
}  // namespace rv32test
