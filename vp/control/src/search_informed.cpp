#include <algorithm>
#include <cmath>

#include "arborist/vp/control/accel_reg_block.hpp"
#include "arborist/vp/control/control_unit.hpp"

// IAFMT* and IABFMT* on the shared datapath (the golden twin: host/src/iafmt.cpp, followed step
// for step). Iteration 0 is FMT* (BFMT*) on the loaded samples, its result written back as
// FMT*'s; then, while a path exists, for k = 1..ITERATIONS (the "iterative planning feedback"
// of the control layer, WRITEBACK back to BUILD):
//  - BUILD: the batch sampler (kdtree::BatchSamplerIf) gets the informed set of c_best; an
//    empty one (c_best the straight-line distance) ends the iterations. It prunes Point Memory
//    to the samples inside it; then draws informed candidates, each checked by the collision
//    units (a state check through toolbox::CollisionIf, counted), the valid ones appended with
//    the next ids until BATCH_SAMPLES (0: NUM_SAMPLES) are in or the draw bound
//    1000 * batch + 10^6 is reached. No sample added ends the iterations. The start and goal
//    close the node set, the radius unit computes r_k, the constructor (or the host core, with
//    PLANNER_OPTS.KD_HOST_BUILD) rebuilds the KD-tree from Point Memory and the index as the
//    sampler left them, the state tables are set up.
//  - SEARCH: FMT* (BFMT*) as in a single query, on the new node set.
//  - WRITEBACK, when a path was found: it is read back (its cost: g(goal), or IABFMT*'s edge
//    sum) and, when strictly cheaper than the best, written to RESULT_ADDR with PATH_ITERATION
//    k: RESULT_ADDR always holds the best path so far.
// Readings (docs/accelerator.md): the radius unit computes r_k in binary64 as the golden does,
// r_k = RADIUS * ((log n_k / n_k) / (log N / N))^(1/D) (n taken as >= 2), rounded to binary32;
// the batch sampler's coordinates are binary64 before their rounding to binary32.
namespace arborist::vp {

namespace rm = regmap;
using rm::ErrorCode;
using rm::Reg;
using sc_core::sc_time;

namespace {
// log(n) / n, n at least 2 (the golden planner's radius_law).
double radius_law(uint64_t n) {
  const double nn = static_cast<double>(std::max<uint64_t>(n, 2));
  return std::log(nn) / nn;
}
// Draws per call of the batch sampler: bounds how far the control thread runs ahead of the
// kernel between two synchronisations (host speed only: results and cycles do not depend on it).
constexpr uint32_t kDrawsPerCall = 4096;
}  // namespace

uint32_t ControlUnit::run_informed(sc_time& t) {
  iterations_ = 1;  // iteration 0 has run
  if (!sum_.found) return 0;
  const auto set_state = [&](rm::State s) {
    const uint32_t st = b_.regs->value(Reg::STATUS);
    b_.regs->set_hw(Reg::STATUS, rm::set<rm::field::STATUS_STATE>(st, static_cast<uint32_t>(s)));
  };
  float best = sum_.path_cost;
  const double law0 = radius_law(q_.num_samples);
  uint32_t n = q_.num_samples;  // the samples of the current node set
  for (uint32_t k = 1; k <= q_.iterations; ++k) {
    if (abort_) return error(ErrorCode::ABORTED, "CTRL.ABORT");
    sync_exact(t);
    set_state(rm::State::BUILD);
    const uint64_t c0 = cycle_at(t);
    b_.sampler->begin_iteration(k, best, q_.batch());
    if (!b_.sampler->informed_nonempty()) break;  // a straight-line path: nothing to add
    uint32_t nk = 0;
    if (const uint32_t e = next_batch(n, nk, t)) return e;
    if (nk == 0) {  // the batch added nothing: the iterations end, as the golden's do
      sum_.build_cycles += cycle_at(t) - c0;
      break;
    }
    // The radius unit: r_k for the new node count.
    t += cfg_.clock.cycles(cfg_.radius_cycles);
    const float rk =
        static_cast<float>(double(q_.radius) * std::pow(radius_law(nk) / law0, 1.0 / double(q_.dims)));
    const uint32_t nodes = nk + 2;
    if (const uint32_t e = build_kd(nodes, true, k, t)) return e;
    if (const uint32_t e = prepare_search(nodes, rk, t)) return e;
    sum_.build_cycles += cycle_at(t) - c0;

    sync_exact(t);
    set_state(rm::State::SEARCH);
    const uint64_t c1 = cycle_at(t);
    sum_.found = false;
    if (const uint32_t e = search(t)) return e;
    sum_.search_cycles += cycle_at(t) - c1;
    ++iterations_;
    nodes_sum_ += nodes;
    n = nk;
    if (!sum_.found) continue;

    sync_exact(t);
    set_state(rm::State::WRITEBACK);
    const uint64_t c2 = cycle_at(t);
    PathRead p;
    if (const uint32_t e = read_path(p, t)) return e;
    if (p.cost < best) {
      best = p.cost;
      path_iteration_ = k;
      ++paths_improved_;
      if (const uint32_t e = write_result(p, t)) return e;
    }
    sum_.dma_cycles += cycle_at(t) - c2;
  }
  sum_.found = true;  // the best path, in RESULT_ADDR
  sum_.path_cost = best;
  return 0;
}

uint32_t ControlUnit::next_batch(uint32_t n, uint32_t& nk, sc_time& t) {
  nk = 0;
  uint32_t kept = 0;
  if (b_.sampler->prune(n + 2, kept, t, &waiter_) != kdtree::BatchSamplerIf::Status::Ok)
    return bus_error("the batch sampler");
  // The most this batch can make must fit: kept + BATCH_SAMPLES samples, the start and the goal.
  const uint32_t batch = q_.batch();
  const uint64_t most = uint64_t(kept) + batch + 2;
  const int reg = static_cast<int>(rm::offset_of(Reg::BATCH_SAMPLES));
  const std::string what = std::to_string(kept) + " kept samples, BATCH_SAMPLES " + std::to_string(batch) +
                           ", the start and the goal: " + std::to_string(most) + " nodes";
  const uint64_t spill = q_.point_spill_addr ? q_.point_spill_bytes : 0;
  if (most * q_.dims * 4 > b_.points->capacity() + spill)
    return error(ErrorCode::CAPACITY_POINT_MEMORY,
                 what + " exceed Point Memory (" + std::to_string(b_.points->capacity()) +
                     " bytes) plus the spill region (" + std::to_string(spill) + ")",
                 reg);
  const uint64_t tables = two_trees() ? 2 : 1;
  if (most * accel::kNodeStateBytes * tables > cfg_.state_mem_bytes)
    return error(ErrorCode::CAPACITY_STATE_TABLE,
                 what + " in " + std::to_string(tables) + " state table(s) exceed the state memory (" +
                     std::to_string(cfg_.state_mem_bytes / accel::kNodeStateBytes) + " entries)",
                 reg);
  if (most * 4 > cfg_.kd_index_bytes)
    return error(ErrorCode::CAPACITY_KD_MEMORY,
                 what + " exceed the KD index memory (" + std::to_string(cfg_.kd_index_bytes / 4) + " ids)", reg);
  // Draw: the generator runs ahead (t_gen); each candidate goes to the collision units when it
  // leaves the informed-set test, and the valid ones are appended in draw order (t_acc).
  uint32_t added = 0;
  bool more = true;
  sc_time t_gen = t, t_acc = t;
  while (added < batch && more) {
    more = b_.sampler->draw(batch - added, kDrawsPerCall, cands_, t_gen);
    for (const kdtree::SampleCandidate& c : cands_) {
      sc_time tc = c.at;
      const bool valid = b_.collision->state_valid(c.q, tc);
      if (b_.collision->read_error()) return bus_error("the collision detector");
      ++point_checks_;
      if (!valid) {
        ++points_invalid_;
        t_acc = std::max(t_acc, tc);
        continue;
      }
      sc_time ta = std::max(t_acc, tc);
      if (b_.sampler->append(c.q, kept + added, kept + added + 1, ta) != kdtree::BatchSamplerIf::Status::Ok)
        return bus_error("the batch sampler");
      t_acc = ta;
      ++added;
    }
    const sc_time d = std::min(t_gen, t_acc);
    if (d >= cfg_.sync_period) {
      ++syncs_;
      wait_local(d);
      t_gen -= d;
      t_acc -= d;
    }
  }
  t = std::max(t_gen, t_acc);
  if (added == 0) return 0;
  nk = kept + added;
  if (b_.sampler->close(nk, t) != kdtree::BatchSamplerIf::Status::Ok) return bus_error("the batch sampler");
  return 0;
}

void ControlUnit::collect_informed_counters(CounterList& list) const {
  list.add("accel.informed.iterations", iterations_);
  list.add("accel.informed.path_iteration", path_iteration_);
  list.add("accel.informed.paths_improved", paths_improved_);
  list.add("accel.informed.point_checks", point_checks_);
  list.add("accel.informed.points_invalid", points_invalid_);
  list.add("accel.informed.nodes_searched", nodes_sum_);
}

}  // namespace arborist::vp
