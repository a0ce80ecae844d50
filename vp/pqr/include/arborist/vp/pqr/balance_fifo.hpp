#pragma once
// Parallel-Query Retrieval: the Balance FIFO (docs/accel/pqr.md). Sits in the neighbour-cache
// write stage and reorders a neighbour list so that consecutive groups of `banks` entries
// start their point records in distinct Point Memory banks as far as the list allows; the
// Query Identifier, reading the cached list in order, then meets fewer bank conflicts.
//
// One lane per Point Memory bank, `threshold` entries deep. An entry enters the lane of the
// bank its neighbour's point record starts in. Drain policy: at the end of a cycle in which
// every lane the layout can reach holds an entry (a complete round), in which the input
// stalled on a full lane (pressure), or once the input has ended (flush, one round a cycle
// until empty), the FIFO emits one round: the head of every non-empty lane, in ascending lane
// order. Input arrives `in_per_cycle` entries a cycle, in order; an entry whose
// lane is full stalls the input until the next round frees it (a full-lane stall).
//
// The output is a permutation of the input (entries of one lane keep their order); the block
// changes cycles only. Disabled: pass-through at no cost.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/pqr/balance_fifo_if.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::pqr {

class BalanceFifo : public sc_core::sc_module, public BalanceFifoIf {
 public:
  static constexpr const char* kMsgType = "arborist/vp/pqr/bfifo";

  struct Config {
    bool enabled = true;
    // The Point Memory's layout (the lanes follow its banks): record of slot s starts at byte
    // point_base + s * dims * 4.
    unsigned banks = 32;                // Point Memory banks = lanes
    unsigned bank_width_bytes = 4;      // Point Memory row width (bytes)
    MultiBankSram::Config::Interleave interleave = MultiBankSram::Config::Word;
    uint64_t point_memory_bytes = 256 * 1024;  // on-chip Point Memory size (Block interleave)
    uint64_t point_base = 0;            // byte address of slot 0's record
    unsigned dims = 2;                  // floats per point record (set_dims at run time)
    // The FIFO itself.
    unsigned threshold = 8;             // lane depth (entries)
    unsigned entry_bytes = 3;           // stored bytes per entry: a 24-bit neighbour address
    uint64_t storage_bytes = 768;       // must equal banks * threshold * entry_bytes
    unsigned in_per_cycle = 8;          // entries accepted per cycle (>= 1)
    unsigned min_round_lanes = 0;       // a round goes once this many lanes hold entries (0: every reachable lane)
    accel::Clock clock;
  };

  // Its parameters under `prefix` (accel.pqr.bfifo), their defaults this Config's. The Point
  // Memory layout and the storage are the top's to fill in and check (config_error).
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  static std::string config_error(const Config& config);
  BalanceFifo(sc_core::sc_module_name name, const Config& config);
  explicit BalanceFifo(sc_core::sc_module_name name);  // the default Config

  // Reorders `in` into `out` (replaced), a permutation of it; t advances by the cycles taken.
  void balance(const std::vector<accel::NeighbourEntry>& in, std::vector<accel::NeighbourEntry>& out,
               sc_core::sc_time& t);
  // Streaming: in[i] arrives at in_at[i] (caller's local time, non-decreasing; none before t)
  // and is accepted no earlier than the cycle it arrives in; out_at[j] is when out[j] leaves
  // (the end of its round's cycle). t: the stream's start in, the last round's end out. The
  // input ends at `end` (the search's end-of-list, no earlier than the last arrival), after
  // which the FIFO flushes.
  void balance(const std::vector<accel::NeighbourEntry>& in, const std::vector<sc_core::sc_time>& in_at,
               const sc_core::sc_time& end, std::vector<accel::NeighbourEntry>& out,
               std::vector<sc_core::sc_time>& out_at, sc_core::sc_time& t) override;

  void set_dims(unsigned dims) override;
  // The lane (Point Memory bank of the record's first word) of a slot.
  unsigned lane_of(accel::Slot slot) const;

  const Config& config() const { return cfg_; }

  struct Counters {
    uint64_t entries = 0;           // entries balanced
    uint64_t rounds = 0;            // rounds emitted
    uint64_t full_rounds = 0;       // complete rounds (an entry from every reachable lane)
    uint64_t pressure_rounds = 0;   // incomplete rounds forced by a full-lane stall (the rest: flush)
    uint64_t full_lane_stalls = 0;  // cycles the input stalled on a full lane
    uint64_t peak_lane_occupancy = 0;  // the most entries any lane held at once
    uint64_t cycles = 0;            // cycles spent in balance() (first cycle to last round, waits for input included)
    uint64_t wide_addresses = 0;    // entries whose slot does not fit entry_bytes (warned once)
  };
  const Counters& counters() const { return c_; }
  const std::vector<uint64_t>& lane_entries() const { return lane_entries_; }  // per-bank load
  // prefix.{entries,rounds,full_rounds,pressure_rounds,full_lane_stalls,peak_lane_occupancy,
  // cycles,wide_addresses,lane_entries_max,lane_entries_min,storage_bytes,side_bytes}.
  // lane_entries_min is over the lanes the layout can reach (even dims never start a record
  // in an odd bank); side_bytes is the cost side-array the model keeps next to the addresses.
  void add_counters(CounterList& list, const std::string& prefix) const;
  // That listing from given counts, per-lane loads and reachable lanes (the RTL's transactor
  // lists its own counts with it).
  static void list_counters(CounterList& list, const std::string& prefix, const Config& config, const Counters& c,
                            const std::vector<uint64_t>& lane_entries, const std::vector<bool>& reachable);
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();

 private:
  Config cfg_;
  Counters c_;
  std::vector<uint64_t> lane_entries_;
  // Scratch: one FIFO per lane, a ring of `threshold` entries each (a lane never holds more).
  std::vector<accel::NeighbourEntry> ring_;
  std::vector<unsigned> head_, count_;
  std::vector<uint64_t> mask_;     // bit l of word l / 64: lane l holds an entry
  std::vector<uint64_t> arrival_;  // per entry: its first cycle (from the stream's base)
  std::vector<unsigned> lane_;     // per entry: its lane
  void run(const std::vector<accel::NeighbourEntry>& in, const std::vector<sc_core::sc_time>* in_at,
           const sc_core::sc_time& end, std::vector<accel::NeighbourEntry>& out, std::vector<sc_core::sc_time>* out_at,
           sc_core::sc_time& t);
  int width_shift_ = -1;  // log2(bank_width_bytes) when width and banks are powers of two
  std::vector<bool> reachable_lanes() const;
  unsigned count_reachable() const;
  unsigned reachable_ = 0;  // lanes the layout can reach (a complete round has one entry from each)
  bool warned_wide_ = false;
};

}  // namespace arborist::vp::pqr
