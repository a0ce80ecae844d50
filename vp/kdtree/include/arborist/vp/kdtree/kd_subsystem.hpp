#pragma once
// The KD-tree subsystem as the accelerator instantiates it: the tree memory and the index
// memory (MultiBankSrams; every block that uses one binds its own port to it), the constructor
// and the search. Point Memory is outside: bind_point_memory() connects the constructor and
// the bucket cache to it. Later blocks that need slot -> id bind a port to index_memory.socket.
#include <string>

#include <systemc>

#include "arborist/vp/kdtree/kd_constructor.hpp"
#include "arborist/vp/kdtree/kd_if.hpp"
#include "arborist/vp/kdtree/kd_search.hpp"
#include "arborist/vp/kdtree/query_distributor.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/vp/memory/point_memory.hpp"
#include "arborist/vp/common/params.hpp"

namespace arborist::vp::kdtree {

class KdSubsystem : public sc_core::sc_module, public KdIf {
 public:
  struct Config {
    KdConstructor::Config constructor;
    KdSearch::Config search;
    QueryDistributor::Config hqd;  // off by default: the TTUs are one pool
    MultiBankSram::Config tree_memory = tree_memory_default();    // 128 KiB, 8 banks x 16 B, 2 cycles
    MultiBankSram::Config index_memory = index_memory_default();  // 128 KiB, 8 banks x 16 B, 2 cycles

    static MultiBankSram::Config tree_memory_default() {
      MultiBankSram::Config c;
      c.size_bytes = 128 * 1024;
      c.banks = 8;
      c.bank_width_bytes = 16;
      c.read_latency_cycles = 2;  // a 128 KiB macro reads slower than the 1-2 KiB cache arrays
      c.write_latency_cycles = 2;
      c.clock_period = sc_core::sc_time(2, sc_core::SC_NS);
      return c;
    }
    static MultiBankSram::Config index_memory_default() {
      MultiBankSram::Config c = tree_memory_default();
      c.size_bytes = 128 * 1024;
      return c;
    }
  };

  // Its parameters under `prefix` (accel.kd): the index and tree memories (.index_mem,
  // .tree_mem), the leaf bucket size, the constructor's (.constructor) and the search's
  // (.search) and the query distributor's (.hqd); their defaults this Config's.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  MultiBankSram tree_memory;
  MultiBankSram index_memory;
  KdConstructor constructor;
  KdSearch search;
  QueryDistributor hqd;  // in front of search's TTUs when enabled

  KdSubsystem(sc_core::sc_module_name name, const Config& config);

  void bind_point_memory(PointMemory& pm);
  // Builds the tree (KdConstructor::build) and, on success, hands it to the search.
  KdConstructor::Status build(uint32_t n, int dims, KdConstructor::Result& result, sc_core::sc_time& t,
                              accel::Waiter* waiter = nullptr) override;
  KdConstructor::Status rebuild(uint32_t n, int dims, KdConstructor::Result& result, sc_core::sc_time& t,
                                accel::Waiter* waiter) override;
  void adopt(uint32_t n, uint32_t nodes, int dims) override {
    search.set_tree(n, nodes, dims);
    hqd.clear_history();
  }
  // Also forgets the query history (its lists are of another radius or tree).
  bool configure(int dims, const Metric<float>& metric, float radius) override {
    hqd.clear_history();
    return search.configure(dims, metric, radius);
  }
  uint64_t queries_filtered() const override { return hqd.enabled() ? hqd.discarded() : 0; }
  HqdCaps hqd_caps() const override { return {search.config().ttus, hqd.enabled() ? hqd.config().sets : 0}; }
  bool configure_hqd(unsigned sets, bool discard) override {
    return hqd.enabled() ? hqd.configure(sets, discard) : sets == 0;
  }
  // Through the distributor when it is enabled (a batch of one).
  bool radius_search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out,
                     sc_core::sc_time& t, std::vector<sc_core::sc_time>* at) override;
  // A step's queries, served in issue-time order, each as radius_search at its issue time; with
  // the distributor enabled, through it (QueryDistributor::serve).
  void radius_search_batch(const std::vector<NearRequest>& in, std::vector<NearResponse>& out) override;

  // The blocks' counters, under their parameters' prefixes: prefix.constructor.*,
  // prefix.search.* and, when enabled, prefix.hqd.* (with `cycles`, the query's: the TTU sets'
  // utilisation).
  void add_counters(CounterList& list, const std::string& prefix, uint64_t cycles = 0) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // The two memories' counters, as prefix + ".index_mem" and prefix + ".tree_mem" (their
  // parameters' names; the chip lists them after its other memories).
  void add_memory_counters(CounterList& list, const std::string& prefix) const;

 private:
  std::vector<uint32_t> order_;  // radius_search_batch: the issue order
  std::vector<NearRequest> one_in_;  // radius_search through the distributor
  std::vector<NearResponse> one_out_;
};

}  // namespace arborist::vp::kdtree
