#pragma once
// Informed anytime FMT* (IAFMT*, Xu et al. 2020) and its bidirectional form IABFMT*: a first
// solution, then batches of informed samples with the roadmap (and its KD-tree) rebuilt,
// keeping the best path. See docs/planners.md.
//
// Our reading:
//  - Iteration 0 plans on problem.samples with run_fmt (IABFMT*: run_bfmt). If it finds no path
//    that failure is returned (informed sampling needs a first solution): success == false,
//    counters.iterations == 1, cost_history empty.
//  - Then, for up to opt.iterations more iterations, with c_best the best path cost so far and
//    the informed set X_inf = {q : |s - q| + |q - g| < c_best} (the space's l2 metric,
//    periodic axes the shorter way round, in the planner's format T: in float32 the two
//    distances, their sum and the comparison are binary32 operations of Metric<float> on the
//    float32 point, start, goal and c_best, exactly what the chip's distance unit computes; in
//    float64, Metric<double>, the test compared against OMPL):
//      * prune: keep the previous iteration's samples inside X_inf (the sets only shrink, so
//        this equals filtering every sample drawn so far);
//      * add: opt.batch_samples new samples (0: as many as problem.samples has), drawn uniformly
//        in the box by rejection (each coordinate rounded with to_float_grid and kept below hi,
//        as sample_free does), accepted when inside X_inf and valid. The generator is
//        arborist::Rng seeded from opt.seed and the iteration number. A sample's validity is
//        the validator's state check in double on the float32-grid point (the chip's collision
//        units run the same check, workloads/collision_semantics.hpp, on the same values). At most
//        1000 * batch + 10^6 draws; when the bound is hit the iteration goes on with the
//        samples it found;
//      * stop early, without planning, if nothing could be added (also when c_best equals the
//        straight-line distance, where X_inf is empty);
//      * radius: the problem's radius rescaled by the FMT* law for the new sample count,
//          r_k = r_0 * ((log(n_k) / n_k) / (log(n_0) / n_0))^(1/d)
//        in double (std::log, std::pow), r_0 the problem's radius in T widened to double (in
//        float32 the RADIUS register's value; float64: problem.radius), r_k then rounded to T
//        by the roadmap,
//        n_0 = problem.samples.size(), n_k = kept + added (n taken as >= 2 in the law). The free
//        volume is left at the whole space's, i.e. the informed set's smaller volume is not
//        used: r_k is larger than the density-matched radius, never smaller (more neighbours,
//        conservative connectivity);
//      * rebuild the Roadmap<T> (node ids: 0 start, 1..n_k the kept then the new samples,
//        n_k + 1 goal; this is the KD-tree rebuild the on-chip constructor exists for), plan
//        again, and keep the new result if it succeeded with a strictly lower path_cost.
//  - success, path, waypoints and path_cost are the best iteration's. NOTE: when that is an
//    iteration k >= 1, the path ids index that iteration's node set (above), not
//    problem.samples; the waypoints carry the coordinates. parent[] and owner[] (for drawing)
//    are always iteration 0's trees, so they index problem.samples (start 0, goal N + 1).
//  - cost_history: the best cost after each iteration run (so it is non-increasing);
//    counters summed over the iterations run, counters.iterations = iterations run (including
//    iteration 0), max_trees_active the maximum, avg_trees_active rounds-weighted.
//  - build_ms: the KD-tree builds (Roadmap::build_ms) of every iteration plus the informed
//    pruning and sampling of iterations >= 1 (the front end adds the first batch's sampling);
//    search_ms: the searches. Both measured with std::chrono::steady_clock.
// Deterministic for a given problem and options.
#include "arborist/host/plan_types.hpp"

namespace arborist {

template <class T>
PlanResult run_informed_anytime(const PlanProblem& problem, const PlannerOptions& opt, bool bidirectional);

}  // namespace arborist
