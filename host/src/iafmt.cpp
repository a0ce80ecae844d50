#include "arborist/host/iafmt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "arborist/host/bfmt.hpp"
#include "arborist/host/fmt.hpp"
#include "arborist/host/roadmap.hpp"
#include "arborist/workloads/rng.hpp"

namespace arborist {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// The batch sampler's seed for iteration k >= 1: one word of the seed's own stream, offset by
// k times an odd constant that is not the splitmix increment (so the streams of neighbouring
// iterations do not share state words).
uint64_t batch_seed(uint64_t seed, int k) {
  Rng base(seed);
  return base.next() + static_cast<uint64_t>(k) * 0xd1b54a32d192ed03ULL;
}

// log(n) / n, the radius law's sample-count factor; n is taken as at least 2 so that a
// one-sample first batch does not divide by log(1) = 0.
double radius_law(size_t n) {
  const double nn = static_cast<double>(std::max<size_t>(n, 2));
  return std::log(nn) / nn;
}

// The informed set {q : |s - q| + |q - g| < c_best} under the space's metric (periodic axes
// go the shorter way round), in the planner's number format T: the two distances, their sum
// and the comparison each one IEEE operation of T (Metric<T>, the datapath's distance unit in
// float32), on the point, start, goal and c_best converted to T (all exact: they are float32
// values in the float32 mode).
template <class T>
struct InformedSet {
  Metric<T> metric;
  int dims;
  std::vector<T> start, goal;
  T c_best;
  mutable std::vector<T> p;  // the point in T
  InformedSet(const Space& space, const double* s, const double* g, double best)
      : metric(space), dims(space.dims), start(s, s + dims), goal(g, g + dims), c_best(static_cast<T>(best)), p(dims) {}
  bool contains(const double* q) const {
    for (int d = 0; d < dims; ++d) p[d] = static_cast<T>(q[d]);
    return metric.dist(start.data(), p.data()) + metric.dist(p.data(), goal.data()) < c_best;
  }
  // False when c_best equals the straight-line distance: the set is empty.
  bool nonempty() const { return metric.dist(start.data(), goal.data()) < c_best; }
};

// Builds the roadmap (the KD-tree rebuild) and runs one search; adds the KD-tree build and the
// search times.
template <class T>
PlanResult plan_once(const PlanProblem& p, const PlannerOptions& opt, bool bidirectional, double& build_ms,
                     double& search_ms) {
  Roadmap<T> rm(p, opt.bucket_size);
  build_ms += rm.build_ms();
  const auto t0 = Clock::now();
  PlanResult r = bidirectional ? run_bfmt(rm, opt) : run_fmt(rm, opt);
  search_ms += ms_since(t0);
  return r;
}

void accumulate(Counters& acc, const Counters& c) {
  acc.expansions += c.expansions;
  acc.rounds += c.rounds;
  acc.neighbour_queries += c.neighbour_queries;
  acc.neighbours_returned += c.neighbours_returned;
  acc.collision_checks += c.collision_checks;
  acc.splits += c.splits;
  acc.overrides += c.overrides;
  acc.hibernations += c.hibernations;
  acc.reactivations += c.reactivations;
  acc.trees_pruned += c.trees_pruned;
  acc.max_trees_active = std::max(acc.max_trees_active, c.max_trees_active);
}

}  // namespace

template <class T>
PlanResult run_informed_anytime(const PlanProblem& problem, const PlannerOptions& opt, bool bidirectional) {
  const Space& space = problem.validator->space();
  const int dims = space.dims;
  double build_ms = 0.0, search_ms = 0.0;
  Counters acc;
  double trees_weighted = 0.0;  // sum over iterations of avg_trees_active * rounds
  auto account = [&](const PlanResult& r) {
    accumulate(acc, r.counters);
    trees_weighted += r.counters.avg_trees_active * static_cast<double>(r.counters.rounds);
    ++acc.iterations;
  };

  // Iteration 0: the first batch, as given.
  PlanResult best = plan_once<T>(problem, opt, bidirectional, build_ms, search_ms);
  account(best);
  std::vector<int32_t> first_parent = best.parent;
  std::vector<int16_t> first_owner = best.owner;
  std::vector<double> history;
  if (best.success) history.push_back(best.path_cost);

  const size_t n0 = problem.samples.size();
  const size_t batch = opt.batch_samples ? opt.batch_samples : n0;
  const double law0 = radius_law(n0);
  // The radius the law rescales: the planner's r_0 in its format T (float32: the datapath's
  // RADIUS register), widened to double exactly.
  const double r0 = static_cast<double>(static_cast<T>(problem.radius));
  SampleSet current = problem.samples;
  for (int k = 1; best.success && k <= opt.iterations; ++k) {
    const auto t_sample = Clock::now();
    const InformedSet<T> informed(space, problem.start.data(), problem.goal.data(), best.path_cost);
    // An informed set of a straight-line solution is empty: nothing can be added.
    if (!informed.nonempty()) break;

    SampleSet next;
    next.dims = dims;
    // Prune: keep the samples of the previous batch set inside the informed set. The sets only
    // shrink (c_best never grows), so this equals filtering every sample drawn so far.
    for (size_t i = 0; i < current.size(); ++i)
      if (informed.contains(current[i])) next.coords.insert(next.coords.end(), current[i], current[i] + dims);
    const size_t kept = next.size();

    // Add: uniform box draws rounded to the float grid as sample_free does, accepted when inside
    // the informed set and valid; at most 1000 draws per wanted sample plus 10^6, then stop.
    Rng rng(batch_seed(opt.seed, k));
    std::vector<double> q(dims);
    const size_t max_attempts = 1000 * batch + 1000000;
    size_t added = 0;
    for (size_t attempts = 0; added < batch && attempts < max_attempts; ++attempts) {
      for (int d = 0; d < dims; ++d) {
        q[d] = to_float_grid(rng.uniform(space.lo[d], space.hi[d]));
        if (q[d] >= space.hi[d]) q[d] = std::nextafter(static_cast<float>(space.hi[d]), -INFINITY);
      }
      if (!informed.contains(q.data()) || !problem.validator->valid(q.data())) continue;
      next.coords.insert(next.coords.end(), q.begin(), q.end());
      ++added;
    }
    build_ms += ms_since(t_sample);
    if (added == 0) break;  // this iteration cannot add samples: stop early

    PlanProblem pk;
    pk.validator = problem.validator;
    pk.edge = problem.edge;
    pk.start = problem.start;
    pk.goal = problem.goal;
    pk.samples = std::move(next);
    const size_t nk = kept + added;
    pk.radius = r0 * std::pow(radius_law(nk) / law0, 1.0 / dims);

    PlanResult r = plan_once<T>(pk, opt, bidirectional, build_ms, search_ms);
    account(r);
    if (r.success && r.path_cost < best.path_cost) {
      best = std::move(r);
      best.path_iteration = k;
    }
    history.push_back(best.path_cost);
    current = std::move(pk.samples);
  }

  PlanResult out = std::move(best);
  // The trees for drawing stay iteration 0's: they index problem.samples, as every consumer
  // of a PlanResult expects; the best path itself comes as waypoints.
  out.parent = std::move(first_parent);
  out.owner = std::move(first_owner);
  out.planner = bidirectional ? "iabfmt" : "iafmt";
  acc.avg_trees_active = acc.rounds ? trees_weighted / static_cast<double>(acc.rounds) : 0.0;
  out.counters = acc;
  out.build_ms = build_ms;
  out.search_ms = search_ms;
  out.cost_history = std::move(history);
  return out;
}

template PlanResult run_informed_anytime<float>(const PlanProblem&, const PlannerOptions&, bool);
template PlanResult run_informed_anytime<double>(const PlanProblem&, const PlannerOptions&, bool);

}  // namespace arborist
