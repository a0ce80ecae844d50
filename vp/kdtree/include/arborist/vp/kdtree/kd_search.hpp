#pragma once
// KD-tree radius search (docs/accel/kdtree.md): Top-Tree Units (query-level parallelism) walk
// the top tree through the top-tree cache and hand every bucket they cannot prune to a Bucket
// Unit (node-level parallelism), which streams the bucket's points through the bucket cache and
// tests them with the exact float metric.
//
// Loosely timed, one call per query: the caller issues a query at its local time t; the query
// takes the TTU that is free first (of its set: set_ttu_sets; waiting for it is a TTU stall),
// each of its buckets takes the BU that is free first when the TTU dispatches it (waiting is a
// BU stall; the TTU does not wait, the dispatch queue holds the bucket). Units keep a free time
// each. On return t is when
// the query's last neighbour is out. Timing knobs change cycles only, never results.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/unit_pool.hpp"
#include "arborist/vp/kdtree/bucket_datapath.hpp"
#include "arborist/vp/kdtree/bucket_datapath_if.hpp"
#include "arborist/vp/kdtree/kd_layout.hpp"
#include "arborist/vp/kdtree/line_cache.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::kdtree {

class KdSearch : public sc_core::sc_module {
 public:
  struct Config {
    unsigned ttus = 64;                // Top-Tree Units
    unsigned bus = 64;                 // Bucket Units
    unsigned dims_per_cycle = 4;       // coordinates the distance/bound datapath handles per cycle
    unsigned bu_point_ii = 1;          // cycles per datapath beat of a BU: a point costs ceil(D/dims_per_cycle) beats
    unsigned bu_pipeline_cycles = 4;   // BU pipeline depth: last point in -> last neighbour out
    unsigned ttu_node_cycles = 1;      // TTU control cycles per node (stack, child select), plus the bound's beats
                                       // (an inner node: D + 1 axis terms, the far child's bound too)
    unsigned dispatch_cycles = 1;      // TTU -> BU hand-over of a bucket
    unsigned line_issue_interval = 1;  // cycles between the bucket-cache line requests of a BU
    LineCache::Config top_cache = top_cache_default();
    LineCache::Config bucket_cache = bucket_cache_default();
    accel::Clock clock;  // 2 ns (500 MHz)

    static LineCache::Config top_cache_default() {
      LineCache::Config c;
      c.size_bytes = 2048;
      return c;
    }
    static LineCache::Config bucket_cache_default() {
      LineCache::Config c;
      c.size_bytes = 1024;
      return c;
    }
  };

  // Its parameters under `prefix` (accel.kd.search: the units, the datapath, and the caches under
  // .top_cache and .bucket_cache), their defaults this Config's.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);
  static constexpr const char* kMsgType = "arborist/vp/kdtree/search";

  LineCache top_cache;             // bind top_cache.backing.socket to the tree memory
  LineCache bucket_cache;          // bind bucket_cache.backing.socket to Point Memory
  BucketDatapath bucket_datapath;  // the Bucket Units' distance datapath, TLM model

  // Throws std::invalid_argument on a bad configuration (elaboration-time parameter error).
  KdSearch(sc_core::sc_module_name name, const Config& config);

  // The datapath the Bucket Units test points with (null: bucket_datapath, the TLM model); it
  // gets configure() at query start. Before the first query.
  void set_bucket_datapath(BucketDatapathIf* dp) { dp_ = dp ? dp : &bucket_datapath; }
  // The datapath's configuration from the search's (dims_per_cycle, bu_point_ii, bu_pipeline_cycles).
  static BucketDatapath::Config datapath_config(const Config& c);

  // The tree the constructor built (its done registers): point count and node records.
  void set_tree(uint32_t points, uint32_t nodes, int dims);
  // At query start: D, the metric's periodic axes, the radius (r2 = radius * radius in float).
  // False (and nothing changes) if dims is outside 1..kMaxDims or the metric does not match.
  bool configure(int dims, const Metric<float>& metric, float radius);

  // Appends every slot s != exclude with dist2(q, p_s) <= r2, cost sqrtf(dist2). False when a
  // memory access answered with an error: the list may then miss neighbours (counted in errors).
  // With `at`, at[i] is when out[i] leaves its Bucket Unit (the bucket's last neighbour out;
  // caller's local time): the stream the PQR write path takes in.
  // `set`: the TTU set the query runs on (set_ttu_sets; 0 when the TTUs are one pool).
  bool radius_search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out, sc_core::sc_time& t,
                     std::vector<sc_core::sc_time>* at = nullptr, unsigned set = 0);

  // The query distributor's partition (query_distributor.hpp): the TTUs as `sets` sets of
  // ttus / sets units, each a pool of its own (set k: units k * M .. k * M + M - 1), all free.
  // False (and nothing changes) unless sets divides the TTU count. One set is the one pool.
  bool set_ttu_sets(unsigned sets);
  unsigned ttu_sets() const { return unsigned(ttu_sets_.size()); }
  // When the set's first TTU frees (absolute time).
  const sc_core::sc_time& ttu_free(unsigned set) const { return ttu_sets_[set].free_at(ttu_sets_[set].earliest()); }
  // TTU busy time of the set since reset_counters (walks on its units).
  const sc_core::sc_time& ttu_busy(unsigned set) const { return ttu_set_busy_[set]; }

  const Config& config() const { return cfg_; }
  uint64_t queries() const { return queries_; }
  // prefix.{queries,nodes_visited,nodes_pruned,far_skipped,buckets_scanned,points_tested,neighbours,errors},
  // prefix.top_tree_units.{busy_cycles,stall_cycles}, prefix.bucket_units.{busy_cycles,stall_cycles},
  // prefix.top_cache.*, prefix.bucket_cache.* (hits, misses, fill_bytes, sram.*)
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // Records each TTU's walk ("walk") and each BU's bucket scan ("bucket") on `tl` (null: none).
  void set_timeline(Timeline* tl);

 private:
  void search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out, sc_core::sc_time& t);
  // D = 0: the runtime D_; else D_ == D with the loops unrolled.
  template <int D>
  void search_tree(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out, sc_core::sc_time& t);
  template <int D>
  float lower_bound(const float* lo, const float* hi, const float* q) const;
  // `now`: sc_time_stamp() of the query.
  template <int D>
  sc_core::sc_time scan_bucket(uint32_t begin, uint32_t end, const float* q, accel::Slot exclude,
                               std::vector<accel::NeighbourEntry>& out, const sc_core::sc_time& t,
                               const sc_core::sc_time& now);
  sc_core::sc_time cycles(uint64_t n) const { return cfg_.clock.cycles(n); }
  uint64_t to_cycles(const sc_core::sc_time& t) const { return t.value() / cfg_.clock.period.value(); }
  void error(const std::string& what);

  Config cfg_;
  int D_ = 0;
  unsigned beats_ = 1;        // ceil(D / dims_per_cycle): a box bound (a bucket)
  unsigned inner_beats_ = 1;  // ceil((D + 1) / dims_per_cycle): the box and the far child's bound
  // The per-node, per-bucket and per-line costs as times (configure and the constructor).
  sc_core::sc_time leaf_time_, inner_time_, dispatch_time_, issue_time_;
  Metric<float> metric_;
  bool any_wrap_ = false;  // a periodic axis
  float r2_ = 0.0f;
  uint32_t points_ = 0, nodes_ = 0;
  std::vector<accel::UnitPool> ttu_sets_;  // the TTUs' free times (absolute), a pool per set
  unsigned ttus_per_set_ = 1, set_ = 0;    // set_: the set of the query being searched
  accel::UnitPool bus_;                    // the BUs' free times (absolute)
  BucketDatapathIf* dp_ = &bucket_datapath;
  std::vector<float> pts_;
  std::vector<BucketLine> lines_;  // scan_bucket: the bucket's lines as they came in
  std::vector<uint32_t> stack_;
  std::vector<sc_core::sc_time>* emit_at_ = nullptr;  // radius_search's `at`, during the call
  bool warned_ = false;
  uint64_t queries_ = 0, visited_ = 0, pruned_ = 0, far_skipped_ = 0, buckets_ = 0, tested_ = 0, neighbours_ = 0;
  uint64_t errors_ = 0;
  sc_core::sc_time ttu_busy_, ttu_stall_, bu_busy_, bu_stall_;
  std::vector<sc_core::sc_time> ttu_set_busy_;
  Timeline* tl_ = nullptr;
  std::vector<Timeline::Track> ttu_tracks_, bu_tracks_;
};

}  // namespace arborist::vp::kdtree
