#pragma once
// The debugger's view of the host core: a DebugTarget over the same CoreRunner that free-runs
// the firmware, so a gdb session steps the core with all of its timing. The GDB server runs
// inside the core's SC_THREAD (set_debug_session), where stepping may advance simulated time.
#include <cstdint>

#include "arborist/vp/debug/debug_target.hpp"
#include "arborist/vp/soc/core_runner.hpp"

namespace arborist::vp {

class GdbBridge : public DebugTarget {
 public:
  GdbBridge(CoreRunner& runner, uint16_t port);

  uint32_t read_reg(unsigned i) override;
  void write_reg(unsigned i, uint32_t v) override;
  bool read_mem(uint32_t addr, uint8_t* out, size_t n) override;
  bool write_mem(uint32_t addr, const uint8_t* in, size_t n) override;
  Stop step() override;
  Stop resume(const std::function<bool(uint32_t pc)>& should_stop) override;
  void kill() override;

 private:
  void session();
  Stop stop_after_step();

  CoreRunner& runner_;
  uint16_t port_;
};

}  // namespace arborist::vp
