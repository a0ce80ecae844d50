// Test support for the RV32 core: a trivial BusPort (a byte vector at 0x80000000, everything
// else unmapped, optionally with a hole and wait cycles) and a small harness that places code
// (encoded with rv32_encode.h) and steps it.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "arborist/vp/core/rv32_core.h"
#include "rv32_encode.h"

namespace rv32test {

using namespace arborist::vp;

inline constexpr uint32_t kBase = 0x80000000u;
inline constexpr uint32_t kUnmapped = 0x90000000u;

class TestBus : public BusPort {
 public:
  explicit TestBus(uint32_t size = 0x10000) : mem(size, 0) {}

  bool mapped(uint32_t addr, unsigned size) const {
    if (addr < kBase) return false;
    const uint64_t off = addr - kBase;
    if (off + size > mem.size()) return false;
    if (hole_size && addr + size > hole_start && addr < hole_start + hole_size) return false;
    return true;
  }
  bool read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) override {
    ++reads;
    if (addr % size) ++misaligned;
    if (!mapped(addr, size)) return false;
    value = 0;
    std::memcpy(&value, &mem[addr - kBase], size);
    wait_cycles = read_wait;
    return true;
  }
  bool write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) override {
    ++writes;
    if (addr % size) ++misaligned;
    if (!mapped(addr, size)) return false;
    std::memcpy(&mem[addr - kBase], &value, size);
    wait_cycles = write_wait;
    return true;
  }
  bool fetch(uint32_t addr, uint32_t& word, uint32_t& wait_cycles) override {
    ++fetches;
    const uint64_t m = misaligned;  // a fetch may be 2-aligned
    const bool ok = read(addr, 4, word, wait_cycles);
    misaligned = m;
    return ok;
  }

  uint32_t word(uint32_t addr) const {
    uint32_t v;
    std::memcpy(&v, &mem[addr - kBase], 4);
    return v;
  }
  void put32(uint32_t addr, uint32_t v) { std::memcpy(&mem[addr - kBase], &v, 4); }
  void put16(uint32_t addr, uint16_t v) { std::memcpy(&mem[addr - kBase], &v, 2); }
  void put8(uint32_t addr, uint8_t v) { mem[addr - kBase] = v; }
  uint8_t byte(uint32_t addr) const { return mem[addr - kBase]; }

  std::vector<uint8_t> mem;
  uint32_t read_wait = 0, write_wait = 0;
  uint32_t hole_start = 0, hole_size = 0;  // an unmapped range inside the memory
  uint64_t reads = 0, writes = 0, fetches = 0;
  uint64_t misaligned = 0;  // reads and writes (not fetches) not aligned to their size: the contract forbids them
};


// ---- the harness -------------------------------------------------------------------------

class RecordingIo : public SemihostIo {
 public:
  void write(const std::string& text) override { out += text; }
  std::string out;
};

// Places instructions in the test memory, one after the other.
class Asm {
 public:
  Asm(TestBus& bus, uint32_t at) : bus_(bus), at_(at) {}
  Asm& operator()(uint32_t insn) {
    bus_.put32(at_, insn);
    at_ += 4;
    return *this;
  }
  Asm& c(uint16_t insn) {
    bus_.put16(at_, insn);
    at_ += 2;
    return *this;
  }
  uint32_t here() const { return at_; }

 private:
  TestBus& bus_;
  uint32_t at_;
};

// li rd, v as lui + addi (always 2 instructions, 8 bytes).
inline void li(Asm& a, uint32_t rd, uint32_t v) {
  const uint32_t lo = v & 0xFFF;
  const uint32_t hi = (v + 0x800) >> 12;
  a(enc::lui(rd, hi & 0xFFFFF));
  a(enc::addi(rd, rd, static_cast<int32_t>(lo << 20) >> 20));
}

class Rv32CoreTest : public ::testing::Test {
 protected:
  explicit Rv32CoreTest(CycleTable table = CycleTable::defaults()) : core(bus, table) { core.reset(kBase); }

  Asm code(uint32_t at = kBase) { return Asm(bus, at); }
  // Steps n times, expecting every step to be Ok; returns the cycles of the last one.
  uint32_t step(unsigned n = 1) {
    uint32_t c = 0;
    for (unsigned i = 0; i < n; ++i) {
      const StepResult r = core.step();
      EXPECT_EQ(r.status, StepStatus::Ok) << "step " << i << " at pc 0x" << std::hex << core.pc() << ": " << r.message;
      c = r.cycles;
    }
    return c;
  }
  // Steps until a status other than Ok, at most max_steps.
  StepResult run(unsigned max_steps = 100000) {
    StepResult r;
    for (unsigned i = 0; i < max_steps; ++i) {
      r = core.step();
      if (r.status != StepStatus::Ok) return r;
    }
    ADD_FAILURE() << "no stop within " << max_steps << " steps";
    return r;
  }
  uint32_t csr(uint16_t n) {
    uint32_t v = 0;
    EXPECT_TRUE(core.read_csr(n, v)) << "csr 0x" << std::hex << n;
    return v;
  }
  // Installs a trap handler at kBase + 0x1000 (an endless `j .`): traps are observed through
  // mcause / mepc / mtval and pc == handler().
  void install_handler() {
    bus.put32(handler(), enc::jal(0, 0));
    ASSERT_TRUE(core.write_csr(csr::mtvec, handler()));
  }
  static constexpr uint32_t handler() { return kBase + 0x1000; }

  TestBus bus;
  Rv32Core core;
};

}  // namespace rv32test
