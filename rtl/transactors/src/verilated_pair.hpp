#pragma once
// A transactor's Verilated model: the chip's build or a test-only broken one (the same ports),
// one of them running, in its own context, with an optional FST trace. Private to the
// transactors (it needs the Verilator headers).
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>

// Verilated headers, seeing SystemC, take the kernel's time from a global sc_time_stamp().
#include <systemc>
using sc_core::sc_time_stamp;
#include <verilated.h>
#include <verilated_fst_c.h>

namespace arborist::rtl {

inline uint32_t float_bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
inline float bits_float(uint32_t b) {
  float f;
  std::memcpy(&f, &b, 4);
  return f;
}
// Sets 32-bit word j of a port, whether Verilator made it an integer or a VlWide.
template <class T>
void set_word(T& v, unsigned j, uint32_t x) {
  if constexpr (std::is_integral_v<T>) {
    const uint64_t mask = uint64_t(0xFFFFFFFFu) << (32 * j);
    v = T((uint64_t(v) & ~mask) | uint64_t(x) << (32 * j));
  } else {
    v[j] = x;
  }
}

template <class Chip, class Broken>
struct VerilatedPair {
  std::unique_ptr<VerilatedContext> ctx = std::make_unique<VerilatedContext>();
  std::unique_ptr<Chip> chip;
  std::unique_ptr<Broken> broken;
  std::unique_ptr<VerilatedFstC> fst;

  // `name`: the model's top scope.
  VerilatedPair(bool use_chip, const char* name) {
    ctx->traceEverOn(true);
    if (use_chip)
      chip = std::make_unique<Chip>(ctx.get(), name);
    else
      broken = std::make_unique<Broken>(ctx.get(), name);
  }
  ~VerilatedPair() { close(); }

  template <class F>
  void with(F&& f) {
    if (chip)
      f(*chip);
    else
      f(*broken);
  }
  void eval() {
    with([](auto& v) { v.eval(); });
  }
  // Starts an FST trace of every signal into `path` ("" stops it).
  void trace(const std::string& path) {
    close();
    if (path.empty()) return;
    fst = std::make_unique<VerilatedFstC>();
    with([&](auto& v) { v.trace(fst.get(), 99); });
    fst->open(path.c_str());
  }
  void close() {
    if (!fst) return;
    fst->close();
    fst.reset();
  }
  // One clock edge: low at trace time `at`, high at at + 1.
  void tick(uint64_t at) {
    with([](auto& v) { v.clk = 0; });
    eval();
    if (fst) fst->dump(at);
    with([](auto& v) { v.clk = 1; });
    eval();
    if (fst) fst->dump(at + 1);
  }
};

// A transactor's model with a third build of other parameters (test-only: the timing
// calibration's second point): the chip's or the broken build (VerilatedPair), or that one.
// Its cycles run in two halves: low() with the cycle's inputs, evaluated so that the outputs
// can be read and answered, then high(), the rising edge; each dumped at its trace time.
template <class Chip, class Broken, class Other>
struct VerilatedVariants {
  std::unique_ptr<VerilatedPair<Chip, Broken>> chip;
  std::unique_ptr<VerilatedPair<Other, Other>> other;
  VerilatedVariants(bool use_chip, bool use_other, const char* name) {
    if (use_other)
      other = std::make_unique<VerilatedPair<Other, Other>>(true, name);
    else
      chip = std::make_unique<VerilatedPair<Chip, Broken>>(use_chip, name);
  }
  template <class F>
  void with(F&& f) {
    if (chip)
      chip->with(f);
    else
      other->with(f);
  }
  void trace(const std::string& path) {
    if (chip)
      chip->trace(path);
    else
      other->trace(path);
  }
  void tick(uint64_t at) {
    if (chip)
      chip->tick(at);
    else
      other->tick(at);
  }
  template <class F>
  void low(uint64_t at, F&& f) {
    with([&](auto& v) {
      v.clk = 0;
      f(v);
    });
    dump(at);
  }
  void high(uint64_t at) {
    with([](auto& v) {
      v.clk = 1;
      v.eval();
    });
    dump(at + 1);
  }
  void dump(uint64_t at) {
    VerilatedFstC* f = chip ? chip->fst.get() : other->fst.get();
    if (f) f->dump(at);
  }
};

}  // namespace arborist::rtl
