#pragma once
// The Bucket Unit's distance datapath: a bucket's points, streamed in as their bucket-cache
// lines arrive, tested against the query. Times are the caller's local time. The TLM model is
// BucketDatapath; KdSearch keeps the Bucket Units' pool and reads the lines.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::kdtree {

// A bucket-cache line of a bucket: once it is in, the bucket's first `ready` points are
// (every byte of them read).
struct BucketLine {
  sc_core::sc_time at;
  uint32_t ready;
};

struct BucketScan {
  const float* q;           // the query, D floats
  const float* points;      // the records as read: the last line's `ready` points of D floats
  accel::Slot begin;        // the slot of points[0]
  accel::Slot exclude;      // never a neighbour
  const BucketLine* lines;  // in issue order, `ready` not decreasing
  uint32_t n_lines;
  sc_core::sc_time start;  // when the Bucket Unit takes the bucket
};

class BucketDatapathIf {
 public:
  virtual ~BucketDatapathIf() = default;
  // At query start: D (1..kMaxDims, the metric's), the periodic axes, r2 = radius * radius.
  virtual void configure(int dims, const Metric<float>& metric, float r2) = 0;
  // Point i enters once its line is in and the point before it is through its beats; appends
  // every slot s != exclude with dist2(q, p_s) <= r2, cost sqrtf(dist2), to *out (null: only
  // the timing, of a bucket whose read failed). Returns when the bucket's last neighbour is out.
  virtual sc_core::sc_time scan(const BucketScan& b, std::vector<accel::NeighbourEntry>* out) = 0;
};

}  // namespace arborist::vp::kdtree
