#pragma once
// The Commit Arbiter's RTL (rtl/toolbox/commit_arbiter.sv, Verilated) behind the block's one
// interface, CommitArbiterIf: chosen by accel.arbiter.model=rtl. A call of resolve() clocks the
// Verilated model itself, cycle by cycle at the block's clock, for as many cycles as the RTL
// takes (claims in one a cycle, then until `done`), and returns the completion at that many
// cycles after the clock edge the round starts on, as the TLM model does: the caller's local
// time stays valid (temporal decoupling), and the cycles are the RTL's own.
#include <cstdint>
#include <memory>
#include <string>

#include <systemc>

#include "arborist/rtl/rtl_block.hpp"
#include "arborist/vp/common/counter_list.hpp"
#include "arborist/vp/toolbox/commit_arbiter.hpp"
#include "arborist/vp/toolbox/commit_arbiter_if.hpp"

namespace arborist::rtl {

class CommitArbiterRtl : public sc_core::sc_module, public vp::toolbox::CommitArbiterIf, public RtlBlock {
 public:
  enum class Variant { Chip, TieFlip };  // TieFlip: the test-only broken build (tree tie-break reversed)
  // The RTL's table capacity (distinct nodes per round) and compare stage, fixed when it is
  // Verilated (rtl/CMakeLists.txt).
  static unsigned depth();
  static unsigned compare_cycles();
  // "" when `c` is what the RTL implements (one claim a cycle, its compare stage), else what
  // is not, naming the parameter under `prefix`.
  static std::string config_error(const vp::toolbox::CommitArbiter::Config& c, const std::string& prefix);

  // Throws std::invalid_argument on a config_error.
  CommitArbiterRtl(sc_core::sc_module_name name, const vp::toolbox::CommitArbiter::Config& cfg,
                   Variant variant = Variant::Chip);
  ~CommitArbiterRtl() override;

  void resolve(const std::vector<vp::toolbox::Claim>& claims, std::vector<vp::toolbox::Claim>& winners,
               sc_core::sc_time& t) override;

  void add_counters(vp::CounterList& list, const std::string& prefix) const override;
  void reset_counters() override;
  void trace(const std::string& path) override;

  uint64_t last_cycles() const { return last_cycles_; }  // the RTL cycles of the last resolve()

 private:
  struct Model;
  void tick();

  vp::toolbox::CommitArbiter::Config cfg_;
  std::unique_ptr<Model> m_;
  uint64_t cycle_ = 0;  // the model's own clock count (the trace's time base is simulated time)
  uint64_t trace_base_ = 0;
  uint64_t last_cycles_ = 0;
  uint64_t rounds_ = 0, claims_ = 0, winners_ = 0, conflicts_ = 0, busy_cycles_ = 0;
};

}  // namespace arborist::rtl
