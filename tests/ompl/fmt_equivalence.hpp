#pragma once
// The check shared by the OMPL equivalence tests: our FMT* (plan("fmt"), float64) and OMPL's
// ompl::geometric::FMT on the same samples, radius, metric and edge checker (see
// ompl_fmt_bridge.hpp) must give the same path cost (to 1e-9 relative), the same vertex
// sequence, the same tree, the same expansions and, expansion by expansion, the same collision
// checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "arborist/host/planners.hpp"
#include "arborist/workloads/sampling.hpp"
#include "arborist/workloads/workload.hpp"
#include "ompl_fmt_bridge.hpp"

namespace arborist::omplbridge {

inline uint64_t bits(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// Forwards to a validator and records every edge check (the endpoints' coordinates, in order).
class RecordingValidator : public StateValidator {
 public:
  explicit RecordingValidator(std::shared_ptr<const StateValidator> inner) : inner_(std::move(inner)) {}
  const Space& space() const override { return inner_->space(); }
  bool valid(const double* q) const override { return inner_->valid(q); }
  bool edge_valid(const double* a, const double* b, const EdgeMode& mode) const override {
    const int d = inner_->space().dims;
    log_.insert(log_.end(), a, a + d);
    log_.insert(log_.end(), b, b + d);
    return inner_->edge_valid(a, b, mode);
  }
  double fine_resolution() const override { return inner_->fine_resolution(); }
  const std::vector<double>& log() const { return log_; }

 protected:
  bool traversal_valid(const double* a, const double* b) const override {
    return inner_->edge_valid(a, b, EdgeMode{});  // not reached: edge_valid forwards whole
  }

 private:
  std::shared_ptr<const StateValidator> inner_;
  mutable std::vector<double> log_;
};

inline std::string ids_text(const std::vector<uint32_t>& v, size_t from, size_t count) {
  std::string s;
  for (size_t i = from; i < v.size() && i < from + count; ++i) s += (s.empty() ? "" : " ") + std::to_string(v[i]);
  return s;
}

// One comparison: N samples of sample_free(seed), radius fmt_radius(d, N, mu(X_free)).
// must_solve: the case is one where a path exists at this N (so the path comparison is not vacuous).
// radius_hook: give OMPL our radius through InspectableFMT's nearest-neighbour hook instead of the
// radius multiplier (to test the fallback).
inline void check_fmt_equivalence(const std::string& label, const Workload& w, size_t n, uint64_t seed,
                                  const std::string& edge_mode, bool must_solve = true, bool radius_hook = false) {
  SCOPED_TRACE(label + " N=" + std::to_string(n) + " seed=" + std::to_string(seed) + " edge=" + edge_mode);
  auto recorder = std::make_shared<RecordingValidator>(w.validator);
  PlanProblem p;
  p.validator = recorder;
  p.edge = EdgeMode::parse(edge_mode);
  p.start = w.start;
  p.goal = w.goal;
  p.samples = sample_free(*w.validator, n, seed);
  p.radius = fmt_radius(w.dims(), n, w.free_volume);
  const NodeIds ids(p);
  ASSERT_TRUE(ids.unique()) << ids.duplicates() << " nodes share coordinates: node ids would be ambiguous";

  PlannerOptions opt;
  opt.precision = Precision::Float64;
  opt.threads = 1;
  const PlanResult ours = plan("fmt", p, opt);

  PlanProblem q = p;
  q.validator = w.validator;  // the same checker, without our recorder
  OmplFmtOptions oo;
  oo.record_checks = true;
  oo.cache_cc = false;
  oo.force_radius_hook = radius_hook;
  const OmplFmtResult om = run_ompl_fmt(q, oo);

  // OMPL ran on our roadmap.
  EXPECT_EQ(om.sampler_calls, n) << "FMT::sampleFree called sampleUniform a different number of times";
  EXPECT_EQ(om.samplers_allocated, 1u);
  EXPECT_EQ(om.nodes, n + 2) << "OMPL's node set is not start + samples + goal";
  EXPECT_FALSE(om.nearest_k);
  EXPECT_EQ(bits(om.free_volume_used), bits(om.measure)) << "sampleFree's free-volume estimate is not the measure";
  EXPECT_EQ(om.radius_method, radius_hook ? "nn-hook" : "multiplier");
  ASSERT_EQ(bits(om.radius_used), bits(p.radius))
      << "OMPL used radius " << om.radius_used << ", ours is " << p.radius << " (" << om.radius_method << ")";

  // Same outcome.
  ASSERT_EQ(ours.success, om.solved) << "OMPL status: " << om.status;
  if (must_solve) {
    ASSERT_TRUE(ours.success) << "no path at this N: the case compares no path";
  } else {
    EXPECT_FALSE(ours.success) << "expected a case without a path";
  }
  ASSERT_TRUE(om.path_mapped) << "an OMPL path state is not one of our nodes";
  if (ours.success) {
    EXPECT_NEAR(ours.path_cost, om.path_cost, 1e-9 * om.path_cost);
    EXPECT_EQ(ours.path, om.path) << "ours: " << ids_text(ours.path, 0, 40) << "\nOMPL: " << ids_text(om.path, 0, 40);
  }

  // Same tree.
  ASSERT_EQ(ours.parent.size(), om.parent.size());
  size_t parent_diffs = 0, first_diff = 0, tree_size = 0;
  for (size_t i = 0; i < om.parent.size(); ++i) {
    tree_size += om.parent[i] >= 0 ? 1 : 0;
    if (ours.parent[i] != om.parent[i] && parent_diffs++ == 0) first_diff = i;
  }
  EXPECT_EQ(parent_diffs, 0u) << "first differing node " << first_diff << ": our parent " << ours.parent[first_diff]
                              << ", OMPL's " << om.parent[first_diff];

  // Same collision checks, expansion by expansion.
  ASSERT_TRUE(om.checks_mapped);
  const auto& log = recorder->log();
  const int d = w.dims();
  std::vector<std::pair<uint32_t, uint32_t>> our_checks;
  bool mapped = true;
  for (size_t k = 0; k + 2 * d <= log.size(); k += 2 * d) {
    const int64_t a = ids.find(&log[k]), b = ids.find(&log[k + d]);
    mapped = mapped && a >= 0 && b >= 0;
    our_checks.emplace_back(static_cast<uint32_t>(a), static_cast<uint32_t>(b));
  }
  ASSERT_TRUE(mapped);
  EXPECT_EQ(our_checks.size(), om.checks.size());
  EXPECT_EQ(ours.counters.collision_checks, om.motion_checks);
  // OMPL asks the goal once per iteration (about the node it expands next; on success last about
  // the goal), so the queries cut its checks into expansions. Within one expansion the order of
  // the checks is the order of z's neighbourhood, which the two nearest-neighbour structures
  // return differently (our KD-tree bucket by bucket, OMPL's GNAT sorted by distance) and which
  // cannot change the outcome: a node connected while expanding z is neither a parent candidate
  // nor unvisited for the rest of that expansion. So each expansion's checks must be the same
  // set, the expansions in the same order.
  const size_t om_expansions = om.queried.size() - (om.solved ? 1 : 0);
  EXPECT_EQ(ours.counters.expansions, om_expansions);
  size_t blocks_same_set = 0, blocks_same_order = 0, first_block_diff = om_expansions;
  const bool sizes_agree = our_checks.size() == om.checks.size();
  for (size_t e = 0; sizes_agree && e < om_expansions; ++e) {
    const size_t b = om.checks_before_query[e];
    const size_t end = e + 1 < om.checks_before_query.size() ? om.checks_before_query[e + 1] : om.checks.size();
    std::vector<std::pair<uint32_t, uint32_t>> mine(our_checks.begin() + b, our_checks.begin() + end),
        theirs(om.checks.begin() + b, om.checks.begin() + end);
    if (mine == theirs) ++blocks_same_order;
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    if (mine == theirs) ++blocks_same_set;
    else if (first_block_diff == om_expansions) first_block_diff = e;
  }
  EXPECT_EQ(blocks_same_set, om_expansions) << "expansion " << first_block_diff << " (of node "
                                            << (first_block_diff < om.queried.size() ? om.queried[first_block_diff] : -1)
                                            << ") checks different edges";
  if (om.solved) {
    EXPECT_EQ(om.queried.back(), static_cast<int64_t>(n + 1)) << "OMPL's last goal query was not the goal node";
  }
  const bool checks_same = blocks_same_set == om_expansions && sizes_agree;

  std::printf("[ompl-fmt] %-34s N=%-6zu seed=%-3" PRIu64
              " r=%.17g (%s)  success=%d/%d  cost ours=%.17g OMPL=%.17g (%s)  path %zu/%zu nodes %s  tree %zu nodes, "
              "%zu parent diffs  checks %zu/%zu %s (%zu expansions, %zu in the same order)\n",
              label.c_str(), n, seed, p.radius, om.radius_method.c_str(), ours.success ? 1 : 0, om.solved ? 1 : 0, ours.path_cost, om.path_cost,
              bits(ours.path_cost) == bits(om.path_cost) ? "bit-identical" : "differ", ours.path.size(), om.path.size(),
              ours.path == om.path ? "identical" : "DIFFER", tree_size, parent_diffs, our_checks.size(),
              om.checks.size(), checks_same ? "same per expansion" : "DIFFER", om_expansions, blocks_same_order);
}

}  // namespace arborist::omplbridge
