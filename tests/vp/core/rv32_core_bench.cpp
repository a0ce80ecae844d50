// rv32_core_bench: the host core's speed on a compute-bound loop (add / mul / xor / addi /
// branch), through the virtual BusPort and through a DMI window, with step() and with run().
// Not a test: it prints MIPS and checks only that every variant computed the same thing in the
// same simulated cycles.
//
//   rv32_core_bench [instructions [variant]]   (default 200000000, all four variants)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <vector>

#include "arborist/vp/core/rv32_core.h"
#include "rv32_encode.h"

namespace {

using namespace arborist::vp;
using namespace rv32test::enc;

constexpr uint32_t kBase = 0x80000000u;

// The plain memory of the benchmark: a byte array behind the virtual interface.
class ArrayBus : public BusPort {
 public:
  explicit ArrayBus(uint32_t size) : mem(size, 0) {}
  bool read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) override {
    const uint32_t off = addr - kBase;
    if (off >= mem.size() || mem.size() - off < size) return false;
    const uint8_t* p = &mem[off];
    if (size == 4) {
      std::memcpy(&value, p, 4);
    } else if (size == 2) {
      uint16_t h;
      std::memcpy(&h, p, 2);
      value = h;
    } else {
      value = *p;
    }
    wait_cycles = wait;
    return true;
  }
  bool write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) override {
    const uint32_t off = addr - kBase;
    if (off >= mem.size() || mem.size() - off < size) return false;
    uint8_t* p = &mem[off];
    if (size == 4) {
      std::memcpy(p, &value, 4);
    } else if (size == 2) {
      const auto h = static_cast<uint16_t>(value);
      std::memcpy(p, &h, 2);
    } else {
      *p = static_cast<uint8_t>(value);
    }
    wait_cycles = wait;
    return true;
  }
  std::vector<uint8_t> mem;
  uint32_t wait = 1;
};

constexpr uint32_t kTohost = kBase + 0xF000;

// 5 instructions per iteration (one of them compressed), then a store to tohost.
void put_program(ArrayBus& bus, uint32_t iterations) {
  auto put32 = [&](uint32_t at, uint32_t v) { std::memcpy(&bus.mem[at - kBase], &v, 4); };
  auto put16 = [&](uint32_t at, uint16_t v) { std::memcpy(&bus.mem[at - kBase], &v, 2); };
  uint32_t at = kBase;
  auto li = [&](uint32_t rd, uint32_t v) {
    put32(at, lui(rd, ((v + 0x800) >> 12) & 0xFFFFF));
    put32(at + 4, addi(rd, rd, static_cast<int32_t>(v << 20) >> 20));
    at += 8;
  };
  li(5, iterations);  // t0 = count
  li(6, 1);           // t1 = accumulator
  li(7, 3);           // t2 = factor
  li(10, kTohost);
  const uint32_t loop = at;
  put32(at, add(6, 6, 5)), at += 4;
  put32(at, mul(28, 6, 7)), at += 4;
  put32(at, xor_(6, 6, 28)), at += 4;
  put16(at, c_addi(5, -1)), at += 2;
  put32(at, bne(5, 0, static_cast<int32_t>(loop - at))), at += 4;
  put32(at, addi(11, 0, 1)), at += 4;
  put32(at, sw(11, 10, 0)), at += 4;
}

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct Result {
  double seconds = 0, cpu = 0;
  uint64_t instret = 0, cycles = 0;
  uint32_t checksum = 0;
};

Result run(uint32_t iterations, bool dmi, bool batched) {
  ArrayBus bus(0x10000);
  put_program(bus, iterations);
  Rv32Core core(bus);
  core.reset(kBase);
  core.set_tohost(kTohost);
  if (dmi) core.set_dmi(bus.mem.data(), kBase, static_cast<uint32_t>(bus.mem.size()), bus.wait, bus.wait);
  // As a runner would: one StepResult per call.
  auto stop = [](const StepResult& r) {
    if (r.status == StepStatus::Ok) return false;
    if (r.status != StepStatus::Exit) {
      std::fprintf(stderr, "unexpected stop: %s\n", r.message.c_str());
      std::exit(1);
    }
    return true;
  };
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  if (batched) {
    for (;;)
      if (stop(core.run(1u << 20))) break;
  } else {
    for (;;)
      if (stop(core.step())) break;
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = cpu_seconds();
  Result out;
  out.seconds = std::chrono::duration<double>(t1 - t0).count();
  out.cpu = c1 - c0;
  out.instret = core.instret();
  out.cycles = core.cycle();
  out.checksum = core.reg(6);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  uint64_t instructions = 200000000;
  if (argc > 1) instructions = std::strtoull(argv[1], nullptr, 10);
  const int only = argc > 2 ? std::atoi(argv[2]) : -1;  // 0..3: just that variant
  const uint32_t iterations = static_cast<uint32_t>(instructions / 5 > 0 ? instructions / 5 : 1);
  std::printf("rv32_core_bench: %u iterations of a 5-instruction add/mul/xor/c.addi/bne loop\n", iterations);
  std::printf("%-18s %12s %12s %9s %9s %10s\n", "variant", "instructions", "cycles", "wall [s]", "cpu [s]",
              "MIPS (cpu)");
  struct Variant {
    const char* name;
    bool dmi, batched;
  } variants[] = {{"BusPort, step()", false, false},
                  {"DMI, step()", true, false},
                  {"BusPort, run()", false, true},
                  {"DMI, run()", true, true}};
  Result first;
  bool same = true;
  for (size_t i = 0; i < sizeof variants / sizeof variants[0]; ++i) {
    if (only >= 0 && static_cast<size_t>(only) != i) continue;
    const Result r = run(iterations, variants[i].dmi, variants[i].batched);
    std::printf("%-18s %12llu %12llu %9.3f %9.3f %10.1f\n", variants[i].name,
                static_cast<unsigned long long>(r.instret), static_cast<unsigned long long>(r.cycles), r.seconds,
                r.cpu, static_cast<double>(r.instret) / r.cpu / 1e6);
    if (first.instret == 0)
      first = r;
    else if (r.instret != first.instret || r.cycles != first.cycles || r.checksum != first.checksum)
      same = false;
  }
  std::printf("%s\n", same ? "all variants: same instructions, cycles and result"
                           : "MISMATCH between the variants (instructions, cycles or result)");
  return same ? 0 : 1;
}
