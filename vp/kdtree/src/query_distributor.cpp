#include "arborist/vp/kdtree/query_distributor.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::kdtree {

using sc_core::sc_time;

namespace {
// Empty when `sets` can partition `ttus` TTUs.
std::string sets_problem(unsigned sets, unsigned ttus) {
  if (sets == 0) return "must be at least 1";
  if (sets > ttus || ttus % sets != 0)
    return std::to_string(sets) + " does not divide the " + std::to_string(ttus) + " Top-Tree Units";
  return "";
}
}  // namespace

QueryDistributor::QueryDistributor(sc_core::sc_module_name name, const Config& config, KdSearch& search)
    : sc_module(name), qf("qf", config.filter()), cfg_(config), search_(search) {
  if (cfg_.fifo_entries == 0)
    throw std::invalid_argument(std::string(this->name()) + ": fifo_entries must be at least 1");
  if (cfg_.clock.period == sc_core::SC_ZERO_TIME)
    throw std::invalid_argument(std::string(this->name()) + ": clock period must be positive");
  arb_time_ = cfg_.clock.cycles(cfg_.arbiter_cycles);
  if (!cfg_.enabled) return;
  const std::string err = sets_problem(cfg_.sets, search_.config().ttus);
  if (!err.empty()) throw std::invalid_argument(std::string(this->name()) + ": sets " + err);
  configure(cfg_.sets, true);
}

bool QueryDistributor::configure(unsigned sets, bool discard) {
  const unsigned n = sets ? sets : cfg_.sets;
  if (!sets_problem(n, search_.config().ttus).empty()) return false;
  if (n != search_.ttu_sets() && !search_.set_ttu_sets(n)) return false;  // the same partition keeps its units
  per_set_entries_ = filter_->entries() / n;
  Set s;
  s.popped.assign(cfg_.fifo_entries, sc_core::SC_ZERO_TIME);
  s.history.resize(per_set_entries_);
  sets_.assign(n, s);
  filter_->configure(n);
  discard_ = discard;
  issuer_free_ = sc_core::SC_ZERO_TIME;
  if (issued_.size() != n) {  // a query's iterations keep their counts
    issued_.assign(n, 0);
    hits_.assign(n, 0);
  }
  return true;
}

void QueryDistributor::clear_history() { filter_->clear(); }

void QueryDistributor::use_filter(QueryFilterIf& f) {
  filter_ = &f;
  if (!sets_.empty()) configure(sets(), discard_);
}

void QueryDistributor::record(Entry& e, const NearResponse& r, const sc_time& now) {
  e.list = r.list;
  e.at.resize(r.at.size());
  for (size_t j = 0; j < r.at.size(); ++j) e.at[j] = now + r.at[j];
  e.done = now + r.done;
}

void QueryDistributor::serve(const std::vector<NearRequest>& in, const std::vector<uint32_t>& order,
                             std::vector<NearResponse>& out) {
  out.resize(in.size());
  const sc_time now = sc_core::sc_time_stamp();
  const unsigned n = sets();
  const size_t fifo = cfg_.fifo_entries;
  for (uint32_t i : order) {
    const NearRequest& rq = in[i];
    NearResponse& r = out[i];
    ++queries_;
    const accel::Slot key = rq.exclude;
    const unsigned k = key % n;
    Set& s = sets_[k];
    // The issuer, in order: the query enters its set's FIFO once the query fifo places ahead
    // of it has left; until then the issuer (and every query behind it) waits.
    const sc_time it = std::max(now + rq.issue, issuer_free_);
    const size_t place = size_t(s.entered % fifo);
    const sc_time enter = s.entered >= fifo ? std::max(it, s.popped[place]) : it;
    stall_ += enter - it;
    issuer_free_ = enter;
    // The arbiter selects the FIFO's head: one per arbiter_cycles, and not before the local
    // issuer can take the query when its lookup ends.
    const sc_time sel = std::max({enter, s.arb_free, s.issuer_free});
    s.popped[place] = sel;
    ++s.entered;
    s.arb_free = sel + arb_time_;
    const bool filter = discard_ && key != accel::kNoSlot;  // a query with no node has no key
    QueryFilterIf::Lookup f;
    if (filter) f = filter_->lookup(k, key, sel);
    const sc_time checked = filter ? sel + cfg_.clock.cycles(f.cycles) : sel;
    if (f.hit && f.entry >= s.history.size()) {
      SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": the Query Filter names entry " + std::to_string(f.entry) +
                                 " of set " + std::to_string(k) + ", which holds " + std::to_string(s.history.size()))
                                    .c_str());
      f.hit = false;
    }
    if (f.hit) {
      const Entry& h = s.history[f.entry];
      ++hits_[k];
      ++discarded_;
      r.list = h.list;
      r.at.resize(h.at.size());
      for (size_t j = 0; j < h.at.size(); ++j) r.at[j] = std::max(h.at[j], checked) - now;
      r.done = std::max(h.done, checked) - now;
      r.ok = true;
      continue;
    }
    const sc_time dispatch = std::max(checked, search_.ttu_free(k));
    s.issuer_free = dispatch - (checked - sel);  // the next lookup ends no earlier than this dispatch
    ++issued_[k];
    r.list.clear();
    r.done = dispatch - now;
    r.ok = search_.radius_search(rq.q, rq.exclude, r.list, r.done, &r.at, k);
    if (filter && r.ok && !s.history.empty())  // a lossy list is not kept
      record(s.history[filter_->record(k, key, dispatch)], r, now);
  }
}

void QueryDistributor::add_counters(CounterList& list, const std::string& prefix, uint64_t cycles) const {
  list.add(prefix + ".queries", queries_);
  list.add(prefix + ".discarded", discarded_);
  list.add(prefix + ".fifo_stall_cycles", to_cycles(stall_));
  list.add(prefix + ".sets", sets_.size());
  filter_->add_counters(list, prefix + ".qf");
  const uint64_t per_set = sets_.empty() ? 0 : search_.config().ttus / sets_.size();
  for (size_t k = 0; k < issued_.size(); ++k) {
    const std::string p = prefix + ".set" + std::to_string(k);
    const uint64_t busy = k < search_.ttu_sets() ? to_cycles(search_.ttu_busy(unsigned(k))) : 0;
    list.add(p + ".issued", issued_[k]);
    list.add(p + ".history_hits", hits_[k]);
    list.add(p + ".ttu_busy_cycles", busy);
    // Busy cycles per million of the set's TTU cycles over the query (CYCLES x M).
    if (cycles) list.add(p + ".ttu_utilisation_ppm", per_set ? busy * 1000000 / (cycles * per_set) : 0);
  }
}

void QueryDistributor::reset_counters() {
  queries_ = discarded_ = 0;
  stall_ = sc_core::SC_ZERO_TIME;
  std::fill(issued_.begin(), issued_.end(), 0);
  std::fill(hits_.begin(), hits_.end(), 0);
  filter_->reset_counters();
}

void QueryDistributor::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".enabled", d.enabled ? "true" : "false", "bool",
            "Hierarchical Query Distributor with Query Filter in front of the TTUs (false: one TTU pool)");
  p.declare(n + ".sets", std::to_string(d.sets), "count",
            "N: TTU sets (N x M = the TTUs; must divide them); HQD_CTRL.SETS 0 selects it");
  p.declare(n + ".history_entries", std::to_string(d.history_entries), "entries",
            "Query History entries in all (history_entries / N per set, FIFO replacement)");
  p.declare(n + ".fifo_entries", std::to_string(d.fifo_entries), "entries",
            "Query FIFO depth per set (full: the issuer stalls)", ParamSet::Range::integer(1, 65536));
  p.declare(n + ".arbiter_cycles", std::to_string(d.arbiter_cycles), "cycles",
            "cycles per query a set's arbiter takes (0: no limit)");
  p.declare(n + ".filter_cycles", std::to_string(d.filter_cycles), "cycles",
            "Query History lookup: selection -> discard or local issue");
}

QueryDistributor::Config QueryDistributor::read_params(const ParamSet& p, const std::string& n,
                                                       const accel::Clock& clock, unsigned ttus) {
  Config c;
  c.enabled = p.get_bool(n + ".enabled");
  c.sets = p.get_unsigned(n + ".sets");
  c.history_entries = p.get_unsigned(n + ".history_entries", 0);
  c.fifo_entries = p.get_unsigned(n + ".fifo_entries");
  c.arbiter_cycles = p.get_unsigned(n + ".arbiter_cycles", 0);
  c.filter_cycles = p.get_unsigned(n + ".filter_cycles", 0);
  c.clock = clock;
  if (c.enabled) {
    const std::string err = sets_problem(c.sets, ttus);
    if (!err.empty()) throw InputError(n + ".sets", err + " (accel.kd.search.top_tree_units)");
  }
  return c;
}

}  // namespace arborist::vp::kdtree
