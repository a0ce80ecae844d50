#include "arborist/vp/kdtree/batch_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::kdtree {

using sc_core::sc_time;

namespace {
bool ok(tlm::tlm_response_status s) { return s == tlm::TLM_OK_RESPONSE; }
uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
}  // namespace

void BatchSampler::Generator::seed(uint64_t seed) {
  uint64_t x = seed;
  for (uint64_t& w : s) {
    x += 0x9e3779b97f4a7c15ULL;
    uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    w = z ^ (z >> 31);
  }
}

uint64_t BatchSampler::Generator::next() {
  const uint64_t result = rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

BatchSampler::BatchSampler(sc_core::sc_module_name name, const Config& config)
    : sc_module(name), point_port("point_port"), index_port("index_port"), cfg_(config) {}

void BatchSampler::configure(const SamplerSetup& setup) { su_ = setup; }

void BatchSampler::begin_iteration(uint32_t k, float c_best, uint32_t batch) {
  c_best_ = c_best;
  // The iteration's seed: the first word of SEED's own stream plus k times an odd constant.
  Generator base;
  base.seed(su_.seed);
  gen_.seed(base.next() + uint64_t(k) * 0xd1b54a32d192ed03ULL);
  drawn_ = 0;
  bound_ = 1000 * uint64_t(batch) + 1000000;
}

bool BatchSampler::informed(const float* q) const {
  return su_.metric.dist(su_.start, q) + su_.metric.dist(q, su_.goal) < c_best_;
}

bool BatchSampler::informed_nonempty() const { return su_.metric.dist(su_.start, su_.goal) < c_best_; }

float BatchSampler::coordinate(int d) {
  const double u = static_cast<double>(gen_.next() >> 11) * 0x1.0p-53;
  float f = static_cast<float>(su_.lo[d] + (su_.hi[d] - su_.lo[d]) * u);
  if (static_cast<double>(f) >= su_.hi[d]) f = std::nextafter(static_cast<float>(su_.hi[d]), -INFINITY);
  return f;
}

BatchSampler::Status BatchSampler::prune(uint32_t nodes, uint32_t& kept, sc_time& t, accel::Waiter* waiter) {
  ++prunes_;
  const sc_time t_begin = t;
  sc_time synced = sc_core::SC_ZERO_TIME;
  const int D = su_.dims;
  const uint32_t rec = uint32_t(D) * 4;
  const uint32_t per = std::max<uint32_t>(1, cfg_.burst_bytes / rec);
  sc_time t_issue = t, t_proc = t, t_last = t;
  const sc_core::sc_process_handle h = sc_core::sc_get_current_process_handle();
  const bool can_sync = cfg_.sync_quantum > sc_core::SC_ZERO_TIME && h.valid() &&
                        (h.proc_kind() == sc_core::SC_THREAD_PROC_ || h.proc_kind() == sc_core::SC_CTHREAD_PROC_);
  const auto sync = [&] {
    if (!can_sync || t_issue < cfg_.sync_quantum) return;
    const sc_time d = std::min({t_issue, t_proc, t_last});
    if (waiter) waiter->wait(d);
    else sc_core::wait(d);
    synced += d;
    t_issue -= d;
    t_proc -= d;
    t_last -= d;
  };
  keep_.assign(nodes, 0);
  bool failed = false;
  uint32_t w = 0;
  // Pass 1: test every sample, compact the kept ones (records and old ids) to slots [0, w).
  for (uint32_t lo = 0; lo < nodes && !failed; lo += per) {
    const uint32_t cnt = std::min(per, nodes - lo);
    rec_.resize(size_t(cnt) * D);
    ids_.resize(cnt);
    sc_time tr = t_issue, ti = t_issue;
    failed = !ok(point_port.read(uint64_t(lo) * rec, rec_.data(), cnt * rec, tr)) ||
             !ok(index_port.read(uint64_t(lo) * 4, ids_.data(), cnt * 4, ti));
    t_issue += cycles(cfg_.issue_interval);
    t_proc = std::max({t_proc, tr, ti}) + cycles(cnt) + (lo == 0 ? cycles(cfg_.test_cycles) : sc_core::SC_ZERO_TIME);
    uint32_t k = 0;
    for (uint32_t e = 0; e < cnt; ++e) {
      const uint32_t id = ids_[e];
      if (id == 0 || id + 1 >= nodes || !informed(rec_.data() + size_t(e) * D)) continue;
      keep_[id] = 1;
      if (k != e) {
        std::copy_n(rec_.data() + size_t(e) * D, D, rec_.data() + size_t(k) * D);
        ids_[k] = id;
      }
      ++k;
    }
    scanned_ += cnt;
    if (k > 0 && !(w == lo && k == cnt)) {
      sc_time tw = t_proc, tx = t_proc;
      failed = failed || !ok(point_port.write(uint64_t(w) * rec, rec_.data(), k * rec, tw)) ||
               !ok(index_port.write(uint64_t(w) * 4, ids_.data(), k * 4, tx));
      t_last = std::max({t_last, tw, tx});
    }
    w += k;
    sync();
  }
  kept = w;
  kept_ += w;
  // The prefix count over the keep bitmap: new id = 1 + kept samples of lower old id.
  new_id_.assign(nodes, 0);
  uint32_t rank = 0;
  for (uint32_t id = 0; id < nodes; ++id)
    if (keep_[id]) new_id_[id] = ++rank;
  t_proc = std::max(t_proc, t_last) + cycles(uint64_t((nodes + 31) / 32) * cfg_.rank_cycles);
  t_issue = std::max(t_issue, t_proc);
  // Pass 2: the kept slots' index entries, old id to new.
  const uint32_t per_id = std::max<uint32_t>(1, cfg_.burst_bytes / 4);
  for (uint32_t lo = 0; lo < kept && !failed; lo += per_id) {
    const uint32_t cnt = std::min(per_id, kept - lo);
    ids_.resize(cnt);
    sc_time ti = t_issue;
    failed = !ok(index_port.read(uint64_t(lo) * 4, ids_.data(), cnt * 4, ti));
    t_issue += cycles(cfg_.issue_interval);
    t_proc = std::max(t_proc, ti) + cycles(cnt);
    for (uint32_t& id : ids_) id = id < nodes ? new_id_[id] : 0;
    sc_time tw = t_proc;
    failed = failed || !ok(index_port.write(uint64_t(lo) * 4, ids_.data(), cnt * 4, tw));
    t_last = std::max(t_last, tw);
    sync();
  }
  t = std::max({t_issue, t_proc, t_last});
  const uint64_t p = cfg_.clock.period.value();
  prune_cycles_ += ((t + synced - t_begin).value() + p - 1) / p;
  if (failed) {
    SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": pruning got an error response from Point Memory or the "
                                                       "index memory").c_str());
    return Status::MemoryError;
  }
  return Status::Ok;
}

bool BatchSampler::draw(uint32_t want, uint32_t max_draws, std::vector<SampleCandidate>& out, sc_time& t) {
  out.clear();
  const sc_time t0 = t;
  uint32_t made = 0;
  SampleCandidate c;
  while (out.size() < want && made < max_draws && drawn_ < bound_) {
    for (int d = 0; d < su_.dims; ++d) c.q[d] = coordinate(d);
    ++made;
    ++drawn_;
    t += cycles(uint64_t(cfg_.coord_cycles) * uint64_t(su_.dims));
    if (!informed(c.q)) continue;
    c.at = t + cycles(cfg_.test_cycles);
    out.push_back(c);
  }
  draws_ += made;
  informed_ += out.size();
  if (!out.empty()) t = std::max(t, out.back().at);
  const uint64_t p = cfg_.clock.period.value();
  draw_cycles_ += ((t - t0).value() + p - 1) / p;
  if (drawn_ >= bound_) {
    ++bound_hits_;
    return false;
  }
  return true;
}

BatchSampler::Status BatchSampler::append(const float* q, uint32_t slot, uint32_t id, sc_time& t) {
  const uint32_t rec = uint32_t(su_.dims) * 4;
  sc_time tw = t, ti = t;
  const bool good =
      ok(point_port.write(uint64_t(slot) * rec, q, rec, tw)) && ok(index_port.write(uint64_t(slot) * 4, &id, 4, ti));
  t = std::max(tw, ti);
  ++appended_;
  return good ? Status::Ok : Status::MemoryError;
}

BatchSampler::Status BatchSampler::close(uint32_t n, sc_time& t) {
  const uint32_t rec = uint32_t(su_.dims) * 4;
  float pts[2 * kMaxDims];
  std::copy_n(su_.start, su_.dims, pts);
  std::copy_n(su_.goal, su_.dims, pts + su_.dims);
  const uint32_t ids[2] = {0, n + 1};
  sc_time tw = t, ti = t;
  const bool good =
      ok(point_port.write(uint64_t(n) * rec, pts, 2 * rec, tw)) && ok(index_port.write(uint64_t(n) * 4, ids, 8, ti));
  t = std::max(tw, ti);
  return good ? Status::Ok : Status::MemoryError;
}

void BatchSampler::add_counters(CounterList& list, const std::string& prefix) const {
  const std::string p = prefix + ".";
  list.add(p + "prunes", prunes_);
  list.add(p + "scanned", scanned_);
  list.add(p + "kept", kept_);
  list.add(p + "draws", draws_);
  list.add(p + "informed", informed_);
  list.add(p + "appended", appended_);
  list.add(p + "bound_hits", bound_hits_);
  list.add(p + "prune_cycles", prune_cycles_);
  list.add(p + "draw_cycles", draw_cycles_);
}

void BatchSampler::reset_counters() {
  prunes_ = scanned_ = kept_ = draws_ = informed_ = appended_ = bound_hits_ = prune_cycles_ = draw_cycles_ = 0;
}

void BatchSampler::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".burst_bytes", std::to_string(d.burst_bytes), "bytes", "batch sampler: prune stream burst",
            ParamSet::Range::integer(4, kMaxRowBytes));
  p.declare(n + ".issue_interval", std::to_string(d.issue_interval), "cycles",
            "batch sampler: cycles between two prune bursts", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".test_cycles", std::to_string(d.test_cycles), "cycles",
            "batch sampler: informed-set test latency (two distances, add, compare; one point per cycle)");
  p.declare(n + ".coord_cycles", std::to_string(d.coord_cycles), "cycles",
            "batch sampler: generator cycles per coordinate drawn", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".rank_cycles", std::to_string(d.rank_cycles), "cycles",
            "batch sampler: prefix count per 32-id word of the keep bitmap");
}

BatchSampler::Config BatchSampler::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.burst_bytes = p.get_unsigned(n + ".burst_bytes", 4);
  if (c.burst_bytes % 4 != 0)
    throw InputError(n + ".burst_bytes=" + p.get(n + ".burst_bytes"), "must be a multiple of 4");
  c.issue_interval = p.get_unsigned(n + ".issue_interval");
  c.test_cycles = p.get_unsigned(n + ".test_cycles", 0);
  c.coord_cycles = p.get_unsigned(n + ".coord_cycles");
  c.rank_cycles = p.get_unsigned(n + ".rank_cycles", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::kdtree
