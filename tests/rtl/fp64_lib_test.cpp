// The binary64 library (rtl/lib/arborist_fp64_pkg.sv: fp64_add, fp64_sub, fp64_div, fp64_lt,
// fp64_le, fp64_eq, fp64_of_fp32, fp64_of_i64, fp64_floor_i64), Verilated, against the host's
// double bit for bit: corner-case operands pairwise (zeros of both signs, subnormals, the
// normal/subnormal boundary, max finite, infinities, NaNs, rounding ties, cancellation, the
// binary32 extremes), named corners (overflow, ties to even, subnormal quotients, quotients
// below the subnormals) and half a million random operand pairs each from five distributions (any
// bits; close exponents, for cancellation and carries; the subnormal range; far exponents, for
// quotients that overflow or underflow; the traversal's operands, binary32 map coordinates and
// cell indices). A NaN result is compared as a NaN (its payload is the host's business: a
// compiler may swap the operands of a sum); the compares are checked on NaNs too (false).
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
#include "Vfp64_lib_tb.h"
#pragma GCC diagnostic pop

namespace {

uint64_t bits(double d) {
  uint64_t b;
  std::memcpy(&b, &d, 8);
  return b;
}
double from(uint64_t b) {
  double d;
  std::memcpy(&d, &b, 8);
  return d;
}
uint32_t bits32(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
float from32(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
std::string hex(uint64_t b) {
  std::ostringstream o;
  o << "0x" << std::hex << std::setw(16) << std::setfill('0') << b;
  return o.str();
}
bool same(uint64_t rtl, double host) { return std::isnan(host) ? std::isnan(from(rtl)) : rtl == bits(host); }

// floor(a) converted to a 64-bit integer; x86's integer indefinite beyond its range and for a NaN.
uint64_t host_floor(double a) {
  if (std::isnan(a) || !(a >= -0x1p63 && a < 0x1p63)) return uint64_t(1) << 63;
  return uint64_t(static_cast<int64_t>(std::floor(a)));
}

struct Lib {
  VerilatedContext ctx;
  Vfp64_lib_tb v{&ctx, "fp64"};
  uint64_t checked = 0;
  // "" when the library agrees with the host on (a, b) and on the conversions of a and f, else
  // what differs.
  std::string check(uint64_t a, uint64_t b, uint32_t f = 0) {
    v.a = a;
    v.b = b;
    v.f = f;
    v.eval();
    ++checked;
    const double da = from(a), db = from(b);
    const std::string ops = hex(a) + " (" + std::to_string(da) + "), " + hex(b) + " (" + std::to_string(db) + ")";
    if (!same(v.sum, da + db)) return "fp64_add(" + ops + ") = " + hex(v.sum) + ", host " + hex(bits(da + db));
    if (!same(v.diff, da - db)) return "fp64_sub(" + ops + ") = " + hex(v.diff) + ", host " + hex(bits(da - db));
    if (!same(v.quot, da / db)) return "fp64_div(" + ops + ") = " + hex(v.quot) + ", host " + hex(bits(da / db));
    if (bool(v.lt) != (da < db)) return "fp64_lt(" + ops + ") = " + std::to_string(v.lt);
    if (bool(v.le) != (da <= db)) return "fp64_le(" + ops + ") = " + std::to_string(v.le);
    if (bool(v.eq) != (da == db)) return "fp64_eq(" + ops + ") = " + std::to_string(v.eq);
    const double df = static_cast<double>(from32(f));
    if (!same(v.of_fp32, df) || (std::isnan(df) && v.of_fp32 != bits(df)))
      return "fp64_of_fp32(" + hex(f) + ") = " + hex(v.of_fp32) + ", host " + hex(bits(df));
    const double di = static_cast<double>(static_cast<int64_t>(a));
    if (v.of_i64 != bits(di)) return "fp64_of_i64(" + hex(a) + ") = " + hex(v.of_i64) + ", host " + hex(bits(di));
    if (v.floor_i64 != host_floor(da))
      return "fp64_floor_i64(" + hex(a) + " (" + std::to_string(da) + ")) = " + hex(v.floor_i64) + ", host " +
             hex(host_floor(da));
    return "";
  }
};

std::vector<uint64_t> corners() {
  const double sub = std::numeric_limits<double>::denorm_min();
  std::vector<double> d = {0.0,
                           DBL_MIN,
                           DBL_MIN - sub,
                           sub,
                           2 * sub,
                           3 * sub,
                           DBL_MIN / 2,
                           DBL_MAX,
                           std::nextafter(DBL_MAX, 0.0),
                           1.0,
                           1.0 + DBL_EPSILON,
                           1.0 - DBL_EPSILON / 2,
                           0.5,
                           1.5,
                           2.0,
                           3.0,
                           0.1,
                           0x1p-53,
                           0x1p-54,
                           0x1.8p-53,
                           0x1p52,
                           0x1p52 + 0.5,
                           0x1p53,
                           0x1p53 + 2,
                           0x1p62,
                           0x1p63,
                           -0x1p63 + 1024,
                           0x1p1023,
                           0x1p-1022,
                           0x1p-1074,
                           0x1.fffffffffffffp-1,
                           1e300,
                           1e-300,
                           1e-310,
                           double(FLT_MAX),
                           double(FLT_MIN),
                           double(std::numeric_limits<float>::denorm_min()),
                           1023.5,
                           1024.0,
                           std::numeric_limits<double>::infinity()};
  std::vector<uint64_t> v;
  for (double x : d) {
    v.push_back(bits(x));
    v.push_back(bits(-x));
  }
  v.push_back(0x7FF8000000000000ull);  // NaNs: a NaN out, compares false
  v.push_back(0xFFF0000000000001ull);
  v.push_back(0x7FF4000000000123ull);
  return v;
}

std::vector<uint32_t> corners32() {
  const float sub = std::numeric_limits<float>::denorm_min();
  std::vector<float> f = {0.0f,
                          sub,
                          2 * sub,
                          FLT_MIN,
                          FLT_MIN - sub,
                          FLT_MIN / 2,
                          FLT_MAX,
                          1.0f,
                          0.5f,
                          1023.75f,
                          0x1p-126f,
                          0x1.fffffep-1f,
                          std::numeric_limits<float>::infinity()};
  std::vector<uint32_t> v;
  for (float x : f) {
    v.push_back(bits32(x));
    v.push_back(bits32(-x));
  }
  v.push_back(0x7FC00000u);  // NaNs: quieted, the payload kept
  v.push_back(0xFF800001u);
  v.push_back(0x7FA00005u);
  return v;
}

TEST(Fp64Lib, TheHostRoundsToNearestWithSubnormals) {
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  volatile double sub = std::numeric_limits<double>::denorm_min();
  EXPECT_NE(sub * 1.0, 0.0);
  EXPECT_NE(DBL_MIN / 2, 0.0);
}

TEST(Fp64Lib, CornerCasesPairwiseEqualTheHost) {
  Lib lib;
  const auto c = corners();
  const auto c32 = corners32();
  size_t k = 0;
  for (uint64_t a : c)
    for (uint64_t b : c) ASSERT_EQ(lib.check(a, b, c32[k++ % c32.size()]), "");
  for (uint32_t f : c32) ASSERT_EQ(lib.check(0, 0, f), "");
  std::cout << "[ fp64 library ] " << lib.checked << " corner-case pairs\n";
}

TEST(Fp64Lib, NamedCornersEqualTheHost) {
  Lib lib;
  const double sub = std::numeric_limits<double>::denorm_min();
  const double inf = std::numeric_limits<double>::infinity();
  const std::pair<double, double> cases[] = {
      {DBL_MAX, DBL_MAX},             // a sum that overflows to infinity
      {DBL_MAX, -DBL_MAX},            // cancellation to +0
      {-0.0, -0.0},                   // -0 + -0 = -0
      {0.0, -0.0},                    // +0
      {1.0, 0x1p-53},                 // a tie: to even (1)
      {1.0 + DBL_EPSILON, 0x1p-53},   // a tie: to even (up)
      {DBL_MIN, -DBL_MIN + sub},      // a subnormal difference
      {DBL_MIN / 2, DBL_MIN / 2},     // subnormals summing to the smallest normal
      {1.0, -1.0 + DBL_EPSILON / 2},  // cancellation, normalising far left
      {1.0, 3.0},                     // a quotient that rounds (1/3)
      {DBL_MAX, 0.5},                 // a quotient that overflows
      {DBL_MIN, 3.0},                 // a subnormal quotient
      {sub, 2.0},                     // a quotient at half the smallest subnormal: tie to even (0)
      {3 * sub, 2.0},                 // a tie to even (up, to 2 sub)
      {sub, 3.0},                     // below half the smallest subnormal: 0
      {sub, DBL_MAX},                 // far below
      {DBL_MAX, sub},                 // far above: infinity
      {1.0, 0.0},                     // +inf
      {-1.0, 0.0},                    // -inf
      {0.0, 0.0},                     // NaN
      {inf, inf},                     // NaN
      {inf, -inf},                    // NaN (sum), inf (difference)
      {1.0, inf},                     // 0
      {0x1p-1022, 0x1p1023},          // subnormal quotient
  };
  for (const auto& [a, b] : cases) ASSERT_EQ(lib.check(bits(a), bits(b)), "");
}

TEST(Fp64Lib, RandomOperandsEqualTheHost) {
  Lib lib;
  std::mt19937_64 gen(2026);
  const auto rng = [&gen] { return uint64_t(gen()); };
  const uint32_t n = 500000;
  for (uint32_t i = 0; i < n; ++i) {
    uint64_t a = rng(), b = rng();  // any bits (the integer conversions on any 64 bits)
    ASSERT_EQ(lib.check(a, b, uint32_t(rng())), "");
    // Close exponents and either sign: cancellation, carries, ties.
    const uint64_t e = std::min<uint64_t>(((a >> 52) & 0x7FF) + rng() % 5 - 2, 2046) & 0x7FF;
    b = (rng() & (uint64_t(1) << 63)) | e << 52 | (rng() & 0xFFFFFFFFFFFFFull);
    if (rng() % 4 == 0) b = (b & ~uint64_t(0xFFFF)) | (a & 0xFFFF);  // equal low bits: exact ties
    ASSERT_EQ(lib.check(a & ~(uint64_t(1) << 62), b), "");
    // The subnormal range and the smallest normals.
    ASSERT_EQ(lib.check(rng() & 0x801FFFFFFFFFFFFFull, rng() & 0x801FFFFFFFFFFFFFull), "");
    // Far exponents: quotients that overflow or fall into the subnormals.
    ASSERT_EQ(lib.check(0x7C00000000000000ull | (rng() & 0x83FFFFFFFFFFFFFFull),
                        (rng() % 2 ? 0x0000000000000000ull : 0x3C00000000000000ull) | (rng() & 0x83FFFFFFFFFFFFFFull)),
              "");
    // The traversal's operands: binary32 coordinates of a map (the deltas, 1 / delta and the
    // t_max quotients of their differences), and integers up to 2^53 and past it (cells, ties).
    const float fa = float(rng() % (1u << 24)) / float(1u << (rng() % 24));
    const float fb = float(rng() % (1u << 24)) / float(1u << (rng() % 24));
    const double da = fa, db = fb;
    const int64_t k = int64_t(rng() >> (rng() % 64)) * (rng() % 2 ? 1 : -1);
    ASSERT_EQ(lib.check(bits(db - da), bits(double(int64_t(da)) + 1.0 - da), bits32(fa)), "");
    ASSERT_EQ(lib.check(uint64_t(k), bits(1.0), bits32(fb)), "");
  }
  EXPECT_GE(lib.checked, 6u * n);
  std::cout << "[ fp64 library ] " << lib.checked << " random operand pairs\n";
}

}  // namespace
