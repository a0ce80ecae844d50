#pragma once
// The Split Detector's interface: a tree's wavefront in, a split decision (axis and cut) out;
// or, in histogram mode, the wavefronts tracked as nodes enter and leave them. Times are the
// caller's local time. The TLM model is SplitDetector.
#include <cstdint>
#include <vector>

#include <systemc>

#include "arborist/vp/common/limits.hpp"
#include "arborist/vp/common/types.hpp"

namespace arborist::vp::toolbox {

constexpr int kSplitMaxDims = 7;

enum class SplitMode { Gap, Histogram };

struct SplitDecision {
  bool split = false;
  int dim = -1;        // the axis of the cut
  float cut = 0.0f;    // nodes whose coordinate on `dim` is > cut go to the new tree
  float width = 0.0f;  // the chosen gap (Gap) or run * w_bin (Histogram), as the golden computes it
  uint32_t lzr = 0;    // Histogram: the longest zero run on `dim` (bins)
};

struct SplitRequest {
  const std::vector<accel::Slot>* front;  // the tree's wavefront (valid open nodes), any order
  int dims;
  float beta, radius;                     // beta as the float32 register BETA holds it
  SplitMode mode;
  unsigned bins;                          // Histogram: bins per axis (a power of two, 2..max_bins)
  double lo[kMaxDims], extent[kMaxDims];  // the space box per axis, as the golden's Space (lo, hi - lo)
};

// One tracked-wavefront update: node `slot` enters (+1) or leaves (-1) the wavefront of the
// Tree Unit `unit`, issued at the caller's local time `issue`.
struct TrackUpdate {
  unsigned unit;
  accel::Slot slot;
  int delta;
  sc_core::sc_time issue;
};

class SplitDetectorIf {
 public:
  virtual ~SplitDetectorIf() = default;
  // ok = false: a point read got an error response (no split then).
  virtual SplitDecision detect(const SplitRequest& req, sc_core::sc_time& t, bool& ok) = 0;
  virtual void track_begin(unsigned units, const SplitRequest& shape) = 0;
  virtual bool track(unsigned unit, accel::Slot s, int delta, const sc_core::sc_time& t) = 0;  // false: a read error
  // A step's updates at once (a migration's whole front): the same counts, times and counters
  // as track() on each in the order given. False: a read error on one (the others still apply).
  virtual bool track_batch(const std::vector<TrackUpdate>& updates) = 0;
  virtual void track_clear(unsigned unit) = 0;
  virtual uint64_t tracked(unsigned unit) const = 0;
  virtual SplitDecision decide_tracked(unsigned unit, float beta, float radius, sc_core::sc_time& t) = 0;
};

// track_batch as track() on each update in the order given, each at its issue time (the order
// decides who wins a contested bank port): the implementations' shared body.
inline bool track_each(SplitDetectorIf& sd, const std::vector<TrackUpdate>& updates) {
  bool ok = true;
  for (const TrackUpdate& u : updates) ok = sd.track(u.unit, u.slot, u.delta, u.issue) && ok;
  return ok;
}

}  // namespace arborist::vp::toolbox
