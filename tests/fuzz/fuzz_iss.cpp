// libFuzzer target: the host core's ISS (vp/core) on random instruction words and register
// state. The input gives the registers, pc, privilege, trap vector, mstatus, mie, the interrupt
// lines, tohost, semihosting and the memory's wait cycles; the rest is 4 KiB of RAM at
// 0x80000000 (instructions and data). Two cores run it in lockstep, one through the BusPort
// and one through a DMI window on a copy of the RAM. Invariants, every step: no host crash
// (ASan, UBSan); x0 == 0; pc even; the privilege is U or M; at most one instruction retires;
// the core asks the bus only for aligned 1/2/4-byte accesses and 2-aligned fetches; a word the
// decoder calls illegal traps with mcause 2 and mepc = pc (or ends the run as a Fault naming an
// illegal instruction when there is no handler) and retires nothing; both cores agree on
// everything (status, cycles, registers, pc, CSRs, memory).
#include <array>
#include <cstring>

#include "arborist/vp/core/rv32_core.h"
#include "fuzz_support.hpp"
#include "rv32_decode.h"

using namespace arborist;
using namespace arborist::vp;

namespace {

constexpr uint32_t kRamBase = 0x80000000u;
constexpr uint32_t kRamSize = 4096;
constexpr int kMaxSteps = 256;

class Ram : public BusPort {
 public:
  std::array<uint8_t, kRamSize> mem{};
  uint32_t wait = 0;

  bool read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) override {
    FUZZ_CHECK(size == 1 || size == 2 || size == 4, "bus read of size " + std::to_string(size));
    FUZZ_CHECK(addr % size == 0, "misaligned bus read");
    return access(addr, size, &value, nullptr, wait_cycles);
  }
  bool write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) override {
    FUZZ_CHECK(size == 1 || size == 2 || size == 4, "bus write of size " + std::to_string(size));
    FUZZ_CHECK(addr % size == 0, "misaligned bus write");
    return access(addr, size, nullptr, &value, wait_cycles);
  }
  bool fetch(uint32_t addr, uint32_t& word, uint32_t& wait_cycles) override {
    FUZZ_CHECK(addr % 2 == 0, "odd fetch address");
    return access(addr, 4, &word, nullptr, wait_cycles);
  }
  // The instruction bits at pc as the core would see them (false: not all in RAM).
  bool insn_at(uint32_t pc, uint32_t& insn) const {
    if (!inside(pc, 2)) return false;
    insn = mem[pc - kRamBase] | (uint32_t(mem[pc - kRamBase + 1]) << 8);
    if ((insn & 3u) != 3u) return true;
    if (!inside(pc + 2, 2)) return false;
    insn |= (uint32_t(mem[pc - kRamBase + 2]) << 16) | (uint32_t(mem[pc - kRamBase + 3]) << 24);
    return true;
  }

 private:
  static bool inside(uint32_t addr, unsigned size) {
    return addr >= kRamBase && addr - kRamBase <= kRamSize - size;
  }
  bool access(uint32_t addr, unsigned size, uint32_t* rd, const uint32_t* wr, uint32_t& wait_cycles) {
    if (!inside(addr, size)) return false;
    wait_cycles = wait;
    if (rd) {
      *rd = 0;
      std::memcpy(rd, &mem[addr - kRamBase], size);
    } else {
      std::memcpy(&mem[addr - kRamBase], wr, size);
    }
    return true;
  }
};

class Sink : public SemihostIo {
 public:
  void write(const std::string& text) override { out += text; }
  std::string out;
};

uint32_t reg_value(fuzz::Bytes& in) {
  switch (in.u8() % 4) {
    case 0: return in.u32();
    case 1: return kRamBase + in.u16() % kRamSize;
    case 2: return in.u8();
    default: return 0;
  }
}

uint32_t csr_of(const Rv32Core& c, uint16_t n) {
  uint32_t v = 0;
  FUZZ_CHECK(c.read_csr(n, v), "CSR " + std::to_string(n) + " unreadable");
  return v;
}

void compare(const Rv32Core& a, const Rv32Core& b, const Ram& ma, const Ram& mb) {
  FUZZ_CHECK(a.pc() == b.pc(), "DMI and bus cores differ in pc");
  for (unsigned i = 0; i < 32; ++i)
    FUZZ_CHECK(a.reg(i) == b.reg(i), "DMI and bus cores differ in x" + std::to_string(i));
  for (uint16_t n : {csr::mstatus, csr::mepc, csr::mcause, csr::mtval, csr::mcycle, csr::minstret})
    FUZZ_CHECK(csr_of(a, n) == csr_of(b, n), "DMI and bus cores differ in CSR " + std::to_string(n));
  FUZZ_CHECK(a.priv() == b.priv() && a.in_wfi() == b.in_wfi(), "DMI and bus cores differ in mode");
  FUZZ_CHECK(ma.mem == mb.mem, "DMI and bus cores differ in memory");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Ram bus_ram, dmi_ram;
  static Sink sink_a, sink_b;
  static Rv32Core a(bus_ram), b(dmi_ram);
  fuzz::Bytes in(data, size);

  const uint32_t pc = kRamBase + (in.u16() % kRamSize & ~1u);
  std::array<uint32_t, 32> regs{};
  for (unsigned i = 1; i < 32; ++i) regs[i] = reg_value(in);
  const uint8_t mode = in.u8();
  const uint32_t mtvec = (mode & 1) ? kRamBase + in.u16() % kRamSize : in.u8() & 3u;  // base 0: no handler
  const uint32_t mstatus = in.u32(), mie = in.u32();
  const uint8_t lines = in.u8();
  const uint32_t wait = in.u8() % 3;
  bus_ram.mem.fill(0);
  for (size_t i = 0; i < kRamSize && !in.empty(); ++i) bus_ram.mem[i] = in.u8();
  dmi_ram.mem = bus_ram.mem;
  bus_ram.wait = dmi_ram.wait = wait;

  for (Rv32Core* c : {&a, &b}) {
    c->clear_dmi();
    c->reset(pc);
    for (unsigned i = 1; i < 32; ++i) c->set_reg(i, regs[i]);
    c->write_csr(csr::mtvec, mtvec);
    c->write_csr(csr::mstatus, mstatus);
    c->write_csr(csr::mie, mie);
    c->set_priv(mode & 2 ? Rv32Core::Priv::User : Rv32Core::Priv::Machine);
    c->set_irq(irq::msip, lines & 1);
    c->set_irq(irq::mtip, lines & 2);
    c->set_irq(irq::meip, lines & 4);
    if (mode & 4) c->set_tohost(kRamBase + kRamSize - 16);
    else c->clear_tohost();
    c->set_semihosting(mode & 8 ? (c == &a ? &sink_a : &sink_b) : nullptr);
    c->set_fault_on_unhandled_trap(!(mode & 16));
  }
  b.set_dmi(dmi_ram.mem.data(), kRamBase, kRamSize, wait, wait);
  sink_a.out.clear();
  sink_b.out.clear();

  for (int step = 0; step < kMaxSteps; ++step) {
    const uint32_t pc0 = a.pc();
    const uint64_t retired0 = a.retired();
    const bool asleep = a.in_wfi();
    const bool irq_taken =
        a.interrupt_pending() && (a.priv() == Rv32Core::Priv::User || (csr_of(a, csr::mstatus) & mstatus_bits::mie));
    uint32_t insn = 0;
    const bool fetched = bus_ram.insn_at(pc0, insn);
    const StepResult ra = a.step();
    const StepResult rb = b.step();
    FUZZ_CHECK(ra.status == rb.status && ra.cycles == rb.cycles && ra.exit_code == rb.exit_code &&
                    ra.message == rb.message,
                "DMI and bus cores differ in a step's result at pc " + std::to_string(pc0));
    compare(a, b, bus_ram, dmi_ram);
    FUZZ_CHECK(sink_a.out == sink_b.out, "DMI and bus cores differ in semihosting output");

    FUZZ_CHECK(a.reg(0) == 0, "x0 is not 0");
    FUZZ_CHECK((a.pc() & 1u) == 0, "odd pc");
    FUZZ_CHECK(a.priv() == Rv32Core::Priv::User || a.priv() == Rv32Core::Priv::Machine, "a privilege other than U/M");
    FUZZ_CHECK(a.retired() - retired0 <= 1, "more than one instruction retired in a step");
    FUZZ_CHECK((csr_of(a, csr::mepc) & 1u) == 0, "odd mepc");
    if (ra.status == StepStatus::Fault) FUZZ_CHECK(!ra.message.empty(), "a Fault without a message");
    if (ra.status == StepStatus::Ok) FUZZ_CHECK(ra.cycles > 0, "a step that took no cycles");

    if (fetched && !asleep && !irq_taken && detail::decode(insn).op == detail::Op::Illegal) {
      FUZZ_CHECK(a.retired() == retired0, "an illegal instruction retired");
      if (ra.status == StepStatus::Fault) {
        FUZZ_CHECK(ra.message.find("illegal instruction") != std::string::npos,
                    "illegal word " + std::to_string(insn) + " ended as: " + ra.message);
      } else {
        FUZZ_CHECK(ra.status == StepStatus::Ok && csr_of(a, csr::mcause) == cause::illegal_instruction &&
                        csr_of(a, csr::mepc) == pc0 && a.priv() == Rv32Core::Priv::Machine &&
                        a.pc() == (csr_of(a, csr::mtvec) & ~3u),
                    "illegal word " + std::to_string(insn) + " at pc " + std::to_string(pc0) + " did not trap");
      }
    }
    if (ra.status == StepStatus::Exit || ra.status == StepStatus::Fault) break;
  }
  return 0;
}
