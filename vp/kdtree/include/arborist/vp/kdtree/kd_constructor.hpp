#pragma once
// The on-chip exactly balanced KD-tree constructor (docs/accel/kdtree.md). Before a build,
// Point Memory slot i holds the point of id i. The constructor writes id i to slot i of the
// index memory, then builds the tree exactly as the golden KdTree does (Hoare-partition
// Quickselect with a median-of-three pivot on the key (coordinate, id), split axis depth % D,
// mid = begin + (end - begin) / 2, buckets of at most bucket_size points), moving each point
// record and its id together, so that afterwards Point Memory holds the points in bucket
// order and the index memory holds slot -> id. The top tree (kd_layout.hpp) goes to the tree
// memory, node by node, as each node is finished.
//
// A streaming partition engine: every partition pass reads its range [lo, hi] of point
// records and ids in bursts, runs the compare/swap stage over it and writes back the bursts a
// swap touched. Bursts are issued one per issue_interval cycles; the compare stage takes
// pivot_cycles for the median of three, then compare_ii cycles per key comparison, and starts
// with the first burst that arrives. Each bucket gets one read pass (its bounding box, and the
// ids of the start and goal); an inner node's box comes from its first partition pass.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/waiter.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/kdtree/kd_if.hpp"
#include "arborist/vp/kdtree/kd_layout.hpp"

namespace arborist::vp {
class CounterList;
}

namespace arborist::vp::kdtree {

class KdConstructor : public sc_core::sc_module {
 public:
  struct Config {
    uint32_t bucket_size = 32;    // points per leaf bucket, at most (>= 1)
    uint32_t burst_bytes = 128;   // bytes per streaming read/write burst (>= 4, a multiple of 4)
    unsigned issue_interval = 1;  // cycles between two bursts the engine issues
    unsigned max_outstanding = 4; // bursts in flight per stream: the next waits for the oldest (1..64)
    unsigned pivot_cycles = 4;    // cycles of the median-of-three of a pass
    unsigned compare_ii = 1;      // cycles per key comparison of the partition stage
    accel::Clock clock;           // 2 ns (500 MHz)
    // Called from an SC_THREAD, the build synchronises (wait()) whenever its local time runs
    // this far ahead of sc_time_stamp(), so the memories can forget past reservations. Changes
    // host speed only, never cycles or results. Zero: never synchronise.
    sc_core::sc_time sync_quantum = sc_core::sc_time(1, sc_core::SC_US);
  };

  // Its parameters under `prefix` (accel.kd.constructor), their defaults this Config's; bucket_size is
  // the subsystem's (KdSubsystem::declare_params), the layout both engines share.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);
  using Status = BuildStatus;
  using Result = BuildResult;
  static constexpr const char* kMsgType = "arborist/vp/kdtree/constructor";
  static constexpr unsigned kMaxOutstanding = 64;
  static const char* status_name(Status s);

  accel::MemPort point_port;  // to Point Memory (PointMemory::socket)
  accel::MemPort index_port;  // to the index memory
  accel::MemPort tree_port;   // to the tree memory

  KdConstructor(sc_core::sc_module_name name, const Config& config);

  // Sizes of the memories behind index_port and tree_port (capacity checks before a build).
  void set_capacities(uint64_t index_bytes, uint64_t tree_bytes) {
    index_capacity_ = index_bytes;
    tree_capacity_ = tree_bytes;
  }
  // Builds the tree of the n points of D coordinates in Point Memory, starting at local time t;
  // on return t is when the last write completed. Never throws: the status says what failed.
  // It synchronises through `waiter` (which keeps the caller's interrupt horizon), or directly
  // without one. ids_loaded: the index memory already holds slot -> id (a rebuild from the
  // batch sampler's node set), so pass 0 (id i to slot i) is skipped.
  Status build(uint32_t n, int dims, Result& result, sc_core::sc_time& t, accel::Waiter* waiter = nullptr,
               bool ids_loaded = false);

  const Config& config() const { return cfg_; }
  // prefix.{builds,passes,leaf_passes,compares,swaps,elements_streamed,bursts,cycles,errors}
  void add_counters(CounterList& list, const std::string& prefix) const;
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters();
  // Records each build ("build") on `tl` (null: none).
  void set_timeline(Timeline* tl) {
    tl_ = tl;
    if (tl) track_ = tl->track("kd.constructor", "constructor");
  }

 private:
  struct Range {  // one pass's local copy of [lo, hi]
    uint32_t lo = 0, count = 0;
    std::vector<float> rec;
    std::vector<uint32_t> id;
    std::vector<uint8_t> dirty_rec, dirty_id;  // per burst of the write-back
  };
  uint32_t build_node(uint32_t begin, uint32_t end, int depth);
  void maybe_sync();
  bool read_range(uint32_t lo, uint32_t count, sc_core::sc_time& first, sc_core::sc_time& done);
  bool write_back(sc_core::sc_time& t);
  void mark_dirty(uint32_t local);
  // Streams [addr, addr + bytes) in bursts issued from t0 on; done = the last completion and
  // first = the first one. `dirty` (write only) selects the bursts; null: all.
  bool stream(accel::MemPort& port, bool write, uint64_t addr, uint64_t bytes, uint8_t* data,
              const std::vector<uint8_t>* dirty, const sc_core::sc_time& t0, sc_core::sc_time& first,
              sc_core::sc_time& done);
  bool partition_pass(uint32_t lo, uint32_t hi, uint32_t k, int dim, bool with_box, uint32_t& i_out,
                      uint32_t& j_out, float& kth);
  bool key_less(uint32_t a, float ka, uint32_t b, float kb) const { return ka < kb || (ka == kb && a < b); }
  sc_core::sc_time cycles(uint64_t n) const { return cfg_.clock.cycles(n); }

  Config cfg_;
  uint64_t index_capacity_ = UINT64_MAX, tree_capacity_ = UINT64_MAX;
  // State of the build in progress.
  int D_ = 0;
  uint32_t n_ = 0, next_node_ = 0;
  bool failed_ = false, can_sync_ = false;
  accel::Waiter* waiter_ = nullptr;  // during a build
  sc_core::sc_time synced_;  // time given to wait() during this build
  sc_core::sc_time t_;       // the engine's local time
  sc_core::sc_time t_last_;  // the latest completion of any posted write
  Range r_;
  std::vector<float> box_;  // lo[D], hi[D] of the node in progress
  Result* res_ = nullptr;
  // Counters.
  uint64_t builds_ = 0, passes_ = 0, leaf_passes_ = 0, compares_ = 0, swaps_ = 0, streamed_ = 0, bursts_ = 0,
           cycles_ = 0, errors_ = 0;
  Timeline* tl_ = nullptr;
  Timeline::Track track_ = 0;
};

}  // namespace arborist::vp::kdtree
