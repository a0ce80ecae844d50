// RV32M: multiplication and division, including division by zero and signed overflow.
#include "rv32_test_support.h"

namespace rv32test {
namespace {

using namespace enc;

constexpr uint32_t kMin = 0x80000000u;
constexpr uint32_t kM1 = 0xFFFFFFFFu;  // -1

class Rv32mTest : public Rv32CoreTest {
 protected:
  uint32_t exec(uint32_t insn, uint32_t a, uint32_t b) {
    core.reset(kBase);
    core.set_reg(1, a);
    core.set_reg(2, b);
    bus.put32(kBase, insn);
    step();
    return core.reg(3);
  }
};

TEST_F(Rv32mTest, MulKeepsTheLowWord) {
  EXPECT_EQ(exec(mul(3, 1, 2), 6, 7), 42u);
  EXPECT_EQ(exec(mul(3, 1, 2), kM1, kM1), 1u);
  EXPECT_EQ(exec(mul(3, 1, 2), 0x12345678u, 0x9ABCDEF0u), 0x242D2080u);
  EXPECT_EQ(exec(mul(3, 1, 2), kMin, 2), 0u);
  EXPECT_EQ(exec(mul(3, 1, 2), kM1, 5), static_cast<uint32_t>(-5));
}

TEST_F(Rv32mTest, MulhSignedBySigned) {
  EXPECT_EQ(exec(mulh(3, 1, 2), kM1, kM1), 0u);           // 1
  EXPECT_EQ(exec(mulh(3, 1, 2), kM1, 1), kM1);            // -1
  EXPECT_EQ(exec(mulh(3, 1, 2), kMin, kMin), 0x40000000u);  // 2^62
  EXPECT_EQ(exec(mulh(3, 1, 2), kMin, 0x7FFFFFFFu), 0xC0000000u);
  EXPECT_EQ(exec(mulh(3, 1, 2), 0x7FFFFFFFu, 0x7FFFFFFFu), 0x3FFFFFFFu);
  EXPECT_EQ(exec(mulh(3, 1, 2), 0x12345678u, 0x9ABCDEF0u), 0xF8CC93D6u);
}

TEST_F(Rv32mTest, MulhsuSignedByUnsigned) {
  EXPECT_EQ(exec(mulhsu(3, 1, 2), kM1, kM1), kM1);  // -1 * (2^32 - 1) = -(2^32) + 1
  EXPECT_EQ(exec(mulhsu(3, 1, 2), 1, kM1), 0u);
  EXPECT_EQ(exec(mulhsu(3, 1, 2), kMin, kM1), 0x80000000u);
  EXPECT_EQ(exec(mulhsu(3, 1, 2), 2, kMin), 1u);
  EXPECT_EQ(exec(mulhsu(3, 1, 2), kM1, 1), kM1);
  EXPECT_EQ(exec(mulhsu(3, 1, 2), 0x12345678u, 0x9ABCDEF0u), 0x0B00EA4Eu);
}

TEST_F(Rv32mTest, MulhuUnsignedByUnsigned) {
  EXPECT_EQ(exec(mulhu(3, 1, 2), kM1, kM1), 0xFFFFFFFEu);
  EXPECT_EQ(exec(mulhu(3, 1, 2), kMin, 2), 1u);
  EXPECT_EQ(exec(mulhu(3, 1, 2), 0x12345678u, 0x9ABCDEF0u), 0x0B00EA4Eu);
  EXPECT_EQ(exec(mulhu(3, 1, 2), 0xFFFF, 0xFFFF), 0u);
}

TEST_F(Rv32mTest, DivisionRoundsTowardZero) {
  EXPECT_EQ(exec(div(3, 1, 2), 7, static_cast<uint32_t>(-2)), static_cast<uint32_t>(-3));
  EXPECT_EQ(exec(div(3, 1, 2), static_cast<uint32_t>(-7), 2), static_cast<uint32_t>(-3));
  EXPECT_EQ(exec(div(3, 1, 2), static_cast<uint32_t>(-7), static_cast<uint32_t>(-2)), 3u);
  EXPECT_EQ(exec(rem(3, 1, 2), 7, static_cast<uint32_t>(-2)), 1u);
  EXPECT_EQ(exec(rem(3, 1, 2), static_cast<uint32_t>(-7), 2), static_cast<uint32_t>(-1));
  EXPECT_EQ(exec(rem(3, 1, 2), static_cast<uint32_t>(-7), static_cast<uint32_t>(-2)), static_cast<uint32_t>(-1));
  EXPECT_EQ(exec(divu(3, 1, 2), kM1, 2), 0x7FFFFFFFu);
  EXPECT_EQ(exec(divu(3, 1, 2), static_cast<uint32_t>(-7), 2), 0x7FFFFFFCu);
  EXPECT_EQ(exec(remu(3, 1, 2), kM1, 10), 5u);
  EXPECT_EQ(exec(remu(3, 1, 2), static_cast<uint32_t>(-7), 2), 1u);
  EXPECT_EQ(exec(div(3, 1, 2), 0, 5), 0u);
  EXPECT_EQ(exec(divu(3, 1, 2), 5, kM1), 0u);
  EXPECT_EQ(exec(remu(3, 1, 2), 5, kM1), 5u);
}

TEST_F(Rv32mTest, DivisionByZero) {
  EXPECT_EQ(exec(div(3, 1, 2), 42, 0), kM1);  // quotient all ones
  EXPECT_EQ(exec(div(3, 1, 2), static_cast<uint32_t>(-42), 0), kM1);
  EXPECT_EQ(exec(div(3, 1, 2), 0, 0), kM1);
  EXPECT_EQ(exec(divu(3, 1, 2), 42, 0), kM1);
  EXPECT_EQ(exec(divu(3, 1, 2), 0, 0), kM1);
  EXPECT_EQ(exec(rem(3, 1, 2), 42, 0), 42u);  // remainder = dividend
  EXPECT_EQ(exec(rem(3, 1, 2), static_cast<uint32_t>(-42), 0), static_cast<uint32_t>(-42));
  EXPECT_EQ(exec(remu(3, 1, 2), 42, 0), 42u);
  EXPECT_EQ(exec(remu(3, 1, 2), kM1, 0), kM1);
}

TEST_F(Rv32mTest, SignedOverflow) {
  EXPECT_EQ(exec(div(3, 1, 2), kMin, kM1), kMin);  // INT_MIN / -1 = INT_MIN
  EXPECT_EQ(exec(rem(3, 1, 2), kMin, kM1), 0u);
  EXPECT_EQ(exec(divu(3, 1, 2), kMin, kM1), 0u);  // unsigned: no overflow
  EXPECT_EQ(exec(remu(3, 1, 2), kMin, kM1), kMin);
  EXPECT_EQ(exec(div(3, 1, 2), kMin, 1), kMin);
  EXPECT_EQ(exec(div(3, 1, 2), kMin, 2), 0xC0000000u);
}

TEST_F(Rv32mTest, SameRegisterOperands) {
  core.set_reg(5, 9);
  code()(mul(5, 5, 5))(div(6, 5, 5))(rem(7, 5, 5));
  step(3);
  EXPECT_EQ(core.reg(5), 81u);
  EXPECT_EQ(core.reg(6), 1u);
  EXPECT_EQ(core.reg(7), 0u);
}

TEST_F(Rv32mTest, CyclesFollowTheMulAndDivClasses) {
  const CycleTable& t = CycleTable::defaults();
  const uint32_t m[] = {mul(3, 1, 2), mulh(3, 1, 2), mulhsu(3, 1, 2), mulhu(3, 1, 2)};
  const uint32_t d[] = {div(3, 1, 2), divu(3, 1, 2), rem(3, 1, 2), remu(3, 1, 2)};
  for (uint32_t insn : m) {
    core.reset(kBase);
    bus.put32(kBase, insn);
    EXPECT_EQ(step(), t.mul);
  }
  for (uint32_t insn : d) {
    core.reset(kBase);
    bus.put32(kBase, insn);
    EXPECT_EQ(step(), t.div);  // also when dividing by zero (x2 = 0)
  }
}

}  // namespace
}  // namespace rv32test
