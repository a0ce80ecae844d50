#pragma once
// Parallel-Query Retrieval: the Query Identifier (docs/accel/pqr.md). For a neighbour list of
// a node z (as read from the neighbour cache) it reads every neighbour's point record from
// the multi-bank Point Memory and its NodeState from the state memory, `width` entries a
// cycle (baseline: one), and keeps the entries that pass PropagatingPoints as valid queries,
// with their points, in input order. Bank conflicts come from the real address stream: all
// reads of a group are issued in the same cycle and the memories serialize what collides.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/pqr/bounded_fifo.hpp"
#include "arborist/vp/pqr/query_identifier_if.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::pqr {

class QueryIdentifier : public sc_core::sc_module, public QueryIdentifierIf {
 public:
  static constexpr const char* kMsgType = "arborist/vp/pqr/qid";

  struct Config {
    bool enabled = true;         // false: the baseline, one entry at a time
    unsigned width = 32;         // entries (point read + state read each) issued per cycle
    unsigned check_cycles = 1;   // PropagatingPoints compare and output stage (pipelined: charged once)
    uint64_t point_base = 0;     // Point Memory byte address of slot 0's record (slot * dims * 4)
    uint64_t state_base = 0;     // state memory byte address of slot 0's NodeState (slot * 16)
    // The list storage ahead of the identifier (entries; 0: unbounded): a streaming entry enters
    // it no earlier than a slot is free, and leaves when its group issues (BoundedFifo).
    uint32_t list_entries = 0;
    accel::Clock clock;
  };

  // Its parameters under `prefix` (accel.pqr.qid), their defaults this Config's; a config_error
  // is an InputError naming `prefix`.*.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  using Origin = pqr::Origin;

  static std::string config_error(const Config& config);
  QueryIdentifier(sc_core::sc_module_name name, const Config& config);
  explicit QueryIdentifier(sc_core::sc_module_name name);  // the default Config

  accel::MemPort points;  // bind to PointMemory::socket
  accel::MemPort states;  // bind to the state memory (a MultiBankSram)

  // Single tree: valid = Unvisited. False when a read answered with an error (that entry is
  // left out, counted in errors).
  bool identify(const std::vector<accel::NeighbourEntry>& list, int dims, std::vector<ValidQuery>& out,
                sc_core::sc_time& t);
  // Multi-tree PropagatingPoints(z): valid = Unvisited, or (with overriding) owned by another tree with
  // g(n) > g(z).
  bool identify(const std::vector<accel::NeighbourEntry>& list, int dims, const Origin& z,
                std::vector<ValidQuery>& out, sc_core::sc_time& t);
  // Streaming: list[i] arrives at at[i] (non-decreasing, none before t). A group issues as
  // soon as the previous group's data is back and an entry has arrived, with the arrived
  // entries up to `width`; each valid query leaves when its group is checked (ValidQuery::at),
  // t when the last group is.
  bool identify(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at, int dims,
                std::vector<ValidQuery>& out, sc_core::sc_time& t) override;
  bool identify(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>& at, int dims,
                const Origin& z, std::vector<ValidQuery>& out, sc_core::sc_time& t) override;
  // A step's lists, served in issue-time order, each as identify at its issue time.
  void identify_batch(const std::vector<IdentifyRequest>& in, int dims, std::vector<IdentifyResponse>& out) override;
  static bool propagates(const accel::NodeState& n, const Origin* z);

  const Config& config() const { return cfg_; }
  // Selects the state table read (Config::state_base): a tree's own table (BFMT*).
  void set_state_base(uint64_t base) override { cfg_.state_base = base; }

  struct Counters {
    uint64_t entries = 0;         // entries examined
    uint64_t valid = 0;           // valid queries output
    uint64_t point_reads = 0;
    uint64_t state_reads = 0;
    uint64_t groups = 0;          // issue cycles (groups of up to `width` entries)
    uint64_t busy_cycles = 0;     // cycles identify() spent
    uint64_t stall_cycles = 0;    // per group: cycles beyond its fastest read (conflicts, spill)
    uint64_t errors = 0;          // reads answered with a TLM error (entry treated as not valid)
    uint64_t list_stalled = 0;       // streaming entries that found the list storage full
    uint64_t list_stall_cycles = 0;  // cycles their producer waited for a free slot
  };
  const Counters& counters() const { return c_; }
  // prefix.{entries,valid,point_reads,state_reads,groups,busy_cycles,stall_cycles,errors,
  // list_stalled,list_stall_cycles}.
  void add_counters(CounterList& list, const std::string& prefix) const;
  // The same for counters `c` (the RTL's transactor lists its own under these names).
  static void list_counters(CounterList& list, const std::string& prefix, const Counters& c);
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();

 private:
  bool checked_run(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>* at, int dims,
                   const Origin* z, std::vector<ValidQuery>& out, sc_core::sc_time& t);
  void run(const std::vector<accel::NeighbourEntry>& list, const std::vector<sc_core::sc_time>* at, int dims,
           const Origin* z, std::vector<ValidQuery>& out, sc_core::sc_time& t);
  Config cfg_;
  Counters c_;
  std::vector<ValidQuery> q_;  // scratch: one group
  std::vector<accel::NodeState> st_;
  std::vector<uint8_t> ok_;  // per group entry: both reads answered OK
  std::vector<uint32_t> order_;  // identify_batch: the issue order
  BoundedFifo list_fifo_;        // the list storage ahead of the identifier (list_entries > 0)
  std::vector<sc_core::sc_time> in_at_;  // scratch: when each entry is in the list storage
};

}  // namespace arborist::vp::pqr
