#pragma once
// The LPE's reorder buffer in RTL (rtl/lpe/reorder_buffer.sv, Verilated) behind the block's one
// interface, ReorderBufferIf: chosen by accel.lpe.rob.model=rtl, one per Tree Unit. The ring (z,
// g(z), READY), its head and tail, the issue check under L, the in-order commit check and the
// flush with its tail rewind are the RTL's; beside it the transactor keeps each entry's times
// (the scheduler's, indexed as the ring is). A transaction clocks the model itself: its request
// in one cycle and, for validate and flush, the cycles until the RTL answers, each a clock
// period of local time (a flush waits while the scheduler pushes a handed-back node: those
// cycles are skipped). Allocate, complete, commit and begin take their one cycle inside the
// scheduler's own cycles (no time, as the TLM model); reads and the occupancy are combinational.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/lpe/reorder_buffer.hpp"

namespace arborist::rtl {

class ReorderBufferRtl : public vp::lpe::ReorderBufferBase, public RtlBlock {
 public:
  static constexpr const char* kMsgType = "arborist/rtl/reorder_buffer";
  // Chip: the chip's build. OffByOne: the test-only broken build (issue allows L + 1 beyond the
  // head). Small: a test-only build of another depth and latencies (the calibration's second point).
  enum class Variant { Chip, OffByOne, Small };
  // The RTL's entries and cycles, fixed when it is Verilated (rtl/CMakeLists.txt).
  static unsigned depth(Variant v = Variant::Chip);
  static unsigned validate_cycles(Variant v = Variant::Chip);
  static unsigned flush_cycles(Variant v = Variant::Chip);
  // "" when `c` is what the build implements, else what is not, naming the parameter under `prefix`.
  static std::string config_error(const Config& c, const std::string& prefix, Variant v = Variant::Chip);

  // Throws std::invalid_argument on a config_error.
  ReorderBufferRtl(sc_core::sc_module_name name, const Config& cfg, Variant variant = Variant::Chip);
  ~ReorderBufferRtl() override;

  void begin(uint32_t lookahead) override;
  Occupancy occupancy() override;
  bool read(uint64_t seq, Entry& out) override;
  bool allocate(vp::accel::Slot z, float g, const sc_core::sc_time& at, uint64_t& seq) override;
  bool mark_ready(uint64_t seq, const sc_core::sc_time& at) override;
  bool validate(Entry& head, sc_core::sc_time& t) override;
  bool commit(uint64_t seq) override;
  FlushResult flush(uint64_t from, const HandBack& back, sc_core::sc_time& t) override;

  // The ring's counters of this unit (the chip lists them summed, through the control unit).
  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override { c_ = Counters{}; }
  void trace(const std::string& path) override;

  uint64_t last_cycles() const { return last_cycles_; }  // the RTL cycles of the last transaction
  uint64_t cycles() const { return cycle_; }             // every cycle the model was clocked

 private:
  struct Model;
  void tick();
  void sideband(uint64_t seq, Entry& e) const;
  Variant variant_;
  std::unique_ptr<Model> m_;
  std::vector<sc_core::sc_time> issued_, ready_;  // per ring index
  uint64_t cycle_ = 0, trace_last_ = 0, last_cycles_ = 0;
};

}  // namespace arborist::rtl
