#pragma once
// The Hierarchical Query Distributor with Query Filter (HQD-QF, docs/accel/kdtree.md): in front
// of the Top-Tree Units. The TTUs are N sets of M (N * M = the TTU count); a query goes to set
// (key mod N), its key the slot it excludes (Near(s) excludes s). Per set: a Query FIFO of
// fifo_entries (the issuer stalls while it is full), a lightweight arbiter that takes one query
// per arbiter_cycles, the Query History of history_entries / N recent queries (FIFO
// replacement), then the local issuer, which hands the query to the set's TTU that frees first.
// A query whose key the history holds is discarded: it takes no TTU and answers with a copy of
// the recorded list, each entry at max(its recorded time, the lookup's answer). The lists are
// the same by construction (same key, same radius, same tree), only times move. The history's
// ids and their compare are the Query Filter (QueryFilterIf: the TLM model `qf`, or another
// given with use_filter()); its lists are here, at the entry the filter names.
//
// Loosely timed like KdSearch: one wavefront step's queries in issue order; the FIFOs', the
// arbiters' and the issuer's state are absolute times, compared in the caller's local frame.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/kdtree/kd_if.hpp"
#include "arborist/vp/kdtree/kd_search.hpp"
#include "arborist/vp/kdtree/query_filter.hpp"
#include "arborist/vp/kdtree/query_filter_if.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::kdtree {

class QueryDistributor : public sc_core::sc_module {
 public:
  struct Config {
    bool enabled = false;           // off: KdSearch's one pool, issue order, no filter (the Tigris baseline)
    unsigned sets = 8;              // N: the paper's 64 TTUs as 8 sets of 8
    unsigned history_entries = 64;  // the Query History in all; a set holds history_entries / N
    unsigned fifo_entries = 16;     // per set's Query FIFO
    unsigned arbiter_cycles = 1;    // a set's arbiter takes one query per arbiter_cycles (0: no limit)
    unsigned filter_cycles = 1;     // the history lookup: selected -> discarded or at the local issuer
    accel::Clock clock;
    QueryFilter::Config filter() const { return {history_entries, filter_cycles, enabled, clock}; }
  };
  static void declare_params(ParamSet& p, const std::string& prefix);
  // Throws InputError naming prefix.sets when it does not divide `ttus` (the enabled HQD only).
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock, unsigned ttus);
  static constexpr const char* kMsgType = "arborist/vp/kdtree/hqd";

  // Throws std::invalid_argument (elaboration) when enabled and sets does not divide the TTUs.
  QueryDistributor(sc_core::sc_module_name name, const Config& config, KdSearch& search);

  bool enabled() const { return cfg_.enabled; }
  const Config& config() const { return cfg_; }
  // At query start (the control unit, HQD_CTRL): sets 0 = config().sets; discard off bypasses
  // the Query Filter (no lookup, no record, no latency). Repartitions the TTUs and clears the
  // histories and FIFOs. False (nothing changes) if sets does not divide the TTUs.
  bool configure(unsigned sets, bool discard);
  unsigned sets() const { return unsigned(sets_.size()); }
  bool discard() const { return discard_; }
  // Forgets every recorded query (a new tree or radius makes their lists stale).
  void clear_history();
  // The Query Filter the distributor asks from now on (at elaboration: it repartitions, as configure()).
  void use_filter(QueryFilterIf& f);
  QueryFilter qf;  // the TLM model, the filter unless use_filter() gives another

  // in[order[k]] in that order (accel::issue_order); out[i] answers in[i].
  void serve(const std::vector<NearRequest>& in, const std::vector<uint32_t>& order, std::vector<NearResponse>& out);

  uint64_t queries() const { return queries_; }
  uint64_t discarded() const { return discarded_; }
  // prefix.{queries,discarded,history_hits,fifo_stall_cycles,sets}, per set prefix.set<k>.{issued,
  // history_hits,ttu_busy_cycles} and, with `cycles` (the query's), .ttu_utilisation_ppm; the
  // filter's as prefix.qf.*.
  void add_counters(CounterList& list, const std::string& prefix, uint64_t cycles = 0) const;
  void reset_counters();

 private:
  struct Entry {  // a recorded query's answer (its id is the filter's)
    std::vector<accel::NeighbourEntry> list;
    std::vector<sc_core::sc_time> at;  // absolute
    sc_core::sc_time done;             // absolute
  };
  struct Set {
    sc_core::sc_time arb_free;             // the arbiter's next selection, at the earliest
    sc_core::sc_time issuer_free;          // the next selection whose lookup ends when the local issuer is free
    std::vector<sc_core::sc_time> popped;  // ring: when the queries in the FIFO's slots leave it
    uint64_t entered = 0;
    std::vector<Entry> history;  // at the filter's entries of the set
  };
  void record(Entry& e, const NearResponse& r, const sc_core::sc_time& now);
  uint64_t to_cycles(const sc_core::sc_time& t) const { return t.value() / cfg_.clock.period.value(); }

  Config cfg_;
  KdSearch& search_;
  QueryFilterIf* filter_ = &qf;
  std::vector<Set> sets_;
  bool discard_ = true;
  unsigned per_set_entries_ = 0;
  sc_core::sc_time arb_time_;
  sc_core::sc_time issuer_free_;  // the global issuer: in order, stalled by a full FIFO
  uint64_t queries_ = 0, discarded_ = 0;
  std::vector<uint64_t> issued_, hits_;  // per set (sized at configure; kept while the count stays)
  sc_core::sc_time stall_;
};

}  // namespace arborist::vp::kdtree
