#pragma once
// The Split Detector's RTL (rtl/toolbox/split_detector.sv, Verilated) behind the block's one
// interface, SplitDetectorIf: chosen by accel.split.model=rtl. The transactor reads the points
// through its point_port (the platform's Point Memory, as the TLM model does) and bins them
// with the model's arithmetic (SplitDetector::bin_of); the RTL keeps the occupancy bitsets
// and the tracked histograms, scans the zero runs, compares them with the threshold and picks
// the axis. A call clocks the Verilated model itself, from the clock edge the compute starts
// on, for as many cycles as the RTL takes, and returns the completion that many cycles later,
// as the TLM model does. Gap mode (the software gap test, not the paper's detector) has no
// RTL: its requests run the TLM model's gap test in the transactor (rtl/README.md).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/common/mem_port.hpp"
#include "arborist/vp/toolbox/split_detector.hpp"
#include "arborist/vp/toolbox/split_detector_if.hpp"

namespace arborist::rtl {

class SplitDetectorRtl : public sc_core::sc_module, public vp::toolbox::SplitDetectorIf, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/split";
  enum class Variant { Chip, LzrOffByOne };  // LzrOffByOne: the test-only broken build (runs one bin long)
  // What the RTL is built with (rtl/CMakeLists.txt): bins, axis pipelines, points binned and
  // occupancy bits scanned per cycle, Tree Units with a tracked histogram.
  static unsigned max_bins();
  static unsigned axis_pipelines();
  static unsigned points_per_cycle();
  static unsigned lzr_bits_per_cycle();
  static unsigned units();
  // "" when `c` (under `prefix`) with `tree_units` Tree Units (accel.tree.units) is what the
  // RTL implements, else what is not, naming the parameter.
  static std::string config_error(const vp::toolbox::SplitDetector::Config& c, const std::string& prefix,
                                  unsigned tree_units);

  vp::accel::MemPort point_port;  // -> Point Memory

  // Throws std::invalid_argument on a config_error.
  SplitDetectorRtl(sc_core::sc_module_name name, const vp::toolbox::SplitDetector::Config& cfg, unsigned tree_units,
                   Variant variant = Variant::Chip);
  ~SplitDetectorRtl() override;

  vp::toolbox::SplitDecision detect(const vp::toolbox::SplitRequest& req, sc_core::sc_time& t, bool& ok) override;
  void track_begin(unsigned units, const vp::toolbox::SplitRequest& shape) override;
  bool track(unsigned unit, vp::accel::Slot s, int delta, const sc_core::sc_time& t) override;
  bool track_batch(const std::vector<vp::toolbox::TrackUpdate>& updates) override;
  void track_clear(unsigned unit) override;
  uint64_t tracked(unsigned unit) const override;
  vp::toolbox::SplitDecision decide_tracked(unsigned unit, float beta, float radius, sc_core::sc_time& t) override;

  // The TLM model's counters (SplitDetector::add_counters), with its names.
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override;
  void trace(const std::string& path) override;

  uint64_t last_cycles() const { return last_cycles_; }  // the RTL cycles of the last detect()/decide_tracked()

 private:
  struct Model;
  void tick(uint64_t cycle);  // one clock edge, stamped at `cycle` (never before the last stamp)
  void tick_while_busy(uint64_t c0, uint64_t& cycles);  // ticks at c0 + cycles++ while the RTL is busy
  // Sets the request's registers: dims, bins, per axis the threshold (in bins) and bin width.
  void set_registers(int dims, unsigned bins, const double* extent, float beta, float radius);
  // Clocks a scan (after a request's bins, or a tracked decision) from cycle `c0` until done;
  // returns the cycles and the RTL's decision (its cut from the model's arithmetic).
  uint64_t run_scan(uint64_t c0, uint64_t cycles, const double* lo, const double* extent, unsigned bins,
                    vp::toolbox::SplitDecision& best);

  vp::toolbox::SplitDetector::Config cfg_;
  std::unique_ptr<Model> m_;
  uint64_t trace_last_ = 0;
  bool ticked_ = false;
  uint64_t last_cycles_ = 0;
  std::vector<float> points_, proj_;
  vp::toolbox::SplitRequest shape_{};
  unsigned units_ = 0;
  sc_core::sc_time updates_done_;
  bool warned_gap_ = false;
  vp::toolbox::SplitDetector::Counters c_;
};

}  // namespace arborist::rtl
