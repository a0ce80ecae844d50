#include "arborist/vp/kdtree/kd_constructor.hpp"

#include <algorithm>
#include <cstring>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::kdtree {

using sc_core::sc_time;

const char* KdConstructor::status_name(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::BadDims: return "bad dimension";
    case Status::BadConfig: return "bad configuration";
    case Status::IndexMemoryTooSmall: return "index memory too small";
    case Status::TreeMemoryTooSmall: return "tree memory too small";
    case Status::MemoryError: return "memory error";
  }
  return "?";
}

KdConstructor::KdConstructor(sc_core::sc_module_name name, const Config& config)
    : sc_module(name), point_port("point_port"), index_port("index_port"), tree_port("tree_port"), cfg_(config) {}

KdConstructor::Status KdConstructor::build(uint32_t n, int dims, Result& result, sc_time& t, accel::Waiter* waiter,
                                           bool ids_loaded) {
  result = Result{};
  waiter_ = waiter;
  const auto fail = [&](Status s, const std::string& why) {
    result.status = s;
    ++errors_;
    SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": build of " + std::to_string(n) + " points in " +
                                 std::to_string(dims) + "D refused: " + why).c_str());
    return s;
  };
  if (dims < kMinDims || dims > kMaxDims) return fail(Status::BadDims, "D must be 1.." + std::to_string(kMaxDims));
  if (cfg_.bucket_size == 0 || cfg_.burst_bytes < 4 || cfg_.burst_bytes % 4 != 0 || cfg_.issue_interval == 0 ||
      cfg_.max_outstanding == 0 || cfg_.max_outstanding > kMaxOutstanding)
    return fail(Status::BadConfig, "bucket_size >= 1, burst_bytes a multiple of 4, issue_interval >= 1 and max_outstanding 1.." +
                                       std::to_string(kMaxOutstanding) + " needed");
  if (uint64_t(n) * 4 > index_capacity_)
    return fail(Status::IndexMemoryTooSmall, std::to_string(uint64_t(n) * 4) + " bytes of ids, index memory has " +
                                                 std::to_string(index_capacity_));
  const uint64_t need = tree_bytes(n, cfg_.bucket_size, dims);
  if (need > tree_capacity_)
    return fail(Status::TreeMemoryTooSmall,
                std::to_string(need) + " bytes of tree, tree memory has " + std::to_string(tree_capacity_));

  ++builds_;
  D_ = dims;
  n_ = n;
  next_node_ = 0;
  failed_ = false;
  res_ = &result;
  const sc_time t_begin = t, begin_at = sc_core::sc_time_stamp() + t;
  synced_ = sc_core::SC_ZERO_TIME;
  {
    const sc_core::sc_process_handle h = sc_core::sc_get_current_process_handle();
    can_sync_ = cfg_.sync_quantum > sc_core::SC_ZERO_TIME && h.valid() &&
                (h.proc_kind() == sc_core::SC_THREAD_PROC_ || h.proc_kind() == sc_core::SC_CTHREAD_PROC_);
  }
  t_ = t_last_ = t;

  // Pass 0: the index memory gets id i at slot i (a rebuild finds the ids written).
  r_.id.resize(n);
  for (uint32_t i = 0; i < n; ++i) r_.id[i] = i;
  sc_time first, done;
  if (!ids_loaded && n > 0) {
    uint8_t* ids = reinterpret_cast<uint8_t*>(r_.id.data());
    if (!stream(index_port, true, 0, uint64_t(n) * 4, ids, nullptr, t_, first, done))
      failed_ = true;
    else
      t_ = done;
  }

  if (!failed_) {
    if (n > 0) {
      build_node(0, n, 0);
    } else {  // an empty tree: one empty bucket at node 0
      std::vector<uint8_t> rec(node_stride(D_), 0);
      NodeHead h{kNoNode, kNoNode, 0, 0.0f, 0, 0};
      std::memcpy(rec.data(), &h, sizeof h);
      sc_time tw = t_;
      if (tree_port.write(node_address(0, D_), rec.data(), uint32_t(rec.size()), tw) != tlm::TLM_OK_RESPONSE)
        failed_ = true;
      t_last_ = std::max(t_last_, tw);
      next_node_ = 1;
    }
  }
  if (!failed_) {
    TreeHeader hd{kTreeMagic, n, uint32_t(D_), cfg_.bucket_size, n > 0 ? next_node_ : 0, node_stride(D_),
                  result.start_slot, result.goal_slot};
    uint8_t buf[kNodeBase] = {};
    std::memcpy(buf, &hd, sizeof hd);
    if (tree_port.write(0, buf, sizeof buf, t_) != tlm::TLM_OK_RESPONSE) failed_ = true;
  }
  t = std::max(t_, t_last_);
  result.nodes = n > 0 ? next_node_ : 0;
  const uint64_t p = cfg_.clock.period.value();
  result.cycles = ((t + synced_ - t_begin).value() + p - 1) / p;
  if (tl_) tl_->slice(track_, begin_at, sc_core::sc_time_stamp() + t, "build");
  cycles_ += result.cycles;
  res_ = nullptr;
  waiter_ = nullptr;
  if (failed_) {
    result.status = Status::MemoryError;
    ++errors_;
    SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": build of " + std::to_string(n) +
                                 " points failed: a memory answered an error (Point Memory, index or tree memory "
                                 "too small or unmapped?)").c_str());
    return Status::MemoryError;
  }
  return Status::Ok;
}

uint32_t KdConstructor::build_node(uint32_t begin, uint32_t end, int depth) {
  const uint32_t idx = next_node_++;
  NodeHead h{kNoNode, kNoNode, 0, 0.0f, begin, end};
  std::vector<float> box(2 * D_, 0.0f);
  if (failed_) return idx;
  maybe_sync();
  if (end - begin <= cfg_.bucket_size) {
    // The bucket's read pass: its box and the start and goal ids.
    sc_time first, done;
    if (!read_range(begin, end - begin, first, done)) {
      failed_ = true;
      return idx;
    }
    ++leaf_passes_;
    const uint32_t cnt = end - begin;
    for (int d = 0; d < D_; ++d) box[d] = box[D_ + d] = r_.rec[d];
    for (uint32_t e = 0; e < cnt; ++e) {
      for (int d = 0; d < D_; ++d) {
        const float v = r_.rec[size_t(e) * D_ + d];
        box[d] = std::min(box[d], v);
        box[D_ + d] = std::max(box[D_ + d], v);
      }
      if (r_.id[e] == 0) res_->start_slot = begin + e;
      if (r_.id[e] == n_ - 1) res_->goal_slot = begin + e;
    }
    t_ = std::max(done, first + cycles(cnt));
  } else {
    const int dim = depth % D_;
    const uint32_t k = begin + (end - begin) / 2;
    uint32_t lo = begin, hi = end - 1;
    float kth = 0.0f;
    bool first_pass = true;
    while (lo < hi) {
      uint32_t i = 0, j = 0;
      if (!partition_pass(lo, hi, k, dim, first_pass, i, j, kth)) {
        failed_ = true;
        return idx;
      }
      if (first_pass) box = box_;
      first_pass = false;
      maybe_sync();
      if (k <= j) hi = j;
      else if (k >= i) lo = i;
      else break;
    }
    h.dim = uint32_t(dim);
    h.split = kth;
    h.left = build_node(begin, k, depth + 1);
    h.right = build_node(k, end, depth + 1);
    if (failed_) return idx;
  }
  // The node record, posted: the engine goes on while it is written.
  std::vector<uint8_t> rec(node_stride(D_), 0);
  std::memcpy(rec.data(), &h, sizeof h);
  std::memcpy(rec.data() + sizeof h, box.data(), box.size() * sizeof(float));
  sc_time tw = t_;
  if (tree_port.write(node_address(idx, D_), rec.data(), uint32_t(rec.size()), tw) != tlm::TLM_OK_RESPONSE)
    failed_ = true;
  t_last_ = std::max(t_last_, tw);
  t_ += cycles(cfg_.issue_interval);
  return idx;
}

void KdConstructor::maybe_sync() {
  if (!can_sync_ || t_ < cfg_.sync_quantum) return;
  const sc_time d = t_;
  if (waiter_)
    waiter_->wait(d);
  else
    sc_core::wait(d);
  synced_ += d;
  t_ = sc_core::SC_ZERO_TIME;
  t_last_ = t_last_ > d ? t_last_ - d : sc_core::SC_ZERO_TIME;
}

bool KdConstructor::stream(accel::MemPort& port, bool write, uint64_t addr, uint64_t bytes, uint8_t* data,
                           const std::vector<uint8_t>* dirty, const sc_time& t0, sc_time& first, sc_time& done) {
  const uint64_t B = cfg_.burst_bytes;
  const uint64_t c0 = addr / B, c1 = (addr + bytes - 1) / B;
  bool have_first = false;
  first = done = t0;
  uint64_t issued = 0;
  // Completion times of the bursts in flight: with max_outstanding of them out, the next one
  // issues when the oldest has completed (back-pressure, not a queue at the memory).
  const unsigned M = cfg_.max_outstanding;
  sc_time in_flight[kMaxOutstanding];
  const sc_time ii = cycles(cfg_.issue_interval);
  sc_time next_issue = t0;
  for (uint64_t c = c0; c <= c1; ++c) {
    if (dirty && !(*dirty)[c - c0]) continue;
    const uint64_t s = std::max(addr, c * B), e = std::min(addr + bytes, (c + 1) * B);
    sc_time tt = next_issue;
    if (issued >= M) tt = std::max(tt, in_flight[issued % M]);
    next_issue = tt + ii;
    sc_time& slot = in_flight[issued % M];
    ++issued;
    const auto st = write ? port.write(s, data + (s - addr), uint32_t(e - s), tt)
                          : port.read(s, data + (s - addr), uint32_t(e - s), tt);
    if (st != tlm::TLM_OK_RESPONSE) return false;
    slot = tt;
    if (!have_first || tt < first) first = tt;
    have_first = true;
    done = std::max(done, tt);
  }
  bursts_ += issued;
  return true;
}

bool KdConstructor::read_range(uint32_t lo, uint32_t count, sc_time& first, sc_time& done) {
  r_.lo = lo;
  r_.count = count;
  r_.rec.resize(size_t(count) * D_);
  r_.id.resize(count);
  const uint64_t B = cfg_.burst_bytes;
  const uint64_t ra = point_address(lo, D_), rb = uint64_t(count) * D_ * 4;
  const uint64_t ia = index_address(lo), ib = uint64_t(count) * 4;
  r_.dirty_rec.assign((ra + rb - 1) / B - ra / B + 1, 0);
  r_.dirty_id.assign((ia + ib - 1) / B - ia / B + 1, 0);
  sc_time f1, d1, f2, d2;
  if (!stream(point_port, false, ra, rb, reinterpret_cast<uint8_t*>(r_.rec.data()), nullptr, t_, f1, d1)) return false;
  if (!stream(index_port, false, ia, ib, reinterpret_cast<uint8_t*>(r_.id.data()), nullptr, t_, f2, d2)) return false;
  first = std::min(f1, f2);
  done = std::max(d1, d2);
  streamed_ += count;
  return true;
}

void KdConstructor::mark_dirty(uint32_t e) {
  const uint64_t B = cfg_.burst_bytes;
  const uint64_t ra0 = point_address(r_.lo, D_) / B;
  const uint64_t a = point_address(r_.lo + e, D_);
  for (uint64_t c = a / B; c <= (a + uint64_t(D_) * 4 - 1) / B; ++c) r_.dirty_rec[c - ra0] = 1;
  r_.dirty_id[index_address(r_.lo + e) / B - index_address(r_.lo) / B] = 1;
}

bool KdConstructor::write_back(sc_time& t) {
  sc_time f1, d1, f2, d2;
  const uint64_t ra = point_address(r_.lo, D_), rb = uint64_t(r_.count) * D_ * 4;
  const uint64_t ia = index_address(r_.lo), ib = uint64_t(r_.count) * 4;
  if (!stream(point_port, true, ra, rb, reinterpret_cast<uint8_t*>(r_.rec.data()), &r_.dirty_rec, t, f1, d1))
    return false;
  if (!stream(index_port, true, ia, ib, reinterpret_cast<uint8_t*>(r_.id.data()), &r_.dirty_id, t, f2, d2))
    return false;
  t = std::max(d1, d2);
  return true;
}

// One pass of the golden select_median over [lo, hi] (absolute slots), on the pass's copy.
bool KdConstructor::partition_pass(uint32_t lo, uint32_t hi, uint32_t k, int dim, bool with_box, uint32_t& i_out,
                                   uint32_t& j_out, float& kth) {
  sc_time first, done;
  if (!read_range(lo, hi - lo + 1, first, done)) return false;
  const int D = D_;
  float* rec = r_.rec.data();
  uint32_t* id = r_.id.data();
  if (with_box) {
    box_.assign(2 * D, 0.0f);
    for (int d = 0; d < D; ++d) box_[d] = box_[D + d] = rec[d];
    for (uint32_t e = 0; e < r_.count; ++e)
      for (int d = 0; d < D; ++d) {
        const float v = rec[size_t(e) * D + d];
        box_[d] = std::min(box_[d], v);
        box_[D + d] = std::max(box_[D + d], v);
      }
  }
  uint64_t compares = 0;
  const auto key = [&](uint32_t a) { return rec[size_t(a - lo) * D + dim]; };
  const auto less = [&](uint32_t a, uint32_t b) {
    ++compares;
    return key_less(id[a - lo], key(a), id[b - lo], key(b));
  };
  const auto swap = [&](uint32_t a, uint32_t b) {
    if (a == b) return;  // no data moves (the golden's std::swap of an element with itself)
    ++swaps_;
    float* pa = rec + size_t(a - lo) * D;
    float* pb = rec + size_t(b - lo) * D;
    for (int d = 0; d < D; ++d) std::swap(pa[d], pb[d]);
    std::swap(id[a - lo], id[b - lo]);
    mark_dirty(a - lo);
    mark_dirty(b - lo);
  };
  const uint32_t mid = lo + (hi - lo) / 2;
  if (less(mid, lo)) swap(mid, lo);
  if (less(hi, lo)) swap(hi, lo);
  if (less(hi, mid)) swap(hi, mid);
  const float pk = key(mid);
  const uint32_t pid = id[mid - lo];
  uint32_t i = lo, j = hi;
  while (i <= j) {
    while (i <= hi && (++compares, key_less(id[i - lo], key(i), pid, pk))) ++i;
    while (j >= lo && j <= hi && (++compares, key_less(pid, pk, id[j - lo], key(j)))) --j;
    if (i <= j) {
      swap(i, j);
      ++i;
      if (j == 0) break;
      --j;
    }
  }
  i_out = i;
  j_out = j;
  kth = key(k);
  ++passes_;
  compares_ += compares;
  t_ = std::max(done, first + cycles(cfg_.pivot_cycles + compares * cfg_.compare_ii));
  return write_back(t_);
}

void KdConstructor::add_counters(CounterList& list, const std::string& prefix) const {
  list.add(prefix + ".builds", builds_);
  list.add(prefix + ".passes", passes_);
  list.add(prefix + ".leaf_passes", leaf_passes_);
  list.add(prefix + ".compares", compares_);
  list.add(prefix + ".swaps", swaps_);
  list.add(prefix + ".elements_streamed", streamed_);
  list.add(prefix + ".bursts", bursts_);
  list.add(prefix + ".cycles", cycles_);
  list.add(prefix + ".errors", errors_);
}

void KdConstructor::reset_counters() {
  builds_ = passes_ = leaf_passes_ = compares_ = swaps_ = streamed_ = bursts_ = cycles_ = errors_ = 0;
}

void KdConstructor::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".burst_bytes", std::to_string(d.burst_bytes), "bytes", "constructor streaming burst",
            ParamSet::Range::integer(4, kMaxRowBytes));
  p.declare(n + ".compare_ii", std::to_string(d.compare_ii), "cycles", "constructor: cycles per key comparison", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".pivot_cycles", std::to_string(d.pivot_cycles), "cycles", "constructor: median-of-three per pass");
  p.declare(n + ".issue_interval", std::to_string(d.issue_interval), "cycles",
            "constructor: cycles between two bursts it issues", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".max_outstanding", std::to_string(d.max_outstanding), "count",
            "constructor: bursts in flight per stream", ParamSet::Range::integer(1, kMaxOutstanding));
}

KdConstructor::Config KdConstructor::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.burst_bytes = p.get_unsigned(n + ".burst_bytes", 4);
  if (c.burst_bytes % 4 != 0)
    throw InputError(n + ".burst_bytes=" + p.get(n + ".burst_bytes"), "must be a multiple of 4");
  c.issue_interval = p.get_unsigned(n + ".issue_interval");
  c.max_outstanding = p.get_unsigned(n + ".max_outstanding");
  if (c.max_outstanding > kMaxOutstanding)
    throw InputError(n + ".max_outstanding=" + p.get(n + ".max_outstanding"),
                     "out of range (1.." + std::to_string(kMaxOutstanding) + ")");
  c.compare_ii = p.get_unsigned(n + ".compare_ii");
  c.pivot_cycles = p.get_unsigned(n + ".pivot_cycles", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::kdtree
