#include "arborist/vp/kdtree/kd_subsystem.hpp"

#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/issue_order.hpp"

namespace arborist::vp::kdtree {

KdSubsystem::KdSubsystem(sc_core::sc_module_name name, const Config& config)
    : sc_module(name),
      tree_memory("tree_memory", config.tree_memory),
      index_memory("index_memory", config.index_memory),
      constructor("constructor", config.constructor),
      search("search", config.search),
      hqd("hqd", config.hqd, search) {
  constructor.tree_port.socket.bind(tree_memory.socket);
  constructor.index_port.socket.bind(index_memory.socket);
  search.top_cache.backing.socket.bind(tree_memory.socket);
  constructor.set_capacities(index_memory.size(), tree_memory.size());
}

void KdSubsystem::bind_point_memory(PointMemory& pm) {
  constructor.point_port.socket.bind(pm.socket);
  search.bucket_cache.backing.socket.bind(pm.socket);
}

KdConstructor::Status KdSubsystem::build(uint32_t n, int dims, KdConstructor::Result& result, sc_core::sc_time& t,
                                         accel::Waiter* waiter) {
  const KdConstructor::Status s = constructor.build(n, dims, result, t, waiter);
  hqd.clear_history();
  search.set_tree(s == KdConstructor::Status::Ok ? n : 0, s == KdConstructor::Status::Ok ? result.nodes : 0, dims);
  return s;
}

KdConstructor::Status KdSubsystem::rebuild(uint32_t n, int dims, KdConstructor::Result& result, sc_core::sc_time& t,
                                           accel::Waiter* waiter) {
  const KdConstructor::Status s = constructor.build(n, dims, result, t, waiter, true);
  hqd.clear_history();
  search.set_tree(s == KdConstructor::Status::Ok ? n : 0, s == KdConstructor::Status::Ok ? result.nodes : 0, dims);
  return s;
}

bool KdSubsystem::radius_search(const float* q, accel::Slot exclude, std::vector<accel::NeighbourEntry>& out,
                                sc_core::sc_time& t, std::vector<sc_core::sc_time>* at) {
  if (!hqd.enabled()) return search.radius_search(q, exclude, out, t, at);
  one_in_.assign(1, NearRequest{q, exclude, t});
  order_.assign(1, 0);
  hqd.serve(one_in_, order_, one_out_);
  const NearResponse& r = one_out_[0];
  if (at) {
    at->resize(out.size(), t);
    at->insert(at->end(), r.at.begin(), r.at.end());
  }
  out.insert(out.end(), r.list.begin(), r.list.end());
  t = r.done;
  return r.ok;
}

void KdSubsystem::radius_search_batch(const std::vector<NearRequest>& in, std::vector<NearResponse>& out) {
  out.resize(in.size());
  accel::issue_order(in, order_);
  if (hqd.enabled()) {
    hqd.serve(in, order_, out);
    return;
  }
  for (uint32_t i : order_) {
    NearResponse& r = out[i];
    r.list.clear();
    r.done = in[i].issue;
    r.ok = search.radius_search(in[i].q, in[i].exclude, r.list, r.done, &r.at);
  }
}

void KdSubsystem::add_counters(CounterList& list, const std::string& prefix, uint64_t cycles) const {
  constructor.add_counters(list, prefix + ".constructor");
  search.add_counters(list, prefix + ".search");
  if (hqd.enabled()) hqd.add_counters(list, prefix + ".hqd", cycles);
}

void KdSubsystem::reset_counters() {
  constructor.reset_counters();
  search.reset_counters();
  hqd.reset_counters();
  index_memory.reset_counters();
  tree_memory.reset_counters();
}

void KdSubsystem::add_memory_counters(CounterList& list, const std::string& prefix) const {
  vp::add_counters(list, prefix + ".index_mem", index_memory);
  vp::add_counters(list, prefix + ".tree_mem", tree_memory);
}

void KdSubsystem::declare_params(ParamSet& p, const std::string& n) {
  const Config d;
  MultiBankSram::declare_params(p, n + ".index_mem", "KD index memory (slot -> id, 4 B per point)", d.index_memory);
  MultiBankSram::declare_params(p, n + ".tree_mem", "KD top-tree memory", d.tree_memory);
  p.declare(n + ".bucket_size", std::to_string(d.constructor.bucket_size), "points", "KD-tree leaf bucket size", ParamSet::Range::integer(1, 65536));
  KdConstructor::declare_params(p, n + ".constructor");
  KdSearch::declare_params(p, n + ".search");
  QueryDistributor::declare_params(p, n + ".hqd");
}

KdSubsystem::Config KdSubsystem::read_params(const ParamSet& p, const std::string& n, const accel::Clock& clock) {
  Config c;
  c.index_memory = MultiBankSram::read_params(p, n + ".index_mem", clock.period);
  c.tree_memory = MultiBankSram::read_params(p, n + ".tree_mem", clock.period);
  const unsigned bucket_size = p.get_unsigned(n + ".bucket_size");
  c.constructor = KdConstructor::read_params(p, n + ".constructor", clock);
  c.constructor.bucket_size = bucket_size;
  c.search = KdSearch::read_params(p, n + ".search", clock);
  c.hqd = QueryDistributor::read_params(p, n + ".hqd", clock, c.search.ttus);
  return c;
}

}  // namespace arborist::vp::kdtree
