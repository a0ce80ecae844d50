// The binary32 library (rtl/lib/arborist_fp32_pkg.sv: fp32_add, fp32_mul, fp32_lt, fp32_eq,
// fp32_le, fp32_sqrt),
// Verilated, against the host's float bit for bit: corner-case operands pairwise (zeros of both
// signs, subnormals, the normal/subnormal boundary, max finite, infinities, rounding ties,
// cancellation) and a million random operand pairs each from four distributions (any bits, NaNs
// among them; close exponents, for cancellation; the subnormal range; near overflow). A NaN
// result is compared as a NaN (its payload is the host's business); fp32_lt, fp32_eq and fp32_le
// are compared on NaN-free operands (the chip's). fp32_sqrt is checked on the first operand of
// each pair, and on every exponent with random and extreme significands.
#include <gtest/gtest.h>

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

// The Verilator headers are not built with the tests' warnings.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include "Vfp32_lib_tb.h"
#pragma GCC diagnostic pop

namespace {

uint32_t bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
float from(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
std::string hex(uint32_t b) {
  std::ostringstream o;
  o << "0x" << std::hex << std::setw(8) << std::setfill('0') << b;
  return o.str();
}

struct Lib {
  VerilatedContext ctx;
  Vfp32_lib_tb v{&ctx, "fp32"};
  uint64_t checked = 0;
  // "" when the library agrees with the host on (a, b), else what differs.
  std::string check(uint32_t a, uint32_t b) {
    v.a = a;
    v.b = b;
    v.eval();
    ++checked;
    const float fa = from(a), fb = from(b);
    const float s = fa + fb, p = fa * fb, r = std::sqrt(fa);
    const std::string ops = hex(a) + " (" + std::to_string(fa) + "), " + hex(b) + " (" + std::to_string(fb) + ")";
    if (std::isnan(s) ? !std::isnan(from(v.sum)) : v.sum != bits(s))
      return "fp32_add(" + ops + ") = " + hex(v.sum) + ", host " + hex(bits(s));
    if (std::isnan(p) ? !std::isnan(from(v.prod)) : v.prod != bits(p))
      return "fp32_mul(" + ops + ") = " + hex(v.prod) + ", host " + hex(bits(p));
    if (std::isnan(r) ? !std::isnan(from(v.root)) : v.root != bits(r))
      return "fp32_sqrt(" + hex(a) + " (" + std::to_string(fa) + ")) = " + hex(v.root) + ", host " + hex(bits(r));
    if (!std::isnan(fa) && !std::isnan(fb)) {
      if (bool(v.lt) != (fa < fb)) return "fp32_lt(" + ops + ") = " + std::to_string(v.lt);
      if (bool(v.eq) != (fa == fb)) return "fp32_eq(" + ops + ") = " + std::to_string(v.eq);
      if (bool(v.le) != (fa <= fb)) return "fp32_le(" + ops + ") = " + std::to_string(v.le);
    }
    return "";
  }
};

std::vector<uint32_t> corners() {
  const float sub = std::numeric_limits<float>::denorm_min();
  std::vector<float> f = {0.0f,
                          FLT_MIN,
                          FLT_MIN - sub,
                          sub,
                          2 * sub,
                          3 * sub,
                          FLT_MIN / 2,
                          FLT_MAX,
                          std::nextafter(FLT_MAX, 0.0f),
                          1.0f,
                          1.0f + FLT_EPSILON,
                          1.0f - FLT_EPSILON / 2,
                          0.5f,
                          1.5f,
                          2.0f,
                          3.0f,
                          0x1p-24f,
                          0x1p-25f,
                          0x1.8p-24f,
                          0x1p23f,
                          0x1p24f,
                          0x1p24f + 2,
                          0x1p127f,
                          0x1p-126f,
                          0x1p-149f,
                          0x1.fffffep-1f,
                          1e30f,
                          1e-30f,
                          1e-40f,
                          3.4e38f,
                          std::numeric_limits<float>::infinity()};
  std::vector<uint32_t> v;
  for (float x : f) {
    v.push_back(bits(x));
    v.push_back(bits(-x));
  }
  v.push_back(0x7FC00000u);  // NaNs: no crash, a NaN out
  v.push_back(0xFF800001u);
  return v;
}

TEST(Fp32Lib, TheHostRoundsToNearestWithSubnormals) {
  // The reference is the default FP environment: round to nearest even, no flush to zero.
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  volatile float sub = std::numeric_limits<float>::denorm_min();
  EXPECT_NE(sub * 1.0f, 0.0f);
  EXPECT_NE(FLT_MIN / 2, 0.0f);
}

TEST(Fp32Lib, CornerCasesPairwiseEqualTheHost) {
  Lib lib;
  const auto c = corners();
  for (uint32_t a : c)
    for (uint32_t b : c) ASSERT_EQ(lib.check(a, b), "");
  std::cout << "[ fp32 library ] " << lib.checked << " corner-case pairs\n";
}

TEST(Fp32Lib, NamedCornersEqualTheHost) {
  Lib lib;
  const float sub = std::numeric_limits<float>::denorm_min();
  const std::pair<float, float> cases[] = {
      {FLT_MAX, FLT_MAX},               // overflow to infinity (add), and of the product
      {FLT_MAX, -FLT_MAX},              // cancellation to +0
      {-0.0f, -0.0f},                   // -0 + -0 = -0
      {0.0f, -0.0f},                    // +0
      {1.0f, 0x1p-24f},                 // a tie: to even (1)
      {1.0f + FLT_EPSILON, 0x1p-24f},   // a tie: to even (up)
      {FLT_MIN, -FLT_MIN + sub},        // a subnormal difference
      {FLT_MIN / 2, FLT_MIN / 2},       // subnormals summing to the smallest normal
      {0x1p-75f, 0x1p-75f},             // a product below the subnormals: rounds to 0 / tie to even
      {0x1.8p-75f, 0x1p-75f},           // a product just above half the smallest subnormal
      {1.0f, -1.0f + FLT_EPSILON / 2},  // cancellation, normalising far left
      {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()},  // NaN
      {0.0f, std::numeric_limits<float>::infinity()},                                     // 0 * inf: NaN
  };
  for (const auto& [a, b] : cases) ASSERT_EQ(lib.check(bits(a), bits(b)), "");
}

TEST(Fp32Lib, RandomOperandsEqualTheHost) {
  Lib lib;
  std::mt19937 gen(2026);
  const auto rng = [&gen] { return uint32_t(gen()); };
  const uint32_t n = 1000000;
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t a = rng(), b = rng();  // any bits
    ASSERT_EQ(lib.check(a, b), "");
    // Close exponents and either sign: cancellation, carries, ties.
    const uint32_t e = (a >> 23 & 0xFF) + rng() % 5 - 2;
    b = (rng() & 0x80000000u) | (std::min<uint32_t>(e, 254) & 0xFF) << 23 | (rng() & 0x7FFFFF);
    if (rng() % 4 == 0) b = (b & 0xFFFFFF00u) | (a & 0xFF);  // equal low bits: exact ties
    ASSERT_EQ(lib.check(a & 0xFF7FFFFFu, b), "");
    // The subnormal range and the smallest normals.
    ASSERT_EQ(lib.check(rng() & 0x80FFFFFFu, rng() & 0x80FFFFFFu), "");
    // Near overflow (and products near underflow: large times small).
    ASSERT_EQ(lib.check(0x7E000000u | (rng() & 0x81FFFFFFu),
                        (rng() % 2 ? 0x7E000000u : 0x01000000u) | (rng() & 0x80FFFFFFu)),
              "");
  }
  EXPECT_GE(lib.checked, 4u * n);
  std::cout << "[ fp32 library ] " << lib.checked << " random operand pairs\n";
}

// Square roots on every exponent (subnormals: every leading-zero count), with the significand
// all zeros, all ones, one bit, and random; and the squares of random floats and their
// neighbours (results exactly on and next to a representable root).
TEST(Fp32Lib, SquareRootsOnEveryExponentEqualTheHost) {
  Lib lib;
  std::mt19937 gen(12);
  for (uint32_t e = 0; e < 256; ++e) {
    std::vector<uint32_t> frac = {0, 1, 0x7FFFFF, 0x400000, 0x3FFFFF};
    for (int b = 0; b < 23; ++b) frac.push_back(1u << b);
    for (int k = 0; k < 200; ++k) frac.push_back(uint32_t(gen()) & 0x7FFFFF);
    for (uint32_t f : frac)
      for (uint32_t s : {0u, 0x80000000u}) ASSERT_EQ(lib.check(s | e << 23 | f, 0), "");
  }
  for (int k = 0; k < 200000; ++k) {
    const float x = from(uint32_t(gen()) & 0x5FFFFFFFu);  // squares stay finite
    const uint32_t sq = bits(x * x);
    for (uint32_t d : {sq - 1, sq, sq + 1}) ASSERT_EQ(lib.check(d, sq), "");
  }
  std::cout << "[ fp32 library ] " << lib.checked << " square roots\n";
}

}  // namespace
