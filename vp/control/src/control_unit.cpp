#include "arborist/vp/control/control_unit.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "arborist/vp/control/accel_reg_block.hpp"
#include "arborist/vp/control/query_decoder.hpp"
#include "arborist/vp/memory/multibank_sram.hpp"
#include "arborist/workloads/collision_semantics.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp {

namespace rm = regmap;
using accel::NeighbourEntry;
using accel::NodeSet;
using accel::NodeState;
using accel::Slot;
using pqr::ValidQuery;
using rm::ErrorCode;
using rm::Reg;
using sc_core::sc_time;
using toolbox::MapGeometry;

namespace {
constexpr const char* kMsg = "arborist/vp/control";
constexpr uint32_t E(ErrorCode c) { return static_cast<uint32_t>(c); }
uint32_t bits_of(float f) {
  uint32_t b;
  std::memcpy(&b, &f, 4);
  return b;
}
bool ok(tlm::tlm_response_status s) { return s == tlm::TLM_OK_RESPONSE; }
}  // namespace

ControlUnit::ControlUnit(sc_core::sc_module_name name, const Config& cfg, const Blocks& b)
    : sc_module(name),
      point_port("point_port"),
      state_port("state_port"),
      map_port("map_port"),
      pointw_port("pointw_port"),
      kd_index_port("kd_index_port"),
      kd_tree_port("kd_tree_port"),
      cfg_(cfg),
      b_(b),
      valid_fifo_(pqr::BoundedFifo::Config{cfg.valid_entries, cfg.clock}),
      list_entries_(std::max(1u, cfg.list_entries)) {
  const size_t units = std::max<size_t>(1, b_.trees.size());
  if (b_.robs.size() < units)
    throw std::invalid_argument(std::string(this->name()) + ": " + std::to_string(b_.robs.size()) +
                                " reorder buffers for " + std::to_string(units) + " Tree Units");
  robs_.assign(b_.robs.begin(), b_.robs.begin() + std::ptrdiff_t(units));
  rob_cap_ = robs_[0]->capacity();
  for (const lpe::ReorderBufferIf* r : robs_)
    if (r->capacity() != rob_cap_) throw std::invalid_argument(std::string(this->name()) + ": reorder buffers differ");
  lpe_c_.resize(robs_.size());
  spec_.resize(robs_.size() * rob_cap_);
  lpe_issue_free_.resize(robs_.size());
  SC_HAS_PROCESS(ControlUnit);
  SC_THREAD(thread);
}

void ControlUnit::command(Reg r, uint32_t bits, const sc_time& delay) {
  if (r != Reg::CTRL) return;
  const sc_time at = sc_core::sc_time_stamp() + delay;
  if (bits & rm::field::CTRL_ABORT::mask) {
    if (busy_) abort_ = true;
    if (host_wait_) {  // the host build's wait ends at once
      waiter_.resume_at(at);
      host_ev_.notify(delay);
    }
    return;  // START and ABORT together: ABORT wins
  }
  if (bits & rm::field::CTRL_START::mask) start(delay);
  if (bits & rm::field::CTRL_KD_READY::mask) kd_ready(delay);
}

void ControlUnit::kd_ready(const sc_time& delay) {
  AccelRegBlock& regs = *b_.regs;
  if (host_wait_ && !host_ready_) {
    host_ready_ = true;
    waiter_.resume_at(sc_core::sc_time_stamp() + delay);
    host_ev_.notify(delay);
    return;
  }
  // Not waiting for a host build: the command is refused with its code in CMD_ERROR. A running
  // query goes on and reports it in ERROR_CODE, as START_WHILE_BUSY; while idle ERROR_CODE
  // keeps the last query's code.
  refuse(ErrorCode::HOST_BUILD_UNEXPECTED);
  if (busy_) {
    ready_unexpected_ = true;
    regs.set_hw(Reg::ERROR_CODE, E(ErrorCode::HOST_BUILD_UNEXPECTED));
    regs.set_hw(Reg::ERROR_REG, rm::make<rm::field::ERROR_REG_OFFSET>(rm::offset_of(Reg::CTRL)) |
                                    rm::make<rm::field::ERROR_REG_VALID>(1));
  }
  SC_REPORT_WARNING(kMsg,
                    "CTRL.KD_READY written while no host build was waiting: ignored (CMD_ERROR "
                    "HOST_BUILD_UNEXPECTED)");
}

void ControlUnit::refuse(ErrorCode code) {
  AccelRegBlock& regs = *b_.regs;
  regs.set_hw(Reg::CMD_ERROR, E(code));
  regs.set_hw(Reg::IRQ_STATUS, regs.value(Reg::IRQ_STATUS) | rm::field::IRQ_STATUS_ERROR::mask);
}

void ControlUnit::start(const sc_time& delay) {
  AccelRegBlock& regs = *b_.regs;
  if (busy_) {
    start_while_busy_ = true;
    refuse(ErrorCode::START_WHILE_BUSY);
    regs.set_hw(Reg::ERROR_CODE, E(ErrorCode::START_WHILE_BUSY));
    SC_REPORT_WARNING(kMsg, "START written while a query is running: ignored (ERROR_CODE START_WHILE_BUSY)");
    return;
  }
  busy_ = true;
  abort_ = start_while_busy_ = false;
  host_wait_ = host_ready_ = ready_unexpected_ = false;
  // CYCLES counts from the START write's cycle (the thread wakes then, start_ev_ below).
  start_cycle_ = cfg_.clock.cycle_of(sc_core::sc_time_stamp() + delay);
  if (busy_fn_) busy_fn_(true);
  regs.set_hw(Reg::STATUS, rm::make<rm::field::STATUS_BUSY>(1) |
                               rm::make<rm::field::STATUS_STATE>(static_cast<uint32_t>(rm::State::LOAD)));
  for (Reg c : {Reg::ERROR_CODE,       Reg::ERROR_REG,         Reg::CMD_ERROR,
                Reg::PATH_POINTS,      Reg::PATH_COST,         Reg::RESULT_LENGTH,
                Reg::PATH_ITERATION,   Reg::CYCLES_LO,         Reg::CYCLES_HI,
                Reg::BUILD_CYCLES_LO,  Reg::BUILD_CYCLES_HI,   Reg::SEARCH_CYCLES_LO,
                Reg::SEARCH_CYCLES_HI, Reg::DMA_CYCLES_LO,     Reg::DMA_CYCLES_HI,
                Reg::EXPANSIONS,       Reg::NEIGHBOUR_QUERIES, Reg::NEIGHBOURS_RETURNED,
                Reg::COLLISION_CHECKS, Reg::BANK_CONFLICTS,    Reg::NEIGHBOUR_CACHE_SPILLS,
                Reg::ITERATIONS_DONE,  Reg::MAX_TREES_ACTIVE,  Reg::QUERIES_FILTERED})
    regs.set_hw(c, 0);
  waiter_.resume_at(sc_core::sc_time_stamp() + delay);
  start_ev_.notify(delay);
}

uint64_t ControlUnit::cycles_so_far() const {
  if (!busy_) return sum_.cycles;
  const uint64_t now = cfg_.clock.cycle_of(sc_core::sc_time_stamp());
  return now > start_cycle_ ? now - start_cycle_ : 0;
}

uint32_t ControlUnit::error(ErrorCode code, const std::string& what, int reg_offset) {
  std::string text = std::string(rm::to_string(code)) + ": " + what;
  sum_.message = text;
  error_reg_ =
      reg_offset >= 0
          ? (rm::make<rm::field::ERROR_REG_OFFSET>(uint32_t(reg_offset)) | rm::make<rm::field::ERROR_REG_VALID>(1))
          : 0;
  SC_REPORT_WARNING(kMsg, text.c_str());
  return E(code);
}

uint32_t ControlUnit::bus_error(const std::string& who) {
  return error(ErrorCode::BUS_ERROR, who + " got an error response");
}

// Samples the configuration registers and checks them (the query decoder); nothing has touched
// a memory yet.
DecoderLimits ControlUnit::decoder_limits() const {
  DecoderLimits lim;
  lim.ram_base = cfg_.ram_base;
  lim.ram_size = cfg_.ram_size;
  lim.point_mem_bytes = b_.points->capacity();
  lim.state_mem_bytes = cfg_.state_mem_bytes;
  lim.map_mem_bytes = cfg_.map_mem_bytes;
  lim.max_trees = cfg_.max_trees;
  lim.max_lookahead = lpe::ReorderBuffer::max_lookahead(cfg_.lpe);
  lim.lookahead_variants_mask =
      1u << static_cast<uint32_t>(rm::Variant::FMT) | 1u << static_cast<uint32_t>(rm::Variant::ARBORIST) |
      1u << static_cast<uint32_t>(rm::Variant::IAFMT) | 1u << static_cast<uint32_t>(rm::Variant::BFMT) |
      1u << static_cast<uint32_t>(rm::Variant::IABFMT) | 1u << static_cast<uint32_t>(rm::Variant::ARBORIST_EXACT);
  lim.max_hist_bins = cfg_.max_hist_bins;
  lim.variants_mask = cfg_.variants_mask;
  lim.kd_bucket_size = cfg_.kd_bucket_size;
  const kdtree::HqdCaps hqd = b_.kd->hqd_caps();
  lim.kd_ttus = hqd.ttus;
  lim.hqd_sets = hqd.sets;
  return lim;
}

uint32_t ControlUnit::sample_and_check() {
  const DecoderLimits lim = decoder_limits();
  const AccelRegBlock& regs = *b_.regs;
  DecodeResult d = decode_query([&regs](Reg r) { return regs.value(r); }, lim);
  q_ = d.ok() ? d.q : QueryConfig{};  // a refused configuration has no windows: no DMA at all
  if (d.ok()) return 0;
  return error(d.code, d.message, d.reg_offset);
}

void ControlUnit::sync_exact(sc_time& t) {
  wait_local(t);
  t = sc_core::SC_ZERO_TIME;
}

void ControlUnit::sync(sc_time& t) {
  // Only between wavefront steps: every access after this point is issued at or after now.
  if (t >= cfg_.sync_period) {
    ++syncs_;
    sync_exact(t);
  }
}

bool ControlUnit::read_point(Slot s, float* q, sc_time& t) {
  return ok(point_port.read(uint64_t(s) * q_.dims * 4, q, q_.dims * 4, t));
}

bool ControlUnit::near(Slot s, const float* q, std::vector<NeighbourEntry>& out, std::vector<sc_time>& at, bool keep,
                       sc_time& t) {
  out.clear();
  at.clear();
  if (b_.ncache->lookup(s, t)) {
    ++near_hits_;
    b_.ncache->read_list(s, out, at, t);
    if (!keep) {
      b_.ncache->release(s);
      ++lists_not_kept_;
    }
    return true;
  }
  ++neighbour_queries_;
  scratch_.clear();
  const sc_time start = t;
  if (!b_.kd->radius_search(q, s, scratch_, t, &scratch_at_)) return false;  // a lost neighbour would change the plan
  neighbours_returned_ += scratch_.size();
  stream_list(s, keep, scratch_, scratch_at_, start, t, out, at);
  return true;
}

void ControlUnit::merge_by_arrival(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& list_at,
                                   std::vector<NeighbourEntry>& out, std::vector<sc_time>& out_at) {
  // The Bucket Units' outputs merge in the order they leave them (the search order among equals).
  const size_t n = list.size();
  out.resize(n);
  out_at.resize(n);
  if (std::is_sorted(list_at.begin(), list_at.end())) {  // already in arrival order
    std::copy(list.begin(), list.end(), out.begin());
    std::copy(list_at.begin(), list_at.end(), out_at.begin());
    return;
  }
  order_.resize(n);
  for (uint32_t i = 0; i < n; ++i) order_[i] = {list_at[i], i};
  // A stable insertion sort while the lists are nearly in order (equal times never pass each
  // other), a stable sort of what is left beyond a budget of moves: the stable order either way.
  const auto earlier = [](const auto& a, const auto& b) { return a.first < b.first; };
  size_t budget = 8 * n, i = 1;
  for (; i < n && budget > 0; ++i) {
    const auto v = order_[i];
    size_t j = i;
    for (; j > 0 && v.first < order_[j - 1].first && budget > 0; --j, --budget) order_[j] = order_[j - 1];
    order_[j] = v;
  }
  if (i < n || budget == 0) std::stable_sort(order_.begin(), order_.end(), earlier);
  for (size_t k = 0; k < n; ++k) {
    out[k] = list[order_[k].second];
    out_at[k] = order_[k].first;
  }
}

void ControlUnit::stream_list(Slot s, bool keep, std::vector<NeighbourEntry>& list, std::vector<sc_time>& list_at,
                              const sc_time& start, sc_time& t, std::vector<NeighbourEntry>& out,
                              std::vector<sc_time>& at) {
  merge_by_arrival(list, list_at, sorted_, sorted_at_);
  // The end of the list is known when the search is (its Top-Tree Unit is done): t.
  sc_time tb = start;
  b_.bfifo->balance(sorted_, sorted_at_, t, out, list_at, tb);
  sc_time tw = start;
  const bool cache = b_.ncache->enabled();
  if (keep) {
    if (!b_.ncache->write_list(s, out, list_at, at, tw) && cache) ++spills_;
  } else {
    at = list_at;  // straight on to the Query Identifier
    if (cache) ++lists_not_kept_;
  }
  t = std::max({t, tb, tw});
}

ControlUnit::StepX& ControlUnit::add_x(const ValidQuery& v, const MinConnectIf::Eligibility& who) {
  if (nx_ == xs_.size()) xs_.emplace_back();
  StepX& x = xs_[nx_++];
  x.v = &v;
  x.who = who;
  x.t = v.at;
  x.ch = MinConnectIf::Choice{};
  x.checked = x.edge_free = false;
  return x;
}

void ControlUnit::sample_counters(const sc_time& at) {
  uint64_t open = 0;
  for (const TreeUnitIf* u : b_.trees) open += u->size();
  tl_->counter(track_, "expansions", at, expansions_);
  tl_->counter(track_, "valid queries", at, valid_queries_);
  tl_->counter(track_, "open nodes", at, open);
}

uint32_t ControlUnit::execute_step(bool reverse, bool improving_only, bool edges) {
  if (tl_) sample_counters(sc_core::sc_time_stamp() + (nx_ ? xs_[0].t : sc_core::SC_ZERO_TIME));
  // The valid-query buffer holds valid_entries x's: x_j enters it when it leaves the query
  // identifier and x_{j - valid_entries} has left (completed; in order), so the step runs in
  // windows of valid_entries x's, each entering as the previous window's x's leave.
  const size_t w = valid_fifo_.capacity();
  valid_fifo_.begin();
  for (size_t b = 0; b < nx_; b += w) {
    const size_t e = std::min(nx_, b + w);
    for (size_t i = b; i < e; ++i) xs_[i].t = valid_fifo_.push(xs_[i].t);
    if (const uint32_t code = execute_window(b, e, reverse, improving_only, edges)) return code;
    sc_time left = sc_core::SC_ZERO_TIME;
    for (size_t i = b; i < e; ++i) {
      left = std::max(left, xs_[i].t);  // in order: an x leaves no earlier than the one ahead
      valid_fifo_.pop(left);
    }
  }
  return 0;
}

void ControlUnit::min_connect_window(size_t b, size_t e) {
  const size_t cap = list_entries_;
  mc_req_.clear();
  mc_x_.clear();
  size_t nchunks = 0;
  for (size_t i = b; i < e; ++i) {
    StepX& x = xs_[i];
    if (x.near.size() <= cap) {
      mc_req_.push_back({&x.near, x.v->point.data(), x.who, x.t});
      mc_x_.push_back(uint32_t(i));
    } else {
      nchunks += (x.near.size() + cap - 1) / cap;
      list_chunks_ += (x.near.size() + cap - 1) / cap;
    }
  }
  b_.min_connect->find_batch(mc_req_, mc_resp_);
  for (size_t k = 0; k < mc_req_.size(); ++k) {
    xs_[mc_x_[k]].ch = mc_resp_[k].choice;
    xs_[mc_x_[k]].t = mc_resp_[k].done;
  }
  if (nchunks == 0) return;
  // Long lists: chunk after chunk, every long list's chunk k in one batch.
  if (chunks_.size() < e - b) chunks_.resize(e - b);
  std::vector<size_t> longs;
  for (size_t i = b; i < e; ++i)
    if (xs_[i].near.size() > cap) longs.push_back(i);
  std::vector<sc_time> freed(longs.size(), sc_core::SC_ZERO_TIME);
  std::vector<MinConnectIf::Choice> best(longs.size());
  for (size_t c = 0;; ++c) {
    mc_req_.clear();
    mc_x_.clear();
    for (size_t k = 0; k < longs.size(); ++k) {
      StepX& x = xs_[longs[k]];
      const size_t lo = c * cap;
      if (lo >= x.near.size()) continue;
      const size_t hi = std::min(x.near.size(), lo + cap);
      // The chunk is complete in the storage when its last entry is: an entry enters no earlier
      // than it arrives and than the previous chunk's scan frees the storage; the producer
      // waits from when the chunk's first entry was ready.
      if (lo > 0 && x.near_at[lo] < freed[k]) {
        ++list_stalled_;
        list_stall_cycles_ += cfg_.clock.cycles_between(x.near_at[lo], freed[k]);
      }
      const sc_time in = std::max(x.near_at[hi - 1], freed[k]);
      std::vector<accel::NeighbourEntry>& ch = chunks_[longs[k] - b];
      ch.assign(x.near.begin() + long(lo), x.near.begin() + long(hi));
      mc_req_.push_back({&ch, x.v->point.data(), x.who, in});
      mc_x_.push_back(uint32_t(k));
    }
    if (mc_req_.empty()) break;
    b_.min_connect->find_batch(mc_req_, mc_resp_);
    for (size_t r = 0; r < mc_req_.size(); ++r) {
      const size_t k = mc_x_[r];
      const MinConnectIf::Choice& a = mc_resp_[r].choice;
      MinConnectIf::Choice& m = best[k];
      // One scan's rule over the chunks: the lowest cost, ties to the lower id.
      if (a.parent != accel::kNoSlot &&
          (m.parent == accel::kNoSlot || a.cost < m.cost || (a.cost == m.cost && a.parent_id < m.parent_id))) {
        const bool okm = m.ok;
        m = a;
        m.ok = okm && a.ok;
      } else {
        m.ok = m.ok && a.ok;
      }
      freed[k] = mc_resp_[r].done;
    }
  }
  for (size_t k = 0; k < longs.size(); ++k) {
    xs_[longs[k]].ch = best[k];
    xs_[longs[k]].t = freed[k];
  }
}

uint32_t ControlUnit::execute_window(size_t b, size_t e, bool reverse, bool improving_only, bool edges) {
  // Near(x): the cache's lookups and hits in one batch, the misses' radius queries in one batch.
  cache_rd_req_.clear();
  for (size_t i = b; i < e; ++i) cache_rd_req_.push_back({xs_[i].v->slot, xs_[i].t});
  b_.ncache->lookup_read_batch(cache_rd_req_, cache_rd_resp_);
  near_req_.clear();
  misses_.clear();
  for (size_t i = b; i < e; ++i) {
    StepX& x = xs_[i];
    pqr::ListReadResponse& c = cache_rd_resp_[i - b];
    x.t = c.done;
    x.near.swap(c.list);  // a miss: empty
    x.near_at.swap(c.at);
    if (c.hit) {
      ++near_hits_;
      continue;
    }
    near_req_.push_back({x.v->point.data(), x.v->slot, x.t});
    misses_.push_back(uint32_t(i));
  }
  b_.kd->radius_search_batch(near_req_, near_resp_);
  // The lists up to the first failed search, each merged in arrival order, through the Balance
  // FIFO in one batch, then into the cache in one batch (stream_list's path, kept).
  size_t found = 0;
  while (found < misses_.size() && near_resp_[found].ok) ++found;
  balance_req_.clear();
  for (size_t k = 0; k < found; ++k) {
    kdtree::NearResponse& r = near_resp_[k];
    ++neighbour_queries_;
    neighbours_returned_ += r.list.size();
    merge_by_arrival(r.list, r.at, sorted_, sorted_at_);
    r.list.swap(sorted_);
    r.at.swap(sorted_at_);
    balance_req_.push_back({&r.list, &r.at, r.done, near_req_[k].issue});
  }
  b_.bfifo->balance_batch(balance_req_, balance_resp_);
  cache_wr_req_.clear();
  for (size_t k = 0; k < found; ++k)
    cache_wr_req_.push_back(
        {xs_[misses_[k]].v->slot, &balance_resp_[k].list, &balance_resp_[k].at, near_req_[k].issue});
  b_.ncache->write_list_batch(cache_wr_req_, cache_wr_resp_);
  const bool cache = b_.ncache->enabled();
  for (size_t k = 0; k < found; ++k) {
    StepX& x = xs_[misses_[k]];
    if (!cache_wr_resp_[k].cached && cache) ++spills_;
    x.near.swap(balance_resp_[k].list);
    x.near_at.swap(cache_wr_resp_[k].written);
    x.t = std::max({near_resp_[k].done, balance_resp_[k].done, cache_wr_resp_[k].done});
  }
  if (found < misses_.size()) return bus_error("the KD-tree search");  // a lost neighbour would change the plan
  // Min-connect for every x, from when its list is available.
  min_connect_window(b, e);
  for (size_t i = b; i < e; ++i)
    if (!xs_[i].ch.ok) return bus_error("the min-connect units");
  return edges ? check_edges(b, e, reverse, improving_only) : 0;
}

uint32_t ControlUnit::check_edges(size_t b, size_t e, bool reverse, bool improving_only) {
  // The collision checks of the chosen edges (y*'s point read from Point Memory first).
  cd_req_.clear();
  checks_.clear();
  for (size_t i = b; i < e; ++i) {
    StepX& x = xs_[i];
    if (x.ch.parent == accel::kNoSlot || (improving_only && !(x.ch.cost < x.v->state.g))) continue;
    if (!read_point(x.ch.parent, x.parent_point, x.t)) return bus_error("Point Memory");
    ++collision_checks_;
    const float* xp = x.v->point.data();
    cd_req_.push_back(reverse ? toolbox::EdgeRequest{xp, x.parent_point, x.t}
                              : toolbox::EdgeRequest{x.parent_point, xp, x.t});
    checks_.push_back(uint32_t(i));
  }
  b_.collision->edge_valid_batch(cd_req_, cd_resp_);
  for (size_t k = 0; k < checks_.size(); ++k) {
    if (cd_resp_[k].error) return bus_error("the collision detector");
    StepX& x = xs_[checks_[k]];
    x.checked = true;
    x.edge_free = cd_resp_[k].valid;
    x.t = cd_resp_[k].done;
  }
  return 0;
}

sc_time ControlUnit::step_end(const sc_time& from) const {
  sc_time end = from;
  for (size_t i = 0; i < nx_; ++i) end = std::max(end, xs_[i].t);
  return end;
}

uint32_t ControlUnit::load(sc_time& t) {
  const QueryConfig& q = q_;
  const uint32_t rec = q.dims * 4;
  b_.points->set_spill(q.point_spill_addr ? q.point_spill_addr : 0, q.point_spill_addr ? q.point_spill_bytes : 0);
  b_.points->set_dims(q.dims);
  // Start and goal come inline from the registers; the samples by DMA in between.
  if (!ok(pointw_port.write(0, q.start.data(), rec, t)) ||
      !b_.dma->copy_in(q.samples_addr, pointw_port, rec, uint64_t(q.num_samples) * rec, t) ||
      !ok(pointw_port.write(uint64_t(q.nodes() - 1) * rec, q.goal.data(), rec, t)))
    return error(ErrorCode::BUS_ERROR, "DMA of the samples into Point Memory got an error response");
  if (!b_.dma->copy_in(q.map_addr, map_port, 0, q.map_bytes, t))
    return error(ErrorCode::BUS_ERROR, "DMA of the map into map memory got an error response");
  return 0;
}

uint32_t ControlUnit::check_samples() {
  // The samples as loaded (slot i = id i before the build; slot 0 and N+1 are the start and
  // goal, checked by the collision units). The comparator sits on the load stream: no cycles.
  const uint32_t rec = q_.dims * 4;
  float p[rm::ARBORIST_MAX_DIMS];
  for (uint32_t i = 1; i <= q_.num_samples; ++i) {
    if (point_port.debug(tlm::TLM_READ_COMMAND, uint64_t(i) * rec, p, rec) != rec)
      return error(ErrorCode::BUS_ERROR, "reading the loaded samples back got an error response");
    if (!b_.collision->inside_space(p))
      return error(ErrorCode::BAD_SAMPLE,
                   "sample " + std::to_string(i - 1) + " (at SAMPLES_ADDR + " + std::to_string(uint64_t(i - 1) * rec) +
                       ") is outside the space or not a number",
                   static_cast<int>(rm::offset_of(Reg::SAMPLES_ADDR)));
  }
  return 0;
}

uint32_t ControlUnit::build(sc_time& t) {
  const QueryConfig& q = q_;
  const uint32_t n = q.nodes();
  // The collision units take the map geometry first: its space bounds the samples (the load
  // stream's comparator, BAD_SAMPLE) and the start/goal checks below.
  MapGeometry g;
  g.kind = static_cast<rm::MapKind>(q.map_kind);
  g.dims = int(q.dims);
  for (int d = 0; d < 3; ++d) {
    g.dim[d] = q.map_dim[d];
    g.origin[d] = q.map_origin[d];
  }
  g.res = q.map_res;
  g.link_length = q.arm_link_length;
  g.base_x = q.arm_base_x;
  g.base_y = q.arm_base_y;
  g.edge_mode = static_cast<rm::EdgeMode>(q.edge_mode);
  g.edge_res = q.edge_res;
  b_.collision->configure(g);
  if (const uint32_t e = check_samples()) return e;
  Space space;
  space.dims = int(q.dims);
  const bool arm = q.map_kind == static_cast<uint32_t>(rm::MapKind::ARM);
  for (uint32_t d = 0; d < q.dims; ++d) {
    // Only the period of a joint axis enters the datapath (2 pi rounded to float32).
    space.lo.push_back(0.0);
    space.hi.push_back(arm ? 2.0 * M_PI : 1.0);
    space.wrap.push_back(arm);
  }
  const Metric<float> metric(space);
  metric_ = metric;
  for (uint32_t d = 0; d < q.dims; ++d) {
    // The box the samples lie in, from the map registers (arm joints: [0, 2 pi)).
    space_lo_[d] = arm ? 0.0 : (g.kind == rm::MapKind::VOXEL3D ? double(q.map_origin[d]) : 0.0);
    space_extent_[d] =
        arm ? 2.0 * M_PI
            : (g.kind == rm::MapKind::VOXEL3D ? double(q.map_dim[d]) * double(q.map_res) : double(q.map_dim[d]));
  }
  if (const uint32_t e = build_kd(n, false, 0, t)) return e;
  if (const uint32_t e = prepare_search(n, q.radius, t)) return e;
  if (iterative()) {
    // The batch sampler's setup: the datapath's metric, start, goal, the space's box, SEED.
    kdtree::SamplerSetup su;
    su.dims = int(q.dims);
    su.metric = metric;
    const Space box = arm ? arm_space(int(q.dims))
                      : g.kind == rm::MapKind::VOXEL3D
                          ? voxel_space(g.origin, g.res, int(g.dim[0]), int(g.dim[1]), int(g.dim[2]))
                          : grid_space(int(g.dim[0]), int(g.dim[1]));
    for (uint32_t d = 0; d < q.dims; ++d) {
      su.start[d] = q.start[d];
      su.goal[d] = q.goal[d];
      su.lo[d] = box.lo[d];
      su.hi[d] = box.hi[d];
    }
    su.seed = q.seed;
    b_.sampler->configure(su);
  }
  if (!b_.collision->state_valid(q.start.data(), t))
    return error(ErrorCode::START_INVALID, "the start state is outside the space or in collision");
  if (!b_.collision->state_valid(q.goal.data(), t))
    return error(ErrorCode::GOAL_INVALID, "the goal state is outside the space or in collision");
  return 0;
}

uint32_t ControlUnit::prepare_search(uint32_t n, float radius, sc_time& t) {
  const QueryConfig& q = q_;
  nodes_ = n;
  // Every block reads the one state table at 0; BFMT* gives its backward tree (Tree Unit 1)
  // a second table after the first, initialised alongside it.
  for (TreeUnitIf* u : b_.trees) u->set_state_base(0);
  b_.qid->set_state_base(0);
  b_.min_connect->set_state_base(0);
  const bool two_tables = two_trees();
  if (two_tables) b_.trees[1]->set_state_base(uint64_t(n) * accel::kNodeStateBytes);
  sc_time t_second = t;
  if (b_.trees[0]->begin(n, q.heap_spill_addr, q.heap_spill_addr ? q.heap_spill_bytes : 0, t) !=
          TreeUnitIf::Status::Ok ||
      (two_tables && b_.trees[1]->begin(n, 0, 0, t_second) != TreeUnitIf::Status::Ok))
    return error(ErrorCode::BUS_ERROR, "initialising the node state table got an error response");
  t = std::max(t, t_second);
  b_.kd->configure(int(q.dims), metric_, radius);
  b_.kd->configure_hqd(q.hqd_sets, q.hqd_discard);  // HQD_CTRL, checked by the decoder
  b_.ncache->invalidate_all();
  b_.bfifo->set_dims(q.dims);
  b_.min_connect->begin();
  b_.min_connect->configure(int(q.dims), metric_);
  return 0;
}

bool ControlUnit::iterative() const {
  return q_.variant == static_cast<uint32_t>(rm::Variant::IAFMT) ||
         q_.variant == static_cast<uint32_t>(rm::Variant::IABFMT);
}

bool ControlUnit::two_trees() const {
  return q_.variant == static_cast<uint32_t>(rm::Variant::BFMT) ||
         q_.variant == static_cast<uint32_t>(rm::Variant::IABFMT);
}

uint32_t ControlUnit::search(sc_time& t) {
  if (q_.variant == static_cast<uint32_t>(rm::Variant::ARBORIST)) return search_arborist(t);
  if (q_.variant == static_cast<uint32_t>(rm::Variant::ARBORIST_EXACT)) return search_exact(t);
  if (two_trees()) return search_bfmt(t);
  return search_fmt(t);
}

uint32_t ControlUnit::writeback(sc_time& t) {
  PathRead p;
  if (const uint32_t e = read_path(p, t)) return e;
  return write_result(p, t);
}

uint32_t ControlUnit::read_path(PathRead& p, sc_time& t) {
  const QueryConfig& q = q_;
  std::vector<Slot>& slots = p.slots;
  NodeState st{};
  if (sum_.found) {
    // The parent chain from s in unit u's state table, appended to the path.
    const bool bfmt = two_trees();
    const size_t limit = size_t(nodes_) * (bfmt ? 2 : 1);
    const auto chain = [&](TreeUnitIf& u, Slot s) -> uint32_t {
      while (s != accel::kNoSlot) {
        if (u.read_state(s, st, t) != TreeUnitIf::Status::Ok)
          return error(ErrorCode::BUS_ERROR, "reading the path back got an error response");
        if (s == goal_slot_) p.cost = st.g;
        slots.push_back(s);
        p.ids.push_back(st.id);
        if (slots.size() > limit)
          return error(ErrorCode::BUS_ERROR, "the parent chain does not end (state table corrupt)");
        s = st.parent;
      }
      return 0;
    };
    // FMT*, Arborist: goal .. start in the one table. BFMT*: meet .. start in the forward table.
    if (const uint32_t e = chain(*b_.trees[0], bfmt ? meet_slot_ : goal_slot_)) return e;
    std::reverse(slots.begin(), slots.end());
    std::reverse(p.ids.begin(), p.ids.end());
    if (bfmt) {
      // Then meet .. goal: the meeting node's parents in the backward tree's table.
      if (b_.trees[1]->read_state(meet_slot_, st, t) != TreeUnitIf::Status::Ok)
        return error(ErrorCode::BUS_ERROR, "reading the path back got an error response");
      if (const uint32_t e = chain(*b_.trees[1], st.parent)) return e;
    }
  }
  const uint32_t points = static_cast<uint32_t>(slots.size());
  const uint64_t body = uint64_t(points) * 4 + uint64_t(points) * q.dims * 4;
  p.overflow = rm::ARBORIST_RESULT_HEADER_BYTES + body > q.result_bytes;
  // With one tree g(goal) is the path's cost. With several, an overridden node's descendants
  // keep the costs they were claimed at, and BFMT*'s path joins two trees, so the cost is the
  // sum of the path's edges (in order, in float32: the golden planners' path cost), from the
  // states read for the result.
  const bool sum_edges =
      q.variant != static_cast<uint32_t>(rm::Variant::FMT) && q.variant != static_cast<uint32_t>(rm::Variant::IAFMT);
  if (!p.overflow || sum_edges) {
    p.states.resize(size_t(points) * q.dims);
    for (uint32_t k = 0; k < points; ++k)
      if (!read_point(slots[k], p.states.data() + size_t(k) * q.dims, t))
        return error(ErrorCode::BUS_ERROR, "reading a path state got an error response");
  }
  if (sum_edges && points) {
    float cost = 0.0f;
    for (uint32_t k = 1; k < points; ++k)
      cost = cost + metric_.dist(p.states.data() + size_t(k - 1) * q.dims, p.states.data() + size_t(k) * q.dims);
    p.cost = cost;
  }
  return 0;
}

uint32_t ControlUnit::write_result(const PathRead& p, sc_time& t) {
  const QueryConfig& q = q_;
  sum_.path_ids = p.ids;
  sum_.path_cost = p.cost;
  const uint32_t points = static_cast<uint32_t>(p.slots.size());
  const uint64_t body = uint64_t(points) * 4 + uint64_t(points) * q.dims * 4;
  const bool overflow = p.overflow;
  uint32_t header[4] = {(sum_.found ? 1u : 0u) | (overflow ? 2u : 0u), points, bits_of(sum_.path_cost),
                        path_iteration_};
  std::vector<uint8_t> out(sizeof header);
  std::memcpy(out.data(), header, sizeof header);
  if (!overflow) {
    out.resize(rm::ARBORIST_RESULT_HEADER_BYTES + body);
    if (points) std::memcpy(out.data() + rm::ARBORIST_RESULT_HEADER_BYTES, p.ids.data(), points * 4);
    if (points)
      std::memcpy(out.data() + rm::ARBORIST_RESULT_HEADER_BYTES + points * 4, p.states.data(), p.states.size() * 4);
  }
  if (!b_.dma->write_out(q.result_addr, out.data(), out.size(), t))
    return error(ErrorCode::BUS_ERROR, "DMA of the result to RESULT_ADDR got an error response");
  result_length_ = static_cast<uint32_t>(out.size());
  if (overflow)
    return error(ErrorCode::RESULT_OVERFLOW,
                 "the path of " + std::to_string(points) + " states needs " +
                     std::to_string(rm::ARBORIST_RESULT_HEADER_BYTES + body) + " bytes, RESULT_BYTES is " +
                     std::to_string(q.result_bytes),
                 static_cast<int>(rm::offset_of(Reg::RESULT_BYTES)));
  return 0;
}

// The trees dump at TREE_ADDR: every state entry read back in bursts, and per node id its
// parent's id and its tree (what `arborist-vp run --svg` draws).
uint32_t ControlUnit::write_trees(sc_time& t) {
  const uint32_t n = q_.nodes();
  constexpr uint32_t kBurst = 4;  // state entries per read (64 bytes)
  std::vector<NodeState> st(n);
  for (uint32_t s = 0; s < n; s += kBurst) {
    const uint32_t k = std::min(kBurst, n - s);
    if (!ok(state_port.read(uint64_t(s) * accel::kNodeStateBytes, st.data() + s, k * accel::kNodeStateBytes, t)))
      return error(ErrorCode::BUS_ERROR, "reading the state table for the trees dump got an error response");
  }
  std::vector<uint32_t> out(2 * size_t(n), 0xFFFFFFFFu);
  for (uint32_t s = 0; s < n; ++s) {
    const NodeState& e = st[s];
    if (e.id >= n) return error(ErrorCode::BUS_ERROR, "the state table names a node id beyond NUM_SAMPLES + 1");
    if (e.set() == NodeSet::Unvisited) continue;
    out[2 * size_t(e.id)] = e.parent == accel::kNoSlot || e.parent >= n ? 0xFFFFFFFFu : st[e.parent].id;
    out[2 * size_t(e.id) + 1] = e.tree();
  }
  if (!b_.dma->write_out(q_.tree_addr, out.data(), out.size() * 4, t))
    return error(ErrorCode::BUS_ERROR, "DMA of the trees to TREE_ADDR got an error response");
  return 0;
}

void ControlUnit::collect_counters(CounterList& list) const {
  list.add("accel.control.expansions", expansions_);
  list.add("accel.control.neighbour_queries", neighbour_queries_);
  list.add("accel.control.neighbour_cache_hits", near_hits_);
  list.add("accel.control.neighbours_returned", neighbours_returned_);
  list.add("accel.control.valid_queries", valid_queries_);
  list.add("accel.control.collision_checks", collision_checks_);
  list.add("accel.control.neighbour_cache_spills", spills_);
  list.add("accel.control.lists_not_kept", lists_not_kept_);
  list.add("accel.control.list_chunks", list_chunks_);
  list.add("accel.control.list_stalled", list_stalled_);
  list.add("accel.control.list_stall_cycles", list_stall_cycles_);
  valid_fifo_.add_counters(list, "accel.pqr.valid_fifo");
  if (q_.lookahead > 0) collect_lpe_counters(list);
}

void ControlUnit::collect_lpe_counters(CounterList& list) const {
  lpe::ReorderBufferIf::Counters sum;
  lpe::ScheduleCounters use;
  for (size_t u = 0; u < robs_.size(); ++u) {
    const auto& c = robs_[u]->counters();
    sum.issued += c.issued;
    sum.committed += c.committed;
    sum.flushed += c.flushed;
    sum.peak_in_flight = std::max(sum.peak_in_flight, c.peak_in_flight);
    sum.wraps += c.wraps;
    const lpe::ScheduleCounters& s = lpe_c_[u];
    use.order_mismatches += s.order_mismatches;
    use.choice_mismatches += s.choice_mismatches;
    use.window_full += s.window_full;
    use.window_full_cycles += s.window_full_cycles;
    use.hits += s.hits;
    use.pin_stalls += s.pin_stalls;
  }
  lpe::ReorderBufferBase::add_counters(sum, use, list, "accel.lpe.rob");
  list.add("accel.lpe.lookahead", q_.lookahead);
  // Committed entries whose speculation held (no mismatch of either kind), per million committed.
  const uint64_t bad = use.order_mismatches + use.choice_mismatches;
  list.add("accel.lpe.success_ppm", sum.committed + use.order_mismatches
                                        ? (sum.committed - std::min(sum.committed, use.choice_mismatches)) * 1000000u /
                                              (sum.committed + use.order_mismatches)
                                        : 0);
  list.add("accel.lpe.mismatches", bad);
  list.add("accel.lpe.validated_x", lpe_validated_x_);
  list.add("accel.lpe.dropped_x", lpe_dropped_x_);
  list.add("accel.lpe.validation_refetches", lpe_validation_refetches_);
  list.add("accel.lpe.squashed_after_goal", lpe_goal_squashed_);
  if (q_.variant == static_cast<uint32_t>(rm::Variant::ARBORIST_EXACT)) {
    // The exact mode's parallelism: trees with work in flight at a commit, summed over the
    // commits (over accel.lpe.rob.committed: the average), and commits whose tree differs from
    // the one before.
    list.add("accel.lpe.exact.trees", q_.num_trees);
    list.add("accel.lpe.exact.in_flight_sum", lpe_exact_in_flight_sum_);
    list.add("accel.lpe.exact.tree_switches", lpe_exact_switches_);
  }
}

void ControlUnit::reset_counters() {
  expansions_ = neighbour_queries_ = neighbours_returned_ = collision_checks_ = spills_ = valid_queries_ = 0;
  near_hits_ = lists_not_kept_ = 0;
  point_checks_ = points_invalid_ = paths_improved_ = nodes_sum_ = 0;
  list_chunks_ = list_stalled_ = list_stall_cycles_ = 0;
  host_builds_ = host_wait_cycles_ = host_bytes_out_ = host_bytes_in_ = 0;
  valid_fifo_.reset_counters();
  for (lpe::ReorderBufferIf* r : robs_) r->reset_counters();
  std::fill(lpe_c_.begin(), lpe_c_.end(), lpe::ScheduleCounters{});
  lpe_validation_refetches_ = lpe_validated_x_ = lpe_dropped_x_ = lpe_goal_squashed_ = 0;
  lpe_exact_in_flight_sum_ = lpe_exact_switches_ = 0;
}

void ControlUnit::finish(uint32_t code, const sc_time& t) {
  wait_local(t);  // the end of the query is at the accelerator's local time
  AccelRegBlock& r = *b_.regs;
  // What the query leaves in registers appears now, at its end, not when it was computed.
  snapshot_ = std::move(pending_snapshot_);
  pending_snapshot_ = CounterList{};
  r.set_hw(Reg::RESULT_LENGTH, result_length_);
  sum_.error = code;
  sum_.done = code == 0;
  sum_.expansions = expansions_;
  const bool found = code == 0 && sum_.found;
  r.set_hw(Reg::STATUS, rm::make<rm::field::STATUS_DONE>(code == 0) | rm::make<rm::field::STATUS_ERROR>(code != 0) |
                            rm::make<rm::field::STATUS_FOUND>(found) |
                            rm::make<rm::field::STATUS_STATE>(
                                static_cast<uint32_t>(code == 0 ? rm::State::DONE : rm::State::ERROR)));
  // A refused command during a successful query stays visible: START_WHILE_BUSY, else
  // HOST_BUILD_UNEXPECTED (naming CTRL).
  const uint32_t notice = start_while_busy_   ? E(ErrorCode::START_WHILE_BUSY)
                          : ready_unexpected_ ? E(ErrorCode::HOST_BUILD_UNEXPECTED)
                                              : 0;
  const uint32_t ctrl_reg =
      rm::make<rm::field::ERROR_REG_OFFSET>(rm::offset_of(Reg::CTRL)) | rm::make<rm::field::ERROR_REG_VALID>(1);
  r.set_hw(Reg::ERROR_CODE, code != 0 ? code : notice);
  r.set_hw(Reg::ERROR_REG, code != 0 ? error_reg_ : !start_while_busy_ && ready_unexpected_ ? ctrl_reg : 0);
  r.set_hw(Reg::PATH_POINTS, found ? static_cast<uint32_t>(sum_.path_ids.size()) : 0);
  r.set_hw(Reg::PATH_COST, found ? bits_of(sum_.path_cost) : 0);
  const auto set64 = [&](Reg lo, Reg hi, uint64_t v) {
    r.set_hw(lo, static_cast<uint32_t>(v));
    r.set_hw(hi, static_cast<uint32_t>(v >> 32));
  };
  set64(Reg::CYCLES_LO, Reg::CYCLES_HI, sum_.cycles);
  set64(Reg::BUILD_CYCLES_LO, Reg::BUILD_CYCLES_HI, sum_.build_cycles);
  set64(Reg::SEARCH_CYCLES_LO, Reg::SEARCH_CYCLES_HI, sum_.search_cycles);
  set64(Reg::DMA_CYCLES_LO, Reg::DMA_CYCLES_HI, sum_.dma_cycles);
  r.set_hw(Reg::EXPANSIONS, static_cast<uint32_t>(expansions_));
  r.set_hw(Reg::NEIGHBOUR_QUERIES, static_cast<uint32_t>(neighbour_queries_));
  r.set_hw(Reg::NEIGHBOURS_RETURNED, static_cast<uint32_t>(neighbours_returned_));
  r.set_hw(Reg::COLLISION_CHECKS, static_cast<uint32_t>(collision_checks_));
  r.set_hw(Reg::BANK_CONFLICTS, b_.point_sram ? static_cast<uint32_t>(b_.point_sram->total().conflicts) : 0u);
  r.set_hw(Reg::NEIGHBOUR_CACHE_SPILLS, static_cast<uint32_t>(spills_));
  r.set_hw(Reg::QUERIES_FILTERED, static_cast<uint32_t>(b_.kd->queries_filtered()));
  sum_.iterations = iterations_;
  sum_.path_iteration = found ? path_iteration_ : 0;
  r.set_hw(Reg::ITERATIONS_DONE, iterations_);
  r.set_hw(Reg::PATH_ITERATION, sum_.path_iteration);
  const bool multi = q_.variant == static_cast<uint32_t>(rm::Variant::ARBORIST);
  const uint32_t fixed_trees = two_trees() ? 2 : 1;
  r.set_hw(Reg::MAX_TREES_ACTIVE, code != 0 ? 0
                                  : multi   ? static_cast<uint32_t>(b_.manager->counters().peak_active)
                                            : fixed_trees);
  r.set_hw(Reg::COUNTER_COUNT, static_cast<uint32_t>(snapshot_.entries().size()));
  r.set_hw(Reg::IRQ_STATUS, r.value(Reg::IRQ_STATUS) |
                                (code == 0 ? rm::field::IRQ_STATUS_DONE::mask : rm::field::IRQ_STATUS_ERROR::mask));
  busy_ = false;
  if (busy_fn_) busy_fn_(false);
  if (code != 0) SC_REPORT_INFO_VERB(kMsg, ("query failed: " + sum_.message).c_str(), sc_core::SC_MEDIUM);
}

void ControlUnit::thread() {
  for (;;) {
    wait(start_ev_);
    reset_counters();
    if (reset_counters_) reset_counters_();
    sum_ = Summary{};
    result_length_ = 0;
    iterations_ = path_iteration_ = 0;
    sc_time t = sc_core::SC_ZERO_TIME;
    const auto cycles_at = [&](const sc_time& local) { return cfg_.clock.cycle_of(sc_core::sc_time_stamp() + local); };
    const auto set_state = [&](rm::State s) {
      b_.regs->set_hw(Reg::STATUS,
                      rm::set<rm::field::STATUS_STATE>(b_.regs->value(Reg::STATUS), static_cast<uint32_t>(s)));
    };
    uint32_t code = sample_and_check();
    uint64_t c0 = cycles_at(t);
    // --timeline: a slice per phase, from its begin (`at`) to the control thread's time now.
    const auto now_at = [&] { return sc_core::sc_time_stamp() + t; };
    const auto phase_slice = [&](const sc_time& at, const char* what) {
      if (!tl_) return;
      tl_->slice(track_, at, now_at(), what);
      sample_counters(now_at());
    };
    sc_time at = now_at();
    if (!code) code = load(t);
    phase_slice(at, "LOAD");
    uint64_t c1 = cycles_at(t);
    sum_.dma_cycles += c1 - c0;
    // Phase boundaries are exact in kernel time: firmware that polls STATUS.STATE sees each
    // phase begin when it does, whatever the quanta.
    const auto phase = [&](rm::State s, uint32_t (ControlUnit::*run)(sc_time&)) {
      if (code) return;
      sync_exact(t);
      set_state(s);
      const sc_time begin = now_at();
      code = (this->*run)(t);
      phase_slice(begin, rm::to_string(s));
    };
    phase(rm::State::BUILD, &ControlUnit::build);
    uint64_t c2 = cycles_at(t);
    sum_.build_cycles = c2 - c1;
    phase(rm::State::SEARCH, &ControlUnit::search);
    uint64_t c3 = cycles_at(t);
    sum_.search_cycles = c3 - c2;
    phase(rm::State::WRITEBACK, &ControlUnit::writeback);
    sum_.dma_cycles += cycles_at(t) - c3;
    // IAFMT*/IABFMT*: the trees dump holds the first search's trees (their ids are the
    // samples'), written before the iterations renumber the nodes; then the iterations.
    if (!code && iterative()) {
      at = now_at();
      const uint64_t c4 = cycles_at(t);
      if (q_.tree_addr) code = write_trees(t);
      sum_.dma_cycles += cycles_at(t) - c4;
      if (!code) code = run_informed(t);
      phase_slice(at, "ITERATIONS");
    }
    // CYCLES covers START to the result in RAM; the snapshot's own DMA (below) comes after.
    sum_.cycles = cycles_at(t) - start_cycle_;
    sum_.expansions = expansions_;
    at = now_at();
    pending_snapshot_ = CounterList{};
    if (collect_) collect_(pending_snapshot_);
    if (code != E(ErrorCode::ABORTED) && q_.counters_addr && q_.counters_bytes) {
      std::vector<uint64_t> v;
      for (const auto& e : pending_snapshot_.entries()) v.push_back(e.second);
      const uint64_t bytes = std::min<uint64_t>(v.size() * 8, q_.counters_bytes / 8 * 8);
      if (!b_.dma->write_out(q_.counters_addr, v.data(), bytes, t) && !code)
        code = error(ErrorCode::BUS_ERROR, "DMA of the counters to COUNTERS_ADDR got an error response");
    }
    if (!code && q_.tree_addr && !iterative()) {
      const uint32_t e = write_trees(t);
      if (e && !code) code = e;
    }
    if (tl_) tl_->slice(track_, at, now_at(), "DUMP");
    finish(code, t);
  }
}

void ControlUnit::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".issue_cycles", std::to_string(d.issue_cycles), "cycles",
            "control unit: dispatch of one wavefront step");
  p.declare(n + ".commit_cycles", std::to_string(d.commit_cycles), "cycles",
            "control unit: per committed node (state write, heap hand-off)");
  p.declare(n + ".sync_ns", std::to_string(static_cast<uint64_t>(d.sync_period.to_seconds() * 1e9 + 0.5)), "ns",
            "control thread: synchronises with the kernel after this much run-ahead (ABORT is seen at the next one; "
            "0: every step)",
            ParamSet::Range::integer(0, 1u << 24));
  p.declare(n + ".radius_cycles", std::to_string(d.radius_cycles), "cycles",
            "IAFMT/IABFMT radius unit: r_k per iteration (binary64 log, divide, pow)");
}

ControlUnit::Config ControlUnit::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.clock = clock;
  c.issue_cycles = p.get_unsigned(n + ".issue_cycles", 0);
  c.commit_cycles = p.get_unsigned(n + ".commit_cycles", 0);
  c.sync_period = sc_core::sc_time(static_cast<double>(p.get_unsigned(n + ".sync_ns", 0)), sc_core::SC_NS);
  c.radius_cycles = p.get_unsigned(n + ".radius_cycles", 0);
  return c;
}

}  // namespace arborist::vp
