#pragma once
// The Bucket Unit's distance datapath, TLM model (bucket_datapath_if.hpp): dims_per_cycle
// coordinates a beat, ceil(D / dims_per_cycle) beats of point_ii cycles a point, the points in
// slot order, each from when its line is in; the bucket's neighbours out pipeline_cycles after
// the last point's beats. The test is Metric<float>::dist2's operations in its order.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/types.hpp"
#include "arborist/vp/kdtree/bucket_datapath_if.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::kdtree {

class BucketDatapath : public BucketDatapathIf {
 public:
  struct Config {
    unsigned dims_per_cycle = 4;   // coordinates a beat
    unsigned point_ii = 1;         // cycles a beat
    unsigned pipeline_cycles = 4;  // last point's beats done -> last neighbour out
    accel::Clock clock;
  };

  explicit BucketDatapath(const Config& c);

  void configure(int dims, const Metric<float>& metric, float r2) override;
  sc_core::sc_time scan(const BucketScan& b, std::vector<accel::NeighbourEntry>* out) override;

  const Config& config() const { return cfg_; }
  // Cycles a point takes in the datapath at D (its beats times point_ii).
  static uint64_t point_cycles(const Config& c, int dims) {
    return uint64_t((unsigned(dims) + c.dims_per_cycle - 1) / c.dims_per_cycle) * c.point_ii;
  }

 private:
  // D = 0: the runtime D_.
  template <int D>
  void test_points(const BucketScan& b, uint32_t cnt, std::vector<accel::NeighbourEntry>& out) const;

  Config cfg_;
  int D_ = 0;
  sc_core::sc_time point_time_, pipeline_time_;
  Metric<float> metric_;
  bool any_wrap_ = false;  // a periodic axis
  // The metric's axes in place, for the workloads' D (test_points<D>): P, and the diff above
  // which P - diff is taken (P / 2 on a periodic axis, +inf on another: never).
  static constexpr int kAxes = 7;
  float period_[kAxes] = {}, wrap_above_[kAxes] = {};
  float r2_ = 0.0f;
};

}  // namespace arborist::vp::kdtree
