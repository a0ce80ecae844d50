#pragma once
// The batch sampler's interface to the control layer (IAFMT*/IABFMT*, docs/accel/kdtree.md,
// "The batch sampler"): between two iterations it prunes Point Memory to the samples inside
// the informed set, draws new informed candidates from its generator, appends the ones the
// collision units accept, and closes the node set with the start and the goal, so that the
// constructor can rebuild the KD-tree from Point Memory and the index memory (slot -> id) as
// they are. Times are the caller's local time: in at issue, out at completion. The TLM model
// is BatchSampler.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/waiter.hpp"
#include "arborist/workloads/space.hpp"

namespace arborist::vp::kdtree {

// At the start of an iterative query: the datapath's metric, the start and goal (float32, from
// the registers), the sampling box [lo, hi) per axis (binary64, the space the map registers
// describe) and SEED.
struct SamplerSetup {
  int dims = 0;
  Metric<float> metric;
  float start[kMaxDims] = {}, goal[kMaxDims] = {};
  double lo[kMaxDims] = {}, hi[kMaxDims] = {};
  uint64_t seed = 1;
};

// One informed candidate in draw order: its point and when it left the informed-set test.
struct SampleCandidate {
  float q[kMaxDims] = {};
  sc_core::sc_time at;
};

class BatchSamplerIf {
 public:
  enum class Status { Ok, MemoryError };
  virtual ~BatchSamplerIf() = default;
  virtual void configure(const SamplerSetup& setup) = 0;
  // Iteration k >= 1: the informed set of c_best, the generator seeded from SEED and k, and the
  // draw bound 1000 * batch + 10^6.
  virtual void begin_iteration(uint32_t k, float c_best, uint32_t batch) = 0;
  // Whether the informed set can hold a point (false when c_best is the straight-line distance).
  virtual bool informed_nonempty() const = 0;
  // Prune: of Point Memory slots [0, nodes) with their ids in the index memory (0 the start,
  // nodes - 1 the goal), the samples inside the informed set move to slots [0, kept) in slot
  // order, each with its new id (1 + the number of kept samples of a lower old id). Waits in
  // the kernel, when it must, through `waiter`.
  virtual Status prune(uint32_t nodes, uint32_t& kept, sc_core::sc_time& t, accel::Waiter* waiter) = 0;
  // Draws until `want` informed candidates are out, `max_draws` draws have been made in this
  // call, or the iteration's draw bound is reached; out: the candidates in draw order. True
  // while the bound is not reached.
  virtual bool draw(uint32_t want, uint32_t max_draws, std::vector<SampleCandidate>& out, sc_core::sc_time& t) = 0;
  // A candidate the collision units accepted: its record to Point Memory slot `slot`, `id` to
  // the index memory, from local time t (t out: the writes' completion).
  virtual Status append(const float* q, uint32_t slot, uint32_t id, sc_core::sc_time& t) = 0;
  // Closes the node set of n samples: the start at slot n (id 0), the goal at slot n + 1
  // (id n + 1).
  virtual Status close(uint32_t n, sc_core::sc_time& t) = 0;
};

}  // namespace arborist::vp::kdtree
