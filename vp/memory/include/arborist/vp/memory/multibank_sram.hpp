#pragma once
// The one SRAM model of the project: system RAM and, later, every memory inside the
// accelerator. A loosely-timed TLM-2.0 target whose timing comes from the request stream
// itself: banks with a fixed number of ports, each port busy for the access latency, so
// accesses that meet on a bank in the same cycle beyond its ports serialize (a conflict).
//
// Timing of b_transport. A request is issued at the initiator's local time
// t = sc_time_stamp() + delay, is captured at the next clock edge c = ceil(t / period), and
// touches the banks its bytes map to. On each bank it needs one row access per bank-width row
// it covers (a single-row access: one), issued back to back through one port, each row busy
// for the read or write latency. The bank's port that can take it earliest starts it at
// s >= c; s > c is a conflict (s - c stall cycles). The transaction completes when its last
// bank does, and b_transport returns delay = completion - sc_time_stamp().
//
// Ports keep calendars of their busy cycles rather than a single "next free" cycle, so a request
// may fill a gap left before a later reservation: an initiator that ran ahead of another
// (temporal decoupling) then does not make the other wait for accesses that are, in
// simulated time, still in its future. For one initiator, or for initiators whose streams do
// not really overlap, the timing is therefore independent of the quantum and of the order
// the requests arrive in; where streams do overlap, the request that arrives first wins the
// port, as in any loosely-timed model.
//
// DMI grants the whole array with the read/write latency of a single row access
// (latency_cycles * clock_period). The DMI path cannot see bank conflicts or clock rounding
// and does not update the counters: a platform that needs conflict-exact timing or complete
// counters for a memory disables DMI on it (set_dmi_enabled(false), which also revokes the
// pointers already granted). Both paths give the same times when one initiator makes one
// row access at a time, on this memory's clock edges, and adds the returned delay before
// its next access (the CPU on system RAM: one bank per port, nobody else in between).
//
// Bad configurations throw std::invalid_argument naming the instance and the field (they are
// parameter errors found at elaboration, before anything could be simulated); bad accesses
// never throw and answer a TLM error response.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/direct_access_if.hpp"

namespace arborist::vp {

class ParamSet;

// The target implements the forward interface itself (as Accellera's LT examples do) rather
// than through a simple_target_socket: the socket's callback layer is on the path of every
// access. nb_transport_fw completes a request at once (TLM_COMPLETED, timed as b_transport).
// Any number of initiators bind to `socket` directly (the blocks that share a memory): they
// meet in the one calendar of its ports, which is where their conflicts come from.
class MultiBankSram final : public sc_core::sc_module, public tlm::tlm_fw_transport_if<>, public DirectAccessIf {
 public:
  struct Config {
    enum Interleave {
      Word,   // bank = (address / bank_width_bytes) % banks
      Block,  // contiguous: bank = address / (size_bytes / banks)
    };
    uint64_t size_bytes = 64 * 1024;  // any size that banks * bank_width_bytes divides
    unsigned banks = 1;
    unsigned bank_width_bytes = 4;  // bytes of one row of one bank
    Interleave interleave = Word;
    unsigned read_latency_cycles = 1;   // >= 1: cycles a port is busy per row read
    unsigned write_latency_cycles = 1;  // >= 1: cycles a port is busy per row write
    unsigned ports_per_bank = 1;
    sc_core::sc_time clock_period = sc_core::sc_time(1, sc_core::SC_NS);
  };

  // Per bank, for the energy model. Only b_transport counts (not debug, not DMI).
  struct BankCounters {
    uint64_t reads = 0;          // row reads (one per bank-width row a read touches)
    uint64_t writes = 0;         // row writes
    uint64_t bytes_read = 0;     // payload bytes read from this bank
    uint64_t bytes_written = 0;  // payload bytes written to this bank (byte-enabled or not)
    uint64_t conflicts = 0;      // transactions that found every port of the bank busy
    uint64_t conflict_stall_cycles = 0;  // cycles those transactions waited for a port
    uint64_t busy_cycles = 0;            // port-cycles the bank spent on accesses
  };

  static constexpr const char* kMsgType = "arborist/vp/memory/sram";
  // An access issued more than this many cycles ahead of sc_time_stamp() gets a generic error
  // response: only a broken initiator runs that far ahead, and the port calendars would have
  // to span all of it.
  static constexpr uint64_t kMaxLeadCycles = uint64_t(1) << 26;

  tlm::tlm_target_socket<32, tlm::tlm_base_protocol_types, 0> socket;  // 0: any number of initiators

  // Throws std::invalid_argument (message: "<instance name>: <what is wrong>") on a bad config.
  MultiBankSram(sc_core::sc_module_name name, const Config& config);

  // What is wrong with `config`, or an empty string; for parameter checks before construction.
  static std::string config_error(const Config& config);
  // Its parameters under `prefix` (.size, .banks, .bank_width, .read_latency, .write_latency,
  // .ports), `what` naming the memory in their descriptions, `defaults` giving their defaults.
  static void declare_params(ParamSet& p, const std::string& prefix, const std::string& what, const Config& defaults);
  // Reads them (Word interleave, `period`); a config_error is an InputError naming `prefix`.*.
  static Config read_params(const ParamSet& p, const std::string& prefix, const sc_core::sc_time& period);

  const Config& config() const { return cfg_; }
  // The backdoor (ELF loader, test benches, result readers): the whole array, zero-initialised.
  uint8_t* data() { return mem_.get(); }
  const uint8_t* data() const { return mem_.get(); }
  uint64_t size() const { return cfg_.size_bytes; }
  unsigned bank_of(uint64_t offset) const;

  const std::vector<BankCounters>& counters() const;
  BankCounters total() const;  // summed over the banks
  uint64_t reads(unsigned bank) const { return counters().at(bank).reads; }
  uint64_t writes(unsigned bank) const { return counters().at(bank).writes; }
  uint64_t bytes_read(unsigned bank) const { return counters().at(bank).bytes_read; }
  uint64_t bytes_written(unsigned bank) const { return counters().at(bank).bytes_written; }
  uint64_t conflicts(unsigned bank) const { return conflicts_.at(bank); }
  uint64_t conflict_stall_cycles(unsigned bank) const { return stall_cycles_.at(bank); }
  void reset_counters();

  // The timed path of b_transport without a payload, for a block wired straight to this memory
  // (a cache on its own data array, a front whose socket is bound to it): a read or write of
  // `len` bytes at `addr` (no byte enables, streaming width `len`) issued at local time `delay`
  // gives the same data, time, counters and response (and warning) as that b_transport.
  // Inline: the blocks' MemPorts (DirectAccessIf) and the caches call it on every access.
  tlm::tlm_response_status access(bool is_read, uint64_t addr, uint8_t* data, uint64_t len,
                                  sc_core::sc_time& delay) override {
    uint64_t x, cycle;
    if (len == 0 || !data || addr >= cfg_.size_bytes || len > cfg_.size_bytes - addr || !capture(delay, x, cycle))
      return access_refused(is_read, addr, data, len, delay);
    uint8_t* const mem = mem_.get() + addr;
    if (is_read) std::memcpy(data, mem, len);
    else std::memcpy(mem, data, len);
    complete(time_access(is_read, addr, len, len, cycle), x, delay);
    return tlm::TLM_OK_RESPONSE;
  }
  // The memory an initiator's socket is bound to when it is this model (not another target, not
  // an interconnect in between), else nullptr: `bound` is the socket's get_interface().
  static MultiBankSram* behind(sc_core::sc_interface* bound) { return dynamic_cast<MultiBankSram*>(bound); }

  // DMI is on by default. Turning it off invalidates every pointer granted so far.
  void set_dmi_enabled(bool enabled);
  bool dmi_enabled() const { return dmi_enabled_; }
  // For a while (another initiator is active): grants are refused and held pointers revoked,
  // but transactions still say DMI is allowed, so an initiator keeps treating this as memory
  // (not a device) and asks again; lifting it revokes once more, so that initiators re-ask.
  void set_dmi_withdrawn(bool withdrawn);

 private:
  // The array: anonymous pages of its own (zero, and only touched when used), so a large
  // memory costs what the run writes to it, not its size.
  struct ArrayDeleter {
    uint64_t bytes;  // no initialiser: the deleter must be default-constructible in this class
    void operator()(uint8_t* p) const;
  };
  // Division by a constant, a shift when it is a power of two (the usual case): address
  // decoding is on the path of every access.
  struct Divisor {
    uint64_t d = 1;
    int shift = 0;  // -1: not a power of two
    explicit Divisor(uint64_t v = 1);
    uint64_t div(uint64_t x) const { return shift >= 0 ? x >> shift : x / d; }
    uint64_t mod(uint64_t x) const { return shift >= 0 ? x & (d - 1) : x % d; }
  };

  void b_transport(tlm::tlm_generic_payload& trans, sc_core::sc_time& delay) override;
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& trans, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) override;
  unsigned transport_dbg(tlm::tlm_generic_payload& trans) override;
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& trans, tlm::tlm_dmi& dmi) override;
  void end_of_elaboration() override;

  // Adds, per bank, the rows and bytes of the byte range [offset, offset + n) to the scratch.
  void tally_range(uint64_t offset, uint64_t n, uint64_t times);

  // Port calendars: one bit per port per cycle, busy or free, over a window of the cycles from
  // the current one on. A bitmap rather than a list of intervals: requests from units that run
  // ahead of each other land in each other's gaps, and finding or filling a gap is then a few
  // word operations. All ports share one window, stored as a ring of 64-cycle words laid out
  // [word][port], so the ports of one wide access (consecutive banks, one cycle) are adjacent
  // words, and dropping the past is one step per memory, not per port.
  uint64_t* cal_word(uint64_t word, unsigned column) { return &ring_[(word & ring_mask_) * columns_ + column]; }
  uint64_t cal_peek(uint64_t word, unsigned column) const {
    return word >= base_word_ + window_words_ ? 0 : ring_[(word & ring_mask_) * columns_ + column];
  }
  // Drops the words before the one holding `now_cycle` (they can no longer be requested).
  void cal_advance(uint64_t now_cycle);
  // Makes the window reach `word` (grows the ring; the window is never shortened).
  void cal_reach(uint64_t word) {
    if (word >= base_word_ + window_words_) cal_grow(word);
  }
  void cal_grow(uint64_t word);
  // The first cycle >= c at which `length` consecutive cycles of `column` are free.
  uint64_t cal_first_free(unsigned column, uint64_t c, uint64_t length);
  uint64_t* full_group(uint64_t group, unsigned column) {
    return &full_[(group & (ring_mask_ >> 6)) * columns_ + column];
  }
  void cal_set(unsigned column, uint64_t start, uint64_t length);
  // The earliest start >= cycle for `length` cycles on one port of `bank`; reserves it.
  uint64_t reserve(unsigned bank, uint64_t cycle, uint64_t length);
  // A bad access through access(): b_transport's checks, warning and response.
  tlm::tlm_response_status access_refused(bool is_read, uint64_t addr, uint8_t* data, uint64_t len,
                                          sc_core::sc_time& delay);
  // The cycle that captures a request at local time `delay` (x: the request time in time units),
  // the calendar moved on to sc_time_stamp(); false when the request is too far ahead of it.
  bool capture(const sc_core::sc_time& delay, uint64_t& x, uint64_t& cycle) {
    const uint64_t period = period_;
    const uint64_t now = simc_->time_stamp().value();  // sc_time_stamp(), inline
    // ceil(x / period) without a division on every access: floor(x / period) from a fixed-point
    // reciprocal (it may be one short), made exact, then rounded up.
    x = now + delay.value();
    cycle = static_cast<uint64_t>((static_cast<unsigned __int128>(x) * recip_period_) >> 64);
    if ((cycle + 1) * period <= x) ++cycle;
    if (cycle * period < x) ++cycle;
    if (now != now_value_) advance_to(now);  // sc_time_stamp() moves once a quantum, not every access
    return cycle - now_cycle_ <= kMaxLeadCycles;
  }
  void advance_to(uint64_t now);
  // The timing and counters of a valid access (the data has moved): the completion cycle.
  // Inline, the usual case: single-ported banks of a power-of-two width and count, one row per
  // bank, no wrap around the banks, all in one calendar word.
  uint64_t time_access(bool is_read, uint64_t addr, uint64_t extent, uint64_t len, uint64_t cycle) {
    if (fast_ && extent == len) {
      const uint64_t latency = is_read ? cfg_.read_latency_cycles : cfg_.write_latency_cycles;
      const uint64_t bit = cycle & 63, word = cycle >> 6;
      const uint64_t first_row = addr >> width_.shift, last_row = (addr + extent - 1) >> width_.shift;
      const uint64_t fb = first_row & (cfg_.banks - 1), n = last_row - first_row + 1;
      if (bit + latency <= 64 && fb + n <= cfg_.banks && word < base_word_ + window_words_) {
        // Every row carries a bank width of bytes (counted with the rows) but the first and
        // the last, which may carry part of one; the rows are counted as one bank range.
        const uint64_t w = cfg_.bank_width_bytes;
        uint64_t* const bytes = is_read ? bytes_read_.data() : bytes_written_.data();
        uint64_t* const runs = is_read ? run_diff_read_.data() : run_diff_written_.data();
        bytes[fb] -= addr - first_row * w;
        bytes[last_row & (cfg_.banks - 1)] -= (last_row + 1) * w - (addr + extent);
        ++runs[fb];
        --runs[fb + n];
        uint64_t* const p = &ring_[(word & ring_mask_) * columns_ + fb];
        const uint64_t mask = (latency == 64 ? ~uint64_t(0) : (uint64_t(1) << latency) - 1) << bit;
        uint64_t hits = 0;
        for (uint64_t i = 0; i < n; ++i) hits |= p[i] & mask;
        if (hits) return take_rows(unsigned(fb), n, cycle, latency);
        for (uint64_t i = 0; i < n; ++i) p[i] |= mask;
        return cycle + latency;
      }
    }
    return time_access_general(is_read, addr, extent, len, cycle);
  }
  // One row on each of the single-ported banks [b0, b0 + count) from `cycle` on, which lies in
  // one calendar word with its `latency` cycles; some of the banks are busy then. Each row takes
  // its bank's first free start (a conflict when later than `cycle`): the completion cycle.
  uint64_t take_rows(unsigned b0, uint64_t count, uint64_t cycle, uint64_t latency);
  uint64_t time_access_general(bool is_read, uint64_t addr, uint64_t extent, uint64_t len, uint64_t cycle);
  // delay += the completion cycle `done` less the request time x.
  void complete(uint64_t done, uint64_t x, sc_core::sc_time& delay) {
    // The delay grows by done * period - x: a handful of values (latency, rounding, stalls), so
    // the sc_time of the last one is kept rather than built on every access.
    const uint64_t inc = done * period_ - x;
    if (inc != last_inc_) {
      last_inc_ = inc;
      inc_time_ = sc_core::sc_time::from_value(inc);
    }
    delay += inc_time_;
  }
  void warn_once(const char* what, const std::string& text);

  Config cfg_;
  Divisor width_, banks_, block_;  // bank_width_bytes, banks, bytes per bank (Block interleave)
  std::unique_ptr<uint8_t, ArrayDeleter> mem_;
  // Per-bank counters, one array per field: the access loop touches two of them per row.
  std::vector<uint64_t> rows_read_, rows_written_, bytes_read_, bytes_written_, conflicts_, stall_cycles_;
  std::vector<uint64_t> run_diff_read_, run_diff_written_;  // banks + 1: rows counted as bank ranges
  mutable std::vector<BankCounters> counters_;  // assembled from the arrays when read
  unsigned columns_ = 1;                        // banks * ports_per_bank: calendar columns
  // Per port, one bit per calendar word: known to be full (set by the searches that meet one;
  // a ring of 64-word groups, [group][port]). A conflict on a bank booked far ahead (units that
  // all want it) then skips 64 words at a time instead of reading each.
  std::vector<uint64_t> full_;
  std::vector<uint64_t> ring_;                  // window_words_ * columns_ calendar words
  uint64_t window_words_ = 0, ring_mask_ = 0;   // window length in words (a power of two)
  uint64_t base_word_ = 0;                      // the oldest live word: the current cycle's
  uint64_t now_value_ = 0, now_cycle_ = 0;      // sc_time_stamp() of the last access, in units and cycles
  sc_core::sc_simcontext* simc_ = nullptr;     // the kernel this memory was built in
  uint64_t last_inc_ = 0;                       // the last delay increment, in time units,
  sc_core::sc_time inc_time_;                   // and as a time
  uint64_t period_ = 1;        // the clock period in time units
  uint64_t recip_period_ = 1;  // floor((2^64 - 1) / clock period): the cycle of a request, fast
  // Scratch for one transaction: rows and bytes per bank, and the banks touched.
  std::vector<uint64_t> rows_, bytes_;
  std::vector<unsigned> touched_;
  bool dmi_enabled_ = true;
  bool dmi_withdrawn_ = false;
  void revoke_dmi();  // every initiator drops the pointers it holds
  bool elaborated_ = false;
  bool warned_ = false;
  bool fast_ = false;  // Word interleave, one port per bank, width and banks powers of two
};

// prefix.{reads,writes,bytes_read,bytes_written,conflicts,conflict_stall_cycles,busy_cycles}
// summed, then the same per bank as prefix.bank<i>.<name>.
void add_counters(CounterList& list, const std::string& prefix, const MultiBankSram& sram);

}  // namespace arborist::vp
