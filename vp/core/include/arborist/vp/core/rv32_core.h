// The host core's instruction-set simulator: an RV32IMC hart with machine and user mode, as a
// plain C++ class (no SystemC). A runner owns the clock: it calls step() (or run()), turns the
// cycles each call reports into time, drives the interrupt inputs and advances mcycle while the
// core sleeps in WFI. The core reaches memory only through a BusPort, or through one DMI window
// that bypasses it with the same timing.
//
// Timing: every instruction costs the cycles of its class in the CycleTable plus the wait cycles
// its accesses (fetch included) report. A trapping instruction costs what it would have cost
// plus trap_entry; taking an interrupt costs trap_entry.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "arborist/vp/core/rv32_defs.h"

namespace arborist::vp {

// What the core sees of the bus. Returns false for an access fault (decode miss / error response).
// wait_cycles: extra cycles the access cost (the memory's latency), added to the instruction's cycles.
class BusPort {
 public:
  virtual ~BusPort() = default;
  // size 1, 2 or 4 (always naturally aligned: the core traps misaligned loads and stores);
  // value zero-extended.
  virtual bool read(uint32_t addr, unsigned size, uint32_t& value, uint32_t& wait_cycles) = 0;
  virtual bool write(uint32_t addr, unsigned size, uint32_t value, uint32_t& wait_cycles) = 0;
  // An instruction fetch of 4 bytes at a 2-aligned address (so it may straddle a word). When it
  // fails, the core reads the instruction as halfwords: read(addr, 2), and read(addr + 2, 2) if
  // the first halfword starts a 32-bit instruction (a 16-bit instruction in the last halfword
  // of a memory still executes).
  virtual bool fetch(uint32_t addr, uint32_t& word, uint32_t& wait_cycles) { return read(addr, 4, word, wait_cycles); }
};

// One table of cycles per instruction class (the only source of instruction timing).
struct CycleTable {
  uint32_t alu = 1, branch_taken = 3, branch_not_taken = 1, jump = 3, load = 2, store = 1, mul = 3, div = 34, csr = 2,
           system = 4 /*ecall, ebreak, mret, fence.i*/, fence = 1, wfi = 2, trap_entry = 4;
  static const CycleTable& defaults();
  // Named access for the platform's parameter system: "alu", "branch_taken", ...; returns false
  // for an unknown name (and changes nothing).
  bool set(const std::string& name, uint32_t cycles);
  bool get(const std::string& name, uint32_t& cycles) const;
  static std::vector<std::string> names();
  // One line per entry for a parameter listing: what the class covers.
  static std::string description(const std::string& name);
};

enum class StepStatus { Ok, Wfi, DebugBreak, Exit, Fault };

struct StepResult {
  StepStatus status = StepStatus::Ok;
  uint32_t cycles = 0;       // cycles this step consumed (table + bus wait cycles); run(): all its steps;
                             // DebugBreak: 0; Fault: what the instruction spent before it faulted
  int exit_code = 0;         // Exit: from tohost or semihosting SYS_EXIT
  std::string message;       // Fault: e.g. "illegal instruction 0x0000ffff at pc 0x80000010 (no trap handler: mtvec = 0)"
};

class SemihostIo {
 public:
  virtual ~SemihostIo() = default;
  virtual void write(const std::string& text) = 0;
};

namespace detail {
struct DecodeEntry;
}

class Rv32Core {
 public:
  explicit Rv32Core(BusPort& bus, CycleTable table = CycleTable::defaults());
  ~Rv32Core();
  Rv32Core(const Rv32Core&) = delete;
  Rv32Core& operator=(const Rv32Core&) = delete;

  // Machine mode, x1..x31 = 0, every CSR at its reset value (mstatus, mie, mip, mtvec, mepc,
  // mcause, mtval, mscratch, mcounteren, mcycle, minstret = 0), interrupt inputs low, not in
  // WFI. Keeps the cycle table, DMI window, tohost, semihosting and the debug settings.
  void reset(uint32_t pc);

  // Takes a pending enabled interrupt, or executes one instruction. While the core sleeps in
  // WFI with no interrupt pending: returns Wfi with 0 cycles and does nothing.
  StepResult step();
  // Steps until at least cycle_budget cycles have passed or a step returns anything but Ok;
  // returns that last status (with its exit code / message) and the cycles of all the steps.
  StepResult run(uint64_t cycle_budget);

  // Interrupt inputs, level-sensitive: the MIP bits MSIP (3), MTIP (7), MEIP (11). Other bit
  // numbers are ignored.
  void set_irq(unsigned mip_bit, bool level);
  bool interrupt_pending() const;  // some mip & mie bit set (regardless of mstatus.MIE: WFI wakes on it)
  bool in_wfi() const { return wfi_; }

  // A store of v != 0 to tohost ends the run: v == 1 -> exit 0; (n<<1)|1 -> exit n. (An even
  // v != 0, an HTIF syscall request, ends it with a Fault: not served.) The store itself also
  // goes to memory when the address is mapped.
  void set_tohost(uint32_t addr);
  void clear_tohost();

  // picolibc --oslib=semihost: the sequence slli x0,x0,0x1f; ebreak; srai x0,x0,7 with a0 = op,
  // a1 = param block. Served: SYS_OPEN (":tt", ":semihosting-features"), SYS_CLOSE, SYS_WRITEC,
  // SYS_WRITE0, SYS_WRITE (handles 1 and 2), SYS_READ, SYS_READC, SYS_ISERROR, SYS_ISTTY,
  // SYS_SEEK, SYS_FLEN, SYS_ERRNO, SYS_GET_CMDLINE, SYS_EXIT, SYS_EXIT_EXTENDED; unknown ops
  // return -1 in a0. nullptr switches semihosting off (the ebreak is then an ordinary ebreak).
  void set_semihosting(SemihostIo* io);
  // ebreak / c.ebreak stops with DebugBreak (pc at the ebreak, nothing retired, 0 cycles)
  // instead of trapping. Semihosting sequences are still served.
  void set_debug_break(bool on);
  // Default on: a synchronous trap while mtvec's base is 0 -> Fault (with cause, pc,
  // instruction word), and so is an instruction fetch fault at the trap vector itself (which
  // would loop forever). The core's state is left at the faulting instruction.
  void set_fault_on_unhandled_trap(bool on);

  // A direct-memory window (TLM DMI): fetches, loads and stores entirely inside
  // [start, start + size) use base[addr - start] instead of the BusPort, each costing
  // read_wait / write_wait cycles, which must equal what the BusPort reports for that memory.
  // Accesses that leave the window go through the BusPort, and so do stores when the window
  // is not writable (a ROM). size 0 or a null base (or clear_dmi) switches it off. One window
  // at a time: a new one replaces the old. row_bytes (a power of two, 0: none) is the memory's
  // row width: a 4-byte fetch that straddles two rows costs read_wait twice, as the memory
  // charges it on the bus (loads and stores are naturally aligned and never straddle).
  void set_dmi(uint8_t* base, uint32_t start, uint32_t size, uint32_t read_wait, uint32_t write_wait,
               bool writable = true, uint32_t row_bytes = 0);
  void clear_dmi();
  bool has_dmi() const { return dmi_size_ != 0; }

  // The data access the next step() would make, without making it (for the debugger's
  // watchpoints): true when it executes a load or store (the interrupt check first: false when
  // it would take an interrupt, or sleeps in WFI) whose naturally aligned access of `size` bytes
  // at `addr` would go to the bus; insn: the instruction's bits at pc (as fetched).
  struct DataAccess {
    bool write = false;
    uint32_t addr = 0;
    unsigned size = 0;
  };
  bool next_data_access(uint32_t insn, DataAccess& a) const;

  void set_cycle_table(const CycleTable& table);
  const CycleTable& cycle_table() const { return table_; }

  uint32_t pc() const { return pc_; }
  void set_pc(uint32_t pc) { pc_ = pc & ~1u; }
  uint32_t reg(unsigned i) const { return i < 32 ? regs_[i] : 0; }
  void set_reg(unsigned i, uint32_t v) {
    if (i != 0 && i < 32) regs_[i] = v;
  }
  // For the debugger and tests: reads / writes as machine mode would, without side effects on
  // the counters; false for a CSR the core does not have (write: or a read-only one).
  bool read_csr(uint16_t csr, uint32_t& v) const;
  bool write_csr(uint16_t csr, uint32_t v);

  // The minstret CSR (64 bits): software may write it.
  uint64_t instret() const { return minstret_; }
  // Instructions retired since reset, counted apart from minstret (which software may write):
  // what run limits and reports count.
  uint64_t retired() const { return minstret_ - instret_written_; }
  // mcycle counts the cycles the core has been given (step cycles + idle cycles below).
  uint64_t cycle() const { return mcycle_; }
  // The runner advances mcycle while the core sleeps in WFI.
  void add_idle_cycles(uint64_t n) {
    mcycle_ += n;
    elapsed_ += n;
  }
  // Cycles the core has been given since construction, monotonic (software may write mcycle):
  // the runner's clock for the position of a bus access inside run().
  uint64_t elapsed() const { return elapsed_; }
  // Cycles the current instruction's fetch took through the direct pointer: not in elapsed()
  // yet and never seen by the bus, so a bus access later in the same instruction starts after
  // them (a fetch through the bus is timed by the bus itself: 0 then).
  uint32_t dmi_fetch_wait() const { return dmi_fetch_wait_; }
  // Ends run() after the current instruction: the runner calls it from a BusPort access that may
  // have changed an interrupt source, so the next instruction sees the new state.
  void request_stop() { stop_requested_ = true; }

  enum class Priv { User = 0, Machine = 3 };
  Priv priv() const { return priv_; }
  void set_priv(Priv p) { priv_ = p; }  // for the debugger

 private:
  // Executes instructions until budget cycles have passed (at least one step; exactly one
  // with kOneStep) or a step stops; r gets the status and the cycles of all the steps.
  template <bool kOneStep>
  void execute(StepResult& r, uint64_t budget);
  // One instruction (no interrupt check); returns its cycles, sets r's status when not Ok.
  uint32_t execute_one(StepResult& r);
  // Raises a synchronous exception for the instruction at pc_ (or reports it as a Fault);
  // returns the step's cycles.
  uint32_t exception(StepResult& r, uint32_t mcause, uint32_t mtval, uint32_t insn, unsigned insn_len,
                     uint32_t cycles);
  uint32_t take_interrupt();
  void trap_enter(uint32_t mcause, uint32_t mtval);
  uint32_t retire(uint32_t next_pc, uint32_t cycles);
  uint32_t tohost_exit(StepResult& r, uint32_t value, uint32_t next_pc, uint32_t cycles);
  bool fetch_halfwords(uint32_t pc, uint32_t& raw, uint32_t& wait);
  bool load(uint32_t addr, unsigned size, uint32_t& v, uint32_t& cycles);
  bool store(uint32_t addr, unsigned size, uint32_t v, uint32_t& cycles);
  bool peek(uint32_t addr, unsigned size, uint32_t& v);  // untimed accesses (semihosting)
  bool poke(uint32_t addr, unsigned size, uint32_t v);
  bool csr_accessible(uint16_t a, bool write) const;
  bool csr_read(uint16_t a, uint32_t& v) const;
  bool csr_write(uint16_t a, uint32_t v, bool by_insn, uint32_t step_cycles);
  // Serves the semihosting call whose ebreak is at pc_; false if it is not one.
  bool semihosting_call(StepResult& r);
  void rebuild_op_cycles();

  BusPort& bus_;
  CycleTable table_;
  uint32_t regs_[32] = {};
  uint32_t pc_ = 0;
  Priv priv_ = Priv::Machine;
  bool wfi_ = false;

  // CSRs.
  uint32_t mstatus_ = 0, mie_ = 0, mip_ = 0, mtvec_ = 0, mepc_ = 0, mcause_ = 0, mtval_ = 0, mscratch_ = 0,
           mcounteren_ = 0;
  uint64_t mcycle_ = 0, minstret_ = 0;
  uint64_t instret_written_ = 0;  // what software's writes have added to minstret (modulo 2^64)
  uint64_t elapsed_ = 0;
  bool stop_requested_ = false;
  uint32_t pending_ = 0;  // mip_ & mie_, kept up to date by set_irq and mie writes

  // DMI window.
  uint8_t* dmi_base_ = nullptr;
  uint32_t dmi_start_ = 0, dmi_size_ = 0, dmi_write_size_ = 0, dmi_fetch_span_ = 0, dmi_read_wait_ = 0,
           dmi_write_wait_ = 0;
  uint32_t dmi_fetch_wait_ = 0;
  uint32_t dmi_row_mask_ = 0, dmi_straddle_from_ = ~0u;  // pc & mask >= from: the fetch straddles two rows

  uint64_t tohost_ = uint64_t{1} << 32;  // out of the 32-bit address range: off
  SemihostIo* semihost_ = nullptr;
  uint32_t semihost_features_pos_ = 0;
  bool debug_break_ = false;
  bool fault_on_unhandled_ = true;

  // Per-opcode cycles (from table_), indexed by the decoder's opcode (riscv-vp style).
  static constexpr unsigned kMaxOps = 64;
  uint32_t op_cycles_[kMaxOps] = {};
  uint32_t taken_extra_ = 0;  // branch_taken - branch_not_taken (modulo 2^32)
  std::unique_ptr<detail::DecodeEntry[]> decode_cache_;
};

}  // namespace arborist::vp
