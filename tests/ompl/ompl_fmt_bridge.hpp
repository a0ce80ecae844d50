#pragma once
// Runs OMPL's FMT* (ompl::geometric::FMT, OMPL 1.5) on exactly the roadmap our planners see:
//
//  * node set: OMPL's is start + samples + goal, as ours (PlanProblem: id 0 the start, ids 1..N
//    the samples in order, id N+1 the goal). The samples are fed through ReplaySampler, a
//    StateSampler that returns our list in order; it is installed with the state space's
//    setStateSamplerAllocator. FMT::sampleFree calls sampleUniform until numSamples_ valid
//    states are found, testing each with isValid: every one of ours is valid, so it is called
//    exactly N times (the sampler throws if asked for more). assureGoalIsSampled then adds the
//    goal (the goal threshold is the smallest positive double, so no sample can stand in for it).
//  * radius: OMPL computes NNr_ = calculateRadius(dim, |V|) with |V| = N + 2 and a free volume
//    that sampleFree overwrites with binomial_upper_bound(attempts, successes) * measure = the
//    space's measure (all attempts succeed, and the bound is then exactly 1). FMT has no setter
//    for NNr_, so InspectableFMT picks the radius multiplier, ulp by ulp, for which the
//    library's own calculateRadius returns our radius bit for bit. Where no multiplier does
//    (the rounding of calculateRadius's last product can step over r: seen on 7d-arm), it wraps
//    FMT's nearest-neighbour structure so that NNr_ is set to r just before its first use. After
//    solve() it reads NNr_ back so the caller can check it.
//  * metric: RealVectorStateSpace::distance (sqrt of the sum of squared differences in axis
//    order, the same IEEE operations as Metric<double>); on spaces with periodic axes a
//    RealVectorStateSpace whose distance() is our Metric<double>.
//  * checker: our StateValidator::valid() as the StateValidityChecker and our
//    edge_valid(a, b, mode) as the MotionValidator, so both planners check edges identically.
//  * FMT settings: radius neighbourhoods (setNearestK(false)), no cost-to-go heuristic in the
//    heap (setHeuristics(false)), plain FMT* (setExtendedFMT(false)); setCacheCC(false) by
//    default, so OMPL repeats a failed check as our planner does and the collision checks of
//    each expansion can be compared (their order within one expansion is the neighbourhood's
//    order, which the two nearest-neighbour structures give differently).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "arborist/host/plan_types.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::omplbridge {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

inline double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

inline const double* coords(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }

// Exact coordinates -> node id of the problem's roadmap (start 0, samples 1..N, goal N+1).
class NodeIds {
 public:
  explicit NodeIds(const PlanProblem& p) : dims_(p.samples.dims) {
    const size_t n = p.samples.size() + 2;
    map_.reserve(2 * n);
    add(p.start.data(), 0);
    for (size_t i = 0; i < p.samples.size(); ++i) add(p.samples[i], static_cast<uint32_t>(i + 1));
    add(p.goal.data(), static_cast<uint32_t>(n - 1));
  }
  // -1 if q is not exactly one of the nodes.
  int64_t find(const double* q) const {
    const auto it = map_.find(key(q));
    return it == map_.end() ? -1 : it->second;
  }
  bool unique() const { return duplicates_ == 0; }
  size_t duplicates() const { return duplicates_; }
  int dims() const { return dims_; }

 private:
  std::string key(const double* q) const {
    // +0.0 and -0.0 are the same point.
    std::string k(static_cast<size_t>(dims_) * sizeof(double), '\0');
    for (int d = 0; d < dims_; ++d) {
      const double v = q[d] == 0.0 ? 0.0 : q[d];
      std::memcpy(&k[d * sizeof(double)], &v, sizeof(double));
    }
    return k;
  }
  void add(const double* q, uint32_t id) {
    if (!map_.emplace(key(q), id).second) ++duplicates_;
  }
  int dims_;
  size_t duplicates_ = 0;
  std::unordered_map<std::string, uint32_t> map_;
};

// A RealVectorStateSpace whose distance is the project's metric (periodic axes go the short way).
class MetricSpace : public ob::RealVectorStateSpace {
 public:
  explicit MetricSpace(const Space& s) : ob::RealVectorStateSpace(static_cast<unsigned>(s.dims)), metric_(s) {}
  double distance(const ob::State* a, const ob::State* b) const override { return metric_.dist(coords(a), coords(b)); }

 private:
  Metric<double> metric_;
};

// Returns the given samples, in order, from sampleUniform.
class ReplaySampler : public ob::StateSampler {
 public:
  ReplaySampler(const ob::StateSpace* space, const SampleSet* samples, size_t* calls)
      : ob::StateSampler(space), samples_(samples), calls_(calls) {}
  void sampleUniform(ob::State* state) override {
    if (next_ >= samples_->size())
      throw ompl::Exception("ReplaySampler: asked for more than the " + std::to_string(samples_->size()) + " samples");
    double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* q = (*samples_)[next_++];
    for (int d = 0; d < samples_->dims; ++d) v[d] = q[d];
    ++*calls_;
  }
  void sampleUniformNear(ob::State*, const ob::State*, double) override {
    throw ompl::Exception("ReplaySampler: sampleUniformNear is not part of the replay");
  }
  void sampleGaussian(ob::State*, const ob::State*, double) override {
    throw ompl::Exception("ReplaySampler: sampleGaussian is not part of the replay");
  }

 private:
  const SampleSet* samples_;
  size_t* calls_;
  size_t next_ = 0;
};

// Our StateValidator::valid() as OMPL's state validity checker.
class ValidityBridge : public ob::StateValidityChecker {
 public:
  ValidityBridge(const ob::SpaceInformationPtr& si, std::shared_ptr<const StateValidator> v)
      : ob::StateValidityChecker(si), v_(std::move(v)) {}
  bool isValid(const ob::State* s) const override { return v_->valid(coords(s)); }

 private:
  std::shared_ptr<const StateValidator> v_;
};

// Our StateValidator::edge_valid(a, b, mode) as OMPL's motion validator; optionally records
// every check (the two endpoints' coordinates, in call order).
class MotionBridge : public ob::MotionValidator {
 public:
  MotionBridge(const ob::SpaceInformationPtr& si, std::shared_ptr<const StateValidator> v, EdgeMode mode, bool record)
      : ob::MotionValidator(si), v_(std::move(v)), mode_(mode), record_(record), dims_(v_->space().dims) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    ++calls_;
    if (record_) {
      log_.insert(log_.end(), coords(a), coords(a) + dims_);
      log_.insert(log_.end(), coords(b), coords(b) + dims_);
    }
    const bool ok = v_->edge_valid(coords(a), coords(b), mode_);
    if (ok) ++valid_;
    else ++invalid_;
    return ok;
  }
  // Not used by FMT*; answers conservatively (no valid prefix reported).
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      if (last_valid.first) si_->copyState(last_valid.first, a);
      last_valid.second = 0.0;
    }
    return ok;
  }
  uint64_t calls() const { return calls_; }
  const std::vector<double>& log() const { return log_; }  // 2 * dims doubles per check

 private:
  std::shared_ptr<const StateValidator> v_;
  EdgeMode mode_;
  bool record_;
  int dims_;
  mutable uint64_t calls_ = 0;
  mutable std::vector<double> log_;
};

// The goal state; notes when FMT* first asks whether a node is the goal. In FMT::solve that is
// right after sampling, building the nearest-neighbour structure, adding the goal, computing the
// radius and the start's neighbourhood: the end of OMPL's "build", the start of its search.
// FMT::solve asks once per iteration, about the node z it is about to expand (or the goal), so
// an observer sees the order of expansion.
class TimedGoal : public ob::GoalState {
 public:
  explicit TimedGoal(const ob::SpaceInformationPtr& si) : ob::GoalState(si) {}
  using ob::GoalState::isSatisfied;
  bool isSatisfied(const ob::State* st) const override {
    if (!first_query_) first_query_ = Clock::now();
    if (observer_) observer_(st);
    return ob::GoalState::isSatisfied(st);
  }
  void reset_clock() { first_query_.reset(); }
  std::optional<Clock::time_point> first_query() const { return first_query_; }
  void set_observer(std::function<void(const ob::State*)> f) { observer_ = std::move(f); }

 private:
  mutable std::optional<Clock::time_point> first_query_;
  std::function<void(const ob::State*)> observer_;
};

// FMT with read access to what it used, and the exact-radius set-up.
class InspectableFMT : public og::FMT {
 public:
  explicit InspectableFMT(const ob::SpaceInformationPtr& si) : og::FMT(si) {
    NNr_ = std::numeric_limits<double>::quiet_NaN();  // FMT leaves it uninitialised until solve()
  }

  // Chooses radiusMultiplier_ so that the library's calculateRadius(dim, nodes) with the given
  // free volume returns `r` exactly. Returns false if no multiplier does: the last product of
  // calculateRadius, by pow(log(n) / n, 1/d), can step over r; the multiplier is then the
  // closest one found and install_radius_hook() must supply r.
  bool aim_radius(double r, unsigned dim, unsigned nodes, double free_volume) {
    freeSpaceVolume_ = free_volume;
    radiusMultiplier_ = 1.0;
    double m = r / calculateRadius(dim, nodes);
    bool went_up = false, went_down = false;
    for (int step = 0; step < 512; ++step) {
      radiusMultiplier_ = m;
      const double got = calculateRadius(dim, nodes);
      if (got == r) return true;
      if (got < r) {
        if (went_down) break;  // r lies between two neighbouring multipliers
        went_up = true;
        m = std::nextafter(m, std::numeric_limits<double>::infinity());
      } else {
        if (went_up) break;
        went_down = true;
        m = std::nextafter(m, 0.0);
      }
    }
    return false;
  }

  // The fallback when aim_radius fails; call before setup(). Wraps the default nearest-neighbour
  // structure (nn_, protected, which FMT::setup keeps if set): on the first radius query made
  // with the radius solve() has just computed into NNr_ (saveNeighborhood of the start, the
  // first use of NNr_), NNr_ is set to r and that query runs with r; every later query reads r
  // from NNr_. The goal query of assureGoalIsSampled comes earlier, while NNr_ is still NaN.
  void install_radius_hook(double r) {
    hook_radius_ = r;
    hook_armed_ = true;
    nn_ = std::make_shared<RadiusHookNN>(
        std::shared_ptr<ompl::NearestNeighbors<Motion*>>(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion*>(this)),
        this);
  }
  bool radius_hooked() const { return !hook_armed_ && hook_radius_ == hook_radius_; }
  double computed_radius() const { return computed_radius_; }  // what calculateRadius gave in solve()

  double used_radius() const { return NNr_; }
  size_t node_count() const { return nn_ ? nn_->size() : 0; }
  unsigned collision_checks() const { return collisionChecks_; }
  bool nearest_k() const { return nearestK_; }

  // The tree: for every motion, its state and its parent's state (nullptr: none).
  std::vector<std::pair<const ob::State*, const ob::State*>> tree() const {
    std::vector<std::pair<const ob::State*, const ob::State*>> out;
    if (!nn_) return out;
    std::vector<Motion*> motions;
    nn_->list(motions);
    out.reserve(motions.size());
    for (const Motion* m : motions)
      out.emplace_back(m->getState(), m->getParent() ? m->getParent()->getState() : nullptr);
    return out;
  }

 private:
  // Returns the radius a radius query should use (see install_radius_hook).
  double hooked(double requested) {
    if (hook_armed_ && requested == NNr_) {
      computed_radius_ = NNr_;
      NNr_ = hook_radius_;
      hook_armed_ = false;
      return hook_radius_;
    }
    return requested;
  }

  class RadiusHookNN : public ompl::NearestNeighbors<Motion*> {
   public:
    RadiusHookNN(std::shared_ptr<ompl::NearestNeighbors<Motion*>> inner, InspectableFMT* owner)
        : inner_(std::move(inner)), owner_(owner) {}
    void setDistanceFunction(const DistanceFunction& f) override {
      ompl::NearestNeighbors<Motion*>::setDistanceFunction(f);
      inner_->setDistanceFunction(f);
    }
    bool reportsSortedResults() const override { return inner_->reportsSortedResults(); }
    void clear() override { inner_->clear(); }
    void add(Motion* const& m) override { inner_->add(m); }
    void add(const std::vector<Motion*>& v) override { inner_->add(v); }
    bool remove(Motion* const& m) override { return inner_->remove(m); }
    Motion* nearest(Motion* const& m) const override { return inner_->nearest(m); }
    void nearestK(Motion* const& m, std::size_t k, std::vector<Motion*>& nbh) const override {
      inner_->nearestK(m, k, nbh);
    }
    void nearestR(Motion* const& m, double radius, std::vector<Motion*>& nbh) const override {
      inner_->nearestR(m, owner_->hooked(radius), nbh);
    }
    std::size_t size() const override { return inner_->size(); }
    void list(std::vector<Motion*>& v) const override { inner_->list(v); }

   private:
    std::shared_ptr<ompl::NearestNeighbors<Motion*>> inner_;
    InspectableFMT* owner_;
  };

  double hook_radius_ = std::numeric_limits<double>::quiet_NaN();
  bool hook_armed_ = false;
  double computed_radius_ = std::numeric_limits<double>::quiet_NaN();
};

struct OmplFmtOptions {
  bool record_checks = false;  // keep the sequence of collision checks (node id pairs)
  bool cache_cc = false;       // FMT's collision-check cache (off: same checks as ours)
  bool force_radius_hook = false;  // set NNr_ through the hook even where a multiplier would do
};

struct OmplFmtResult {
  bool solved = false;
  double path_cost = 0.0;       // PathGeometric::length(): distances summed start to goal
  std::vector<uint32_t> path;   // node ids, start to goal
  bool path_mapped = true;      // every path state is one of our nodes
  std::vector<int32_t> parent;  // per node id (-1: none)
  std::vector<std::pair<uint32_t, uint32_t>> checks;  // (a, b) of each checkMotion call, in order
  bool checks_mapped = true;
  // With record_checks: the node z of each goal query (one per iteration: the node about to be
  // expanded, last the goal on success) and the number of checks made before it.
  std::vector<int64_t> queried;
  std::vector<size_t> checks_before_query;
  uint64_t motion_checks = 0;   // calls of the motion validator
  // The configuration OMPL actually ran with.
  bool radius_aimed = false;    // a multiplier giving exactly our radius was found
  std::string radius_method;    // "multiplier", "nn-hook" (see InspectableFMT) or "FAILED"
  double radius_computed = 0.0; // what OMPL's calculateRadius returned in solve()
  double radius_used = 0.0;     // NNr_ after solve()
  double radius_multiplier = 0.0, free_volume_used = 0.0, measure = 0.0;
  size_t nodes = 0, sampler_calls = 0, samplers_allocated = 0;
  bool nearest_k = true;
  std::string status;
  double setup_ms = 0.0, build_ms = 0.0, search_ms = 0.0;  // build includes setup
};

inline void quiet_ompl() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }

inline OmplFmtResult run_ompl_fmt(const PlanProblem& p, const OmplFmtOptions& o = {}) {
  quiet_ompl();
  OmplFmtResult res;
  const Space& sp = p.validator->space();
  const int dims = sp.dims;
  const size_t n = p.samples.size();
  const NodeIds ids(p);
  const auto t0 = Clock::now();

  std::shared_ptr<ob::RealVectorStateSpace> space =
      sp.any_wrap() ? std::make_shared<MetricSpace>(sp) : std::make_shared<ob::RealVectorStateSpace>(dims);
  ob::RealVectorBounds bounds(static_cast<unsigned>(dims));
  for (int d = 0; d < dims; ++d) {
    bounds.setLow(d, sp.lo[d]);
    bounds.setHigh(d, sp.hi[d]);
  }
  space->setBounds(bounds);
  const SampleSet* samples = &p.samples;
  size_t* calls = &res.sampler_calls;
  size_t* allocated = &res.samplers_allocated;
  space->setStateSamplerAllocator([samples, calls, allocated](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    ++*allocated;
    return std::make_shared<ReplaySampler>(s, samples, calls);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ValidityBridge>(si, p.validator));
  auto mv = std::make_shared<MotionBridge>(si, p.validator, p.edge, o.record_checks);
  si->setMotionValidator(mv);
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal(space);
  for (int d = 0; d < dims; ++d) {
    start[d] = p.start[d];
    goal[d] = p.goal[d];
  }
  pdef->addStartState(start);
  auto g = std::make_shared<TimedGoal>(si);
  g->setState(goal);
  // GoalRegion::isSatisfied tests d < threshold (strict), assureGoalIsSampled d <= threshold:
  // with the smallest positive double both hold only for d == 0, the goal node itself.
  g->setThreshold(std::numeric_limits<double>::denorm_min());
  pdef->setGoal(g);

  auto planner = std::make_shared<InspectableFMT>(si);
  planner->setNumSamples(static_cast<unsigned>(n));
  planner->setNearestK(false);
  planner->setHeuristics(false);
  planner->setExtendedFMT(false);
  planner->setCacheCC(o.cache_cc);
  planner->setProblemDefinition(pdef);
  // sampleFree sets the free volume to find_upper_bound_on_p(N, N, 0.05) * measure = measure.
  res.measure = space->getMeasure();
  res.radius_aimed = planner->aim_radius(p.radius, static_cast<unsigned>(dims), static_cast<unsigned>(n + 2), res.measure) &&
                     !o.force_radius_hook;
  res.radius_multiplier = planner->getRadiusMultiplier();
  if (!res.radius_aimed) planner->install_radius_hook(p.radius);
  planner->setup();
  const auto t1 = Clock::now();

  if (o.record_checks)
    g->set_observer([&res, &ids, mv](const ob::State* st) {
      res.queried.push_back(ids.find(coords(st)));
      res.checks_before_query.push_back(static_cast<size_t>(mv->calls()));
    });
  g->reset_clock();
  const ob::PlannerStatus status = planner->solve(ob::plannerNonTerminatingCondition());
  const auto t2 = Clock::now();
  const auto t_search = g->first_query().value_or(t2);
  res.setup_ms = ms_between(t0, t1);
  res.build_ms = res.setup_ms + ms_between(t1, t_search);
  res.search_ms = ms_between(t_search, t2);

  res.status = status.asString();
  res.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  res.radius_used = planner->used_radius();
  res.radius_method = res.radius_aimed ? "multiplier" : planner->radius_hooked() ? "nn-hook" : "FAILED";
  res.radius_computed = res.radius_aimed ? res.radius_used : planner->computed_radius();
  res.free_volume_used = planner->getFreeSpaceVolume();
  res.nodes = planner->node_count();
  res.nearest_k = planner->nearest_k();
  res.motion_checks = mv->calls();

  g->set_observer(nullptr);
  res.parent.assign(n + 2, -1);
  for (const auto& [state, parent] : planner->tree()) {
    const int64_t id = ids.find(coords(state));
    if (id < 0 || !parent) continue;
    const int64_t pid = ids.find(coords(parent));
    res.parent[id] = static_cast<int32_t>(pid);
  }
  if (res.solved) {
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    res.path_cost = path->length();
    for (const ob::State* s : path->getStates()) {
      const int64_t id = ids.find(coords(s));
      if (id < 0) res.path_mapped = false;
      else res.path.push_back(static_cast<uint32_t>(id));
    }
  }
  if (o.record_checks) {
    const auto& log = mv->log();
    for (size_t k = 0; k + 2 * dims <= log.size(); k += 2 * dims) {
      const int64_t a = ids.find(&log[k]), b = ids.find(&log[k + dims]);
      if (a < 0 || b < 0) res.checks_mapped = false;
      res.checks.emplace_back(static_cast<uint32_t>(a), static_cast<uint32_t>(b));
    }
  }
  return res;
}

}  // namespace arborist::omplbridge
