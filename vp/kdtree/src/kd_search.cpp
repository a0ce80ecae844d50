#include "arborist/vp/kdtree/kd_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"

namespace arborist::vp::kdtree {

using sc_core::sc_time;

namespace {
std::string check(const KdSearch::Config& c) {
  if (c.ttus == 0) return "ttus must be at least 1";
  if (c.bus == 0) return "bus must be at least 1";
  if (c.dims_per_cycle == 0) return "dims_per_cycle must be at least 1";
  if (c.bu_point_ii == 0) return "bu_point_ii must be at least 1";
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period must be positive";
  return "";
}
}  // namespace

KdSearch::KdSearch(sc_core::sc_module_name name, const Config& config)
    : sc_module(name),
      top_cache("top_cache", config.top_cache),
      bucket_cache("bucket_cache", config.bucket_cache),
      bucket_datapath(datapath_config(config)),
      cfg_(config) {
  const std::string err = check(cfg_);
  if (!err.empty()) throw std::invalid_argument(std::string(this->name()) + ": " + err);
  set_ttu_sets(1);
  bus_.reset(cfg_.bus);
  dispatch_time_ = cycles(cfg_.dispatch_cycles);
  issue_time_ = cycles(cfg_.line_issue_interval);
  stack_.reserve(256);
}

BucketDatapath::Config KdSearch::datapath_config(const Config& c) {
  BucketDatapath::Config d;
  d.dims_per_cycle = c.dims_per_cycle;
  d.point_ii = c.bu_point_ii;
  d.pipeline_cycles = c.bu_pipeline_cycles;
  d.clock = c.clock;
  return d;
}

void KdSearch::error(const std::string& what) {
  ++errors_;
  const std::string msg = std::string(name()) + ": " + what;
  if (!warned_) {
    warned_ = true;
    SC_REPORT_WARNING(kMsgType, (msg + " (further errors at SC_DEBUG)").c_str());
  } else {
    SC_REPORT_INFO_VERB(kMsgType, msg.c_str(), sc_core::SC_DEBUG);
  }
}

void KdSearch::set_tree(uint32_t points, uint32_t nodes, int dims) {
  points_ = points;
  nodes_ = nodes;
  if (dims >= kMinDims && dims <= kMaxDims) {
    bucket_cache.set_backing_limit(point_address(points, dims));
    top_cache.set_backing_limit(node_address(std::max<uint32_t>(nodes, 1), dims));
  }
  top_cache.invalidate();
  bucket_cache.invalidate();
}

bool KdSearch::set_ttu_sets(unsigned sets) {
  if (sets == 0 || sets > cfg_.ttus || cfg_.ttus % sets != 0) return false;
  ttus_per_set_ = cfg_.ttus / sets;
  ttu_sets_.assign(sets, accel::UnitPool(ttus_per_set_));
  if (ttu_set_busy_.size() != sets)
    ttu_set_busy_.assign(sets, sc_core::SC_ZERO_TIME);  // kept across a query's iterations
  return true;
}

bool KdSearch::configure(int dims, const Metric<float>& metric, float radius) {
  if (dims < kMinDims || dims > kMaxDims || metric.dims != dims || int(metric.wrap.size()) != dims ||
      int(metric.period.size()) != dims || int(metric.half_period.size()) != dims) {
    SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": configure: D = " + std::to_string(dims) + " is outside 1.." +
                                 std::to_string(kMaxDims) + " or does not match the metric")
                                    .c_str());
    return false;
  }
  D_ = dims;
  metric_ = metric;
  r2_ = radius * radius;
  beats_ = (unsigned(dims) + cfg_.dims_per_cycle - 1) / cfg_.dims_per_cycle;
  inner_beats_ = (unsigned(dims) + cfg_.dims_per_cycle) / cfg_.dims_per_cycle;
  any_wrap_ = std::any_of(metric.wrap.begin(), metric.wrap.end(), [](unsigned char w) { return w != 0; });
  leaf_time_ = cycles(cfg_.ttu_node_cycles + beats_);
  inner_time_ = cycles(cfg_.ttu_node_cycles + inner_beats_);
  dp_->configure(dims, metric, r2_);
  return true;
}

// A lower bound of dist2(q, p) over the box [lo, hi], from the same monotone IEEE operations
// as the metric; on a periodic axis the circular distance to the nearer box face, scaled by
// 0.999 to stay safe under rounding (the golden's bound). D = 0: the runtime D_.
template <int D>
[[gnu::always_inline]] inline float KdSearch::lower_bound(const float* lo, const float* hi, const float* q) const {
  const int dims = D > 0 ? D : D_;
  float s = 0.0f;
  for (int d = 0; d < dims; ++d) {
    float diff = 0.0f;
    if (q[d] < lo[d])
      diff = lo[d] - q[d];
    else if (q[d] > hi[d])
      diff = q[d] - hi[d];
    if (any_wrap_ && metric_.wrap[d] && diff > 0.0f)
      diff = std::min(metric_.axis_diff(d, q[d], lo[d]), metric_.axis_diff(d, q[d], hi[d])) * 0.999f;
    s = s + diff * diff;
  }
  return s;
}

bool KdSearch::radius_search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out, sc_time& t,
                             std::vector<sc_time>* at, unsigned set) {
  const uint64_t errors = errors_;
  set_ = set < ttu_sets_.size() ? set : 0;
  emit_at_ = at;
  if (at) at->resize(out.size(), t);
  search(q, exclude, out, t);
  emit_at_ = nullptr;
  return errors_ == errors;
}

void KdSearch::search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out, sc_time& t) {
  ++queries_;
  if (D_ == 0) {
    error("radius_search before configure");
    return;
  }
  if (points_ == 0) return;
  switch (D_) {  // the workloads' D with the loops unrolled
    case 2:
      search_tree<2>(q, exclude, out, t);
      break;
    case 3:
      search_tree<3>(q, exclude, out, t);
      break;
    case 5:
      search_tree<5>(q, exclude, out, t);
      break;
    case 7:
      search_tree<7>(q, exclude, out, t);
      break;
    default:
      search_tree<0>(q, exclude, out, t);
      break;
  }
}

template <int D>
void KdSearch::search_tree(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out, sc_time& t) {
  const int dims = D > 0 ? D : D_;
  // Unit free times are absolute (the caller synchronises between calls, which moves
  // sc_time_stamp() and rebases t); they are compared in the caller's local frame.
  const sc_time now = sc_core::sc_time_stamp();
  accel::UnitPool& ttus = ttu_sets_[set_];
  const size_t u = ttus.earliest();
  const sc_time& free_u = ttus.free_at(u);
  const sc_time start = std::max(t, free_u > now ? free_u - now : sc_core::SC_ZERO_TIME);
  ttu_stall_ += start - t;
  sc_time tt = start, qdone = start;
  // The node record as the tree memory holds it: the head, then the box (lo[D], hi[D]).
  struct Record {
    NodeHead h;
    float box[2 * kMaxDims];
  } rec;
  static_assert(offsetof(Record, box) == sizeof(NodeHead), "the box follows the head");
  const uint32_t rec_bytes = uint32_t(sizeof(NodeHead)) + 8u * uint32_t(dims);
  const uint32_t nodes = std::max<uint32_t>(nodes_, 1);
  stack_.clear();
  stack_.push_back(0);
  while (!stack_.empty()) {
    const uint32_t ni = stack_.back();
    stack_.pop_back();
    if (ni >= nodes) {
      error("node " + std::to_string(ni) + " outside the tree");
      break;
    }
    if (!top_cache.read(node_address(ni, dims), &rec, rec_bytes, tt)) {
      error("top-tree cache: the tree memory answered an error");
      break;
    }
    ++visited_;
    const NodeHead& h = rec.h;
    const bool leaf = h.left == kNoNode;
    tt += leaf ? leaf_time_ : inner_time_;
    float* const flo = rec.box;
    float* const fhi = rec.box + dims;
    if (lower_bound<D>(flo, fhi, q) > r2_) {
      ++pruned_;
      continue;
    }
    if (leaf) {
      if (h.end > h.begin) {
        tt += dispatch_time_;
        qdone = std::max(qdone, scan_bucket<D>(h.begin, h.end, q, exclude, out, tt, now));
      }
      continue;
    }
    if (h.dim >= uint32_t(dims)) {
      error("node " + std::to_string(ni) + " has split axis " + std::to_string(h.dim));
      break;
    }
    // The near child first; the far one only if the bound of its region (this node's box with
    // the split plane as the far side's face on the split axis) is within r2: decided from the
    // record the TTU holds, before the far child is fetched. On a periodic axis the far side may
    // be near the other way round; the wrapped bound sees it.
    const bool go_left = q[h.dim] - h.split < 0.0f;
    if (go_left)
      flo[h.dim] = h.split;  // far = right: keys >= split
    else
      fhi[h.dim] = h.split;  // far = left: keys <= split
    const bool far_ok = lower_bound<D>(flo, fhi, q) <= r2_;
    if (!far_ok) ++far_skipped_;
    if (go_left) {
      if (far_ok) stack_.push_back(h.right);
      stack_.push_back(h.left);
    } else {
      stack_.push_back(h.right);
      if (far_ok) stack_.push_back(h.left);
    }
  }
  ttu_busy_ += tt - start;
  ttu_set_busy_[set_] += tt - start;
  if (tl_) tl_->slice(ttu_tracks_[set_ * ttus_per_set_ + u], now + start, now + tt, "walk");
  ttus.set_free_at(u, now + tt);
  t = std::max(tt, qdone);
}

template <int D>
sc_time KdSearch::scan_bucket(uint32_t begin, uint32_t end, const float* q, accel::Slot exclude,
                              std::vector<accel::NeighbourEntry>& out, const sc_time& t, const sc_time& now) {
  const int dims = D > 0 ? D : D_;
  const size_t v = bus_.earliest();
  const sc_time& free_v = bus_.free_at(v);
  const sc_time s = std::max(t, free_v > now ? free_v - now : sc_core::SC_ZERO_TIME);
  bu_stall_ += s - t;
  ++buckets_;
  const uint32_t cnt = end - begin;
  const uint64_t rec = uint64_t(dims) * 4;
  if (pts_.size() < size_t(cnt) * dims) pts_.resize(size_t(cnt) * dims);
  uint8_t* buf = reinterpret_cast<uint8_t*>(pts_.data());
  const uint64_t a0 = point_address(begin, dims), a1 = point_address(end, dims);
  const uint64_t L = bucket_cache.config().line_bytes;
  sc_time tl0 = s;  // the issue time of line k
  bool ok = true;
  lines_.clear();
  for (uint64_t c = a0 / L; c <= (a1 - 1) / L; ++c, tl0 += issue_time_) {
    const uint64_t cs = std::max(a0, c * L), ce = std::min(a1, (c + 1) * L);
    sc_time tl = tl0;
    if (!bucket_cache.read(cs, buf + (cs - a0), uint32_t(ce - cs), tl)) {
      ok = false;
      break;
    }
    // The points whose last byte came with this line enter the distance datapath.
    lines_.push_back({tl, uint32_t((ce - a0) / rec)});
  }
  const size_t before = out.size();
  const BucketScan scan{q, pts_.data(), begin, exclude, lines_.data(), uint32_t(lines_.size()), s};
  const sc_time done = dp_->scan(scan, ok ? &out : nullptr);
  bu_busy_ += done - s;
  if (tl_) tl_->slice(bu_tracks_[v], now + s, now + done, "bucket");
  bus_.set_free_at(v, now + done);
  if (!ok) {
    error("bucket cache: Point Memory answered an error");
    return done;
  }
  tested_ += cnt;
  neighbours_ += out.size() - before;
  if (emit_at_) emit_at_->resize(out.size(), done);  // the bucket's neighbours leave when it is done
  return done;
}

void KdSearch::add_counters(CounterList& list, const std::string& prefix) const {
  list.add(prefix + ".queries", queries_);
  list.add(prefix + ".nodes_visited", visited_);
  list.add(prefix + ".nodes_pruned", pruned_);
  list.add(prefix + ".far_skipped", far_skipped_);
  list.add(prefix + ".buckets_scanned", buckets_);
  list.add(prefix + ".points_tested", tested_);
  list.add(prefix + ".neighbours", neighbours_);
  list.add(prefix + ".errors", errors_);
  list.add(prefix + ".top_tree_units.busy_cycles", to_cycles(ttu_busy_));
  list.add(prefix + ".top_tree_units.stall_cycles", to_cycles(ttu_stall_));
  list.add(prefix + ".bucket_units.busy_cycles", to_cycles(bu_busy_));
  list.add(prefix + ".bucket_units.stall_cycles", to_cycles(bu_stall_));
  top_cache.add_counters(list, prefix + ".top_cache");
  bucket_cache.add_counters(list, prefix + ".bucket_cache");
}

void KdSearch::set_timeline(Timeline* tl) {
  tl_ = tl;
  ttu_tracks_.clear();
  bu_tracks_.clear();
  if (!tl) return;
  for (size_t u = 0; u < cfg_.ttus; ++u) ttu_tracks_.push_back(tl->track("kd.search", "TTU " + std::to_string(u)));
  for (size_t u = 0; u < bus_.size(); ++u) bu_tracks_.push_back(tl->track("kd.search", "BU " + std::to_string(u)));
}

void KdSearch::reset_counters() {
  queries_ = visited_ = pruned_ = far_skipped_ = buckets_ = tested_ = neighbours_ = errors_ = 0;
  ttu_busy_ = ttu_stall_ = bu_busy_ = bu_stall_ = sc_core::SC_ZERO_TIME;
  ttu_set_busy_.assign(ttu_set_busy_.size(), sc_core::SC_ZERO_TIME);
  top_cache.reset_counters();
  bucket_cache.reset_counters();
}

void KdSearch::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".top_tree_units", std::to_string(d.ttus), "count", "Top-Tree Units");
  p.declare(n + ".bucket_units", std::to_string(d.bus), "count", "Bucket Units");
  p.declare(n + ".dims_per_cycle", std::to_string(d.dims_per_cycle), "count",
            "distance datapath width (time-multiplexed above)");
  p.declare(n + ".bucket_unit_point_ii", std::to_string(d.bu_point_ii), "cycles", "BU cycles per datapath beat",
            ParamSet::Range::integer(1, 65536));
  p.declare(n + ".top_tree_unit_node_cycles", std::to_string(d.ttu_node_cycles), "cycles",
            "TTU cycles per top-tree node", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".bucket_unit_pipeline_cycles", std::to_string(d.bu_pipeline_cycles), "cycles",
            "BU pipeline depth: last point in -> last neighbour out");
  p.declare(n + ".dispatch_cycles", std::to_string(d.dispatch_cycles), "cycles", "TTU -> BU hand-over of a bucket");
  p.declare(n + ".line_issue_interval", std::to_string(d.line_issue_interval), "cycles",
            "cycles between a BU's bucket-cache line requests", ParamSet::Range::integer(1, 65536));
  LineCache::declare_params(p, n + ".top_cache", "top-tree cache", d.top_cache);
  LineCache::declare_params(p, n + ".bucket_cache", "bucket cache", d.bucket_cache);
}

KdSearch::Config KdSearch::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.ttus = p.get_unsigned(n + ".top_tree_units");
  c.bus = p.get_unsigned(n + ".bucket_units");
  c.dims_per_cycle = p.get_unsigned(n + ".dims_per_cycle");
  c.bu_point_ii = p.get_unsigned(n + ".bucket_unit_point_ii");
  c.ttu_node_cycles = p.get_unsigned(n + ".top_tree_unit_node_cycles");
  c.bu_pipeline_cycles = p.get_unsigned(n + ".bucket_unit_pipeline_cycles", 0);
  c.dispatch_cycles = p.get_unsigned(n + ".dispatch_cycles", 0);
  c.line_issue_interval = p.get_unsigned(n + ".line_issue_interval");
  c.top_cache = LineCache::read_params(p, n + ".top_cache", clock.period);
  c.bucket_cache = LineCache::read_params(p, n + ".bucket_cache", clock.period);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::kdtree
