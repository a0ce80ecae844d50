#include "arborist/vp/soc/arborist_soc.hpp"

#include <new>

#include "arborist/regmap/platform.hpp"
#include "arborist/vp/soc/accel_params.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp {

namespace pm = regmap::platform;

void declare_platform_params(ParamSet& p) {
  using Range = ParamSet::Range;
  p.declare("core.clock_hz", "500000000", "Hz", "host core clock (the platform clock of RAM and peripherals too)",
            Range::real(1e3, 1e11));
  p.declare("core.quantum_ns", "1000", "ns", "TLM temporal-decoupling quantum; changes speed, never simulated time",
            Range::real(0.001, 1e9));
  p.declare("core.dmi", "true", "bool", "direct memory interface to RAM; changes speed, never simulated time");
  p.declare("core.boot_pc", "0x80000000", "address", "reset pc (overridden by the ELF entry point)");
  const CycleTable& t = CycleTable::defaults();
  for (const auto& n : CycleTable::names()) {
    uint32_t v = 0;
    t.get(n, v);
    p.declare("core.cycles." + n, std::to_string(v), "cycles", "cycles of one '" + n + "' instruction");
  }
  p.declare("platform.ram.size", std::to_string(pm::RAM_SIZE), "bytes", "system RAM size (at 0x80000000)",
            Range::integer(1, uint64_t{1} << 31));
  p.declare("platform.ram.banks", "1", "count", "RAM banks");
  p.declare("platform.ram.bank_width", "4", "bytes", "RAM bank width", Range::integer(1, 4096));
  p.declare("platform.ram.interleave", "word", "text", "address-to-bank interleaving: word or block");
  p.declare("platform.ram.read_latency", "1", "cycles", "RAM read latency");
  p.declare("platform.ram.write_latency", "1", "cycles", "RAM write latency");
  p.declare("platform.ram.ports", "2", "count",
            "ports per RAM bank (2: the core and the accelerator's bus master never wait on each other)",
            Range::integer(1, 16));
  p.declare("platform.clint.timebase_hz", "10000000", "Hz", "mtime tick frequency", Range::real(1, 1e11));
  p.declare("platform.uart.output", "-", "text", "UART transmit output: - for stdout, or a file path");
  p.declare("platform.accel.access_cycles", "1", "cycles", "latency of one accelerator register access");
  declare_accel_params(p);
}

namespace {
// The core clock, checked before anything is computed from it (RAM, CLINT and register timing).
double core_clock_hz(const ParamSet& p) {
  const double hz = p.get_double("core.clock_hz");
  if (!(hz >= 1e3 && hz <= 1e11)) throw InputError("core.clock_hz=" + p.get("core.clock_hz"), "must be between 1 kHz and 100 GHz");
  return hz;
}

MultiBankSram::Config ram_config(const ParamSet& p) {
  MultiBankSram::Config c;
  c.size_bytes = p.get_u64("platform.ram.size");
  c.banks = static_cast<unsigned>(p.get_u64("platform.ram.banks"));
  c.bank_width_bytes = static_cast<unsigned>(p.get_u64("platform.ram.bank_width"));
  const std::string il = p.get("platform.ram.interleave");
  if (il != "word" && il != "block") throw InputError("platform.ram.interleave=" + il, "expected word or block");
  c.interleave = il == "word" ? MultiBankSram::Config::Word : MultiBankSram::Config::Block;
  c.read_latency_cycles = static_cast<unsigned>(p.get_u64("platform.ram.read_latency"));
  c.write_latency_cycles = static_cast<unsigned>(p.get_u64("platform.ram.write_latency"));
  c.ports_per_bank = static_cast<unsigned>(p.get_u64("platform.ram.ports"));
  c.clock_period = sc_core::sc_time(1.0 / core_clock_hz(p), sc_core::SC_SEC);
  const std::string err = MultiBankSram::config_error(c);
  if (!err.empty()) throw InputError("platform.ram.*", err);
  if (c.size_bytes > 0x80000000ULL) throw InputError("platform.ram.size", "at most 2 GiB fits above 0x80000000");
  return c;
}

CoreRunner::Config core_config(const ParamSet& p) {
  CoreRunner::Config c;
  c.clock_hz = core_clock_hz(p);
  const double q = p.get_double("core.quantum_ns");
  if (!(q > 0)) throw InputError("core.quantum_ns", "must be positive");
  c.quantum = sc_core::sc_time(q, sc_core::SC_NS);
  c.dmi = p.get_bool("core.dmi");
  c.boot_pc = static_cast<uint32_t>(p.get_u64("core.boot_pc"));
  // Two rows of one bank serialize (one access takes one port), rows in two banks (word
  // interleaving) overlap: so a fetch that straddles two rows costs two accesses only when both
  // rows are in the same bank.
  const bool same_bank_rows = p.get_u64("platform.ram.banks") == 1 || p.get("platform.ram.interleave") == "block";
  c.ram_row_bytes = same_bank_rows ? static_cast<uint32_t>(p.get_u64("platform.ram.bank_width")) : 0;
  for (const auto& n : CycleTable::names()) c.cycles.set(n, static_cast<uint32_t>(p.get_u64("core.cycles." + n)));
  return c;
}
}  // namespace

// A platform too large for the host's memory is refused naming the parameters it was built from.
ArboristSoc::ArboristSoc(sc_core::sc_module_name name, const ParamSet& p, const std::string& uart_output) try
    : sc_module(name),
      bus("bus"),
      ram("ram", ram_config(p)),
      clint("clint", p.get_double("platform.clint.timebase_hz")),
      accel_irq("accel_irq"),
      ram_base_(pm::RAM_BASE) {
  const std::string out = uart_output.empty() ? p.get("platform.uart.output") : uart_output;
  uart = out == "-" ? std::make_unique<Uart>("uart") : std::make_unique<Uart>("uart", out);
  cpu = std::make_unique<CoreRunner>("cpu", core_config(p), clint);
  ArboristAccel::Config ac = accel_config(p, pm::RAM_BASE, ram.size());
  ac.reg_access_latency = sc_core::sc_time(static_cast<double>(p.get_u64("platform.accel.access_cycles")) / core_clock_hz(p),
                                           sc_core::SC_SEC);
  try {
    accel = std::make_unique<ArboristAccel>("accel", ac);
  } catch (const std::bad_alloc&) {
    throw InputError("accel.*", "out of memory building the accelerator from these parameters (see arborist-vp params)");
  }
  // Initiators: the core and the accelerator's system-bus master (DMA, spill regions).
  cpu->socket.bind(bus.target_socket);
  accel->bus.target.bind(bus.target_socket);
  // While a query runs, the accelerator is a second initiator on system RAM: the core's direct
  // pointer would bypass the bank reservations the DMA's accesses meet, so it is withdrawn at
  // START and granted again once the query has ended (DMI then changes no cycle).
  accel->control.on_busy([this](bool busy) { ram.set_dmi_withdrawn(busy); });
  // Targets, in index order.
  bus.initiator_socket.bind(ram.socket);
  bus.initiator_socket.bind(clint.socket);
  bus.initiator_socket.bind(uart->socket);
  bus.initiator_socket.bind(accel->regs.socket);
  bus.map(0, pm::RAM_BASE, ram.size());
  bus.map(1, pm::CLINT_BASE, pm::CLINT_SIZE);
  bus.map(2, pm::UART_BASE, pm::UART_SIZE);
  bus.map(3, pm::ACCEL_BASE, pm::ACCEL_SIZE);
  accel->regs.irq(accel_irq);
  cpu->external_irq(accel_irq);
  cpu->set_external_horizon([this] { return accel->control.irq_horizon(); });
  cpu->set_external_level([this] { return accel->regs.irq_level(); });
} catch (const std::bad_alloc&) {
  throw InputError("platform.ram.*", "out of memory building the platform from these parameters (see arborist-vp params)");
}

}  // namespace arborist::vp
