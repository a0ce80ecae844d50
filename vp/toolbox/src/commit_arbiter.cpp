#include "arborist/vp/toolbox/commit_arbiter.hpp"

#include <algorithm>
#include <stdexcept>

namespace arborist::vp::toolbox {

using sc_core::sc_time;

namespace {

const CommitArbiter::Config& checked(const char* name, const CommitArbiter::Config& c) {
  const std::string e = CommitArbiter::config_error(c);
  if (!e.empty()) throw std::invalid_argument(std::string(name) + ": " + e);
  return c;
}

}  // namespace

std::string CommitArbiter::config_error(const Config& c) {
  if (c.claims_per_cycle == 0) return "claims_per_cycle is 0";
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period is 0";
  return {};
}

bool CommitArbiter::beats(const Claim& a, const Claim& b) {
  if (a.cost != b.cost) return a.cost < b.cost;
  if (a.tree != b.tree) return a.tree < b.tree;
  if (a.parent_id != b.parent_id) return a.parent_id < b.parent_id;
  if (a.parent != b.parent) return a.parent < b.parent;
  return a.x < b.x;
}

CommitArbiter::CommitArbiter(sc_core::sc_module_name name, const Config& cfg)
    : sc_module(name), cfg_(checked(name, cfg)) {}

uint64_t CommitArbiter::resolve_cycles(size_t claims) const {
  if (claims == 0) return 0;
  return (claims + cfg_.claims_per_cycle - 1) / cfg_.claims_per_cycle + cfg_.compare_cycles;
}

void CommitArbiter::resolve(const std::vector<Claim>& claims, std::vector<Claim>& winners, sc_time& t) {
  ++rounds_;
  winners.clear();
  if (claims.empty()) return;
  const sc_time now = sc_core::sc_time_stamp();
  const sc_time start = cfg_.clock.edge(now + t);
  // The comparator table: a claim for a new x takes an entry; one for a claimed x replaces
  // the entry when it beats it.
  table_.clear();
  index_.clear();
  for (const Claim& c : claims) {
    const auto [it, fresh] = index_.try_emplace(c.x_id, table_.size());
    if (fresh) table_.push_back(c);
    else if (beats(c, table_[it->second])) table_[it->second] = c;
  }
  std::sort(table_.begin(), table_.end(), [](const Claim& a, const Claim& b) { return a.x_id < b.x_id; });
  winners.assign(table_.begin(), table_.end());
  claims_ += claims.size();
  winners_ += winners.size();
  conflicts_ += claims.size() - winners.size();
  const sc_time end = start + cfg_.clock.cycles(resolve_cycles(claims.size()));
  busy_cycles_ += cfg_.clock.cycle_of(end) - cfg_.clock.cycle_of(start);
  if (tl_) tl_->slice(track_, start, end, "resolve");
  t = end - now;
}

void CommitArbiter::add_counters(CounterList& list, const std::string& p) const {
  list.add(p + ".rounds", rounds_);
  list.add(p + ".claims", claims_);
  list.add(p + ".winners", winners_);
  list.add(p + ".conflicts", conflicts_);
  list.add(p + ".busy_cycles", busy_cycles_);
}

void CommitArbiter::reset_counters() {
  rounds_ = claims_ = winners_ = conflicts_ = busy_cycles_ = 0;
}

void CommitArbiter::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".claims_per_cycle", std::to_string(d.claims_per_cycle), "count",
            "Commit Arbiter: claims accepted per cycle");
  p.declare(n + ".compare_cycles", std::to_string(d.compare_cycles), "cycles", "Commit Arbiter: the min-compare stage");
}

CommitArbiter::Config CommitArbiter::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.claims_per_cycle = p.get_unsigned(n + ".claims_per_cycle");
  c.compare_cycles = p.get_unsigned(n + ".compare_cycles", 0);
  c.clock = clock;
  return c;
}

}  // namespace arborist::vp::toolbox
