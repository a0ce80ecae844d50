#pragma once
// Parallel-Query Retrieval: the Neighbour Cache (docs/accel/pqr.md). A ring buffer of
// NeighbourEntry (neighbour slot + edge cost, 8 bytes) in its own MultiBankSram, holding the
// r-neighbourhood lists of recent nodes so that a node expanded again (or looked at by the
// look-ahead engine) need not be searched in the KD-tree again.
//
// Lists are appended at the ring's tail, wrapping around its end; a small fully associative
// tag store maps the owner (the slot whose neighbourhood the list is) to the list's ring
// position and length. A list is evicted when the tail overwrites any of its entries or when
// its tag is the oldest one and the tag store needs room. Every entry really goes through TLM
// into and out of the ring SRAM, `burst_entries` entries per SRAM access, one access a cycle.
//
// Timing: every call takes the caller's local time t (offset from sc_time_stamp()) and
// returns it updated to the call's completion. Disabled (the baseline without PQR): lookup
// always misses, write_list writes nothing; neither costs time.
#include <cstdint>
#include <list>
#include <string>
#include <unordered_map>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/pqr/neighbour_cache_if.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::pqr {

class NeighbourCache : public sc_core::sc_module, public NeighbourCacheIf {
 public:
  static constexpr const char* kMsgType = "arborist/vp/pqr/ncache";

  struct Config {
    bool enabled = true;
    uint64_t capacity_bytes = 16 * 1024;  // ring SRAM size (bytes): 2048 entries of 8 bytes
    unsigned tag_entries = 64;            // lists the tag store can name at once (>= 1)
    unsigned burst_entries = 8;           // entries per ring SRAM access (= the SRAM's banks, 8 B wide each)
    unsigned read_latency_cycles = 1;     // ring SRAM row read latency (cycles)
    unsigned write_latency_cycles = 1;    // ring SRAM row write latency (cycles)
    unsigned tag_lookup_cycles = 1;       // tag store match (cycles) charged by lookup
    accel::Clock clock;                   // the accelerator clock (2 ns, 500 MHz)
  };

  // Its parameters under `prefix` (accel.pqr.ncache), their defaults this Config's; a
  // config_error is an InputError naming `prefix`.*.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  // What is wrong with `config`, or an empty string.
  static std::string config_error(const Config& config);

  // Throws std::invalid_argument ("<name>: <what>") on a bad config.
  NeighbourCache(sc_core::sc_module_name name, const Config& config);
  explicit NeighbourCache(sc_core::sc_module_name name);  // the default Config

  // Hit: owner's list is resident. Counts a lookup and a hit or a miss.
  bool lookup(accel::Slot owner, sc_core::sc_time& t) override;
  // After a hit: reads the list's entries out of the ring SRAM (wrapping around its end) into
  // `out` (replaced). A list that is not resident is an error (SC_REPORT_ERROR; out empty).
  void read_list(accel::Slot owner, std::vector<accel::NeighbourEntry>& out, sc_core::sc_time& t);
  // The same, streaming: at[i] is when out[i] is out of the ring (its burst's completion).
  void read_list(accel::Slot owner, std::vector<accel::NeighbourEntry>& out, std::vector<sc_core::sc_time>& at,
                 sc_core::sc_time& t) override;
  // Appends `list` at the tail as owner's list (replacing any older list of owner), evicting
  // the lists it overwrites. A list longer than the whole ring cannot be cached: returns false,
  // counts a spill, writes nothing and drops any older list of owner (the caller streams the
  // list through and will search again next time). Disabled: returns false, no cost.
  bool write_list(accel::Slot owner, const std::vector<accel::NeighbourEntry>& list, sc_core::sc_time& t);
  // The same, streaming: list[i] arrives at at[i] (non-decreasing, none before t); a burst is
  // written once its last entry has arrived, one burst a cycle; written[i] is when list[i] is
  // in the ring (its burst's completion; a spilled list: at[i], it passes straight through).
  // t: the stream's start in, the last burst's completion out.
  bool write_list(accel::Slot owner, const std::vector<accel::NeighbourEntry>& list,
                  const std::vector<sc_core::sc_time>& at, std::vector<sc_core::sc_time>& written,
                  sc_core::sc_time& t) override;
  // The step's batches: lookup (and read_list on a hit), write_list, per request in index order.
  void lookup_read_batch(const std::vector<ListReadRequest>& in, std::vector<ListReadResponse>& out) override;
  void write_list_batch(const std::vector<ListWriteRequest>& in, std::vector<ListWriteResponse>& out) override;
  // Drops owner's list, if resident, because it can never be read again (its owner left the
  // wavefront for good): its tag is free at once, its entries are overwritten in turn. No time.
  void release(accel::Slot owner) override;
  bool pin(accel::Slot owner) override;
  void unpin(accel::Slot owner) override;
  uint64_t pinned_entries() const override { return pinned_; }
  uint64_t capacity_entries() const override { return cfg_.enabled ? entries_ : 0; }

  // Drops every list (the firmware's flush between planning problems); no time.
  void invalidate_all() override;

  const Config& config() const { return cfg_; }
  bool enabled() const override { return cfg_.enabled; }
  uint64_t ring_entries() const { return entries_; }
  size_t resident_lists() const { return tags_.size(); }
  MultiBankSram& sram() { return ring_; }
  const MultiBankSram& sram() const { return ring_; }

  struct Counters {
    uint64_t lookups = 0, hits = 0, misses = 0;
    uint64_t lists_written = 0, entries_written = 0, lists_read = 0, entries_read = 0;
    uint64_t evictions = 0;            // lists evicted, both causes
    uint64_t overwrite_evictions = 0;  // ... because the tail overwrote one of their entries
    uint64_t tag_evictions = 0;        // ... because the tag store needed room
    uint64_t rewrites = 0;             // write_list for an owner already resident (old list dropped)
    uint64_t wraps = 0;                // times the tail wrapped from the ring's end to its start
    uint64_t spills = 0;               // lists longer than the ring (not cached)
    uint64_t releases = 0;             // resident lists dropped by release() (never read again)
    uint64_t fill_waits = 0;           // reads of a list whose write was still in flight (they wait for it)
    uint64_t pinned_spills = 0;        // lists not cached: the ring too pinned to take them
    uint64_t pinned_skips = 0;         // writes whose tail moved past a pinned list
    // Reuse distance of a re-referenced list: the ring entries written between the end of the
    // owner's last write and its lookup (model bookkeeping, over owners written before).
    uint64_t rereferences = 0;         // lookups of an owner whose list was written before
    uint64_t reuse_distance_sum = 0;   // their reuse distances, summed
    uint64_t reuse_within_ring = 0;    // ... of which distance + own length <= ring entries
    uint64_t reuse_lost = 0;           // ... of which missed (overwritten, tag-evicted, or released)
    uint64_t cycles = 0;               // cycles the calls spent (sum of their durations)
  };
  const Counters& counters() const { return c_; }
  // prefix.{lookups,hits,misses,lists_written,entries_written,lists_read,entries_read,
  // evictions,overwrite_evictions,tag_evictions,rewrites,wraps,spills,cycles} and the ring
  // SRAM's under prefix.ring.
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();

 private:
  struct Tag {
    accel::Slot owner;
    uint64_t start;  // absolute (ever-increasing) ring position of the first entry
    uint64_t length;
    sc_core::sc_time ready;  // absolute: when its last burst is in the ring (a read waits for it)
    uint32_t pins = 0;       // the LPE's pins: never evicted while above 0
  };
  uint64_t pinned_ = 0;  // entries of the pinned lists
  void drop(std::list<Tag>::iterator it);
  // Issues the bursts covering [start, start + n) (absolute positions), one a cycle.
  // at: when each entry may go (writes; nullptr: all at t); done: per entry, its burst's completion.
  void transfer(bool write, uint64_t start, accel::NeighbourEntry* data, uint64_t n, sc_core::sc_time& t,
                const std::vector<sc_core::sc_time>* at = nullptr, std::vector<sc_core::sc_time>* done = nullptr);
  bool write(accel::Slot owner, const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>* at,
             std::vector<sc_core::sc_time>* written, sc_core::sc_time& t);

  Config cfg_;
  uint64_t entries_;
  MultiBankSram ring_;
  accel::MemPort port_;
  std::list<Tag> tags_;  // oldest first (= ring order)
  std::unordered_map<accel::Slot, std::list<Tag>::iterator> by_owner_;
  uint64_t tail_ = 0;  // absolute position of the next entry written
  std::unordered_map<accel::Slot, std::pair<uint64_t, uint64_t>> last_write_;  // owner -> (end, length): reuse distance
  Counters c_;
};

}  // namespace arborist::vp::pqr
