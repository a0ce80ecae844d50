#include "arborist/vp/kdtree/bucket_datapath.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace arborist::vp::kdtree {

using sc_core::sc_time;

namespace {
// c ? a : b on the bits, without a branch.
inline float select(bool c, float a, float b) {
  uint32_t x, y;
  std::memcpy(&x, &a, 4);
  std::memcpy(&y, &b, 4);
  const uint32_t m = 0u - uint32_t(c);
  const uint32_t r = (x & m) | (y & ~m);
  float f;
  std::memcpy(&f, &r, 4);
  return f;
}
}  // namespace

BucketDatapath::BucketDatapath(const Config& c) : cfg_(c), pipeline_time_(c.clock.cycles(c.pipeline_cycles)) {}

void BucketDatapath::configure(int dims, const Metric<float>& metric, float r2) {
  D_ = dims;
  metric_ = metric;
  r2_ = r2;
  any_wrap_ = std::any_of(metric.wrap.begin(), metric.wrap.end(), [](unsigned char w) { return w != 0; });
  for (int d = 0; d < kAxes; ++d) {
    const bool wrap = d < dims && size_t(d) < metric.wrap.size() && metric.wrap[size_t(d)] != 0;
    period_[d] = wrap ? metric.period[size_t(d)] : 0.0f;
    wrap_above_[d] = wrap ? metric.half_period[size_t(d)] : std::numeric_limits<float>::infinity();
  }
  point_time_ = cfg_.clock.cycles(point_cycles(cfg_, dims));
}

sc_time BucketDatapath::scan(const BucketScan& b, std::vector<accel::NeighbourEntry>* out) {
  // The points whose last byte came with a line enter one after the other, from when it is in.
  sc_time tc = b.start;
  uint32_t ready = 0;
  for (uint32_t k = 0; k < b.n_lines; ++k) {
    const BucketLine& l = b.lines[k];
    tc = std::max(tc, l.at);
    if (l.ready > ready) tc += point_time_ * double(l.ready - ready);
    ready = l.ready;
  }
  if (out) {
    switch (D_) {  // the workloads' D with the loops unrolled
      case 2:
        test_points<2>(b, ready, *out);
        break;
      case 3:
        test_points<3>(b, ready, *out);
        break;
      case 5:
        test_points<5>(b, ready, *out);
        break;
      case 7:
        test_points<7>(b, ready, *out);
        break;
      default:
        test_points<0>(b, ready, *out);
        break;
    }
  }
  return tc + pipeline_time_;
}

// dist2 as Metric<float>::dist2 computes it (the same operations in the same order, so the
// same bits), kept when <= r2 and not the excluded slot.
template <int D>
void BucketDatapath::test_points(const BucketScan& b, uint32_t cnt, std::vector<accel::NeighbourEntry>& out) const {
  if constexpr (D > 0) {
    static_assert(D <= kAxes);
    // Metric::axis_diff without its branch: P - diff is computed on every axis and taken where
    // the axis is periodic and diff > P / 2 (the same operations on the values kept).
    float q[D], per[D], above[D];
    for (int d = 0; d < D; ++d) {
      q[d] = b.q[d];
      per[d] = period_[d];
      above[d] = wrap_above_[d];
    }
    const bool wrap = any_wrap_;
    const float* p = b.points;
    for (uint32_t i = 0; i < cnt; ++i, p += D) {
      float d2 = 0.0f;
      for (int d = 0; d < D; ++d) {
        float diff = std::fabs(q[d] - p[d]);
        if (wrap) diff = select(diff > above[d], per[d] - diff, diff);
        d2 = d2 + diff * diff;
      }
      const accel::Slot slot = b.begin + i;
      if (d2 <= r2_ && slot != b.exclude) out.push_back({slot, std::sqrt(d2)});
    }
    return;
  }
  const int dims = D > 0 ? D : D_;
  const float* q = b.q;
  const float* p = b.points;
  for (uint32_t i = 0; i < cnt; ++i, p += dims) {
    float d2 = 0.0f;
    for (int d = 0; d < dims; ++d) {
      const float diff = any_wrap_ ? metric_.axis_diff(d, q[d], p[d]) : std::fabs(q[d] - p[d]);
      d2 = d2 + diff * diff;
    }
    const accel::Slot slot = b.begin + i;
    if (d2 <= r2_ && slot != b.exclude) out.push_back({slot, std::sqrt(d2)});
  }
}

}  // namespace arborist::vp::kdtree
