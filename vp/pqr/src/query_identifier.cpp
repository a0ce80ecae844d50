#include "arborist/vp/pqr/query_identifier.hpp"

#include <algorithm>
#include <stdexcept>

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/issue_order.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/workloads/error.hpp"

namespace arborist::vp::pqr {

using accel::NeighbourEntry;
using accel::NodeSet;
using accel::NodeState;
using sc_core::sc_time;

namespace {

const QueryIdentifier::Config& checked(const char* name, const QueryIdentifier::Config& c) {
  const std::string e = QueryIdentifier::config_error(c);
  if (!e.empty()) throw std::invalid_argument(std::string(name) + ": " + e);
  return c;
}

}  // namespace

std::string QueryIdentifier::config_error(const Config& c) {
  if (c.width == 0) return "width is 0";
  if (c.clock.period == sc_core::SC_ZERO_TIME) return "clock period is 0";
  if (c.list_entries > BoundedFifo::kMaxEntries) return "list_entries above " + std::to_string(BoundedFifo::kMaxEntries);
  return {};
}

QueryIdentifier::QueryIdentifier(sc_core::sc_module_name name) : QueryIdentifier(name, Config()) {}

QueryIdentifier::QueryIdentifier(sc_core::sc_module_name name, const Config& config)
    : sc_module(name),
      points("points"),
      states("states"),
      cfg_(checked(name, config)),
      list_fifo_(BoundedFifo::Config{std::max(1u, cfg_.list_entries), cfg_.clock}) {}

bool QueryIdentifier::propagates(const NodeState& n, const Origin* z) {
  if (n.set() == NodeSet::Unvisited) return true;
  if (z == nullptr || !z->overriding) return false;
  return n.tree() != z->tree && n.g > z->g;
}

bool QueryIdentifier::identify(const std::vector<NeighbourEntry>& list, int dims, std::vector<ValidQuery>& out,
                               sc_time& t) {
  return checked_run(list, nullptr, dims, nullptr, out, t);
}

bool QueryIdentifier::identify(const std::vector<NeighbourEntry>& list, int dims, const Origin& z,
                               std::vector<ValidQuery>& out, sc_time& t) {
  return checked_run(list, nullptr, dims, &z, out, t);
}

bool QueryIdentifier::identify(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at, int dims,
                               std::vector<ValidQuery>& out, sc_time& t) {
  return checked_run(list, &at, dims, nullptr, out, t);
}

bool QueryIdentifier::identify(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>& at, int dims,
                               const Origin& z, std::vector<ValidQuery>& out, sc_time& t) {
  return checked_run(list, &at, dims, &z, out, t);
}

void QueryIdentifier::identify_batch(const std::vector<IdentifyRequest>& in, int dims,
                                     std::vector<IdentifyResponse>& out) {
  out.resize(in.size());
  accel::issue_order(in, order_);
  for (uint32_t i : order_) {
    sc_time t = in[i].issue;
    out[i].valid.clear();
    out[i].ok = checked_run(*in[i].list, in[i].at, dims, in[i].origin, out[i].valid, t);
    out[i].done = t;
  }
}

bool QueryIdentifier::checked_run(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>* at, int dims,
                                  const Origin* z, std::vector<ValidQuery>& out, sc_time& t) {
  if (at && at->size() != list.size()) {
    out.clear();
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": identify: " + std::to_string(at->size()) +
                               " arrival times for " + std::to_string(list.size()) + " entries").c_str());
    return false;
  }
  const uint64_t errors = c_.errors;
  run(list, at, dims, z, out, t);
  return c_.errors == errors;
}

void QueryIdentifier::run(const std::vector<NeighbourEntry>& list, const std::vector<sc_time>* at, int dims,
                          const Origin* z, std::vector<ValidQuery>& out, sc_time& t) {
  out.clear();
  if (dims < 1 || dims > kMaxDims) {
    SC_REPORT_ERROR(kMsgType, (std::string(name()) + ": dims " + std::to_string(dims) + " outside 1.." +
                               std::to_string(kMaxDims)).c_str());
    return;
  }
  if (list.empty()) return;
  const size_t width = cfg_.enabled ? cfg_.width : 1;
  const uint32_t record = uint32_t(dims) * 4u;
  const sc_time begin = t;
  sc_time issue = cfg_.clock.edge_offset(t);
  q_.resize(width);
  st_.resize(width);
  ok_.resize(width);
  // Bounded list storage: entry k is in it no earlier than entry k - list_entries has left
  // (its group issued); a group takes at most list_entries entries.
  const bool bounded = at && cfg_.list_entries > 0;
  const size_t cap = bounded ? std::min<size_t>(width, cfg_.list_entries) : width;
  const BoundedFifo::Counters f0 = list_fifo_.counters();
  if (bounded) {
    list_fifo_.begin();
    in_at_.resize(list.size());
  }
  size_t pushed = 0;
  const sc_time never = sc_core::sc_max_time();
  for (size_t g = 0; g < list.size();) {
    // The group: the entries that have arrived by its issue cycle, up to width (at least one).
    size_t m = std::min(cap, list.size() - g);
    if (bounded)
      for (; pushed < g + m; ++pushed) in_at_[pushed] = list_fifo_.push((*at)[pushed]);
    const std::vector<sc_time>* arr = bounded ? &in_at_ : at;
    if (arr) issue = std::max(issue, cfg_.clock.edge_offset((*arr)[g]));
    if (arr)
      for (size_t k = 1; k < m; ++k)
        if ((*arr)[g + k] > issue) {
          m = k;
          break;
        }
    if (bounded)
      for (size_t k = 0; k < m; ++k) list_fifo_.pop(issue);  // read out when the group issues
    sc_time done = issue, fastest = never;
    // The whole group is issued in one cycle; the memories serialize what collides.
    for (size_t k = 0; k < m; ++k) {
      const NeighbourEntry& e = list[g + k];
      ValidQuery& q = q_[k];
      q.slot = e.slot;
      q.cost = e.cost;
      q.point.fill(0.0f);
      sc_time tp = issue, ts = issue;
      const auto rp = points.read(cfg_.point_base + uint64_t(e.slot) * record, q.point.data(), record, tp);
      const auto rs = states.read(cfg_.state_base + uint64_t(e.slot) * accel::kNodeStateBytes, &st_[k],
                                  accel::kNodeStateBytes, ts);
      ok_[k] = rp == tlm::TLM_OK_RESPONSE && rs == tlm::TLM_OK_RESPONSE;
      if (!ok_[k] && c_.errors++ == 0)
        SC_REPORT_WARNING(kMsgType, (std::string(name()) + ": read of slot " + std::to_string(e.slot) +
                                     " failed (entry not valid; later failures are only counted)").c_str());
      done = std::max({done, tp, ts});
      fastest = std::min({fastest, tp, ts});
    }
    c_.point_reads += m;
    c_.state_reads += m;
    ++c_.groups;
    c_.stall_cycles += cfg_.clock.cycles_between(fastest, done);
    // The next group issues when this one's data is back, a cycle after its issue at the
    // earliest (a group whose every read is answered at once, with an error, still takes it).
    issue = cfg_.clock.edge_offset(std::max(done, issue + cfg_.clock.cycles(1)));
    const sc_time leave = issue + cfg_.clock.cycles(cfg_.check_cycles);  // the group's compare
    for (size_t k = 0; k < m; ++k)
      if (ok_[k] && propagates(st_[k], z)) {
        q_[k].state = st_[k];
        q_[k].at = leave;
        out.push_back(q_[k]);
      }
    g += m;
  }
  t = issue + cfg_.clock.cycles(cfg_.check_cycles);  // the compare of the last group
  c_.entries += list.size();
  c_.valid += out.size();
  c_.busy_cycles += cfg_.clock.cycles_between(begin, t);
  c_.list_stalled += list_fifo_.counters().stalled - f0.stalled;
  c_.list_stall_cycles += list_fifo_.counters().stall_cycles - f0.stall_cycles;
}

void QueryIdentifier::add_counters(CounterList& list, const std::string& prefix) const {
  list_counters(list, prefix, c_);
}

void QueryIdentifier::list_counters(CounterList& list, const std::string& prefix, const Counters& c) {
  list.add(prefix + ".entries", c.entries);
  list.add(prefix + ".valid", c.valid);
  list.add(prefix + ".point_reads", c.point_reads);
  list.add(prefix + ".state_reads", c.state_reads);
  list.add(prefix + ".groups", c.groups);
  list.add(prefix + ".busy_cycles", c.busy_cycles);
  list.add(prefix + ".stall_cycles", c.stall_cycles);
  list.add(prefix + ".errors", c.errors);
  list.add(prefix + ".list_stalled", c.list_stalled);
  list.add(prefix + ".list_stall_cycles", c.list_stall_cycles);
}

void QueryIdentifier::reset_counters() {
  c_ = Counters{};
}

void QueryIdentifier::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  p.declare(n + ".enabled", d.enabled ? "true" : "false", "bool",
            "PQR parallel query identifier (off: one neighbour at a time)");
  p.declare(n + ".width", std::to_string(d.width), "count", "query identifier reads issued per cycle");
  p.declare(n + ".check_cycles", std::to_string(d.check_cycles), "cycles",
            "query identifier: PropagatingPoints compare and output stage");
}

QueryIdentifier::Config QueryIdentifier::read_params(const ParamSet& p, const std::string& n,
                                                     const accel::Clock& clock) {
  Config c;
  c.enabled = p.get_bool(n + ".enabled");
  c.width = p.get_unsigned(n + ".width");
  c.check_cycles = p.get_unsigned(n + ".check_cycles", 0);
  c.clock = clock;
  const std::string err = config_error(c);
  if (!err.empty()) throw InputError(n + ".*", err);
  return c;
}

}  // namespace arborist::vp::pqr
