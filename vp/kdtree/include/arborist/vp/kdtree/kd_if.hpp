#pragma once
// The KD-tree subsystem's interface to the control layer: the build (the constructor) and the
// radius search (the Top-Tree and Bucket Units). Times are the caller's local time (offset
// from sc_time_stamp()): in at issue, out at completion. The TLM model is KdSubsystem.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/waiter.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::kdtree {

enum class BuildStatus {
  Ok,
  BadDims,              // D outside 1..kMaxDims
  BadConfig,            // bucket_size 0 or a burst size that is not a multiple of 4
  IndexMemoryTooSmall,  // n * 4 bytes do not fit the index memory
  TreeMemoryTooSmall,   // the top tree does not fit the tree memory
  MemoryError,          // a memory answered an error response (e.g. Point Memory too small)
};
struct BuildResult {
  BuildStatus status = BuildStatus::Ok;
  uint32_t nodes = 0;                       // node records
  accel::Slot start_slot = accel::kNoSlot;  // slot of id 0
  accel::Slot goal_slot = accel::kNoSlot;   // slot of id n - 1
  uint64_t cycles = 0;                      // build time in clock cycles
};

// One radius query of a wavefront step: every slot != exclude within the radius of q.
struct NearRequest {
  const float* q;
  accel::Slot exclude;
  sc_core::sc_time issue;
};
struct NearResponse {
  std::vector<accel::NeighbourEntry> list;  // slot and edge cost, in the order the search found them
  std::vector<sc_core::sc_time> at;         // at[i]: when list[i] leaves its Bucket Unit
  sc_core::sc_time done;                    // the query's last neighbour out
  bool ok = true;                           // false: a memory answered an error (the list may miss some)
};

// The query distributor an implementation has (HQD-QF, query_distributor.hpp): what the query
// decoder checks HQD_CTRL against.
struct HqdCaps {
  uint32_t ttus = 0;  // Top-Tree Units
  uint32_t sets = 0;  // the distributor's default set count; 0: no distributor (HQD_CTRL.SETS must be 0)
};

class KdIf {
 public:
  virtual ~KdIf() = default;
  // Builds the tree of the n points in Point Memory (they end in bucket order); waits in the
  // kernel, when it must, through `waiter` (null: directly).
  virtual BuildStatus build(uint32_t n, int dims, BuildResult& result, sc_core::sc_time& t, accel::Waiter* waiter) = 0;
  // The same from the node set as Point Memory and the index memory hold it (slot -> id
  // already written, e.g. by the batch sampler): the constructor does not number the points.
  virtual BuildStatus rebuild(uint32_t n, int dims, BuildResult& result, sc_core::sc_time& t,
                              accel::Waiter* waiter) = 0;
  // The KD memories hold a tree of n points and `nodes` records that another agent loaded (the
  // host core's build, copied in by DMA): the search takes it, as after a build.
  virtual void adopt(uint32_t n, uint32_t nodes, int dims) = 0;
  // At query start: D, the metric, the radius. False if they do not fit the datapath.
  virtual bool configure(int dims, const Metric<float>& metric, float radius) = 0;
  virtual HqdCaps hqd_caps() const = 0;
  // Queries the Query Filter discarded since the query started (QUERIES_FILTERED).
  virtual uint64_t queries_filtered() const = 0;
  // At query start, after configure (HQD_CTRL): the TTU sets (0: the default) and whether the
  // Query Filter discards duplicates. False if the sets do not fit (without a distributor: any
  // sets but 0); the decoder has checked them.
  virtual bool configure_hqd(unsigned sets, bool discard) = 0;
  virtual bool radius_search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out,
                             sc_core::sc_time& t, std::vector<sc_core::sc_time>* at) = 0;
  // A step's queries with their issue times; out[i] answers in[i].
  virtual void radius_search_batch(const std::vector<NearRequest>& in, std::vector<NearResponse>& out) = 0;
};

}  // namespace arborist::vp::kdtree
