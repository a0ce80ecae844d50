#include "arborist/vp/toolbox/split_detector.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/workloads/error.hpp"

namespace arborist::vp::toolbox {

using sc_core::sc_time;

namespace {

bool power_of_two(uint64_t v) { return v != 0 && (v & (v - 1)) == 0; }

uint64_t div_up(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

// ceil(log2(n)) for n >= 1: the merge levels of a sort of n values.
uint64_t log2_up(uint64_t n) { return n <= 1 ? 0 : 64 - __builtin_clzll(n - 1); }

const SplitDetector::Config& checked(const char* name, const SplitDetector::Config& c) {
  const std::string e = SplitDetector::config_error(c);
  if (!e.empty()) throw std::invalid_argument(std::string(name) + ": " + e);
  return c;
}

}  // namespace

std::string SplitDetector::config_error(const Config& c) {
  // Up to 2^16 bins the bin widths of two different runs never round to the same float32,
  // so the longest run is the golden's choice (docs/accel/toolbox.md).
  if (c.max_bins < 2 || c.max_bins > 65536 || !power_of_two(c.max_bins))
    return "max_bins (" + std::to_string(c.max_bins) + ") is not a power of two in 2..65536";
  if (c.axis_pipelines == 0) return "axis_pipelines is 0";
  if (c.points_per_cycle == 0) return "points_per_cycle is 0";
  if (c.lzr_bits_per_cycle == 0) return "lzr_bits_per_cycle is 0";
  if (c.sort_cycles_per_point == 0) return "sort_cycles_per_point is 0";
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period is 0";
  return {};
}

std::string SplitDetector::request_error(const SplitRequest& r, const Config& c) {
  if (r.front == nullptr) return "no wavefront";
  if (r.dims < 1 || r.dims > kSplitMaxDims) return "dims (" + std::to_string(r.dims) + ") is not in 1..7";
  if (r.mode == SplitMode::Histogram && (r.bins < 2 || r.bins > c.max_bins || !power_of_two(r.bins)))
    return "bins (" + std::to_string(r.bins) + ") is not a power of two in 2.." + std::to_string(c.max_bins);
  if (r.mode == SplitMode::Histogram)
    for (int d = 0; d < r.dims; ++d)
      if (!(r.extent[d] > 0.0)) return "extent of axis " + std::to_string(d) + " is not positive";
  return {};
}

SplitDetector::SplitDetector(sc_core::sc_module_name name, const Config& cfg)
    : sc_module(name), point_port("point_port"), cfg_(checked(name, cfg)) {}

uint64_t SplitDetector::compute_cycles(size_t count, int dims, SplitMode mode, unsigned bins) const {
  return compute_cycles(cfg_, count, dims, mode, bins);
}

uint64_t SplitDetector::compute_cycles(const Config& c, size_t count, int dims, SplitMode mode, unsigned bins) {
  if (count < 2) return 0;
  const uint64_t passes = div_up(uint64_t(dims), c.axis_pipelines);
  // Histogram: each pass bins the buffered points, then each pipeline's scanner reads its
  // bitset (the pipelines of a pass scan at once). Gap: each pass sorts (the gap scan runs
  // on the sorter's last merge level).
  const uint64_t per_pass = mode == SplitMode::Histogram
                                ? div_up(count, c.points_per_cycle) + div_up(bins, c.lzr_bits_per_cycle)
                                : uint64_t(count) * log2_up(count) * c.sort_cycles_per_point;
  return passes * per_pass;
}

size_t SplitDetector::read_points(accel::MemPort& port, const Config& c, const std::vector<accel::Slot>& front,
                                  unsigned dims, const sc_time& issue0, std::vector<float>& points, sc_time& done) {
  // One read issued per cycle, in front order, into the point buffer.
  points.resize(front.size() * dims);
  const sc_time cycle = c.clock.cycles(1);
  sc_time issue = issue0;
  done = issue0;
  for (size_t k = 0; k < front.size(); ++k, issue += cycle) {
    sc_time rt = issue;
    const uint64_t addr = c.point_base + uint64_t(front[k]) * dims * 4;
    const bool ok = port.read(addr, &points[k * dims], dims * 4, rt) == tlm::TLM_OK_RESPONSE;
    done = std::max(done, rt);
    if (!ok) return k;
  }
  return front.size();
}

int SplitDetector::bin_of(float p, double lo, double w, unsigned bins) {
  return std::clamp(static_cast<int>((static_cast<double>(p) - lo) / w), 0, int(bins) - 1);
}

double SplitDetector::threshold_bins(float beta, float radius, double w) {
  return static_cast<double>(beta) * static_cast<double>(radius) / w;
}

float SplitDetector::width_of(int run, double w) { return static_cast<float>(run * w); }

float SplitDetector::cut_of(double lo, double w, int first, int run) {
  return static_cast<float>(lo + (first + run / 2.0) * w);
}

SplitDecision SplitDetector::detect(const SplitRequest& req, sc_time& t, bool& ok) {
  ok = true;
  const std::string err = request_error(req, cfg_);
  if (!err.empty()) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": " + err).c_str());
    return {};
  }
  ++c_.requests;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(now + t);
  const std::vector<accel::Slot>& front = *req.front;
  const size_t count = front.size();
  const unsigned dims = unsigned(req.dims);
  SplitDecision best;
  if (count < 2) {  // nothing to split: answered at the first edge, no point read
    t = start - now;
    return best;
  }
  sc_time done;
  const size_t read = read_points(point_port, cfg_, front, dims, start - now, points_, done);
  c_.points += read;
  if (read < count) {
    ok = false;
    ++c_.read_errors;
    t = done;
    c_.busy_cycles += cfg_.clock.cycle_of(now + t) - cfg_.clock.cycle_of(start);
    if (tl_) tl_->slice(track_, start, now + t, "detect");
    return {};
  }
  c_.passes += div_up(dims, cfg_.axis_pipelines);
  const float thresh = req.beta * req.radius;
  for (int d = 0; d < req.dims; ++d) {
    if (req.mode == SplitMode::Histogram) histogram_axis(req, d, best);
    else gap_axis(points_.data(), count, dims, d, thresh, proj_, best);
  }
  best.split = best.dim >= 0;
  c_.splits += best.split;
  const uint64_t compute = compute_cycles(count, req.dims, req.mode, req.bins);
  const sc_time end = cfg_.clock.edge(now + done) + cfg_.clock.cycles(compute);
  c_.busy_cycles += cfg_.clock.cycle_of(end) - cfg_.clock.cycle_of(start);
  if (tl_) tl_->slice(track_, start, end, "detect");
  t = end - now;
  return best;
}

void SplitDetector::histogram_axis(const SplitRequest& req, int d, SplitDecision& best) {
  const unsigned dims = unsigned(req.dims), bins = req.bins;
  const size_t count = points_.size() / dims;
  const double w = req.extent[d] / bins, lo = req.lo[d];
  occ_.assign((bins + 63) / 64, 0);
  for (size_t k = 0; k < count; ++k) {
    const int b = bin_of(points_[k * dims + d], lo, w, bins);
    occ_[unsigned(b) >> 6] |= uint64_t(1) << (unsigned(b) & 63u);
  }
  zero_runs(occ_, d, lo, w, req.beta, req.radius, best);
}

void SplitDetector::zero_runs(const std::vector<uint64_t>& occ, int d, double lo, double w, float beta, float radius,
                              SplitDecision& best) {
  // The zero-run scanner: from one occupied bin to the next, the first longest run between two.
  int prev = -1, run = 0, first = -1;
  for (size_t wi = 0; wi < occ.size(); ++wi)
    for (uint64_t word = occ[wi]; word != 0; word &= word - 1) {
      const int b = int(wi * 64) + __builtin_ctzll(word);
      if (prev >= 0 && b - prev - 1 > run) {
        run = b - prev - 1;
        first = prev + 1;
      }
      prev = b;
    }
  if (run == 0) return;
  const double th = threshold_bins(beta, radius, w);
  const float width = width_of(run, w);
  if (run >= th && width > best.width) {
    best.width = width;
    best.dim = d;
    best.cut = cut_of(lo, w, first, run);
    best.lzr = uint32_t(run);
  }
}

void SplitDetector::track_begin(unsigned units, const SplitRequest& shape) {
  shape_ = shape;
  shape_.front = nullptr;
  counts_.assign(units, std::vector<uint32_t>(size_t(shape.dims) * shape.bins, 0));
  tracked_.assign(units, 0);
  updates_done_ = sc_core::SC_ZERO_TIME;
}

void SplitDetector::track_clear(unsigned unit) {
  std::fill(counts_[unit].begin(), counts_[unit].end(), 0);
  tracked_[unit] = 0;
}

bool SplitDetector::track(unsigned unit, accel::Slot s, int delta, const sc_time& t) {
  const unsigned dims = unsigned(shape_.dims), bins = shape_.bins;
  float p[kSplitMaxDims];
  sc_time rt = t;
  if (point_port.read(cfg_.point_base + uint64_t(s) * dims * 4, p, dims * 4, rt) != tlm::TLM_OK_RESPONSE) {
    ++c_.read_errors;
    return false;
  }
  ++c_.tracked_updates;
  updates_done_ = std::max(updates_done_, sc_core::sc_time_stamp() + rt);
  std::vector<uint32_t>& c = counts_[unit];
  for (unsigned d = 0; d < dims; ++d) {
    const double w = shape_.extent[d] / bins;
    const int b = bin_of(p[d], shape_.lo[d], w, bins);
    c[size_t(d) * bins + unsigned(b)] += static_cast<uint32_t>(delta);
  }
  tracked_[unit] += static_cast<uint64_t>(static_cast<int64_t>(delta));
  return true;
}

bool SplitDetector::track_batch(const std::vector<TrackUpdate>& updates) { return track_each(*this, updates); }

SplitDecision SplitDetector::decide_tracked(unsigned unit, float beta, float radius, sc_time& t) {
  ++c_.requests;
  ++c_.tracked_decisions;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(std::max(now + t, updates_done_));
  SplitDecision best;
  const unsigned dims = unsigned(shape_.dims), bins = shape_.bins;
  if (tracked_[unit] >= 2) {
    const std::vector<uint32_t>& c = counts_[unit];
    for (unsigned d = 0; d < dims; ++d) {
      occ_.assign((bins + 63) / 64, 0);
      for (unsigned b = 0; b < bins; ++b)
        if (c[size_t(d) * bins + b]) occ_[b >> 6] |= uint64_t(1) << (b & 63u);
      zero_runs(occ_, int(d), shape_.lo[d], shape_.extent[d] / bins, beta, radius, best);
    }
    c_.passes += div_up(dims, cfg_.axis_pipelines);
  }
  best.split = best.dim >= 0;
  c_.splits += best.split;
  const uint64_t scan = tracked_[unit] >= 2 ? div_up(dims, cfg_.axis_pipelines) * div_up(bins, cfg_.lzr_bits_per_cycle) : 0;
  const sc_time end = start + cfg_.clock.cycles(scan);
  c_.busy_cycles += cfg_.clock.cycle_of(end) - cfg_.clock.cycle_of(start);
  if (tl_) tl_->slice(track_, start, end, "decide");
  t = end - now;
  return best;
}

void SplitDetector::gap_axis(const float* points, size_t count, unsigned dims, int d, float thresh,
                             std::vector<float>& proj, SplitDecision& best) {
  proj.resize(count);
  for (size_t k = 0; k < count; ++k) proj[k] = points[k * dims + d];
  std::sort(proj.begin(), proj.end());
  // The first largest gap of the sorted projections.
  float gap = 0.0f;
  size_t at = 0;
  for (size_t i = 1; i < count; ++i) {
    const float g = proj[i] - proj[i - 1];
    if (g > gap) {
      gap = g;
      at = i;
    }
  }
  if (at == 0) return;
  if (gap >= thresh && gap > best.width) {
    best.width = gap;
    best.dim = d;
    best.cut = proj[at - 1] + gap / 2.0f;
    best.lzr = 0;
  }
}

void SplitDetector::list_counters(CounterList& list, const std::string& p, const Counters& c) {
  list.add(p + ".requests", c.requests);
  list.add(p + ".points", c.points);
  list.add(p + ".passes", c.passes);
  list.add(p + ".splits", c.splits);
  list.add(p + ".busy_cycles", c.busy_cycles);
  list.add(p + ".read_errors", c.read_errors);
  list.add(p + ".tracked_updates", c.tracked_updates);
  list.add(p + ".tracked_decisions", c.tracked_decisions);
}

void SplitDetector::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".max_bins", std::to_string(d.max_bins), "count", "Split Detector: histogram bins per axis pipeline", ParamSet::Range::integer(2, 1024));
  p.declare(n + ".axis_pipelines", std::to_string(d.axis_pipelines), "count",
            "Split Detector: axes histogrammed at once");
  p.declare(n + ".points_per_cycle", std::to_string(d.points_per_cycle), "count",
            "Split Detector: points binned per cycle");
  p.declare(n + ".lzr_bits_per_cycle", std::to_string(d.lzr_bits_per_cycle), "bits",
            "Split Detector: occupancy bits the zero-run scanner reads per cycle", ParamSet::Range::integer(1, 1u << 24));
  p.declare(n + ".sort_cycles_per_point", std::to_string(d.sort_cycles_per_point), "cycles",
            "Split Detector, gap mode: the sorter's cycles per point per log2 level");
}

SplitDetector::Config SplitDetector::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.max_bins = p.get_unsigned(n + ".max_bins", 2);
  c.axis_pipelines = p.get_unsigned(n + ".axis_pipelines");
  c.points_per_cycle = p.get_unsigned(n + ".points_per_cycle");
  c.lzr_bits_per_cycle = p.get_unsigned(n + ".lzr_bits_per_cycle");
  c.sort_cycles_per_point = p.get_unsigned(n + ".sort_cycles_per_point", 0);
  c.clock = clock;
  const std::string err = config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

}  // namespace arborist::vp::toolbox
