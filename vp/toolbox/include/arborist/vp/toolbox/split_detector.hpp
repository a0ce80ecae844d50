#pragma once
// The Split Detector (docs/accel/toolbox.md): Step 1's split decision for one tree's
// wavefront. It reads every front node's point once from Point Memory into its point buffer,
// then examines the axes `axis_pipelines` at a time. Histogram mode (the paper's detector):
// each axis pipeline bins the projections into a `bins`-bit occupancy SRAM, and a zero-run
// scanner finds the longest run of empty bins between occupied ones (LZR); the axis
// qualifies when LZR >= T_h = beta * r_n / w_bin. Gap mode (the software gap test): each
// pipeline sorts the projections and takes the largest adjacent gap >= beta * r_n. Over the
// axes in order the widest qualifying interval wins (ties keep the first axis). Every value
// is computed as the golden Arborist's split rule computes it, bit for bit in float32.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/common/types.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/params.hpp"
#include "arborist/vp/common/timeline.hpp"
#include "arborist/vp/toolbox/split_detector_if.hpp"

namespace arborist::vp::toolbox {

class SplitDetector : public sc_core::sc_module, public SplitDetectorIf {
 public:
  static constexpr const char* kMsgType = "arborist/vp/toolbox/split";

  struct Config {
    unsigned max_bins = 1024;       // histogram SRAM bits per axis pipeline
    unsigned axis_pipelines = 4;    // axes histogrammed at once (more axes take more passes)
    unsigned points_per_cycle = 1;  // points a pipeline bins per cycle
    unsigned lzr_bits_per_cycle = 64;  // occupancy bits the zero-run scanner reads per cycle
    unsigned sort_cycles_per_point = 1; // Gap mode: the sorter's cost per point per log2 level
    uint64_t point_base = 0;        // Point Memory byte address of slot 0 (slot * dims * 4)
    accel::Clock clock;
  };

  // Its parameters under `prefix` (accel.split), their defaults this Config's; a config_error is
  // an InputError naming `prefix`.*.
  static void declare_params(ParamSet& p, const std::string& prefix);
  static Config read_params(const ParamSet& p, const std::string& prefix, const accel::Clock& clock);

  // "" when the configuration is usable, else what is wrong with it.
  static std::string config_error(const Config& config);
  // "" when `req` is a request this configuration can serve (dims 1..7, front set; Histogram:
  // bins a power of two in 2..max_bins), else what is wrong with it. detect() reports an
  // SC_REPORT_ERROR on such a request: the caller checks its registers first.
  static std::string request_error(const SplitRequest& req, const Config& config);

  accel::MemPort point_port;  // -> Point Memory: reads each front node's point once

  SplitDetector(sc_core::sc_module_name name, const Config& cfg);  // throws std::invalid_argument on a config_error
  // t: the caller's local time in; on return, when the decision is out. ok=false: a point read
  // got an error response (no split then; t is when the error came back).
  SplitDecision detect(const SplitRequest& req, sc_core::sc_time& t, bool& ok) override;

  // Histogram mode, kept as the wavefronts change: per Tree Unit a count per axis and bin of
  // its open nodes, updated as nodes enter and leave (each update reads the node's point
  // through point_port, off the caller's path), so that a split attempt reads no point: it
  // waits for the last update and takes the zero-run scans only. `shape` gives dims, bins and
  // the space box (its front is not used).
  void track_begin(unsigned units, const SplitRequest& shape) override;
  bool track(unsigned unit, accel::Slot s, int delta, const sc_core::sc_time& t) override;  // false: a read error
  bool track_batch(const std::vector<TrackUpdate>& updates) override;
  void track_clear(unsigned unit) override;
  uint64_t tracked(unsigned unit) const override { return tracked_[unit]; }  // open nodes counted
  SplitDecision decide_tracked(unsigned unit, float beta, float radius, sc_core::sc_time& t) override;

  // The cycles a request of `count` nodes takes after its point reads (the passes and scans).
  uint64_t compute_cycles(size_t count, int dims, SplitMode mode, unsigned bins) const;
  static uint64_t compute_cycles(const Config& c, size_t count, int dims, SplitMode mode, unsigned bins);

  // The arithmetic of the golden's split rule, in the order it computes it (an RTL transactor
  // shares it): a coordinate's bin on an axis from `lo` in bins of width `w` (double); T_h =
  // beta * r_n / w_bin (double, beta and r_n as their float32 registers hold them); a run's
  // width float(run * w); the cut at the middle of the run of `run` bins from bin `first`.
  // The point reads of a request: each front node's point into `points`, one read issued a
  // cycle from local time `issue` through `port`. Returns how many were read (all, or up to the
  // one that got an error response); `done`: when the last of them (or the failed one) returned.
  static size_t read_points(accel::MemPort& port, const Config& c, const std::vector<accel::Slot>& front,
                            unsigned dims, const sc_core::sc_time& issue, std::vector<float>& points,
                            sc_core::sc_time& done);
  static int bin_of(float p, double lo, double w, unsigned bins);
  static double threshold_bins(float beta, float radius, double w);
  static float width_of(int run, double w);
  static float cut_of(double lo, double w, int first, int run);
  // Gap mode's test of axis `d` over `count` buffered points (`dims` floats each): updates
  // `best` when the axis' first largest gap qualifies and is wider. `proj`: scratch.
  static void gap_axis(const float* points, size_t count, unsigned dims, int d, float thresh,
                       std::vector<float>& proj, SplitDecision& best);

  const Config& config() const { return cfg_; }
  // prefix.{requests,points,passes,splits,busy_cycles,read_errors}.
  void add_counters(CounterList& list, const std::string& prefix) const { list_counters(list, prefix, c_); }
  // Zeroes what add_counters lists (at START: the counter window is one query).
  void reset_counters() { c_ = Counters{}; }
  struct Counters {
    uint64_t requests = 0, points = 0, passes = 0, splits = 0, busy_cycles = 0, read_errors = 0;
    uint64_t tracked_updates = 0, tracked_decisions = 0;
  };
  // prefix.{requests,points,passes,splits,busy_cycles,read_errors,tracked_updates,tracked_decisions}
  // (the RTL's transactor lists its counters with the same names).
  static void list_counters(CounterList& list, const std::string& prefix, const Counters& c);
  // Records each detection ("detect") and tracked decision ("decide") on `tl` (null: none).
  void set_timeline(Timeline* tl) {
    tl_ = tl;
    if (tl) track_ = tl->track("split", "split detector");
  }

 private:
  Timeline* tl_ = nullptr;
  Timeline::Track track_ = 0;
  // One axis: the Histogram pipeline's occupancy bitset and zero-run scan; the Gap
  // pipeline's sort and gap scan. Updates `best` when the axis wins.
  void histogram_axis(const SplitRequest& req, int d, SplitDecision& best);
  // The zero-run scan of one axis' occupancy bitset (occ_) and the threshold test.
  static void zero_runs(const std::vector<uint64_t>& occ, int d, double lo, double w, float beta, float radius,
                        SplitDecision& best);

  Config cfg_;
  std::vector<float> points_;     // the point buffer: count * dims floats
  std::vector<float> proj_;       // one axis' projections
  std::vector<uint64_t> occ_;     // one axis' occupancy bitset (bins bits)
  SplitRequest shape_{};          // the tracked histograms' dims, bins and box
  std::vector<std::vector<uint32_t>> counts_;  // per unit: dims * bins counters
  std::vector<uint64_t> tracked_;
  sc_core::sc_time updates_done_;  // absolute: when the last update's point read returned
  Counters c_;
};

}  // namespace arborist::vp::toolbox
