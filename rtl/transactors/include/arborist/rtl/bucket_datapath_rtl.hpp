#pragma once
// The Bucket Unit distance datapath's RTL (rtl/kdtree/bucket_datapath.sv, Verilated) behind the
// block's one interface, BucketDatapathIf: chosen by accel.kd.search.bucket_datapath.model=rtl.
// KdSearch keeps the Bucket Units' pool and reads the bucket's lines through the bucket cache;
// a unit's datapath keeps nothing from one bucket to the next, so one Verilated datapath runs
// every bucket. A call of scan() clocks it itself, cycle by cycle from the bucket's start (cycle
// 0 = the call's start; a line is in from the first whole cycle at or after its time): it
// offers each point from the cycle its line is in, the RTL takes it when its beats are free,
// and the call returns the end of the cycle the RTL raises `done` in, as the TLM model returns
// its own; the neighbours are the RTL's results, in slot order.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/kdtree/bucket_datapath.hpp"
#include "arborist/vp/kdtree/bucket_datapath_if.hpp"

namespace arborist::rtl {

class BucketDatapathRtl : public sc_core::sc_module, public vp::kdtree::BucketDatapathIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/bucket_datapath";
  // LeFlip: the test-only broken build (d2 < r2: points exactly at the radius dropped). Slow: a
  // test-only build with another width, beat and pipeline (the timing calibration's second point).
  enum class Variant { Chip, LeFlip, Slow };
  // The build's lanes (coordinates a beat), cycles a beat and pipeline stages, fixed when it is
  // Verilated (rtl/CMakeLists.txt).
  static unsigned dims_per_cycle(Variant v = Variant::Chip);
  static unsigned point_ii(Variant v = Variant::Chip);
  static unsigned pipeline_cycles(Variant v = Variant::Chip);
  // "" when `c` is what the build implements, else what is not, naming the parameter (under
  // `prefix`, the search's: accel.kd.search).
  static std::string config_error(const vp::kdtree::BucketDatapath::Config& c, const std::string& prefix,
                                  Variant v = Variant::Chip);

  // Throws std::invalid_argument on a config_error.
  BucketDatapathRtl(sc_core::sc_module_name name, const vp::kdtree::BucketDatapath::Config& cfg,
                    Variant variant = Variant::Chip);
  ~BucketDatapathRtl() override;

  void configure(int dims, const Metric<float>& metric, float r2) override;
  sc_core::sc_time scan(const vp::kdtree::BucketScan& b, std::vector<vp::accel::NeighbourEntry>* out) override;

  // The search counts the points and neighbours (accel.kd.search.*): none of its own.
  void add_counters(vp::CounterList&, const std::string&) const override {}
  void reset_counters() override {}
  void trace(const std::string& path) override;

  // What the RTL did in the last scan(), in cycles from the bucket's start: the cycle each point
  // was taken in, each result came out in, and the cycle `done` rose in.
  struct Observed {
    std::vector<uint64_t> taken, out;
    uint64_t done = 0;
  };
  const Observed& last() const { return last_; }

 private:
  struct Model;

  vp::kdtree::BucketDatapath::Config cfg_;
  Variant variant_;
  std::unique_ptr<Model> m_;
  int dims_ = 0;
  uint64_t trace_last_ = 0;
  Observed last_;
  std::vector<uint64_t> arrive_;  // scan: the cycle each point is in
};

}  // namespace arborist::rtl
