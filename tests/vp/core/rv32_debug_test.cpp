// The debugger's view of the next step: Rv32Core::next_data_access predicts exactly the data
// access the step then makes (the watchpoints rely on it), for every load and store form,
// and none when the step makes none.
#include <optional>
#include <vector>

#include "rv32_test_support.h"

namespace rv32test {
namespace {

struct Access {
  bool write;
  uint32_t addr;
  unsigned size;
};

// A TestBus that logs the data accesses (not the fetches).
class LoggingBus : public TestBus {
 public:
  bool read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) override {
    if (!fetching_) log.push_back({false, addr, size});
    return TestBus::read(addr, size, value, wait_cycles);
  }
  bool write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) override {
    log.push_back({true, addr, size});
    return TestBus::write(addr, size, value, wait_cycles);
  }
  bool fetch(uint32_t addr, uint32_t& word, uint32_t& wait_cycles) override {
    fetching_ = true;
    const bool ok = TestBus::fetch(addr, word, wait_cycles);
    fetching_ = false;
    return ok;
  }
  std::vector<Access> log;

 private:
  bool fetching_ = false;
};

class Rv32NextAccessTest : public ::testing::Test {
 protected:
  Rv32NextAccessTest() : core(bus) {
    core.reset(kBase);
    core.set_reg(8, kBase + 0x800);  // s0: a data pointer for the compressed forms
    core.set_reg(9, 0x11223344);
    core.set_reg(2, kBase + 0x900);  // sp
    core.set_reg(10, kBase + 0x802);
  }
  // What the core predicts for the instruction at pc, then what the step did.
  std::optional<Access> predicted() {
    uint32_t insn = 0;
    std::memcpy(&insn, &bus.mem[core.pc() - kBase], 4);
    Rv32Core::DataAccess a;
    if (!core.next_data_access(insn, a)) return std::nullopt;
    return Access{a.write, a.addr, a.size};
  }
  std::optional<Access> stepped() {
    bus.log.clear();
    core.step();
    EXPECT_LE(bus.log.size(), 1u);
    if (bus.log.empty()) return std::nullopt;
    return bus.log[0];
  }
  // Places one instruction at pc, predicts and steps it: the two agree.
  void check(uint32_t insn, bool compressed, std::optional<Access> expected) {
    const uint32_t pc = core.pc();
    if (compressed) bus.put16(pc, static_cast<uint16_t>(insn));
    else bus.put32(pc, insn);
    if (compressed) bus.put16(pc + 2, enc::c_nop());
    const std::optional<Access> p = predicted();
    const std::optional<Access> s = stepped();
    ASSERT_EQ(p.has_value(), expected.has_value()) << std::hex << insn;
    ASSERT_EQ(s.has_value(), expected.has_value()) << std::hex << insn;
    if (!expected) return;
    EXPECT_EQ(p->write, expected->write);
    EXPECT_EQ(p->addr, expected->addr) << std::hex << insn;
    EXPECT_EQ(p->size, expected->size);
    EXPECT_EQ(s->write, p->write);
    EXPECT_EQ(s->addr, p->addr);
    EXPECT_EQ(s->size, p->size);
  }

  static constexpr uint32_t handler_at() { return kBase + 0x1000; }

  LoggingBus bus;
  Rv32Core core;
};

TEST_F(Rv32NextAccessTest, EveryLoadAndStoreForm) {
  const uint32_t d = kBase + 0x800;
  check(enc::lb(5, 8, 3), false, Access{false, d + 3, 1});
  check(enc::lbu(5, 8, -1), false, Access{false, d - 1, 1});
  check(enc::lh(5, 8, 6), false, Access{false, d + 6, 2});
  check(enc::lhu(5, 10, 0), false, Access{false, d + 2, 2});
  check(enc::lw(5, 8, 0x7fc), false, Access{false, d + 0x7fc, 4});
  check(enc::sb(9, 8, 1), false, Access{true, d + 1, 1});
  check(enc::sh(9, 8, -2), false, Access{true, d - 2, 2});
  check(enc::sw(9, 8, 12), false, Access{true, d + 12, 4});
  check(enc::c_lw(9, 8, 0x44), true, Access{false, d + 0x44, 4});
  check(enc::c_sw(9, 8, 0x7c), true, Access{true, d + 0x7c, 4});
  check(enc::c_lwsp(5, 0xfc), true, Access{false, kBase + 0x900 + 0xfc, 4});
  check(enc::c_swsp(9, 0x80), true, Access{true, kBase + 0x900 + 0x80, 4});
}

TEST_F(Rv32NextAccessTest, NoAccessNoPrediction) {
  check(enc::addi(5, 5, 1), false, std::nullopt);
  check(enc::c_addi(5, 1), true, std::nullopt);
  check(enc::csrr(5, csr::mstatus), false, std::nullopt);
  check(enc::jal(0, 4), false, std::nullopt);
}

TEST_F(Rv32NextAccessTest, MisalignedAccessesTrapFirst) {
  bus.put32(handler_at(), enc::jal(0, 0));
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler_at()));
  check(enc::lw(5, 8, 2), false, std::nullopt);
  EXPECT_EQ(core.pc(), handler_at());
  core.set_pc(kBase + 0x40);
  check(enc::sh(9, 8, 1), false, std::nullopt);
  EXPECT_EQ(core.pc(), handler_at());
}

TEST_F(Rv32NextAccessTest, AnInterruptTakenFirstMakesNoAccess) {
  bus.put32(handler_at(), enc::jal(0, 0));
  ASSERT_TRUE(core.write_csr(csr::mtvec, handler_at()));
  ASSERT_TRUE(core.write_csr(csr::mie, 1u << irq::mtip));
  core.set_irq(irq::mtip, true);
  // MIE clear: the interrupt waits, the store runs.
  check(enc::sw(9, 8, 0), false, Access{true, kBase + 0x800, 4});
  // MIE set: the step takes the interrupt instead.
  ASSERT_TRUE(core.write_csr(csr::mstatus, mstatus_bits::mie));
  check(enc::sw(9, 8, 4), false, std::nullopt);
  EXPECT_EQ(core.pc(), handler_at());
}

TEST_F(Rv32NextAccessTest, AsleepInWfiMakesNoAccess) {
  ASSERT_TRUE(core.write_csr(csr::mie, 1u << irq::mtip));
  check(enc::wfi(), false, std::nullopt);
  ASSERT_TRUE(core.in_wfi());
  check(enc::sw(9, 8, 0), false, std::nullopt);  // still asleep: the step does nothing
  core.set_irq(irq::mtip, true);                  // woken with MIE clear: the store runs
  check(enc::sw(9, 8, 0), false, Access{true, kBase + 0x800, 4});
}

}  // namespace
}  // namespace rv32test
