#include "arborist/rtl/bucket_datapath_rtl.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/limits.hpp"

// clang-format off
#include "verilated_pair.hpp"  // first: it sets up the Verilator headers
#include "Vbucket_datapath.h"
#include "Vbucket_datapath_leflip.h"
#include "Vbucket_datapath_slow.h"
// clang-format on

namespace arborist::rtl {

using sc_core::sc_time;
using vp::accel::NeighbourEntry;
using vp::kdtree::BucketDatapath;
using vp::kdtree::BucketScan;

namespace {
static_assert(ARBORIST_RTL_BU_MAX_DIMS == vp::kMaxDims, "the RTL takes the chip's records");
}  // namespace

// The chip's build or the LeFlip one; or the Slow one.
struct BucketDatapathRtl::Model : VerilatedTrio<Vbucket_datapath, Vbucket_datapath_leflip, Vbucket_datapath_slow> {
  explicit Model(Variant v)
      : VerilatedTrio(v == Variant::Slow   ? kSlow
                      : v == Variant::Chip ? kChip
                                           : kBroken,
                      "bucket_datapath") {}
};

unsigned BucketDatapathRtl::dims_per_cycle(Variant v) {
  return v == Variant::Slow ? ARBORIST_RTL_BU_SLOW_DIMS_PER_CYCLE : ARBORIST_RTL_BU_DIMS_PER_CYCLE;
}
unsigned BucketDatapathRtl::point_ii(Variant v) {
  return v == Variant::Slow ? ARBORIST_RTL_BU_SLOW_POINT_II : ARBORIST_RTL_BU_POINT_II;
}
unsigned BucketDatapathRtl::pipeline_cycles(Variant v) {
  return v == Variant::Slow ? ARBORIST_RTL_BU_SLOW_PIPELINE : ARBORIST_RTL_BU_PIPELINE;
}

std::string BucketDatapathRtl::config_error(const BucketDatapath::Config& c, const std::string& prefix, Variant v) {
  const auto built = [](const std::string& what, uint64_t got, uint64_t b) {
    return what + "=" + std::to_string(got) + ": the RTL Bucket Unit datapath is built with " + std::to_string(b);
  };
  if (c.dims_per_cycle != dims_per_cycle(v))
    return built(prefix + ".dims_per_cycle", c.dims_per_cycle, dims_per_cycle(v));
  if (c.point_ii != point_ii(v)) return built(prefix + ".bucket_unit_point_ii", c.point_ii, point_ii(v));
  if (c.pipeline_cycles != pipeline_cycles(v))
    return built(prefix + ".bucket_unit_pipeline_cycles", c.pipeline_cycles, pipeline_cycles(v));
  return {};
}

BucketDatapathRtl::BucketDatapathRtl(sc_core::sc_module_name name, const BucketDatapath::Config& cfg, Variant variant)
    : sc_module(name), cfg_(cfg), variant_(variant) {
  const std::string e = config_error(cfg_, "accel.kd.search", variant);
  if (!e.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + e);
  m_ = std::make_unique<Model>(variant);
  m_->with([](auto& v) {
    v.rst = 1;
    v.cfg_load = 0;
    v.start = 0;
    v.in_valid = 0;
  });
  m_->tick(0);
  m_->with([](auto& v) { v.rst = 0; });
  trace_last_ = 2;
}

BucketDatapathRtl::~BucketDatapathRtl() = default;

void BucketDatapathRtl::trace(const std::string& path) { m_->trace(path); }

// The configuration registers, loaded in a cycle of their own (before the query's buckets).
void BucketDatapathRtl::configure(int dims, const Metric<float>& metric, float r2) {
  dims_ = dims;
  const uint64_t at = std::max(2 * cfg_.clock.cycle_of(sc_core::sc_time_stamp()), trace_last_);
  m_->low(at, [&](auto& v) {
    v.cfg_load = 1;
    v.cfg_dims = uint8_t(dims);
    uint32_t wrap = 0;
    for (int d = 0; d < dims && d < vp::kMaxDims; ++d) {
      if (metric.wrap[d]) wrap |= 1u << d;
      set_word(v.cfg_period, unsigned(d), float_bits(metric.period[d]));
      set_word(v.cfg_half, unsigned(d), float_bits(metric.half_period[d]));
    }
    v.cfg_wrap = uint8_t(wrap);
    v.cfg_r2 = float_bits(r2);
    v.start = 0;
    v.in_valid = 0;
    v.in_end = 0;
    v.eval();
  });
  m_->high(at);
  m_->with([](auto& v) { v.cfg_load = 0; });
  trace_last_ = at + 2;
}

sc_time BucketDatapathRtl::scan(const BucketScan& b, std::vector<NeighbourEntry>* out) {
  const vp::accel::Clock& clk = cfg_.clock;
  const int dims = dims_;
  // The cycle each point is in: its line's, and no earlier than a line before it; `in`: the
  // cycle the last line is in.
  arrive_.clear();
  uint64_t in = 0;
  for (uint32_t k = 0; k < b.n_lines; ++k) {
    in = std::max(in, clk.cycles_between(b.start, b.lines[k].at));
    while (arrive_.size() < b.lines[k].ready) arrive_.push_back(in);
  }
  const uint32_t n = uint32_t(arrive_.size());
  last_ = Observed{};
  const uint64_t trace_base = clk.cycle_of(sc_core::sc_time_stamp() + b.start);
  const uint64_t beats = (uint64_t(dims) + dims_per_cycle(variant_) - 1) / dims_per_cycle(variant_);
  // The RTL is done once the last point is through its beats and the pipeline: more cycles than
  // that is an RTL that hangs.
  const uint64_t limit = in + (uint64_t(n) + 1) * beats * point_ii(variant_) + pipeline_cycles(variant_) + 2;
  uint32_t sent = 0, results = 0;
  bool done = false, hang = false;
  for (uint64_t c = 0; !done; ++c) {
    // The trace's time is the chip's cycle (two units a cycle); a bucket that overlaps an earlier
    // one in time (on another unit) is stamped after it, the trace's time never going back.
    const uint64_t at = std::max(2 * (trace_base + c), trace_last_);
    bool busy = true;
    m_->low(at, [&](auto& v) {
      v.start = c == 0;
      v.count = n;
      v.begin_slot = b.begin;
      v.exclude = b.exclude;
      for (int d = 0; d < dims; ++d) set_word(v.q, unsigned(d), float_bits(b.q[d]));
      const bool offer = sent < n && arrive_[sent] <= c;
      v.in_valid = offer;
      v.in_end = c >= in;
      if (offer)
        for (int d = 0; d < dims; ++d)
          set_word(v.in_point, unsigned(d), float_bits(b.points[size_t(sent) * dims + d]));
      v.eval();
      if (offer && v.in_ready) {
        last_.taken.push_back(c);
        ++sent;
      }
      if (v.out_valid) {
        last_.out.push_back(c);
        ++results;
        if (out && v.out_keep) out->push_back({v.out_slot, bits_float(v.out_dist)});
      }
      if (v.done) {
        done = true;
        last_.done = c;
      }
    });
    m_->high(at);
    trace_last_ = at + 2;
    m_->with([&](auto& v) { busy = v.busy; });
    if (c > limit) {
      hang = true;
      break;
    }
    // Nothing in the datapath and the next point (or the last line) not in yet: the RTL's state
    // holds until it is.
    const uint64_t next = sent < n ? arrive_[sent] : in;
    if (!done && !busy && next > c + 1) c = next - 1;
  }
  if (hang || results != n || sent != n)
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the RTL gave " + std::to_string(results) + " results for " +
                               std::to_string(n) + " points (" + std::to_string(sent) + " taken)" +
                               (hang ? " and never raised done" : ""))
                                  .c_str());
  return b.start + clk.cycles(last_.done + 1);
}

}  // namespace arborist::rtl
